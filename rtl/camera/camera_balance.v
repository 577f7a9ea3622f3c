// SPDX-License-Identifier: Apache-2.0
// Colour balance: per-channel U4.8 gains set at run time, rounded half up and saturated, one pixel per clock.
`default_nettype none
`include "helios_check.vh"

// docs/camera.md section 5: out = min((in * gain + 128) >> 8, 2^DATA_W - 1) per channel. The
// gains are sampled with each frame's tuser beat, which already uses the new values, so a frame
// is balanced with one set. Two stages (products, then rounding and saturation) on one enable;
// a stalled sink holds both.
module camera_balance #(
  parameter integer DATA_W = 10  // bits per channel, 8..16
) (
  input  wire                clk,
  input  wire                rst,

  input  wire [3*DATA_W-1:0] s_axis_tdata,  // {R, G, B}, channel c at [c*DATA_W +: DATA_W]
  input  wire                s_axis_tvalid,
  output wire                s_axis_tready,
  input  wire                s_axis_tlast,
  input  wire                s_axis_tuser,

  output wire [3*DATA_W-1:0] m_axis_tdata,  // {R, G, B}, balanced
  output wire                m_axis_tvalid,
  input  wire                m_axis_tready,
  output wire                m_axis_tlast,
  output wire                m_axis_tuser,

  input  wire [11:0]         gain_r_i,      // U4.8 (CAM_GAIN_W bits, 256 = 1.0), sampled with tuser
  input  wire [11:0]         gain_g_i,
  input  wire [11:0]         gain_b_i
);

  `include "helios_formats.vh"

  generate
    if (DATA_W < 8 || DATA_W > 16) begin : gen_bad_data
      `HELIOS_PARAM_ERROR("camera_balance: DATA_W must be in 8..16")
    end
    if (CAM_GAIN_W != 12 || CAM_GAIN_FRAC != 8) begin : gen_bad_gain
      `HELIOS_PARAM_ERROR("camera_balance: the gain ports are declared for U4.8")
    end
  endgenerate

  localparam integer P_W = DATA_W + CAM_GAIN_W;  // product bits

  wire ce = m_axis_tready || !m_axis_tvalid;
  wire hs = ce && s_axis_tvalid;

  // The gains of the frame in progress; a tuser beat uses (and keeps) the inputs.
  reg  [35:0] gains_q;
  wire [35:0] gains = s_axis_tuser ? {gain_r_i, gain_g_i, gain_b_i} : gains_q;

  always @(posedge clk) begin
    if (rst) begin
      gains_q <= {3{CAM_GAIN_ONE[11:0]}};
    end else if (hs && s_axis_tuser) begin
      gains_q <= gains;
    end
  end

  // The gain of each channel, indexed like the tdata word's channels (CAM_RGB_*). Wires, not a
  // function called in the loop below: Verilator 5.006 counts a function's line-coverage points
  // with the argument of its previous call, so one branch would never count.
  wire [11:0] gain_ch [0:2];
  assign gain_ch[CAM_RGB_R] = gains[35:24];
  assign gain_ch[CAM_RGB_G] = gains[23:12];
  assign gain_ch[CAM_RGB_B] = gains[11:0];

  // Stage 1: the three products.
  reg           s1_valid_q;
  reg           s1_last_q;
  reg           s1_user_q;
  reg [P_W-1:0] prod_q [0:2];   // indexed by channel (CAM_RGB_*)

  integer ch;
  always @(posedge clk) begin
    if (ce) begin
      for (ch = 0; ch < 3; ch = ch + 1) begin
        prod_q[ch] <= s_axis_tdata[ch*DATA_W +: DATA_W] * gain_ch[ch];
      end
      s1_last_q <= s_axis_tlast;
      s1_user_q <= s_axis_tuser;
    end
  end

  // Stage 2: round half up, drop the fraction, saturate.
  reg                s2_valid_q;
  reg                s2_last_q;
  reg                s2_user_q;
  reg [3*DATA_W-1:0] out_q;

  localparam [P_W:0] HALF = 1 << (CAM_GAIN_FRAC - 1);

  wire [3*DATA_W-1:0] balanced;
  genvar gc;
  generate
    for (gc = 0; gc < 3; gc = gc + 1) begin : gen_round
      wire [P_W:0] rounded = {1'b0, prod_q[gc]} + HALF;
      // Anything above DATA_W bits after the shift saturates.
      assign balanced[gc*DATA_W +: DATA_W] =
        (rounded[P_W:CAM_GAIN_FRAC+DATA_W] != 0) ? {DATA_W{1'b1}} : rounded[CAM_GAIN_FRAC +: DATA_W];
      wire unused_frac = ^rounded[CAM_GAIN_FRAC-1:0];
    end
  endgenerate

  always @(posedge clk) begin
    if (ce) begin
      out_q     <= balanced;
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

  assign s_axis_tready = ce;
  assign m_axis_tdata  = out_q;
  assign m_axis_tvalid = s2_valid_q;
  assign m_axis_tlast  = s2_last_q;
  assign m_axis_tuser  = s2_user_q;

`ifdef FORMAL
  // Proven by `make formal` (docs/robustness.md) with free inputs: the output beat is held,
  // unchanged, until taken, and every input beat, tlast and tuser comes out exactly once.
  `include "helios_formal.vh"
  `HELIOS_FORMAL_RESET
  `HELIOS_FORMAL_AXIS_PIPE({s2_valid_q, s1_valid_q},
                          {s2_last_q, s1_last_q},
                          {s2_user_q, s1_user_q})
`endif

endmodule

`default_nettype wire
