// SPDX-License-Identifier: Apache-2.0
// Icarus Verilog bench of harris_core: the stimulus of bench_sim's bare Verilator loop, for the simulation-speed comparison.
`timescale 1ns / 1ps
`default_nettype none

// Frames of W x H pixels, pixel (x, y) of frame f = (7x + 13y + f) mod 256, presented one per
// clock whenever the core is ready, every output always ready; runs +cycles=N clocks after reset
// and prints the handshake counts and output hashes, which bench_sim's bare loop and
// test_icarus reproduce exactly.
module harris_core_tb;
  localparam integer W = 64; // frame width (width_i), the bare loop's kFrameW
  localparam integer H = 48; // frame height (height_i), the bare loop's kFrameH

  reg clk = 1'b0;
  reg rst = 1'b1;
  reg [7:0] tdata = 8'd0;
  reg tvalid = 1'b0;
  reg tlast = 1'b0;
  reg tuser = 1'b0;
  wire tready;
  wire [31:0] feat_tdata;
  wire feat_tvalid, feat_tlast, feat_tuser;
  wire [15:0] str_tdata;
  wire str_tvalid, str_tlast, str_tuser;
  wire [4:0] frame_err;

  harris_core u_dut (
    .clk(clk), .rst(rst),
    .s_axis_tdata(tdata), .s_axis_tvalid(tvalid), .s_axis_tready(tready),
    .s_axis_tlast(tlast), .s_axis_tuser(tuser),
    .m_axis_feat_tdata(feat_tdata), .m_axis_feat_tvalid(feat_tvalid), .m_axis_feat_tready(1'b1),
    .m_axis_feat_tlast(feat_tlast), .m_axis_feat_tuser(feat_tuser),
    .m_axis_strength_tdata(str_tdata), .m_axis_strength_tvalid(str_tvalid),
    .m_axis_strength_tready(1'b1), .m_axis_strength_tlast(str_tlast),
    .m_axis_strength_tuser(str_tuser),
    .width_i(W[10:0]), .height_i(H[9:0]), .threshold_i(13'd0), .nms_en_i(1'b1),
    .err_clear_i(1'b0), .frame_err_o(frame_err)
  );

  always #5 clk = ~clk;

  integer x = 0, y = 0, f = 0, cycles = 0, max_cycles = 0, pixels_in = 0, feats = 0, strengths = 0;

  // Every output beat folded into a 32-bit hash (hash * 961 + tdata * 31 + {tlast, tuser},
  // modulo 2^32), so the printed line compares data as well as counts (bench/bare.hpp: fold).
  reg [31:0] feat_hash = 32'd0;
  wire [31:0] feat_hash_d =
      feat_tvalid ? feat_hash * 32'd961 + feat_tdata * 32'd31 + {feat_tlast, feat_tuser}
                  : feat_hash;
  reg [31:0] str_hash = 32'd0;
  wire [31:0] str_hash_d =
      str_tvalid ? str_hash * 32'd961 + str_tdata * 32'd31 + {str_tlast, str_tuser} : str_hash;

  // The next pixel goes on the bus once the current one is taken (or none is on it).
  always @(posedge clk) begin
    if (!rst) begin
      cycles <= cycles + 1;
      feat_hash <= feat_hash_d;
      str_hash <= str_hash_d;
      if (tvalid && tready) pixels_in <= pixels_in + 1;
      if (feat_tvalid) feats <= feats + 1;
      if (str_tvalid) strengths <= strengths + 1;
      if (!tvalid || tready) begin
        tvalid <= 1'b1;
        tdata <= (7 * x + 13 * y + f) & 255;
        tlast <= x == W - 1;
        tuser <= x == 0 && y == 0;
        if (x == W - 1) begin
          x <= 0;
          if (y == H - 1) begin
            y <= 0;
            f <= f + 1;
          end else begin
            y <= y + 1;
          end
        end else begin
          x <= x + 1;
        end
      end
      if (cycles + 1 == max_cycles) begin
        $display("cycles=%0d pixels=%0d features=%0d strengths=%0d feat_hash=%08x str_hash=%08x",
                 cycles + 1, pixels_in + (tvalid && tready), feats + feat_tvalid,
                 strengths + str_tvalid, feat_hash_d, str_hash_d);
        $finish;
      end
    end
  end

  initial begin
    if (!$value$plusargs("cycles=%d", max_cycles)) max_cycles = 10000;
    repeat (4) @(posedge clk);
    rst <= 1'b0;
  end
endmodule
