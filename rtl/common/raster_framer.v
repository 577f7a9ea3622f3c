// SPDX-License-Identifier: Apache-2.0
// Raster framer: frame starts, pixel positions, line and frame ends and the stream-error flags of one video stream.
`default_nettype none
`include "helios_check.vh"

// docs/framing.md is the specification; every core that takes a raster stream frames it here,
// so all of them follow one rule set and report one error layout (helios_formats.vh,
// FRAME_ERR_*). The geometry comes from width_i/height_i, sampled with the tuser beat, never
// from tlast: a broken stream can garble the frames it touches but cannot shift later ones or
// make a core wait for a tlast that never comes. The core decides which beats it takes
// (beat_i); the framer says, combinationally, what each beat is, and keeps the position.
module raster_framer #(
  parameter integer MIN_W      = 2,     // smallest legal width_i, 2..MAX_W (pixel (0,0) never ends a row)
  parameter integer MIN_H      = 1,     // smallest legal height_i, 1..MAX_H
  parameter integer MAX_W      = 1024,  // largest legal width_i, MIN_W..1024 (x is 10 bits)
  parameter integer MAX_H      = 512,   // largest legal height_i, MIN_H..512 (y is 9 bits)
  parameter integer FALLBACK_W = MAX_W, // width used for an illegal width_i/height_i, MIN_W..MAX_W
  parameter integer FALLBACK_H = MAX_H  // height used then, MIN_H..MAX_H
) (
  input  wire                   clk,
  input  wire                   rst,

  input  wire                   beat_i,      // the core takes a beat this cycle
  input  wire                   tuser_i,     // its tuser: first pixel of a frame
  input  wire                   tlast_i,     // its tlast: checked against the geometry, never used for it
  input  wire [10:0]            width_i,     // sampled with the tuser beat
  input  wire [9:0]             height_i,
  input  wire                   err_clear_i, // clears frame_err_o (an error of this cycle stays set)

  // Registered: the open frame.
  output wire                   in_frame_o,  // a frame is open: a beat without tuser is its next pixel
  output wire [9:0]             next_x_o,    // position of the open frame's next pixel (where a cut
  output wire [8:0]             next_y_o,    //   frame stops)

  // This beat (meaningful while beat_i).
  output wire                   start_o,     // tuser: pixel (0,0) of a new frame
  output wire                   cut_o,       // tuser while a frame was open: that frame ends before it
  output wire                   pixel_o,     // a pixel of a frame (otherwise outside one: dropped)
  output wire [9:0]             x_o,         // its position
  output wire [8:0]             y_o,
  output wire [9:0]             x_last_o,    // its frame's width - 1 and height - 1 (on a start,
  output wire [8:0]             y_last_o,    //   the size just sampled)
  output wire                   eol_o,       // the last pixel of its row
  output wire                   eof_o,       // the last pixel of its frame

  output wire [FRAME_ERR_W-1:0] frame_err_o  // sticky FRAME_ERR_* flags
);

  `include "helios_formats.vh"

  generate
    if (MIN_W < 2 || MIN_W > MAX_W || MAX_W > 1024) begin : gen_bad_width
      `HELIOS_PARAM_ERROR("raster_framer: need 2 <= MIN_W <= MAX_W <= 1024")
    end
    if (MIN_H < 1 || MIN_H > MAX_H || MAX_H > 512) begin : gen_bad_height
      `HELIOS_PARAM_ERROR("raster_framer: need 1 <= MIN_H <= MAX_H <= 512")
    end
    if (FALLBACK_W < MIN_W || FALLBACK_W > MAX_W || FALLBACK_H < MIN_H || FALLBACK_H > MAX_H) begin : gen_bad_fallback
      `HELIOS_PARAM_ERROR("raster_framer: the fallback size must be a legal size")
    end
  endgenerate

  localparam integer FB_X_LAST_I = FALLBACK_W - 1;
  localparam integer FB_Y_LAST_I = FALLBACK_H - 1;
  localparam [9:0]   FB_X_LAST   = FB_X_LAST_I[9:0];
  localparam [8:0]   FB_Y_LAST   = FB_Y_LAST_I[8:0];
  localparam [10:0]  W_MIN       = MIN_W[10:0];
  localparam [10:0]  W_MAX       = MAX_W[10:0];
  localparam [9:0]   H_MIN       = MIN_H[9:0];
  localparam [9:0]   H_MAX       = MAX_H[9:0];

  reg                   in_frame_q, in_frame_d;
  reg [9:0]             x_q, x_d;             // position of the open frame's next pixel
  reg [8:0]             y_q, y_d;
  reg [9:0]             x_last_q, x_last_d;   // the open frame's width - 1
  reg [8:0]             y_last_q, y_last_d;   // and height - 1
  reg [FRAME_ERR_W-1:0] err_q, err_d;
  reg [FRAME_ERR_W-1:0] err_set;

  // An illegal size falls back to FALLBACK_W x FALLBACK_H, and says so. width_i = 1024 and
  // height_i = 512 wrap to 0 in the low bits, so the subtraction still gives 1023 and 511.
  wire       size_ok   = (width_i >= W_MIN) && (width_i <= W_MAX) &&
                         (height_i >= H_MIN) && (height_i <= H_MAX);
  wire [9:0] x_last_in = size_ok ? width_i[9:0] - 10'd1 : FB_X_LAST;
  wire [8:0] y_last_in = size_ok ? height_i[8:0] - 9'd1 : FB_Y_LAST;

  // What this beat is. A frame's first pixel never ends its row (MIN_W >= 2), so the ends
  // of row and frame come from the registered position alone.
  wire       start  = beat_i && tuser_i;
  wire       cut    = start && in_frame_q;
  wire       pixel  = beat_i && (tuser_i || in_frame_q);
  wire [9:0] x      = start ? 10'd0 : x_q;
  wire [8:0] y      = start ? 9'd0 : y_q;
  wire [9:0] x_last = start ? x_last_in : x_last_q;
  wire [8:0] y_last = start ? y_last_in : y_last_q;
  wire       eol    = !tuser_i && (x_q == x_last_q);
  wire       eof    = eol && (y_q == y_last_q);

  // Raster position and the errors (docs/framing.md, table of rules).
  always @(*) begin
    in_frame_d = in_frame_q;
    x_d        = x_q;
    y_d        = y_q;
    x_last_d   = x_last_q;
    y_last_d   = y_last_q;
    err_set    = {FRAME_ERR_W{1'b0}};
    if (pixel) begin
      in_frame_d = !eof;
      x_d        = start ? 10'd1 : (eol ? 10'd0 : x_q + 10'd1);
      y_d        = start ? 9'd0 : (eol ? y_q + 9'd1 : y_q);
      x_last_d   = x_last;
      y_last_d   = y_last;
      err_set[FRAME_ERR_EOL_EARLY_LSB] = tlast_i && !eol;
      err_set[FRAME_ERR_EOL_LATE_LSB]  = !tlast_i && eol;
    end
    err_set[FRAME_ERR_SOF_EARLY_LSB] = cut;
    err_set[FRAME_ERR_SOF_LATE_LSB]  = beat_i && !pixel;
    err_set[FRAME_ERR_SIZE_LSB]      = start && !size_ok;
    // A clear and a new error in the same cycle: the new error stays set.
    err_d = (err_clear_i ? {FRAME_ERR_W{1'b0}} : err_q) | err_set;
  end

  always @(posedge clk) begin
    if (rst) begin
      in_frame_q <= 1'b0;
      x_q        <= 10'd0;
      y_q        <= 9'd0;
      x_last_q   <= FB_X_LAST;
      y_last_q   <= FB_Y_LAST;
      err_q      <= {FRAME_ERR_W{1'b0}};
    end else begin
      in_frame_q <= in_frame_d;
      x_q        <= x_d;
      y_q        <= y_d;
      x_last_q   <= x_last_d;
      y_last_q   <= y_last_d;
      err_q      <= err_d;
    end
  end

  assign in_frame_o  = in_frame_q;
  assign next_x_o    = x_q;
  assign next_y_o    = y_q;
  assign start_o     = start;
  assign cut_o       = cut;
  assign pixel_o     = pixel;
  assign x_o         = x;
  assign y_o         = y;
  assign x_last_o    = x_last;
  assign y_last_o    = y_last;
  assign eol_o       = eol;
  assign eof_o       = eof;
  assign frame_err_o = err_q;

`ifdef FORMAL
  // Proven by `make formal` (docs/robustness.md) with any beats at all on the input: the
  // position never leaves the frame, a frame ends at its W * H-th pixel and nowhere else (one
  // end per frame; a cut frame has none), the error flags stay set until cleared, and a clear
  // in the cycle of a new error leaves that error set.
  reg f_past_valid = 1'b0;
  always @(posedge clk) f_past_valid <= 1'b1;
  initial assume (rst);

  always @(*) begin
    if (f_past_valid) begin
      if (in_frame_q) assert (x_q <= x_last_q && y_q <= y_last_q);
      else assert (x_q == 10'd0);
      assert (x_last_q >= W_MIN[9:0] - 10'd1 && x_last_q <= W_MAX[9:0] - 10'd1);
      assert (y_last_q >= H_MIN[8:0] - 9'd1 && y_last_q <= H_MAX[8:0] - 9'd1);
    end
  end

  always @(posedge clk) begin
    if (f_past_valid && !$past(rst) && !rst) begin
      if (!$past(err_clear_i)) assert ((err_q & $past(err_q)) == $past(err_q));
      else assert (err_q == $past(err_set));
      if ($past(pixel && eof)) assert (!in_frame_q);
      if ($past(pixel && !eof)) assert (in_frame_q);
    end
  end
`endif

endmodule

`default_nettype wire
