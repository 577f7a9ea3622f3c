// SPDX-License-Identifier: Apache-2.0
// Input side of the Harris core: raster framing, item tags, the end-of-frame flush and the padding of a cut frame.
`default_nettype none

// The framing is raster_framer's (docs/framing.md): geometry from width_i/height_i sampled
// with the tuser beat, never from tlast, so a broken stream can garble one frame's pixels but
// cannot stall the core or shift later frames. Every frame is exactly W*H + 3W + 3 items: the
// real pixels (zero-padded when a tuser cuts a frame short), then the flush that pushes the
// last rows through the three window stages. Items carry their position {in_image, y, x};
// the flush continues past the last row with in_image low.
module harris_frame_ctrl #(
  parameter integer WIDTH  = 640, // largest image width, 5..1024 (line buffer depth)
  parameter integer HEIGHT = 480  // largest image height, 5..512
) (
  input  wire                    clk,
  input  wire                    rst,
  input  wire                    ce_i,          // pipeline advance

  input  wire [7:0]              s_axis_tdata,
  input  wire                    s_axis_tvalid,
  output wire                    s_axis_tready,
  input  wire                    s_axis_tlast,
  input  wire                    s_axis_tuser,

  input  wire [10:0]             width_i,       // this frame's width, 5..WIDTH
  input  wire [9:0]              height_i,      // this frame's height, 5..HEIGHT
  input  wire [12:0]             threshold_i,
  input  wire                    nms_en_i,
  input  wire                    err_clear_i,

  output wire                    item_valid_o,
  output wire [7:0]              item_pix_o,
  output wire [HARRIS_TAG_W-1:0] item_tag_o,    // {in_image, y, x} (HARRIS_TAG_*)
  output wire [9:0]              x_last_o,      // settings of the frame in the pipeline: width - 1
  output wire [9:0]              y_last_o,      // height - 1
  output wire [12:0]             threshold_o,
  output wire                    nms_en_o,
  output wire [FRAME_ERR_W-1:0]  frame_err_o    // sticky FRAME_ERR_* flags (docs/framing.md)
);

  `include "helios_formats.vh"

  localparam [1:0] S_STREAM = 2'd0; // taking beats: pixels of the open frame, or waiting for a tuser
  localparam [1:0] S_FLUSH  = 2'd1; // zero items: the padding of a cut frame, then the flush
  localparam [1:0] S_RESUME = 2'd2; // the tuser pixel held back behind a cut frame enters as (0, 0)

  localparam integer WIDTH_M1_I   = WIDTH - 1;
  localparam integer HEIGHT_M1_I  = HEIGHT - 1;
  localparam [9:0]   WIDTH_M1     = WIDTH_M1_I[9:0];
  localparam [9:0]   HEIGHT_M1    = HEIGHT_M1_I[9:0];
  localparam [9:0]   X_FLUSH_LAST = 10'd2;  // (3W + 2) mod W for W >= 3

  // The item tag of position (x, y).
  function [HARRIS_TAG_W-1:0] tag(input in_image, input [9:0] y, input [9:0] x);
    begin
      tag = {HARRIS_TAG_W{1'b0}};
      tag[HARRIS_TAG_IN_LSB]                  = in_image;
      tag[HARRIS_TAG_Y_LSB +: HARRIS_TAG_Y_W] = y;
      tag[HARRIS_TAG_X_LSB +: HARRIS_TAG_X_W] = x;
    end
  endfunction

  reg [1:0]              state_q, state_d;
  reg [9:0]              x_q, x_d;             // next flush item
  reg [9:0]              y_q, y_d;
  reg                    has_stash_q, has_stash_d;
  reg [7:0]              stash_pix_q, stash_pix_d;  // the held-back tuser beat and the settings it saw
  reg [12:0]             stash_thr_q, stash_thr_d;
  reg                    stash_nms_q, stash_nms_d;
  reg                    item_valid_q, item_valid_d;
  reg [7:0]              item_pix_q, item_pix_d;
  reg [HARRIS_TAG_W-1:0] item_tag_q, item_tag_d;
  reg [9:0]              x_last_q, x_last_d;   // the pipeline's frame: width - 1
  reg [9:0]              y_last_q, y_last_d;   // height - 1
  reg [12:0]             threshold_q, threshold_d;
  reg                    nms_en_q, nms_en_d;
  reg                    start_frame;          // a frame's first pixel enters this cycle
  reg [7:0]              start_pix;            // with its settings
  reg [12:0]             start_thr;
  reg                    start_nms;

  wire accepting = (state_q == S_STREAM);
  wire beat      = s_axis_tvalid && ce_i && accepting;
  wire at_x_last = (x_q == x_last_q);
  wire in_image  = (y_q <= y_last_q);

  // Raster successor of the flush position.
  wire [9:0] x_next = at_x_last ? 10'd0 : x_q + 10'd1;
  wire [9:0] y_next = at_x_last ? y_q + 10'd1 : y_q;

  wire       fr_start;
  wire       fr_cut;
  wire       fr_pixel;
  wire       fr_eof;
  wire [9:0] fr_x;
  wire [8:0] fr_y;
  wire [9:0] fr_next_x;
  wire [8:0] fr_next_y;
  wire [9:0] fr_x_last;
  wire [8:0] fr_y_last;

  raster_framer #(
    .MIN_W(5),
    .MIN_H(5),
    .MAX_W(WIDTH),
    .MAX_H(HEIGHT)
  ) u_framer (
    .clk        (clk),
    .rst        (rst),
    .beat_i     (beat),
    .tuser_i    (s_axis_tuser),
    .tlast_i    (s_axis_tlast),
    .width_i    (width_i),
    .height_i   (height_i),
    .err_clear_i(err_clear_i),
    .in_frame_o (),
    .next_x_o   (fr_next_x),
    .next_y_o   (fr_next_y),
    .start_o    (fr_start),
    .cut_o      (fr_cut),
    .pixel_o    (fr_pixel),
    .x_o        (fr_x),
    .y_o        (fr_y),
    .x_last_o   (fr_x_last),
    .y_last_o   (fr_y_last),
    .eol_o      (),
    .eof_o      (fr_eof),
    .frame_err_o(frame_err_o)
  );

  // One item per enabled cycle: a pixel taken from the stream, a flush or padding zero, or
  // the held-back first pixel of the frame that cut the last one short.
  always @(*) begin
    state_d      = state_q;
    x_d          = x_q;
    y_d          = y_q;
    has_stash_d  = has_stash_q;
    stash_pix_d  = stash_pix_q;
    stash_thr_d  = stash_thr_q;
    stash_nms_d  = stash_nms_q;
    item_valid_d = 1'b0;
    item_pix_d   = item_pix_q;
    item_tag_d   = item_tag_q;
    x_last_d     = x_last_q;
    y_last_d     = y_last_q;
    threshold_d  = threshold_q;
    nms_en_d     = nms_en_q;
    start_frame  = 1'b0;
    start_pix    = s_axis_tdata;
    start_thr    = threshold_i;
    start_nms    = nms_en_i;

    case (state_q)
      S_STREAM: begin
        if (beat && fr_cut) begin
          // A new frame before this one is complete: finish this one with zeros from where
          // it stopped, then start the new one with this pixel and the settings it came with.
          has_stash_d = 1'b1;
          stash_pix_d = s_axis_tdata;
          stash_thr_d = threshold_i;
          stash_nms_d = nms_en_i;
          x_d         = fr_next_x;
          y_d         = {1'b0, fr_next_y};
          state_d     = S_FLUSH;
        end else if (beat && fr_start) begin
          start_frame = 1'b1;
        end else if (beat && fr_pixel) begin
          item_valid_d = 1'b1;
          item_pix_d   = s_axis_tdata;
          item_tag_d   = tag(1'b1, {1'b0, fr_y}, fr_x);
          if (fr_eof) begin
            x_d     = 10'd0;
            y_d     = y_last_q + 10'd1;
            state_d = S_FLUSH;
          end
        end
      end

      S_FLUSH: begin
        if (ce_i) begin
          item_valid_d = 1'b1;
          item_pix_d   = 8'd0;
          item_tag_d   = tag(in_image, y_q, x_q);
          x_d          = x_next;
          y_d          = y_next;
          if ((x_q == X_FLUSH_LAST) && (y_q == y_last_q + 10'd4)) begin
            state_d = has_stash_q ? S_RESUME : S_STREAM;
          end
        end
      end

      S_RESUME: begin
        if (ce_i) begin
          start_frame = 1'b1;
          start_pix   = stash_pix_q;
          start_thr   = stash_thr_q;
          start_nms   = stash_nms_q;
          has_stash_d = 1'b0;
          state_d     = S_STREAM;
        end
      end

      default: begin
        state_d = S_STREAM;
      end
    endcase

    // A frame's first pixel enters at (0, 0) with the settings its tuser beat came with,
    // whether taken now or held back behind a cut frame (then no beat is taken, so the
    // framer's geometry is still the one that beat sampled).
    if (start_frame) begin
      item_valid_d = 1'b1;
      item_pix_d   = start_pix;
      item_tag_d   = tag(1'b1, 10'd0, 10'd0);
      x_last_d     = fr_x_last;
      y_last_d     = {1'b0, fr_y_last};
      threshold_d  = start_thr;
      nms_en_d     = start_nms;
    end
  end

  // Control state is reset; the item data and stash registers are qualified by their valid bits.
  always @(posedge clk) begin
    if (rst) begin
      state_q      <= S_STREAM;
      x_q          <= 10'd0;
      y_q          <= 10'd0;
      has_stash_q  <= 1'b0;
      item_valid_q <= 1'b0;
      x_last_q     <= WIDTH_M1;
      y_last_q     <= HEIGHT_M1;
      threshold_q  <= 13'd0;
      nms_en_q     <= 1'b0;
    end else begin
      state_q      <= state_d;
      x_q          <= x_d;
      y_q          <= y_d;
      has_stash_q  <= has_stash_d;
      x_last_q     <= x_last_d;
      y_last_q     <= y_last_d;
      threshold_q  <= threshold_d;
      nms_en_q     <= nms_en_d;
      if (ce_i) item_valid_q <= item_valid_d;
    end
  end

  always @(posedge clk) begin
    stash_pix_q <= stash_pix_d;
    stash_thr_q <= stash_thr_d;
    stash_nms_q <= stash_nms_d;
    if (ce_i) begin
      item_pix_q <= item_pix_d;
      item_tag_q <= item_tag_d;
    end
  end

  assign s_axis_tready = ce_i && accepting;
  assign item_valid_o  = item_valid_q;
  assign item_pix_o    = item_pix_q;
  assign item_tag_o    = item_tag_q;
  assign x_last_o      = x_last_q;
  assign y_last_o      = y_last_q;
  assign threshold_o   = threshold_q;
  assign nms_en_o      = nms_en_q;

endmodule

`default_nettype wire
