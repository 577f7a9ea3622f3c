// SPDX-License-Identifier: Apache-2.0
// SRAM controller of the template matcher: image writes, result writes and dispatcher reads onto one pipelined 32-bit SRAM port.
`default_nettype none
`include "helios_check.vh"

// One request per clock reaches the SRAM, so its full bandwidth is available (thesis 3.4.2):
// the latency is hidden by carrying each read's tag down a pipeline as long as the SRAM's,
// so reads never wait for one another. Writes win the port: the image writer is fed by the
// camera and holds at most one word, so it always goes first; the auxiliary writer (the system
// top's result write-back) goes next, and the dispatcher, which can wait a cycle, last. The
// SRAM port is registered so the board's pad timing does not depend on the clients' logic.
module tm_sram_ctrl #(
  parameter integer ADDR_W   = 20, // SRAM word address bits (20: 4 MiB of 32-bit words)
  parameter integer TAG_W    = 14, // bits of the read tag returned with the data
  parameter integer SRAM_LAT = 3   // cycles from the SRAM sampling a read to its data, 1..8
) (
  input  wire              clk,
  input  wire              rst,

  // Write client (image address manager).
  input  wire              wr_valid_i,
  output wire              wr_ready_o,
  input  wire [ADDR_W-1:0] wr_addr_i,
  input  wire [31:0]       wr_data_i,

  // Auxiliary write client (result write-back); tie aux_wr_valid_i low when unused.
  input  wire              aux_wr_valid_i,
  output wire              aux_wr_ready_o,
  input  wire [ADDR_W-1:0] aux_wr_addr_i,
  input  wire [31:0]       aux_wr_data_i,

  // Read client (dispatcher); the data returns with the tag, in request order.
  input  wire              rd_valid_i,
  output wire              rd_ready_o,
  input  wire [ADDR_W-1:0] rd_addr_i,
  input  wire [TAG_W-1:0]  rd_tag_i,
  output wire              rd_valid_o,
  output wire [31:0]       rd_data_o,
  output wire [TAG_W-1:0]  rd_tag_o,

  // SRAM: a read sampled at edge c has its word on sram_rdata_i for edge c + SRAM_LAT.
  output wire              sram_rd_o,
  output wire              sram_wr_o,
  output wire [ADDR_W-1:0] sram_addr_o,
  output wire [31:0]       sram_wdata_o,
  input  wire [31:0]       sram_rdata_i
);

  generate
    if (SRAM_LAT < 1 || SRAM_LAT > 8) begin : gen_bad_lat
      `HELIOS_PARAM_ERROR("tm_sram_ctrl: SRAM_LAT must be in 1..8")
    end
  endgenerate

  wire do_wr  = wr_valid_i;
  wire do_aux = aux_wr_valid_i && !wr_valid_i;
  wire do_rd  = rd_valid_i && !wr_valid_i && !aux_wr_valid_i;

  reg              rd_q;
  reg              wr_q;
  reg [ADDR_W-1:0] addr_q;
  reg [31:0]       wdata_q;
  reg [TAG_W-1:0]  tag_q;

  // Stage k holds the read the SRAM sampled k edges ago (stage 0: the one on the port now).
  reg [SRAM_LAT:0]  pipe_valid_q;
  reg [TAG_W-1:0]   pipe_tag_q [0:SRAM_LAT];
  reg               out_valid_q;
  reg [31:0]        out_data_q;
  reg [TAG_W-1:0]   out_tag_q;

  integer k;

  // Control state is reset; addresses, data and tags are qualified by their valid bits.
  always @(posedge clk) begin
    if (rst) begin
      rd_q         <= 1'b0;
      wr_q         <= 1'b0;
      pipe_valid_q <= {(SRAM_LAT+1){1'b0}};
      out_valid_q  <= 1'b0;
    end else begin
      rd_q         <= do_rd;
      wr_q         <= do_wr || do_aux;
      pipe_valid_q <= {pipe_valid_q[SRAM_LAT-1:0], rd_q};
      out_valid_q  <= pipe_valid_q[SRAM_LAT-1];
    end
  end

  always @(posedge clk) begin
    addr_q        <= do_wr ? wr_addr_i : (do_aux ? aux_wr_addr_i : rd_addr_i);
    wdata_q       <= do_wr ? wr_data_i : aux_wr_data_i;
    tag_q         <= rd_tag_i;
    pipe_tag_q[0] <= tag_q;
    for (k = 1; k <= SRAM_LAT; k = k + 1) pipe_tag_q[k] <= pipe_tag_q[k-1];
    out_data_q    <= sram_rdata_i;
    out_tag_q     <= pipe_tag_q[SRAM_LAT-1];
  end

  assign wr_ready_o   = 1'b1;
  assign aux_wr_ready_o = !wr_valid_i;
  assign rd_ready_o   = !wr_valid_i && !aux_wr_valid_i;
  assign rd_valid_o   = out_valid_q;
  assign rd_data_o    = out_data_q;
  assign rd_tag_o     = out_tag_q;
  assign sram_rd_o    = rd_q;
  assign sram_wr_o    = wr_q;
  assign sram_addr_o  = addr_q;
  assign sram_wdata_o = wdata_q;

  wire unused_pipe = ^{pipe_valid_q[SRAM_LAT], pipe_tag_q[SRAM_LAT]};

endmodule

`default_nettype wire
