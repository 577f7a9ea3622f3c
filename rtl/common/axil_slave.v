// SPDX-License-Identifier: Apache-2.0
// AXI4-Lite slave: turns the five channels into a one-cycle register port, one access at a time.
`default_nettype none
`include "helios_check.vh"

// Write address and write data are taken independently, in either order or together, and held
// until both are there; the write then happens in one cycle on the register port and its
// response waits on B until the master takes it. A new address or data beat is taken only once
// the previous one has been used, so a master that holds BREADY (or RREADY) low stalls its own
// channel and nothing else: no beat is lost and nothing deadlocks. A read happens on the
// register port in the cycle its address is taken (exactly once, which is what a FIFO pop
// needs) and its data waits on R. Reads and writes are independent; when both reach the
// register port in one cycle the register block sees both (it gives a read the value before the
// write). Address bits [1:0] are ignored: AXI4-Lite transfers whole words.
module axil_slave #(
  parameter integer ADDR_W = 12 // byte-address bits, 3..32
) (
  input  wire              clk,
  input  wire              rst,

  input  wire [ADDR_W-1:0] s_axil_awaddr,
  input  wire [2:0]        s_axil_awprot,  // not used
  input  wire              s_axil_awvalid,
  output wire              s_axil_awready,
  input  wire [31:0]       s_axil_wdata,
  input  wire [3:0]        s_axil_wstrb,
  input  wire              s_axil_wvalid,
  output wire              s_axil_wready,
  output wire [1:0]        s_axil_bresp,   // OKAY, or SLVERR for an unmapped address
  output wire              s_axil_bvalid,
  input  wire              s_axil_bready,
  input  wire [ADDR_W-1:0] s_axil_araddr,
  input  wire [2:0]        s_axil_arprot,  // not used
  input  wire              s_axil_arvalid,
  output wire              s_axil_arready,
  output wire [31:0]       s_axil_rdata,
  output wire [1:0]        s_axil_rresp,
  output wire              s_axil_rvalid,
  input  wire              s_axil_rready,

  // Register port: each strobe is one access, answered combinationally in its cycle.
  output wire              reg_wr_o,
  output wire [ADDR_W-1:0] reg_wr_addr_o,  // word aligned
  output wire [31:0]       reg_wr_data_o,
  output wire [3:0]        reg_wr_strb_o,
  input  wire              reg_wr_err_i,   // the address is not mapped
  output wire              reg_rd_o,
  output wire [ADDR_W-1:0] reg_rd_addr_o,  // word aligned
  input  wire [31:0]       reg_rd_data_i,
  input  wire              reg_rd_err_i    // not mapped, or an empty FIFO
);

  generate
    if (ADDR_W < 3 || ADDR_W > 32) begin : gen_bad_addr_w
      `HELIOS_PARAM_ERROR("axil_slave: ADDR_W must be in 3..32")
    end
  endgenerate

  localparam [1:0] RESP_OKAY   = 2'b00;
  localparam [1:0] RESP_SLVERR = 2'b10;

  // Write side: one held address, one held data beat, one pending response.
  reg              aw_held_q, aw_held_d;
  reg [ADDR_W-1:0] aw_addr_q, aw_addr_d;
  reg              w_held_q, w_held_d;
  reg [31:0]       w_data_q, w_data_d;
  reg [3:0]        w_strb_q, w_strb_d;
  reg              b_valid_q, b_valid_d;
  reg [1:0]        b_resp_q, b_resp_d;

  wire aw_hs = s_axil_awvalid && !aw_held_q;
  wire w_hs  = s_axil_wvalid && !w_held_q;
  // The beats that will be held after this cycle, whether they arrived now or earlier.
  wire              aw_have = aw_held_q || aw_hs;
  wire              w_have  = w_held_q || w_hs;
  wire [ADDR_W-1:0] wr_addr = aw_held_q ? aw_addr_q : s_axil_awaddr;
  wire [31:0]       wr_data = w_held_q ? w_data_q : s_axil_wdata;
  wire [3:0]        wr_strb = w_held_q ? w_strb_q : s_axil_wstrb;
  // A write goes ahead once both halves are there and the previous response has been taken.
  wire              b_free  = !b_valid_q || s_axil_bready;
  wire              wr_go   = aw_have && w_have && b_free;

  always @(*) begin
    aw_held_d = aw_have && !wr_go;
    aw_addr_d = aw_hs ? s_axil_awaddr : aw_addr_q;
    w_held_d  = w_have && !wr_go;
    w_data_d  = w_hs ? s_axil_wdata : w_data_q;
    w_strb_d  = w_hs ? s_axil_wstrb : w_strb_q;
    b_valid_d = b_valid_q && !s_axil_bready;
    b_resp_d  = b_resp_q;
    if (wr_go) begin
      b_valid_d = 1'b1;
      b_resp_d  = reg_wr_err_i ? RESP_SLVERR : RESP_OKAY;
    end
  end

  // Read side: one pending response.
  reg        r_valid_q, r_valid_d;
  reg [31:0] r_data_q, r_data_d;
  reg [1:0]  r_resp_q, r_resp_d;

  // Only registers decide ARREADY, so no path runs from RREADY to ARREADY (a read every
  // other cycle is plenty for a register bus).
  wire ar_hs = s_axil_arvalid && !r_valid_q;

  always @(*) begin
    r_valid_d = r_valid_q && !s_axil_rready;
    r_data_d  = r_data_q;
    r_resp_d  = r_resp_q;
    if (ar_hs) begin
      r_valid_d = 1'b1;
      r_data_d  = reg_rd_err_i ? 32'd0 : reg_rd_data_i;
      r_resp_d  = reg_rd_err_i ? RESP_SLVERR : RESP_OKAY;
    end
  end

  // Handshake state is reset; the held beats and responses are qualified by it.
  always @(posedge clk) begin
    if (rst) begin
      aw_held_q <= 1'b0;
      w_held_q  <= 1'b0;
      b_valid_q <= 1'b0;
      r_valid_q <= 1'b0;
    end else begin
      aw_held_q <= aw_held_d;
      w_held_q  <= w_held_d;
      b_valid_q <= b_valid_d;
      r_valid_q <= r_valid_d;
    end
  end

  always @(posedge clk) begin
    aw_addr_q <= aw_addr_d;
    w_data_q  <= w_data_d;
    w_strb_q  <= w_strb_d;
    b_resp_q  <= b_resp_d;
    r_data_q  <= r_data_d;
    r_resp_q  <= r_resp_d;
  end

  assign s_axil_awready = !aw_held_q;
  assign s_axil_wready  = !w_held_q;
  assign s_axil_bvalid  = b_valid_q;
  assign s_axil_bresp   = b_resp_q;
  assign s_axil_arready = !r_valid_q;
  assign s_axil_rvalid  = r_valid_q;
  assign s_axil_rdata   = r_data_q;
  assign s_axil_rresp   = r_resp_q;

  assign reg_wr_o      = wr_go;
  assign reg_wr_addr_o = {wr_addr[ADDR_W-1:2], 2'b00};
  assign reg_wr_data_o = wr_data;
  assign reg_wr_strb_o = wr_strb;
  assign reg_rd_o      = ar_hs;
  assign reg_rd_addr_o = {s_axil_araddr[ADDR_W-1:2], 2'b00};

  wire unused_prot = ^{s_axil_awprot, s_axil_arprot, wr_addr[1:0], s_axil_araddr[1:0]};

endmodule

`default_nettype wire
