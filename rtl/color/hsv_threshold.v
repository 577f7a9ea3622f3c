// SPDX-License-Identifier: Apache-2.0
// Per-color HSV box test for COLORS colors at once: HSV pixels in, a COLORS-bit label per pixel out.
`default_nettype none
`include "helios_check.vh"

// docs/color.md section 2. Bounds are inclusive like cv::inRange; a color whose h_lo is above
// its h_hi wraps through hue 0 (red is one setting, not two). The bounds are sampled with each
// frame's first pixel (the tuser beat) and held for the frame, so a host writing them mid-frame
// changes the next frame, never half of this one. One register stage on one enable,
// ce = m_axis_tready || !m_axis_tvalid (also s_axis_tready).
module hsv_threshold #(
  parameter integer COLORS = 2 // colors tested at once, 1..8 (the thesis: red and cyan)
) (
  input  wire                clk,
  input  wire                rst,

  input  wire [HSV_W-1:0]    s_axis_tdata,  // {V, S, H} (HSV_*), as rgb565_to_hsv produces
  input  wire                s_axis_tvalid,
  output wire                s_axis_tready,
  input  wire                s_axis_tlast,
  input  wire                s_axis_tuser,

  output wire [COLORS-1:0]   m_axis_tdata,  // bit c: the pixel is in color c's box
  output wire                m_axis_tvalid,
  input  wire                m_axis_tready,
  output wire                m_axis_tlast,
  output wire                m_axis_tuser,

  // Settings, color c in bits [8c+7:8c]; sampled with each frame's first pixel.
  input  wire [COLORS-1:0]   color_en_i,
  input  wire [8*COLORS-1:0] h_lo_i,
  input  wire [8*COLORS-1:0] h_hi_i,
  input  wire [8*COLORS-1:0] s_lo_i,
  input  wire [8*COLORS-1:0] s_hi_i,
  input  wire [8*COLORS-1:0] v_lo_i,
  input  wire [8*COLORS-1:0] v_hi_i
);

  `include "helios_formats.vh"

  generate
    if (COLORS < 1 || COLORS > 8) begin : gen_bad_colors
      `HELIOS_PARAM_ERROR("hsv_threshold: COLORS must be in 1..8 (the streak record holds a 3-bit color)")
    end
  endgenerate

  wire ce = m_axis_tready || !m_axis_tvalid;
  wire hs = s_axis_tvalid && ce;
  // The frame's first pixel already uses the new settings.
  wire take_settings = hs && s_axis_tuser;

  wire [HSV_H_W-1:0] h = s_axis_tdata[HSV_H_LSB +: HSV_H_W];
  wire [HSV_S_W-1:0] s = s_axis_tdata[HSV_S_LSB +: HSV_S_W];
  wire [HSV_V_W-1:0] v = s_axis_tdata[HSV_V_LSB +: HSV_V_W];

  // Settings of the current frame. Reset to all colors off, so nothing is labelled before
  // the first frame start has loaded real settings.
  reg [COLORS-1:0]   en_q;
  reg [8*COLORS-1:0] h_lo_q, h_hi_q, s_lo_q, s_hi_q, v_lo_q, v_hi_q;

  wire [COLORS-1:0]   cur_en   = take_settings ? color_en_i : en_q;
  wire [8*COLORS-1:0] cur_h_lo = take_settings ? h_lo_i : h_lo_q;
  wire [8*COLORS-1:0] cur_h_hi = take_settings ? h_hi_i : h_hi_q;
  wire [8*COLORS-1:0] cur_s_lo = take_settings ? s_lo_i : s_lo_q;
  wire [8*COLORS-1:0] cur_s_hi = take_settings ? s_hi_i : s_hi_q;
  wire [8*COLORS-1:0] cur_v_lo = take_settings ? v_lo_i : v_lo_q;
  wire [8*COLORS-1:0] cur_v_hi = take_settings ? v_hi_i : v_hi_q;

  always @(posedge clk) begin
    if (rst) begin
      en_q <= {COLORS{1'b0}};
    end else if (take_settings) begin
      en_q <= color_en_i;
    end
  end

  // The bounds themselves are qualified by en_q, so they need no reset.
  always @(posedge clk) begin
    if (take_settings) begin
      h_lo_q <= h_lo_i;
      h_hi_q <= h_hi_i;
      s_lo_q <= s_lo_i;
      s_hi_q <= s_hi_i;
      v_lo_q <= v_lo_i;
      v_hi_q <= v_hi_i;
    end
  end

  // One box test per color: six 8-bit compares and the wrap select.
  wire [COLORS-1:0] label;

  genvar c;
  generate
    for (c = 0; c < COLORS; c = c + 1) begin : gen_color
      wire [7:0] h_lo = cur_h_lo[8*c +: 8];
      wire [7:0] h_hi = cur_h_hi[8*c +: 8];
      wire       ge_lo = (h >= h_lo);
      wire       le_hi = (h <= h_hi);
      wire       hue_ok = (h_lo <= h_hi) ? (ge_lo && le_hi) : (ge_lo || le_hi);
      wire       s_ok = (s >= cur_s_lo[8*c +: 8]) && (s <= cur_s_hi[8*c +: 8]);
      wire       v_ok = (v >= cur_v_lo[8*c +: 8]) && (v <= cur_v_hi[8*c +: 8]);
      assign label[c] = cur_en[c] && hue_ok && s_ok && v_ok;
    end
  endgenerate

  reg              out_valid_q;
  reg              out_last_q;
  reg              out_user_q;
  reg [COLORS-1:0] out_label_q;

  always @(posedge clk) begin
    if (rst) begin
      out_valid_q <= 1'b0;
    end else if (ce) begin
      out_valid_q <= s_axis_tvalid;
    end
  end

  always @(posedge clk) begin
    if (ce) begin
      out_label_q <= label;
      out_last_q  <= s_axis_tlast;
      out_user_q  <= s_axis_tuser;
    end
  end

  assign s_axis_tready = ce;
  assign m_axis_tdata  = out_label_q;
  assign m_axis_tvalid = out_valid_q;
  assign m_axis_tlast  = out_last_q;
  assign m_axis_tuser  = out_user_q;

`ifdef FORMAL
  // Proven by `make formal` (docs/robustness.md) with free inputs: the output beat is held,
  // unchanged, until taken, and every input beat, tlast and tuser comes out exactly once.
  `include "helios_formal.vh"
  `HELIOS_FORMAL_RESET
  `HELIOS_FORMAL_AXIS_PIPE(out_valid_q, out_last_q, out_user_q)
`endif

endmodule

`default_nettype wire
