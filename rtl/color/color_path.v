// SPDX-License-Identifier: Apache-2.0
// The color path of thesis 5.3: RGB565 pixels in, per-color streak records out (HSV, threshold, streak finder).
`default_nettype none

// docs/color.md section 4. The streak finder never stalls its input, so the enables of the
// HSV and threshold pipelines are always high and s_axis_tready is 1: the path takes one
// camera pixel per clock, and a consumer that falls behind loses records, which
// overflow_o / overflow_count_o and the end-of-frame word report.
module color_path #(
  parameter integer COLORS          = 2,   // colors segmented at once, 1..8 (thesis: red and cyan)
  parameter integer WIDTH           = 640, // largest frame width, 2..1024
  parameter integer HEIGHT          = 480, // largest frame height, 1..512
  parameter integer FIFO_DEPTH_LOG2 = 4    // log2 of the streak event FIFO's entries, 2..10
) (
  input  wire                        clk,
  input  wire                        rst,

  input  wire [RGB565_W-1:0]         s_axis_tdata,    // RGB565 {R, G, B} (RGB565_*)
  input  wire                        s_axis_tvalid,
  output wire                        s_axis_tready,
  input  wire                        s_axis_tlast,
  input  wire                        s_axis_tuser,

  output wire [STREAK_W-1:0]         m_axis_tdata,    // streak records and end-of-frame words (streak_finder)
  output wire                        m_axis_tvalid,
  input  wire                        m_axis_tready,
  output wire                        m_axis_tlast,
  output wire                        m_axis_tuser,

  // The thresholds' labels as the streak finder takes them (it never stalls them): a tap for
  // the system's color-mask writer. One pixel per cycle of label_valid_o.
  output wire [COLORS-1:0]           label_o,
  output wire                        label_valid_o,
  output wire                        label_last_o,
  output wire                        label_user_o,

  // Threshold settings (hsv_threshold), color c in bits [8c+7:8c]; sampled per frame.
  input  wire [COLORS-1:0]           color_en_i,
  input  wire [8*COLORS-1:0]         h_lo_i,
  input  wire [8*COLORS-1:0]         h_hi_i,
  input  wire [8*COLORS-1:0]         s_lo_i,
  input  wire [8*COLORS-1:0]         s_hi_i,
  input  wire [8*COLORS-1:0]         v_lo_i,
  input  wire [8*COLORS-1:0]         v_hi_i,
  // Streak finder settings and status.
  input  wire [10:0]                 width_i,
  input  wire [9:0]                  height_i,
  input  wire                        err_clear_i,
  output wire [FRAME_ERR_W-1:0]      frame_err_o,
  output wire                        overflow_o,
  output wire [OVERFLOW_COUNT_W-1:0] overflow_count_o
);

  `include "helios_formats.vh"

  wire [HSV_W-1:0]  hsv_tdata;
  wire              hsv_tvalid;
  wire              hsv_tready;
  wire              hsv_tlast;
  wire              hsv_tuser;

  rgb565_to_hsv u_hsv (
    .clk          (clk),
    .rst          (rst),
    .s_axis_tdata (s_axis_tdata),
    .s_axis_tvalid(s_axis_tvalid),
    .s_axis_tready(s_axis_tready),
    .s_axis_tlast (s_axis_tlast),
    .s_axis_tuser (s_axis_tuser),
    .m_axis_tdata (hsv_tdata),
    .m_axis_tvalid(hsv_tvalid),
    .m_axis_tready(hsv_tready),
    .m_axis_tlast (hsv_tlast),
    .m_axis_tuser (hsv_tuser)
  );

  wire [COLORS-1:0] lbl_tdata;
  wire              lbl_tvalid;
  wire              lbl_tready;
  wire              lbl_tlast;
  wire              lbl_tuser;

  hsv_threshold #(
    .COLORS(COLORS)
  ) u_threshold (
    .clk          (clk),
    .rst          (rst),
    .s_axis_tdata (hsv_tdata),
    .s_axis_tvalid(hsv_tvalid),
    .s_axis_tready(hsv_tready),
    .s_axis_tlast (hsv_tlast),
    .s_axis_tuser (hsv_tuser),
    .m_axis_tdata (lbl_tdata),
    .m_axis_tvalid(lbl_tvalid),
    .m_axis_tready(lbl_tready),
    .m_axis_tlast (lbl_tlast),
    .m_axis_tuser (lbl_tuser),
    .color_en_i   (color_en_i),
    .h_lo_i       (h_lo_i),
    .h_hi_i       (h_hi_i),
    .s_lo_i       (s_lo_i),
    .s_hi_i       (s_hi_i),
    .v_lo_i       (v_lo_i),
    .v_hi_i       (v_hi_i)
  );

  streak_finder #(
    .COLORS         (COLORS),
    .WIDTH          (WIDTH),
    .HEIGHT         (HEIGHT),
    .FIFO_DEPTH_LOG2(FIFO_DEPTH_LOG2)
  ) u_streak (
    .clk          (clk),
    .rst          (rst),
    .s_axis_tdata (lbl_tdata),
    .s_axis_tvalid(lbl_tvalid),
    .s_axis_tready(lbl_tready),
    .s_axis_tlast (lbl_tlast),
    .s_axis_tuser (lbl_tuser),
    .m_axis_tdata (m_axis_tdata),
    .m_axis_tvalid(m_axis_tvalid),
    .m_axis_tready(m_axis_tready),
    .m_axis_tlast (m_axis_tlast),
    .m_axis_tuser (m_axis_tuser),
    .width_i      (width_i),
    .height_i     (height_i),
    .err_clear_i  (err_clear_i),
    .frame_err_o  (frame_err_o),
    .overflow_o      (overflow_o),
    .overflow_count_o(overflow_count_o)
  );

  assign label_o       = lbl_tdata;
  assign label_valid_o = lbl_tvalid && lbl_tready;
  assign label_last_o  = lbl_tlast;
  assign label_user_o  = lbl_tuser;

endmodule

`default_nettype wire
