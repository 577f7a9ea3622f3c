// SPDX-License-Identifier: Apache-2.0
// Streak finder (thesis 5.3.3): per-color runs of labelled pixels in a row become {color, y, x_start, x_end} records.
`default_nettype none

// docs/color.md section 3 is the specification. The pixel side never stalls (s_axis_tready
// is 1: a camera cannot wait); a pixel's records (at most one per color) and, on a frame's
// last pixel, its end of frame go into an event FIFO as one entry, and a serializer sends
// them one word per clock. An entry that finds no room is dropped whole and counted
// (overflow_o, dropped_o, bit 31 of the frame's end word): nothing is lost silently. One
// place is kept for ends of frame, so a consumer stall shorter than a frame never loses one.
// The geometry comes from width_i/height_i sampled at each tuser beat, never from tlast, so
// a broken stream cannot shift later frames; see the framing table in the spec.
module streak_finder #(
  parameter integer COLORS          = 2,   // label bits per pixel, 1..8
  parameter integer WIDTH           = 640, // largest frame width, 2..1024 (x is 10 bits in a record)
  parameter integer HEIGHT          = 480, // largest frame height, 1..512 (y is 9 bits in a record)
  parameter integer FIFO_DEPTH_LOG2 = 4    // log2 of the event FIFO's entries, 2..10
) (
  input  wire              clk,
  input  wire              rst,

  input  wire [COLORS-1:0] s_axis_tdata,  // label bits, bit c = color c
  input  wire              s_axis_tvalid,
  output wire              s_axis_tready, // always 1
  input  wire              s_axis_tlast,  // checked against width_i only
  input  wire              s_axis_tuser,  // first pixel of a frame

  output wire [31:0]       m_axis_tdata,  // record {color[2:0], y[8:0], x_start[9:0], x_end[9:0]},
                                          // or end of frame {dropped, 7'b0, count[23:0]}
  output wire              m_axis_tvalid,
  input  wire              m_axis_tready,
  output wire              m_axis_tlast,  // end-of-frame word
  output wire              m_axis_tuser,  // first word of a frame

  input  wire [10:0]       width_i,       // frame width, 2..WIDTH, sampled with the tuser beat
  input  wire [9:0]        height_i,      // frame height, 1..HEIGHT
  input  wire              err_clear_i,   // clears frame_err_o, overflow_o, dropped_o
  // Sticky: {bad size (the maximum was used), pixel outside a frame, tlast misplaced, frame cut short}
  output wire [3:0]        frame_err_o,
  output wire              overflow_o,    // sticky: some word was dropped
  output wire [23:0]       dropped_o      // words dropped since the last clear, saturating
);

  generate
    if (COLORS < 1 || COLORS > 8) begin : gen_bad_colors
      $error("streak_finder: COLORS must be in 1..8 (3-bit color in a record)");
    end
    if (WIDTH < 2 || WIDTH > 1024) begin : gen_bad_width
      $error("streak_finder: WIDTH must be in 2..1024 (x is 10 bits in a record)");
    end
    if (HEIGHT < 1 || HEIGHT > 512) begin : gen_bad_height
      $error("streak_finder: HEIGHT must be in 1..512 (y is 9 bits in a record)");
    end
    if (FIFO_DEPTH_LOG2 < 2 || FIFO_DEPTH_LOG2 > 10) begin : gen_bad_fifo
      $error("streak_finder: FIFO_DEPTH_LOG2 must be in 2..10");
    end
  endgenerate

  localparam integer WIDTH_M1_I  = WIDTH - 1;
  localparam integer HEIGHT_M1_I = HEIGHT - 1;
  localparam [9:0]   WIDTH_M1    = WIDTH_M1_I[9:0];
  localparam [8:0]   HEIGHT_M1   = HEIGHT_M1_I[8:0];
  localparam [10:0]  WIDTH_MAX   = WIDTH[10:0];
  localparam [9:0]   HEIGHT_MAX  = HEIGHT[9:0];
  localparam integer DEPTH       = 1 << FIFO_DEPTH_LOG2;
  localparam integer DEPTH_M1    = DEPTH - 1;
  localparam [FIFO_DEPTH_LOG2:0] LEVEL_FULL  = DEPTH[FIFO_DEPTH_LOG2:0];
  localparam [FIFO_DEPTH_LOG2:0] LEVEL_SPARE = DEPTH_M1[FIFO_DEPTH_LOG2:0]; // one place kept for ends of frame
  localparam [COLORS-1:0]        ONE_C       = 1;
  // Event entry: {eof, dropped, count[23:0], y[8:0], x[9:0], end mask, ends-at-x mask, x_starts}.
  localparam integer XS_W    = 10 * COLORS;
  localparam integer ENTRY_W = 45 + 12 * COLORS;

  // ---------------------------------------------------------------------------------------
  // Pixel side: framing and runs.
  reg              in_frame_q, in_frame_d;
  reg [9:0]        x_q, x_d;           // position of the next pixel
  reg [8:0]        y_q, y_d;
  reg [9:0]        x_last_q, x_last_d; // this frame's width - 1
  reg [8:0]        y_last_q, y_last_d; // this frame's height - 1
  reg [COLORS-1:0] open_q, open_d;     // color c has a run open in this row
  reg [XS_W-1:0]   xs_q, xs_d;         // x_start of each open run
  reg [23:0]       count_q, count_d;   // records of this frame so far
  reg              fdrop_q, fdrop_d;   // this frame lost a record
  reg [3:0]        err_q, err_d;
  reg [3:0]        err_set;
  reg              ovf_q, ovf_d;
  reg [23:0]       dropped_q, dropped_d;

  // The event this beat produces.
  reg              ev_eof;
  reg              ev_drop;
  reg [23:0]       ev_count;
  reg [8:0]        ev_y;
  reg [9:0]        ev_x;
  reg [COLORS-1:0] ev_mask;
  reg [COLORS-1:0] ev_at_x;            // 1: the run ends at ev_x, 0: at ev_x - 1
  reg [XS_W-1:0]   ev_xs;

  wire [COLORS-1:0] lbl = s_axis_tdata;
  wire              hs  = s_axis_tvalid;

  wire       size_ok   = (width_i >= 11'd2) && (width_i <= WIDTH_MAX) && (height_i >= 10'd1) && (height_i <= HEIGHT_MAX);
  wire [9:0] x_last_in = size_ok ? width_i[9:0] - 10'd1 : WIDTH_M1;
  wire [8:0] y_last_in = size_ok ? height_i[8:0] - 9'd1 : HEIGHT_M1;
  wire       at_x_last = (x_q == x_last_q);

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
  wire                     ev_want = hs && (ev_eof || (ev_mask != {COLORS{1'b0}}));
  // An entry with an end of frame may take the last place; records alone leave it free.
  wire                     ev_room = ev_eof ? (ev_level != LEVEL_FULL) : (ev_level < LEVEL_SPARE);
  wire                     ev_push = ev_want && ev_room;
  wire                     ev_lost = ev_want && !ev_room;
  wire [4:0]               lost_words = {1'b0, popcount(ev_mask)} + {4'd0, ev_eof};
  wire [24:0]              dropped_sum = {1'b0, dropped_q} + {20'd0, lost_words};

  integer c;
  integer k;

  // Per beat: which runs end here, the next run state, and the framing (docs/color.md 3.1, 3.2).
  always @(*) begin
    in_frame_d = in_frame_q;
    x_d        = x_q;
    y_d        = y_q;
    x_last_d   = x_last_q;
    y_last_d   = y_last_q;
    open_d     = open_q;
    xs_d       = xs_q;
    count_d    = count_q;
    fdrop_d    = fdrop_q;
    err_set    = 4'b0000;
    ev_eof     = 1'b0;
    ev_drop    = fdrop_q;
    ev_count   = count_q;
    ev_y       = y_q;
    ev_x       = x_q;
    ev_mask    = {COLORS{1'b0}};
    ev_at_x    = {COLORS{1'b0}};
    ev_xs      = xs_q;

    if (hs) begin
      if (s_axis_tuser) begin
        if (in_frame_q) begin
          // Cut short: the runs still open end at the previous pixel, then the frame ends.
          err_set[0] = 1'b1;
          ev_eof     = 1'b1;
          ev_mask    = open_q;
          ev_count   = count_q + {20'd0, popcount(open_q)};
        end
        // This beat is pixel (0,0) of a new frame; with W >= 2 it ends no run.
        in_frame_d = 1'b1;
        x_last_d   = x_last_in;
        y_last_d   = y_last_in;
        x_d        = 10'd1;
        y_d        = 9'd0;
        open_d     = lbl;
        xs_d       = {XS_W{1'b0}};
        count_d    = 24'd0;
        fdrop_d    = 1'b0;
        if (!size_ok) err_set[3] = 1'b1;
        if (s_axis_tlast) err_set[1] = 1'b1;
      end else if (in_frame_q) begin
        if (s_axis_tlast != at_x_last) err_set[1] = 1'b1;
        for (c = 0; c < COLORS; c = c + 1) begin
          // A zero ends an open run at x - 1; at the row end an open (or just opened) run
          // ends at x. The two are exclusive: the first needs lbl[c] = 0, the second 1.
          ev_mask[c]  = (open_q[c] && !lbl[c]) || (at_x_last && lbl[c]);
          ev_at_x[c]  = at_x_last && lbl[c];
          ev_xs[10*c +: 10] = open_q[c] ? xs_q[10*c +: 10] : x_q;
          xs_d[10*c +: 10]  = ev_xs[10*c +: 10];
        end
        open_d   = at_x_last ? {COLORS{1'b0}} : lbl;
        ev_count = count_q + {20'd0, popcount(ev_mask)};
        count_d  = ev_count;
        if (at_x_last) begin
          x_d = 10'd0;
          y_d = y_q + 9'd1;
          if (y_q == y_last_q) begin
            ev_eof     = 1'b1;
            in_frame_d = 1'b0;
          end
        end else begin
          x_d = x_q + 10'd1;
        end
      end else begin
        err_set[2] = 1'b1;
      end
    end

    // A lost record marks its frame; a new frame starting in this beat starts clean.
    if (ev_lost && !(hs && s_axis_tuser)) fdrop_d = 1'b1;
    ovf_d     = (err_clear_i ? 1'b0 : ovf_q) | ev_lost;
    dropped_d = err_clear_i ? 24'd0 : dropped_q;
    if (ev_lost) dropped_d = dropped_sum[24] ? 24'hffffff : dropped_sum[23:0];
    if (ev_lost && err_clear_i) dropped_d = {19'd0, lost_words};
    err_d = (err_clear_i ? 4'b0000 : err_q) | err_set;
  end

  // Control state and counters are reset; x_start values are qualified by open_q.
  always @(posedge clk) begin
    if (rst) begin
      in_frame_q <= 1'b0;
      x_q        <= 10'd0;
      y_q        <= 9'd0;
      x_last_q   <= WIDTH_M1;
      y_last_q   <= HEIGHT_M1;
      open_q     <= {COLORS{1'b0}};
      count_q    <= 24'd0;
      fdrop_q    <= 1'b0;
      err_q      <= 4'b0000;
      ovf_q      <= 1'b0;
      dropped_q  <= 24'd0;
    end else begin
      in_frame_q <= in_frame_d;
      x_q        <= x_d;
      y_q        <= y_d;
      x_last_q   <= x_last_d;
      y_last_q   <= y_last_d;
      open_q     <= open_d;
      count_q    <= count_d;
      fdrop_q    <= fdrop_d;
      err_q      <= err_d;
      ovf_q      <= ovf_d;
      dropped_q  <= dropped_d;
    end
  end

  always @(posedge clk) begin
    xs_q <= xs_d;
  end

  // ---------------------------------------------------------------------------------------
  // Event FIFO: one entry per pixel that ends runs or a frame.
  wire [ENTRY_W-1:0] ev_entry = {ev_eof, ev_drop, ev_count, ev_y, ev_x, ev_mask, ev_at_x, ev_xs};
  wire [ENTRY_W-1:0] hd;
  reg                ev_pop;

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

  wire              hd_eof   = hd[ENTRY_W-1];
  wire              hd_drop  = hd[ENTRY_W-2];
  wire [23:0]       hd_count = hd[ENTRY_W-3 -: 24];
  wire [8:0]        hd_y     = hd[ENTRY_W-27 -: 9];
  wire [9:0]        hd_x     = hd[ENTRY_W-36 -: 10];
  wire [COLORS-1:0] hd_mask  = hd[XS_W + 2*COLORS - 1 -: COLORS];
  wire [COLORS-1:0] hd_at_x  = hd[XS_W + COLORS - 1 -: COLORS];
  wire [XS_W-1:0]   hd_xs    = hd[XS_W-1:0];

  // ---------------------------------------------------------------------------------------
  // Serializer: the head entry's records in color order, then its end of frame, one word per
  // clock into the output register.
  reg [COLORS-1:0] done_q, done_d;     // records of the head entry already sent
  reg              out_valid_q, out_valid_d;
  reg [31:0]       out_data_q, out_data_d;
  reg              out_last_q, out_last_d;
  reg              out_user_q, out_user_d;
  reg              first_q, first_d;   // the next word starts a frame

  wire [COLORS-1:0] rem    = hd_mask & ~done_q;
  wire [COLORS-1:0] pick   = rem & (~rem + ONE_C); // lowest color left
  wire              load   = !out_valid_q || m_axis_tready;

  reg [2:0] pick_color;
  reg [9:0] pick_xs;
  reg       pick_at_x;

  always @(*) begin
    pick_color = 3'd0;
    pick_xs     = 10'd0;
    pick_at_x   = 1'b0;
    for (k = 0; k < COLORS; k = k + 1) begin
      if (pick[k]) begin
        pick_color = k[2:0];
        pick_xs     = hd_xs[10*k +: 10];
        pick_at_x   = hd_at_x[k];
      end
    end
  end

  wire [9:0] pick_xe = pick_at_x ? hd_x : hd_x - 10'd1;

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
        out_data_d = {pick_color, hd_y, pick_xs, pick_xe};
        out_last_d = 1'b0;
        first_d    = 1'b0;
        done_d     = done_q | pick;
        if ((rem == pick) && !hd_eof) begin
          ev_pop = 1'b1;
          done_d = {COLORS{1'b0}};
        end
      end else begin
        out_data_d = {hd_drop, 7'd0, hd_count};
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
  assign frame_err_o   = err_q;
  assign overflow_o    = ovf_q;
  assign dropped_o     = dropped_q;

endmodule

`default_nettype wire
