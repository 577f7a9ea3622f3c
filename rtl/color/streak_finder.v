// SPDX-License-Identifier: Apache-2.0
// Streak finder (thesis 5.3.3): per-color runs of labelled pixels in a row become {color, y, x_start, x_end} records.
`default_nettype none
`include "helios_check.vh"

// docs/color.md section 3 is the specification. The pixel side never stalls (s_axis_tready
// is 1: a camera cannot wait); a pixel's records (at most one per color) and, on a frame's
// last pixel, its end of frame go into an event FIFO as one entry, and a serializer sends
// them one word per clock. An entry that finds no room is dropped whole and counted
// (overflow_o, overflow_count_o, the dropped bit of the frame's end word): nothing is lost
// silently. One place is kept for ends of frame, so a consumer stall shorter than a frame
// never loses one. The framing is raster_framer's (docs/framing.md): the geometry comes from
// width_i/height_i sampled at each tuser beat, never from tlast.
module streak_finder #(
  parameter integer COLORS          = 2,   // label bits per pixel, 1..8
  parameter integer WIDTH           = 640, // largest frame width, 2..1024 (x is 10 bits in a record)
  parameter integer HEIGHT          = 480, // largest frame height, 1..512 (y is 9 bits in a record)
  parameter integer FIFO_DEPTH_LOG2 = 4    // log2 of the event FIFO's entries, 2..10
) (
  input  wire                        clk,
  input  wire                        rst,

  input  wire [COLORS-1:0]           s_axis_tdata,    // label bits, bit c = color c
  input  wire                        s_axis_tvalid,
  output wire                        s_axis_tready,   // always 1
  input  wire                        s_axis_tlast,    // checked against width_i only
  input  wire                        s_axis_tuser,    // first pixel of a frame

  output wire [STREAK_W-1:0]         m_axis_tdata,    // record {color, y, x_start, x_end}, or end
                                                      // of frame {dropped, 0, count} (STREAK_*)
  output wire                        m_axis_tvalid,
  input  wire                        m_axis_tready,
  output wire                        m_axis_tlast,    // end-of-frame word
  output wire                        m_axis_tuser,    // first word of a frame

  input  wire [10:0]                 width_i,         // frame width, 2..WIDTH, sampled with the tuser beat
  input  wire [9:0]                  height_i,        // frame height, 1..HEIGHT
  input  wire                        err_clear_i,     // clears frame_err_o, overflow_o, overflow_count_o
  output wire [FRAME_ERR_W-1:0]      frame_err_o,     // sticky FRAME_ERR_* flags (docs/framing.md)
  output wire                        overflow_o,      // sticky: some word was dropped
  output wire [OVERFLOW_COUNT_W-1:0] overflow_count_o // words dropped since the last clear, saturating
);

  `include "helios_formats.vh"

  generate
    if (COLORS < 1 || COLORS > 8) begin : gen_bad_colors
      `HELIOS_PARAM_ERROR("streak_finder: COLORS must be in 1..8 (3-bit color in a record)")
    end
    if (WIDTH < 2 || WIDTH > 1024) begin : gen_bad_width
      `HELIOS_PARAM_ERROR("streak_finder: WIDTH must be in 2..1024 (x is 10 bits in a record)")
    end
    if (HEIGHT < 1 || HEIGHT > 512) begin : gen_bad_height
      `HELIOS_PARAM_ERROR("streak_finder: HEIGHT must be in 1..512 (y is 9 bits in a record)")
    end
    if (FIFO_DEPTH_LOG2 < 2 || FIFO_DEPTH_LOG2 > 10) begin : gen_bad_fifo
      `HELIOS_PARAM_ERROR("streak_finder: FIFO_DEPTH_LOG2 must be in 2..10")
    end
  endgenerate

  localparam integer DEPTH       = 1 << FIFO_DEPTH_LOG2;
  localparam integer DEPTH_M1    = DEPTH - 1;
  localparam [FIFO_DEPTH_LOG2:0] LEVEL_FULL  = DEPTH[FIFO_DEPTH_LOG2:0];
  localparam [FIFO_DEPTH_LOG2:0] LEVEL_SPARE = DEPTH_M1[FIFO_DEPTH_LOG2:0]; // one place kept for ends of frame
  localparam [COLORS-1:0]        ONE_C       = 1;
  localparam integer X_W        = STREAK_XS_W;        // a column
  localparam integer Y_W        = STREAK_Y_W;         // a row
  localparam integer CNT_W      = STREAK_END_COUNT_W; // records of a frame
  localparam integer XS_W       = X_W * COLORS;
  // Event entry, low to high: x_starts, ends-at-x mask, end mask, x, y, count, dropped, eof.
  localparam integer E_XS_LSB   = 0;
  localparam integer E_ATX_LSB  = E_XS_LSB + XS_W;
  localparam integer E_MASK_LSB = E_ATX_LSB + COLORS;
  localparam integer E_X_LSB    = E_MASK_LSB + COLORS;
  localparam integer E_Y_LSB    = E_X_LSB + X_W;
  localparam integer E_CNT_LSB  = E_Y_LSB + Y_W;
  localparam integer E_DROP_LSB = E_CNT_LSB + CNT_W;
  localparam integer E_EOF_LSB  = E_DROP_LSB + 1;
  localparam integer ENTRY_W    = E_EOF_LSB + 1;

  // ---------------------------------------------------------------------------------------
  // Pixel side: framing and runs.
  reg [COLORS-1:0] open_q, open_d;     // color c has a run open in this row
  reg [XS_W-1:0]   xs_q, xs_d;         // x_start of each open run
  reg [CNT_W-1:0]  count_q, count_d;   // records of this frame so far
  reg              fdrop_q, fdrop_d;   // this frame lost a record

  // The event this beat produces.
  reg              ev_eof;
  reg              ev_drop;
  reg [CNT_W-1:0]  ev_count;
  reg [COLORS-1:0] ev_mask;
  reg [COLORS-1:0] ev_at_x;            // 1: the run ends at ev_x, 0: at ev_x - 1
  reg [XS_W-1:0]   ev_xs;

  wire [COLORS-1:0] lbl = s_axis_tdata;

  // The pixel stream never stalls: every valid beat is taken. A beat that ends runs reports
  // them at the open frame's position (next_x/next_y), which for a cut is where the cut frame
  // stopped; on every other pixel it is the pixel's own position.
  wire       fr_start;
  wire       fr_cut;
  wire       fr_pixel;
  wire       fr_eol;
  wire       fr_eof;
  wire [9:0] ev_x;
  wire [8:0] ev_y;

  raster_framer #(
    .MIN_W(2),
    .MIN_H(1),
    .MAX_W(WIDTH),
    .MAX_H(HEIGHT)
  ) u_framer (
    .clk        (clk),
    .rst        (rst),
    .beat_i     (s_axis_tvalid),
    .tuser_i    (s_axis_tuser),
    .tlast_i    (s_axis_tlast),
    .width_i    (width_i),
    .height_i   (height_i),
    .err_clear_i(err_clear_i),
    .in_frame_o (),
    .next_x_o   (ev_x),
    .next_y_o   (ev_y),
    .start_o    (fr_start),
    .cut_o      (fr_cut),
    .pixel_o    (fr_pixel),
    .x_o        (),
    .y_o        (),
    .x_last_o   (),
    .y_last_o   (),
    .eol_o      (fr_eol),
    .eof_o      (fr_eof),
    .frame_err_o(frame_err_o)
  );

  // Records in the event mask, for the frame count and the drop count.
  function [3:0] popcount(input [COLORS-1:0] m);
    integer b;
    begin
      popcount = 4'd0;
      for (b = 0; b < COLORS; b = b + 1) popcount = popcount + {3'd0, m[b]};
    end
  endfunction

  wire [FIFO_DEPTH_LOG2:0] ev_level;
  wire                     ev_empty;
  wire                     ev_full;
  wire                     ev_want = ev_eof || (ev_mask != {COLORS{1'b0}});
  // An entry with an end of frame may take the last place; records alone leave it free.
  wire                     ev_room = ev_eof ? (ev_level != LEVEL_FULL) : (ev_level < LEVEL_SPARE);
  wire                     ev_push = ev_want && ev_room;
  wire                     ev_lost = ev_want && !ev_room;
  wire [4:0]               lost_words = ev_lost ? {1'b0, popcount(ev_mask)} + {4'd0, ev_eof} : 5'd0;

  overflow_counter #(
    .LOST_W(5)
  ) u_overflow (
    .clk       (clk),
    .rst       (rst),
    .lost_i    (lost_words),
    .clear_i   (err_clear_i),
    .overflow_o(overflow_o),
    .count_o   (overflow_count_o)
  );

  integer c;
  integer k;

  // Per beat: which runs end here and the next run state (docs/color.md section 3).
  always @(*) begin
    open_d     = open_q;
    xs_d       = xs_q;
    count_d    = count_q;
    fdrop_d    = fdrop_q;
    ev_eof     = 1'b0;
    ev_drop    = fdrop_q;
    ev_count   = count_q;
    ev_mask    = {COLORS{1'b0}};
    ev_at_x    = {COLORS{1'b0}};
    ev_xs      = xs_q;
    c          = 0;        // the loop index only runs on some beats; no latch on the others

    if (fr_start) begin
      if (fr_cut) begin
        // Cut short: the runs still open end at the previous pixel, then the frame ends.
        ev_eof   = 1'b1;
        ev_mask  = open_q;
        ev_count = count_q + {{(CNT_W - 4){1'b0}}, popcount(open_q)};
      end
      // This beat is pixel (0,0) of a new frame; with W >= 2 it ends no run.
      open_d  = lbl;
      xs_d    = {XS_W{1'b0}};
      count_d = {CNT_W{1'b0}};
      fdrop_d = 1'b0;
    end else if (fr_pixel) begin
      for (c = 0; c < COLORS; c = c + 1) begin
        // A zero ends an open run at x - 1; at the row end an open (or just opened) run
        // ends at x. The two are exclusive: the first needs lbl[c] = 0, the second 1.
        ev_mask[c]          = (open_q[c] && !lbl[c]) || (fr_eol && lbl[c]);
        ev_at_x[c]          = fr_eol && lbl[c];
        ev_xs[X_W*c +: X_W] = open_q[c] ? xs_q[X_W*c +: X_W] : ev_x;
        xs_d[X_W*c +: X_W]  = ev_xs[X_W*c +: X_W];
      end
      open_d   = fr_eol ? {COLORS{1'b0}} : lbl;
      ev_count = count_q + {{(CNT_W - 4){1'b0}}, popcount(ev_mask)};
      count_d  = ev_count;
      ev_eof   = fr_eof;
    end

    // A lost record marks its frame; a new frame starting in this beat starts clean.
    if (ev_lost && !fr_start) fdrop_d = 1'b1;
  end

  // Control state and counters are reset; x_start values are qualified by open_q.
  always @(posedge clk) begin
    if (rst) begin
      open_q  <= {COLORS{1'b0}};
      count_q <= {CNT_W{1'b0}};
      fdrop_q <= 1'b0;
    end else begin
      open_q  <= open_d;
      count_q <= count_d;
      fdrop_q <= fdrop_d;
    end
  end

  always @(posedge clk) begin
    xs_q <= xs_d;
  end

  // ---------------------------------------------------------------------------------------
  // Event FIFO: one entry per pixel that ends runs or a frame.
  reg  [ENTRY_W-1:0] ev_entry;
  wire [ENTRY_W-1:0] hd;
  reg                ev_pop;

  always @(*) begin
    ev_entry                            = {ENTRY_W{1'b0}};
    ev_entry[E_XS_LSB +: XS_W]          = ev_xs;
    ev_entry[E_ATX_LSB +: COLORS]       = ev_at_x;
    ev_entry[E_MASK_LSB +: COLORS]      = ev_mask;
    ev_entry[E_X_LSB +: X_W]            = ev_x;
    ev_entry[E_Y_LSB +: Y_W]            = ev_y;
    ev_entry[E_CNT_LSB +: CNT_W]        = ev_count;
    ev_entry[E_DROP_LSB]                = ev_drop;
    ev_entry[E_EOF_LSB]                 = ev_eof;
  end

  sync_fifo #(
    .DATA_W    (ENTRY_W),
    .DEPTH_LOG2(FIFO_DEPTH_LOG2)
  ) u_event_fifo (
    .clk      (clk),
    .rst      (rst),
    .wr_en_i  (ev_push),
    .wr_data_i(ev_entry),
    .rd_en_i  (ev_pop),
    .rd_data_o(hd),
    .empty_o  (ev_empty),
    .full_o   (ev_full),
    .level_o  (ev_level)
  );

  wire              hd_eof   = hd[E_EOF_LSB];
  wire              hd_drop  = hd[E_DROP_LSB];
  wire [CNT_W-1:0]  hd_count = hd[E_CNT_LSB +: CNT_W];
  wire [Y_W-1:0]    hd_y     = hd[E_Y_LSB +: Y_W];
  wire [X_W-1:0]    hd_x     = hd[E_X_LSB +: X_W];
  wire [COLORS-1:0] hd_mask  = hd[E_MASK_LSB +: COLORS];
  wire [COLORS-1:0] hd_at_x  = hd[E_ATX_LSB +: COLORS];
  wire [XS_W-1:0]   hd_xs    = hd[E_XS_LSB +: XS_W];

  // ---------------------------------------------------------------------------------------
  // Serializer: the head entry's records in color order, then its end of frame, one word per
  // clock into the output register.
  reg [COLORS-1:0] done_q, done_d;     // records of the head entry already sent
  reg              out_valid_q, out_valid_d;
  reg [STREAK_W-1:0] out_data_q, out_data_d;
  reg              out_last_q, out_last_d;
  reg              out_user_q, out_user_d;
  reg              first_q, first_d;   // the next word starts a frame

  wire [COLORS-1:0] rem    = hd_mask & ~done_q;
  wire [COLORS-1:0] pick   = rem & (~rem + ONE_C); // lowest color left
  wire              load   = !out_valid_q || m_axis_tready;

  reg [STREAK_COLOR_W-1:0] pick_color;
  reg [X_W-1:0]            pick_xs;
  reg                      pick_at_x;

  always @(*) begin
    pick_color = {STREAK_COLOR_W{1'b0}};
    pick_xs    = {X_W{1'b0}};
    pick_at_x  = 1'b0;
    for (k = 0; k < COLORS; k = k + 1) begin
      if (pick[k]) begin
        pick_color = k[STREAK_COLOR_W-1:0];
        pick_xs    = hd_xs[X_W*k +: X_W];
        pick_at_x  = hd_at_x[k];
      end
    end
  end

  wire [X_W-1:0] pick_xe = pick_at_x ? hd_x : hd_x - 10'd1;

  // The two output words (STREAK_*).
  reg [STREAK_W-1:0] record_word;
  reg [STREAK_W-1:0] end_word;

  always @(*) begin
    record_word = {STREAK_W{1'b0}};
    record_word[STREAK_COLOR_LSB +: STREAK_COLOR_W] = pick_color;
    record_word[STREAK_Y_LSB +: STREAK_Y_W]         = hd_y;
    record_word[STREAK_XS_LSB +: STREAK_XS_W]       = pick_xs;
    record_word[STREAK_XE_LSB +: STREAK_XE_W]       = pick_xe;
    end_word = {STREAK_W{1'b0}};
    end_word[STREAK_END_DROPPED_LSB]                       = hd_drop;
    end_word[STREAK_END_COUNT_LSB +: STREAK_END_COUNT_W]   = hd_count;
  end

  always @(*) begin
    done_d      = done_q;
    out_valid_d = out_valid_q && !m_axis_tready;
    out_data_d  = out_data_q;
    out_last_d  = out_last_q;
    out_user_d  = out_user_q;
    first_d     = first_q;
    ev_pop      = 1'b0;
    if (load && !ev_empty) begin
      out_valid_d = 1'b1;
      out_user_d  = first_q;
      if (rem != {COLORS{1'b0}}) begin
        out_data_d = record_word;
        out_last_d = 1'b0;
        first_d    = 1'b0;
        done_d     = done_q | pick;
        if ((rem == pick) && !hd_eof) begin
          ev_pop = 1'b1;
          done_d = {COLORS{1'b0}};
        end
      end else begin
        out_data_d = end_word;
        out_last_d = 1'b1;
        first_d    = 1'b1;
        ev_pop     = 1'b1;
        done_d     = {COLORS{1'b0}};
      end
    end
  end

  always @(posedge clk) begin
    if (rst) begin
      done_q      <= {COLORS{1'b0}};
      out_valid_q <= 1'b0;
      first_q     <= 1'b1;
    end else begin
      done_q      <= done_d;
      out_valid_q <= out_valid_d;
      first_q     <= first_d;
    end
  end

  always @(posedge clk) begin
    out_data_q <= out_data_d;
    out_last_q <= out_last_d;
    out_user_q <= out_user_d;
  end

  // Room is decided from the level (one place is kept for ends of frame), not from full.
  wire unused_fifo = ev_full;

  assign s_axis_tready = 1'b1;
  assign m_axis_tdata  = out_data_q;
  assign m_axis_tvalid = out_valid_q;
  assign m_axis_tlast  = out_last_q;
  assign m_axis_tuser  = out_user_q;

`ifdef FORMAL
  // Proven by `make formal` (docs/robustness.md) with free inputs: s_axis_tready is 1, the
  // output beat is held, unchanged, until taken, the event FIFO is never pushed full or popped
  // empty, and the flags stay set until cleared (the framer's and the overflow counter's own
  // proofs run with them), and a frame end (a frame's last pixel or a cut) is lost only with
  // the FIFO full (counted in overflow_o). BMC only (FORMAL_BMC): every frame end that enters
  // the FIFO gives exactly one end-of-frame word, and none is owed once the FIFO and the output
  // register are empty.
  `include "helios_formal.vh"
  `HELIOS_FORMAL_RESET
  `HELIOS_FORMAL_AXIS_HELD(m_axis_tvalid, m_axis_tready, {m_axis_tuser, m_axis_tlast, m_axis_tdata})
  `HELIOS_FORMAL_NO_PUSH_FULL(ev_push, ev_full)
  `HELIOS_FORMAL_NO_POP_EMPTY(ev_pop, ev_empty)
  `HELIOS_FORMAL_STICKY({overflow_o, frame_err_o}, err_clear_i)
  always @(*) begin
    assert (s_axis_tready);
    if (f_past_valid && !rst && ev_want && !ev_push) assert (ev_level == LEVEL_FULL || !ev_eof);
  end
`ifdef FORMAL_BMC
  `HELIOS_FORMAL_MARKERS(f_ends, ev_push && ev_eof, m_axis_tvalid && m_axis_tready && m_axis_tlast,
                         ev_empty && !out_valid_q)
`endif
`endif

endmodule

`default_nettype wire
