// SPDX-License-Identifier: Apache-2.0
// Streaming Harris feature detector (thesis section 3.3): gray pixels in, {strength, x, y} feature words out.
`default_nettype none
`include "helios_check.vh"

// docs/harris.md is the specification. The datapath is a chain of stages that all advance
// on one enable, ce, which is high while both output FIFOs have room: ce depends only on
// registered FIFO levels, so no combinational path runs from m_axis_*_tready back to
// s_axis_tready, and a stalled sink freezes the chain without losing anything.
module harris_core #(
  parameter integer WIDTH           = 640, // largest image width in pixels, 5..1024 (line buffer depth)
  parameter integer HEIGHT          = 480, // largest image height in rows, 5..512
  parameter integer STRENGTH_EN     = 1,   // 1: produce the strength image stream
  parameter integer FIFO_DEPTH_LOG2 = 4    // log2 of each output FIFO's depth, 2..10
) (
  input  wire                         clk,
  input  wire                         rst,

  input  wire [7:0]                   s_axis_tdata,
  input  wire                         s_axis_tvalid,
  output wire                         s_axis_tready,
  input  wire                         s_axis_tlast,
  input  wire                         s_axis_tuser,

  output wire [HARRIS_FEAT_W-1:0]     m_axis_feat_tdata,      // {strength, x, y}, or the marker {0, count} (HARRIS_FEAT_*)
  output wire                         m_axis_feat_tvalid,
  input  wire                         m_axis_feat_tready,
  output wire                         m_axis_feat_tlast,      // end-of-frame marker
  output wire                         m_axis_feat_tuser,      // first word of a frame

  output wire [HARRIS_STRENGTH_W-1:0] m_axis_strength_tdata,  // {0, strength} (HARRIS_STRENGTH_*)
  output wire                         m_axis_strength_tvalid,
  input  wire                         m_axis_strength_tready,
  output wire                         m_axis_strength_tlast,
  output wire                         m_axis_strength_tuser,

  // Settings, sampled with each frame's first pixel.
  input  wire [10:0]                  width_i,                // frame width, 5..WIDTH
  input  wire [9:0]                   height_i,               // frame height, 5..HEIGHT
  input  wire [12:0]                  threshold_i,            // features need strength > threshold_i
  input  wire                         nms_en_i,               // 3x3 non-maximum suppression
  input  wire                         err_clear_i,            // clears frame_err_o (an error of this cycle stays set)
  output wire [FRAME_ERR_W-1:0]       frame_err_o             // sticky FRAME_ERR_* flags (docs/framing.md)
);

  `include "helios_formats.vh"

  generate
    if (WIDTH < 5 || WIDTH > 1024) begin : gen_bad_width
      `HELIOS_PARAM_ERROR("harris_core: WIDTH must be in 5..1024 (x is 10 bits in the feature word)")
    end
    if (HEIGHT < 5 || HEIGHT > 512) begin : gen_bad_height
      `HELIOS_PARAM_ERROR("harris_core: HEIGHT must be in 5..512 (y is 9 bits in the feature word)")
    end
    if (STRENGTH_EN != 0 && STRENGTH_EN != 1) begin : gen_bad_strength_en
      `HELIOS_PARAM_ERROR("harris_core: STRENGTH_EN must be 0 or 1")
    end
    if (FIFO_DEPTH_LOG2 < 2 || FIFO_DEPTH_LOG2 > 10) begin : gen_bad_fifo
      `HELIOS_PARAM_ERROR("harris_core: FIFO_DEPTH_LOG2 must be in 2..10")
    end
    if (HARRIS_TAG_X_LSB != 0) begin : gen_bad_tag
      `HELIOS_PARAM_ERROR("harris_core: window3x3 reads the column from the low bits of the item tag")
    end
  endgenerate

  localparam integer TAG_W = HARRIS_TAG_W; // {in_image, y, x} of the item as it entered

  wire feat_full;
  wire str_full;
  wire ce = !feat_full && !str_full;

  // Input framing and flush.
  wire        item_valid;
  wire [7:0]  item_pix;
  wire [TAG_W-1:0] item_tag;
  wire [9:0]  frame_x_last;
  wire [9:0]  frame_y_last;
  wire [12:0] frame_threshold;
  wire        frame_nms_en;

  harris_frame_ctrl #(
    .WIDTH (WIDTH),
    .HEIGHT(HEIGHT)
  ) u_frame_ctrl (
    .clk          (clk),
    .rst          (rst),
    .ce_i         (ce),
    .s_axis_tdata (s_axis_tdata),
    .s_axis_tvalid(s_axis_tvalid),
    .s_axis_tready(s_axis_tready),
    .s_axis_tlast (s_axis_tlast),
    .s_axis_tuser (s_axis_tuser),
    .width_i      (width_i),
    .height_i     (height_i),
    .threshold_i  (threshold_i),
    .nms_en_i     (nms_en_i),
    .err_clear_i  (err_clear_i),
    .item_valid_o (item_valid),
    .item_pix_o   (item_pix),
    .item_tag_o   (item_tag),
    .x_last_o     (frame_x_last),
    .y_last_o     (frame_y_last),
    .threshold_o  (frame_threshold),
    .nms_en_o     (frame_nms_en),
    .frame_err_o  (frame_err_o)
  );

  // Pixel window, then gradients and their products.
  wire             pix_win_valid;
  wire [71:0]      pix_win;
  wire [TAG_W-1:0] pix_win_tag;

  window3x3 #(
    .DATA_W(8),
    .WIDTH (WIDTH),
    .ROWS  (2),
    .TAG_W (TAG_W)
  ) u_pixel_window (
    .clk         (clk),
    .rst         (rst),
    .ce_i        (ce),
    .in_valid_i  (item_valid),
    .in_data_i   (item_pix),
    .in_tag_i    (item_tag),
    .in_wr_i     (1'b1),
    .in_top_i    (1'b1),
    .out_valid_o (pix_win_valid),
    .out_window_o(pix_win),
    .out_tag_o   (pix_win_tag)
  );

  wire             grad_valid;
  wire [26:0]      grad_dx;
  wire [26:0]      grad_dy;
  wire [TAG_W-1:0] grad_tag;

  harris_gradient #(
    .TAG_W(TAG_W)
  ) u_gradient (
    .clk        (clk),
    .rst        (rst),
    .ce_i       (ce),
    .in_valid_i (pix_win_valid),
    .in_window_i(pix_win),
    .in_tag_i   (pix_win_tag),
    .out_valid_o(grad_valid),
    .out_dx_o   (grad_dx),
    .out_dy_o   (grad_dy),
    .out_tag_o  (grad_tag)
  );

  wire             prod_valid;
  wire [42:0]      prod_g;
  wire [TAG_W-1:0] prod_tag;

  harris_products #(
    .TAG_W(TAG_W)
  ) u_products (
    .clk        (clk),
    .rst        (rst),
    .ce_i       (ce),
    .in_valid_i (grad_valid),
    .in_dx_i    (grad_dx),
    .in_dy_i    (grad_dy),
    .in_tag_i   (grad_tag),
    .out_valid_o(prod_valid),
    .out_g_o    (prod_g),
    .out_tag_o  (prod_tag)
  );

  // Second three-row buffer: window sums of the products, then the response.
  wire             g_win_valid;
  wire [9*43-1:0]  g_win;
  wire [TAG_W-1:0] g_win_tag;

  window3x3 #(
    .DATA_W(43),
    .WIDTH (WIDTH),
    .ROWS  (2),
    .TAG_W (TAG_W)
  ) u_product_window (
    .clk         (clk),
    .rst         (rst),
    .ce_i        (ce),
    .in_valid_i  (prod_valid),
    .in_data_i   (prod_g),
    .in_tag_i    (prod_tag),
    .in_wr_i     (1'b1),
    .in_top_i    (1'b1),
    .out_valid_o (g_win_valid),
    .out_window_o(g_win),
    .out_tag_o   (g_win_tag)
  );

  wire             sum_valid;
  wire [16:0]      sum_xx;
  wire [16:0]      sum_yy;
  wire [17:0]      sum_xy;
  wire [TAG_W-1:0] sum_tag;

  harris_window_sum #(
    .TAG_W(TAG_W)
  ) u_window_sum (
    .clk        (clk),
    .rst        (rst),
    .ce_i       (ce),
    .in_valid_i (g_win_valid),
    .in_window_i(g_win),
    .in_tag_i   (g_win_tag),
    .out_valid_o(sum_valid),
    .out_sxx_o  (sum_xx),
    .out_syy_o  (sum_yy),
    .out_sxy_o  (sum_xy),
    .out_tag_o  (sum_tag)
  );

  wire             resp_valid;
  wire [12:0]      resp_strength;
  wire [TAG_W-1:0] resp_tag;

  harris_response u_response (
    .clk           (clk),
    .rst           (rst),
    .ce_i          (ce),
    .in_valid_i    (sum_valid),
    .in_sxx_i      (sum_xx),
    .in_syy_i      (sum_yy),
    .in_sxy_i      (sum_xy),
    .in_tag_i      (sum_tag),
    .out_valid_o   (resp_valid),
    .out_strength_o(resp_strength),
    .out_tag_o     (resp_tag)
  );

  // Third window: strengths, for non-maximum suppression.
  wire             s_win_valid;
  wire [9*13-1:0]  s_win;
  wire [TAG_W-1:0] s_win_tag;

  window3x3 #(
    .DATA_W(13),
    .WIDTH (WIDTH),
    .ROWS  (2),
    .TAG_W (TAG_W)
  ) u_strength_window (
    .clk         (clk),
    .rst         (rst),
    .ce_i        (ce),
    .in_valid_i  (resp_valid),
    .in_data_i   (resp_strength),
    .in_tag_i    (resp_tag),
    .in_wr_i     (1'b1),
    .in_top_i    (1'b1),
    .out_valid_o (s_win_valid),
    .out_window_o(s_win),
    .out_tag_o   (s_win_tag)
  );

  wire             nms_valid;
  wire [12:0]      nms_strength;
  wire             nms_max;
  wire [TAG_W-1:0] nms_tag;

  harris_nms #(
    .TAG_W(TAG_W)
  ) u_nms (
    .clk           (clk),
    .rst           (rst),
    .ce_i          (ce),
    .in_valid_i    (s_win_valid),
    .in_window_i   (s_win),
    .in_tag_i      (s_win_tag),
    .out_valid_o   (nms_valid),
    .out_strength_o(nms_strength),
    .out_max_o     (nms_max),
    .out_tag_o     (nms_tag)
  );

  // Output stage. The item that entered at raster position i = (tag_x, tag_y) now carries
  // the result for position i - 3W - 3: the three windows each delay by W + 1.
  wire [9:0] tag_x   = nms_tag[HARRIS_TAG_X_LSB +: HARRIS_TAG_X_W];
  wire [9:0] tag_y   = nms_tag[HARRIS_TAG_Y_LSB +: HARRIS_TAG_Y_W];
  wire       live    = (tag_y >= 10'd4) || ((tag_y == 10'd3) && (tag_x >= 10'd3));
  wire       raster0 = (tag_y == 10'd3) && (tag_x == 10'd3);
  wire       step    = ce && nms_valid && live;

  // Settings are copied from the input side when the frame's first result leaves, so a
  // frame uses the settings its first pixel saw even while the next frame is entering.
  reg [9:0]  out_x_last_q, out_x_last_d;
  reg [9:0]  out_y_last_q, out_y_last_d;
  reg [12:0] out_threshold_q, out_threshold_d;
  reg        out_nms_en_q, out_nms_en_d;
  reg [18:0] count_q, count_d;
  reg        first_q, first_d;        // the next feature-stream word starts a frame

  // The frame's settings, already valid for its first result.
  wire [9:0]  cur_x_last    = raster0 ? frame_x_last    : out_x_last_q;
  wire [9:0]  cur_y_last    = raster0 ? frame_y_last    : out_y_last_q;
  wire [12:0] cur_threshold = raster0 ? frame_threshold : out_threshold_q;
  wire        cur_nms_en    = raster0 ? frame_nms_en    : out_nms_en_q;

  // Raster position of the result; x + W - 3 is x - 3 + W for the wrap into the previous row.
  wire [9:0] out_x        = (tag_x >= 10'd3) ? tag_x - 10'd3 : tag_x + cur_x_last - 10'd2;
  wire [9:0] out_y        = (tag_x >= 10'd3) ? tag_y - 10'd3 : tag_y - 10'd4;
  wire       out_eol      = (out_x == cur_x_last);
  wire       out_last_pix = out_eol && (out_y == cur_y_last);

  wire is_feature = (nms_strength > cur_threshold) && (!cur_nms_en || nms_max);
  wire feat_push  = step && !raster0 && (is_feature || out_last_pix);
  wire str_push   = step && (STRENGTH_EN != 0);

  always @(*) begin
    out_x_last_d    = out_x_last_q;
    out_y_last_d    = out_y_last_q;
    out_threshold_d = out_threshold_q;
    out_nms_en_d    = out_nms_en_q;
    count_d         = count_q;
    first_d         = first_q;
    if (step && raster0) begin
      out_x_last_d    = frame_x_last;
      out_y_last_d    = frame_y_last;
      out_threshold_d = frame_threshold;
      out_nms_en_d    = frame_nms_en;
      count_d         = 19'd0;
      first_d         = 1'b1;
    end else if (feat_push) begin
      first_d = 1'b0;
      if (!out_last_pix) count_d = count_q + 19'd1;
    end
  end

  always @(posedge clk) begin
    if (rst) begin
      out_x_last_q    <= 10'd0;
      out_y_last_q    <= 10'd0;
      out_threshold_q <= 13'd0;
      out_nms_en_q    <= 1'b0;
      count_q         <= 19'd0;
      first_q         <= 1'b0;
    end else begin
      out_x_last_q    <= out_x_last_d;
      out_y_last_q    <= out_y_last_d;
      out_threshold_q <= out_threshold_d;
      out_nms_en_q    <= out_nms_en_d;
      count_q         <= count_d;
      first_q         <= first_d;
    end
  end

  reg [HARRIS_FEAT_W-1:0] feat_word;
  always @(*) begin
    feat_word = {HARRIS_FEAT_W{1'b0}};
    if (out_last_pix) begin
      feat_word[HARRIS_MARKER_COUNT_LSB +: HARRIS_MARKER_COUNT_W] = count_q;
    end else begin
      feat_word[HARRIS_FEAT_S_LSB +: HARRIS_FEAT_S_W] = nms_strength;
      feat_word[HARRIS_FEAT_X_LSB +: HARRIS_FEAT_X_W] = out_x;
      feat_word[HARRIS_FEAT_Y_LSB +: HARRIS_FEAT_Y_W] = out_y[HARRIS_FEAT_Y_W-1:0];
    end
  end

  wire feat_empty;

  sync_fifo #(
    .DATA_W    (HARRIS_FEAT_W + 2),
    .DEPTH_LOG2(FIFO_DEPTH_LOG2)
  ) u_feat_fifo (
    .clk      (clk),
    .rst      (rst),
    .wr_en_i  (feat_push),
    .wr_data_i({first_q, out_last_pix, feat_word}),
    .rd_en_i  (m_axis_feat_tready),
    .rd_data_o({m_axis_feat_tuser, m_axis_feat_tlast, m_axis_feat_tdata}),
    .empty_o  (feat_empty),
    .full_o   (feat_full),
    .level_o  ()
  );

  assign m_axis_feat_tvalid = !feat_empty;

  generate
    if (STRENGTH_EN != 0) begin : gen_strength
      wire                       str_empty;
      wire [HARRIS_STRENGTH_S_W-1:0] str_value;

      sync_fifo #(
        .DATA_W    (HARRIS_STRENGTH_S_W + 2),
        .DEPTH_LOG2(FIFO_DEPTH_LOG2)
      ) u_strength_fifo (
        .clk      (clk),
        .rst      (rst),
        .wr_en_i  (str_push),
        .wr_data_i({raster0, out_eol, nms_strength}),
        .rd_en_i  (m_axis_strength_tready),
        .rd_data_o({m_axis_strength_tuser, m_axis_strength_tlast, str_value}),
        .empty_o  (str_empty),
        .full_o   (str_full),
        .level_o  ()
      );

      reg [HARRIS_STRENGTH_W-1:0] str_word;
      always @(*) begin
        str_word = {HARRIS_STRENGTH_W{1'b0}};
        str_word[HARRIS_STRENGTH_S_LSB +: HARRIS_STRENGTH_S_W] = str_value;
      end

      assign m_axis_strength_tdata  = str_word;
      assign m_axis_strength_tvalid = !str_empty;
    end else begin : gen_no_strength
      wire unused_strength = ^{str_push, m_axis_strength_tready};

      assign str_full               = 1'b0;
      assign m_axis_strength_tdata  = 16'd0;
      assign m_axis_strength_tvalid = 1'b0;
      assign m_axis_strength_tlast  = 1'b0;
      assign m_axis_strength_tuser  = 1'b0;
    end
  endgenerate

  wire unused_tag = ^{out_y[9], nms_tag[HARRIS_TAG_IN_LSB]};

endmodule

`default_nettype wire
