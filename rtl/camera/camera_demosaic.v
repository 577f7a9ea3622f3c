// SPDX-License-Identifier: Apache-2.0
// Bilinear Bayer demosaicer, bit-exact with OpenCV's cv::demosaicing including its border: raw pixels in, {R, G, B} out, one pixel per clock.
`default_nettype none
`include "helios_check.vh"

// docs/camera.md sections 3 and 4 are the specification. Five register stages (framing;
// line-buffer read and window, both in window3x3 with three stored rows; means; output)
// advance on one enable, ce, high while the output register is free or being taken;
// s_axis_tready is ce while the core waits for, receives or drops a frame, and 0 during the
// 2W + 2 flush slots after a frame's last pixel. The output stage repeats results for the
// border: output (x', y') leaves at slot (y' + 2) * W + x' + 2 with the result of column
// clamp(x', 1, W - 2), the fresh one for x' = 0 and otherwise the one kept from the slot before
// (which, for x' = W-2 and W-1, is the row's last interior result).
module camera_demosaic #(
  parameter integer WIDTH  = 752, // largest frame width, 3..1024 (line buffer depth)
  parameter integer HEIGHT = 480, // largest frame height, 3..1021
  parameter integer DATA_W = 10   // bits per raw pixel and per output channel, 8..16
) (
  input  wire                clk,
  input  wire                rst,

  input  wire [DATA_W-1:0]   s_axis_tdata,   // raw Bayer pixel
  input  wire                s_axis_tvalid,
  output wire                s_axis_tready,
  input  wire                s_axis_tlast,   // checked against width_i; a misplaced one cuts the frame
  input  wire                s_axis_tuser,   // first pixel of a frame

  output wire [3*DATA_W-1:0] m_axis_tdata,   // {R, G, B}, channel c at [c*DATA_W +: DATA_W]
  output wire                m_axis_tvalid,
  input  wire                m_axis_tready,
  output wire                m_axis_tlast,
  output wire                m_axis_tuser,

  input  wire [10:0]         width_i,        // frame width, 3..WIDTH, sampled with tuser
  input  wire [9:0]          height_i,       // frame height, 3..HEIGHT
  input  wire [1:0]          pattern_i,      // Bayer pattern code (CAM_BAYER_*), sampled with tuser
  input  wire                err_clear_i,    // clears frame_err_o
  // Sticky stream-error flags in the layout of formats::framing (FRAME_ERR_W bits).
  output wire [4:0]          frame_err_o
);

  `include "helios_formats.vh"

  generate
    if (WIDTH < 3 || WIDTH > 1024) begin : gen_bad_width
      `HELIOS_PARAM_ERROR("camera_demosaic: WIDTH must be in 3..1024")
    end
    if (HEIGHT < 3 || HEIGHT > 1021) begin : gen_bad_height
      `HELIOS_PARAM_ERROR("camera_demosaic: HEIGHT must be in 3..1021 (the flush rows need HEIGHT + 2 < 1024)")
    end
    if (DATA_W < 8 || DATA_W > 16) begin : gen_bad_data
      `HELIOS_PARAM_ERROR("camera_demosaic: DATA_W must be in 8..16")
    end
    if (FRAME_ERR_W != 5) begin : gen_bad_err_w
      `HELIOS_PARAM_ERROR("camera_demosaic: frame_err_o is declared for FRAME_ERR_W = 5")
    end
  endgenerate

  localparam integer ADDR_W = $clog2(WIDTH);
  localparam integer ROW_W  = $clog2(HEIGHT + 3);

  // Only an output register that the sink does not take stops the pipeline.
  wire ce = m_axis_tready || !m_axis_tvalid;

  // Stage 0: slots and their tags.
  wire              it_valid;
  wire [DATA_W-1:0] it_pix;
  wire [ADDR_W-1:0] it_addr;
  wire              it_wr;
  wire              it_top;
  wire              it_col_red;
  wire              it_row_red;
  wire              it_out;
  wire              it_user;
  wire              it_last;
  wire              it_fresh;
  wire              it_keep;

  camera_demosaic_ctrl #(
    .WIDTH (WIDTH),
    .HEIGHT(HEIGHT),
    .DATA_W(DATA_W),
    .ADDR_W(ADDR_W),
    .ROW_W (ROW_W)
  ) u_ctrl (
    .clk           (clk),
    .rst           (rst),
    .ce_i          (ce),
    .s_axis_tdata  (s_axis_tdata),
    .s_axis_tvalid (s_axis_tvalid),
    .s_axis_tready (s_axis_tready),
    .s_axis_tlast  (s_axis_tlast),
    .s_axis_tuser  (s_axis_tuser),
    .width_i       (width_i),
    .height_i      (height_i),
    .pattern_i     (pattern_i),
    .err_clear_i   (err_clear_i),
    .item_valid_o  (it_valid),
    .item_pix_o    (it_pix),
    .item_addr_o   (it_addr),
    .item_wr_o     (it_wr),
    .item_top_o    (it_top),
    .item_col_red_o(it_col_red),
    .item_row_red_o(it_row_red),
    .item_out_o    (it_out),
    .item_user_o   (it_user),
    .item_last_o   (it_last),
    .item_fresh_o  (it_fresh),
    .item_keep_o   (it_keep),
    .frame_err_o   (frame_err_o)
  );

  // Stages 1 and 2: the window (three stored rows; the slot's row choice). The tag is
  // {site, output control, column}: the site for the means, the rest for the output stage.
  localparam integer OUT_TAG_W = 5;
  localparam integer WIN_TAG_W = OUT_TAG_W + 2 + ADDR_W;
  wire                 win_valid;
  wire [9*DATA_W-1:0]  win;
  wire [WIN_TAG_W-1:0] win_tag;

  window3x3 #(
    .DATA_W(DATA_W),
    .WIDTH (WIDTH),
    .ROWS  (3),
    .TAG_W (WIN_TAG_W)
  ) u_window (
    .clk         (clk),
    .rst         (rst),
    .ce_i        (ce),
    .in_valid_i  (it_valid),
    .in_data_i   (it_pix),
    .in_tag_i    ({it_col_red, it_row_red, it_out, it_user, it_last, it_fresh, it_keep, it_addr}),
    .in_wr_i     (it_wr),
    .in_top_i    (it_top),
    .out_valid_o (win_valid),
    .out_window_o(win),
    .out_tag_o   (win_tag)
  );

  // The column has done its work in the line buffer.
  wire unused_win_addr = ^win_tag[ADDR_W-1:0];

  // Stage 3: means; the site select follows combinationally.
  wire                 px_valid;
  wire [3*DATA_W-1:0]  px_rgb;
  wire [OUT_TAG_W-1:0] px_tag;

  camera_interp #(
    .DATA_W(DATA_W),
    .TAG_W (OUT_TAG_W)
  ) u_interp (
    .clk         (clk),
    .rst         (rst),
    .ce_i        (ce),
    .in_valid_i  (win_valid),
    .in_window_i (win),
    .in_col_red_i(win_tag[WIN_TAG_W-1]),
    .in_row_red_i(win_tag[WIN_TAG_W-2]),
    .in_tag_i    (win_tag[ADDR_W +: OUT_TAG_W]),
    .out_valid_o (px_valid),
    .out_rgb_o   (px_rgb),
    .out_tag_o   (px_tag)
  );

  wire px_out   = px_tag[4];
  wire px_user  = px_tag[3];
  wire px_last  = px_tag[2];
  wire px_fresh = px_tag[1];
  wire px_keep  = px_tag[0];

  // Stage 4: the border's column repeat, and the output register.
  reg                out_valid_q;
  reg [3*DATA_W-1:0] out_data_q;
  reg                out_last_q;
  reg                out_user_q;
  reg [3*DATA_W-1:0] kept_q;       // the previous slot's interior result

  always @(posedge clk) begin
    if (rst) begin
      out_valid_q <= 1'b0;
    end else if (ce) begin
      out_valid_q <= px_valid && px_out;
    end
  end

  always @(posedge clk) begin
    if (ce) begin
      out_data_q <= px_fresh ? px_rgb : kept_q;
      out_last_q <= px_last;
      out_user_q <= px_user;
      if (px_valid && px_keep) kept_q <= px_rgb;
    end
  end

  assign m_axis_tdata  = out_data_q;
  assign m_axis_tvalid = out_valid_q;
  assign m_axis_tlast  = out_last_q;
  assign m_axis_tuser  = out_user_q;

`ifdef FORMAL
  // Proven by `make formal` (docs/robustness.md) with a free input stream, sizes, pattern and
  // consumer: the output beat is held, unchanged, until taken (the controller's flag properties
  // hold inside).
  `include "helios_formal.vh"
  `HELIOS_FORMAL_RESET
  `HELIOS_FORMAL_AXIS_HELD(m_axis_tvalid, m_axis_tready, {m_axis_tuser, m_axis_tlast, m_axis_tdata})
`endif

endmodule

`default_nettype wire
