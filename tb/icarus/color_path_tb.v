// SPDX-License-Identifier: Apache-2.0
// Icarus Verilog bench of color_path: the stimulus of bench_sim's bare Verilator loop, for the simulation-speed comparison.
`timescale 1ns / 1ps
`default_nettype none

// Frames of W x H pixels, pixel (x, y) of frame f = (977x + 1291y + 31f) mod 65536, presented
// one per clock whenever the core is ready, the output always ready, two colour boxes; runs
// +cycles=N clocks after reset and prints the handshake counts and output hashes, which
// bench_sim's bare loop and test_icarus reproduce exactly.
module color_path_tb;
  localparam integer W = 64; // frame width, the bare loop's kFrameW
  localparam integer H = 48; // frame height, the bare loop's kFrameH

  reg clk = 1'b0;
  reg rst = 1'b1;
  reg [15:0] tdata = 16'd0;
  reg tvalid = 1'b0;
  reg tlast = 1'b0;
  reg tuser = 1'b0;
  wire tready;
  wire [31:0] m_tdata;
  wire m_tvalid, m_tlast, m_tuser;
  wire [4:0] frame_err;
  wire overflow;
  wire [23:0] overflow_count;

  color_path u_dut (
    .clk(clk), .rst(rst),
    .s_axis_tdata(tdata), .s_axis_tvalid(tvalid), .s_axis_tready(tready),
    .s_axis_tlast(tlast), .s_axis_tuser(tuser),
    .m_axis_tdata(m_tdata), .m_axis_tvalid(m_tvalid), .m_axis_tready(1'b1),
    .m_axis_tlast(m_tlast), .m_axis_tuser(m_tuser),
    // Two wide colour boxes, so records come often (bench_sim's ColorStim: the same).
    .color_en_i(2'b11), .h_lo_i(16'h8000), .h_hi_i(16'hFF7F), .s_lo_i(16'h4040),
    .s_hi_i(16'hFFFF), .v_lo_i(16'h4040), .v_hi_i(16'hFFFF),
    .width_i(W[10:0]), .height_i(H[9:0]), .err_clear_i(1'b0), .frame_err_o(frame_err),
    .overflow_o(overflow), .overflow_count_o(overflow_count)
  );

  always #5 clk = ~clk;

  integer x = 0, y = 0, f = 0, cycles = 0, max_cycles = 0, pixels_in = 0, outs = 0;

  // Every output beat folded into a 32-bit hash (hash * 961 + tdata * 31 + {tlast, tuser},
  // modulo 2^32), so the printed line compares data as well as counts (bench/bare.hpp: fold).
  reg [31:0] hash = 32'd0;
  wire [31:0] hash_d = m_tvalid ? hash * 32'd961 + m_tdata * 32'd31 + {m_tlast, m_tuser} : hash;

  // The next pixel goes on the bus once the current one is taken (or none is on it).
  always @(posedge clk) begin
    if (!rst) begin
      cycles <= cycles + 1;
      hash <= hash_d;
      if (tvalid && tready) pixels_in <= pixels_in + 1;
      if (m_tvalid) outs <= outs + 1;
      if (!tvalid || tready) begin
        tvalid <= 1'b1;
        tdata <= (977 * x + 1291 * y + 31 * f) & 65535;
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
        $display("cycles=%0d pixels=%0d records=%0d hash=%08x", cycles + 1,
                 pixels_in + (tvalid && tready), outs + m_tvalid, hash_d);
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
