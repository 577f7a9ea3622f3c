// SPDX-License-Identifier: Apache-2.0
// RGB565 to 8-bit gray, bit-exact with OpenCV's cvtColor(COLOR_RGB2GRAY) on the RGB888 expansion.
`default_nettype none

// docs/rgb565_to_gray.md: each channel is widened to 8 bits by replicating its top bits
// (so 0 -> 0 and full scale -> 255), then Y = (9798 R + 19235 G + 3735 B + 2^14) >> 15,
// OpenCV 4's 15-bit gray weights with rounding (not the 14-bit YUV set, which differs on
// some colors). The weights sum to 2^15, so Y <= 255.
// Two stages, one pixel per clock; a stalled sink holds both stages (ready is the
// pipeline enable).
module rgb565_to_gray (
  input  wire                clk,
  input  wire                rst,

  input  wire [RGB565_W-1:0] s_axis_tdata,  // {R, G, B} (RGB565_*)
  input  wire                s_axis_tvalid,
  output wire                s_axis_tready,
  input  wire                s_axis_tlast,
  input  wire                s_axis_tuser,

  output wire [7:0]          m_axis_tdata,
  output wire                m_axis_tvalid,
  input  wire                m_axis_tready,
  output wire                m_axis_tlast,
  output wire                m_axis_tuser
);

  `include "helios_formats.vh"

  localparam [14:0] R2Y = 15'd9798;
  localparam [14:0] G2Y = 15'd19235;
  localparam [14:0] B2Y = 15'd3735;

  // Only an output register that the sink does not take stops the pipeline.
  wire ce = m_axis_tready || !m_axis_tvalid;

  wire [7:0] r8;
  wire [7:0] g8;
  wire [7:0] b8;

  rgb565_expand u_expand (
    .rgb565_i(s_axis_tdata),
    .r8_o    (r8),
    .g8_o    (g8),
    .b8_o    (b8)
  );

  // Stage 1: the three weighted channels.
  reg        s1_valid_q;
  reg        s1_last_q;
  reg        s1_user_q;
  reg [22:0] r_w_q;
  reg [22:0] g_w_q;
  reg [22:0] b_w_q;

  always @(posedge clk) begin
    if (ce) begin
      r_w_q     <= r8 * R2Y;
      g_w_q     <= g8 * G2Y;
      b_w_q     <= b8 * B2Y;
      s1_last_q <= s_axis_tlast;
      s1_user_q <= s_axis_tuser;
    end
  end

  // Stage 2: sum, round, drop the 15 fraction bits.
  reg        s2_valid_q;
  reg        s2_last_q;
  reg        s2_user_q;
  reg [7:0]  gray_q;

  wire [23:0] sum = {1'b0, r_w_q} + {1'b0, g_w_q} + {1'b0, b_w_q} + 24'd16384;

  always @(posedge clk) begin
    if (ce) begin
      gray_q    <= sum[22:15];
      s2_last_q <= s1_last_q;
      s2_user_q <= s1_user_q;
    end
  end

  always @(posedge clk) begin
    if (rst) begin
      s1_valid_q <= 1'b0;
      s2_valid_q <= 1'b0;
    end else if (ce) begin
      s1_valid_q <= s_axis_tvalid;
      s2_valid_q <= s1_valid_q;
    end
  end

  // The rounded sum never exceeds 255.5 * 2^15, so bit 23 is always 0; the fraction is dropped.
  wire unused_sum = ^{sum[23], sum[14:0]};

  assign s_axis_tready = ce;
  assign m_axis_tdata  = gray_q;
  assign m_axis_tvalid = s2_valid_q;
  assign m_axis_tlast  = s2_last_q;
  assign m_axis_tuser  = s2_user_q;

`ifdef FORMAL
  // Proven by `make formal` (docs/robustness.md) with free inputs: the output beat is held,
  // unchanged, until taken, and every input beat, tlast and tuser comes out exactly once.
  `include "helios_formal.vh"
  `HELIOS_FORMAL_RESET
  `HELIOS_FORMAL_AXIS_PIPE({s2_valid_q, s1_valid_q}, {s2_last_q, s1_last_q}, {s2_user_q, s1_user_q})
`endif

endmodule

`default_nettype wire
