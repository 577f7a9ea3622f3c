// SPDX-License-Identifier: Apache-2.0
// Feature FIFO of the template matcher: buffers Harris feature words and markers, never back-pressures, counts what it loses.
`default_nettype none
`include "helios_check.vh"

// docs/tm.md section 4. Harris cannot be held up, so s_axis_feat_tready is 1 and a word that
// finds no room is lost: a feature needs two free entries, because one is kept for the end-of-
// frame marker so that a flood of features cannot lose the frame's end. Lost features are
// counted (overflow_counter, docs/framing.md section 5). A marker is never lost: the n-th
// feature frame must stay the n-th image's, or every later pair would join the wrong images.
// A marker that still finds the FIFO full (two frames' ends in a row under a flood) is owed:
// it enters as soon as there is room, and every feature that arrives meanwhile, which belongs
// to a later frame, is dropped and counted, so the owed marker still ends its own frame. The
// sticky marker_lost_o says that a marker had to wait.
module tm_feat_fifo #(
  parameter integer FEAT_FIFO_LOG2 = 12 // log2 of the depth, 2..16
) (
  input  wire                        clk,
  input  wire                        rst,

  input  wire [HARRIS_FEAT_W-1:0]    s_axis_feat_tdata,  // Harris word {strength, x, y}, or the marker
  input  wire                        s_axis_feat_tvalid,
  output wire                        s_axis_feat_tready, // always 1: overflow is counted, not back-pressured
  input  wire                        s_axis_feat_tlast,  // end-of-frame marker
  input  wire                        s_axis_feat_tuser,  // not used

  input  wire                        pop_i,              // take the head
  output wire                        empty_o,
  output wire                        head_marker_o,      // the head is a frame's marker
  output wire [HARRIS_FEAT_X_W-1:0]  head_x_o,           // else the head feature's position
  output wire [HARRIS_FEAT_Y_W-1:0]  head_y_o,

  input  wire                        err_clear_i,
  output wire                        overflow_o,         // sticky: a feature was lost to a full FIFO
  output wire [OVERFLOW_COUNT_W-1:0] overflow_count_o,   // features lost (saturating)
  output wire                        marker_lost_o       // sticky: a marker found the FIFO full (it was owed)
);

  `include "helios_formats.vh"

  generate
    if (FEAT_FIFO_LOG2 < 2 || FEAT_FIFO_LOG2 > 16) begin : gen_bad_fifo
      `HELIOS_PARAM_ERROR("tm_feat_fifo: FEAT_FIFO_LOG2 must be in 2..16")
    end
  endgenerate

  localparam integer FDEPTH = 1 << FEAT_FIFO_LOG2;
  localparam [FEAT_FIFO_LOG2:0] FEAT_ROOM = FDEPTH[FEAT_FIFO_LOG2:0] - 1'b1;
  // Entry, low to high: y, x, marker.
  localparam integer E_Y_LSB    = 0;
  localparam integer E_X_LSB    = E_Y_LSB + HARRIS_FEAT_Y_W;
  localparam integer E_MARK_LSB = E_X_LSB + HARRIS_FEAT_X_W;
  localparam integer ENTRY_W    = E_MARK_LSB + 1;

  wire [ENTRY_W-1:0]      head;
  wire                    full;
  wire [FEAT_FIFO_LOG2:0] level;

  // Markers owed to the FIFO, oldest first; 8 bits as the dispatcher's frame numbers, which
  // never let more frames than that be in flight. A marker arriving at 255 owed is truly lost.
  localparam [7:0] OWED_MAX = 8'hFF;
  reg  [7:0] owed_q, owed_d;
  wire       owing     = (owed_q != 8'd0);

  wire in_marker = s_axis_feat_tvalid && s_axis_feat_tlast;
  wire in_feat   = s_axis_feat_tvalid && !s_axis_feat_tlast;
  // While a marker is owed nothing overtakes it: features are dropped, markers queue behind.
  wire push_feat = in_feat && !owing && (level < FEAT_ROOM);
  wire push_owed = owing && !full;
  wire push_mark = in_marker && !owing && !full;
  wire owe_mark  = in_marker && (owing || full);
  wire mark_lost = owe_mark && !push_owed && (owed_q == OWED_MAX);

  always @(*) begin
    owed_d = owed_q;
    if (owe_mark && !push_owed && !mark_lost) owed_d = owed_q + 8'd1;
    else if (!owe_mark && push_owed)          owed_d = owed_q - 8'd1;
  end

  always @(posedge clk) begin
    if (rst) owed_q <= 8'd0;
    else     owed_q <= owed_d;
  end

  reg [ENTRY_W-1:0] entry;
  always @(*) begin
    entry                              = {ENTRY_W{1'b0}};
    entry[E_Y_LSB +: HARRIS_FEAT_Y_W]  = s_axis_feat_tdata[HARRIS_FEAT_Y_LSB +: HARRIS_FEAT_Y_W];
    entry[E_X_LSB +: HARRIS_FEAT_X_W]  = s_axis_feat_tdata[HARRIS_FEAT_X_LSB +: HARRIS_FEAT_X_W];
    entry[E_MARK_LSB]                  = in_marker || push_owed;
  end

  sync_fifo #(
    .DATA_W    (ENTRY_W),
    .DEPTH_LOG2(FEAT_FIFO_LOG2)
  ) u_fifo (
    .clk      (clk),
    .rst      (rst),
    .wr_en_i  (push_feat || push_mark || push_owed),
    .wr_data_i(entry),
    .rd_en_i  (pop_i),
    .rd_data_o(head),
    .empty_o  (empty_o),
    .full_o   (full),
    .level_o  (level)
  );

  overflow_counter #(
    .LOST_W(1)
  ) u_overflow (
    .clk       (clk),
    .rst       (rst),
    .lost_i    (in_feat && !push_feat),
    .clear_i   (err_clear_i),
    .overflow_o(overflow_o),
    .count_o   (overflow_count_o)
  );

  // Sticky; a clear in the same cycle as a new owed marker leaves it flagged (docs/framing.md).
  reg marker_lost_q;
  always @(posedge clk) begin
    if (rst) begin
      marker_lost_q <= 1'b0;
    end else begin
      marker_lost_q <= (err_clear_i ? 1'b0 : marker_lost_q) | (in_marker && !push_mark);
    end
  end

  // The marker's count and the strength are not needed: pairs are counted on the way out.
  wire unused_in = ^{s_axis_feat_tuser, s_axis_feat_tdata[HARRIS_FEAT_S_LSB +: HARRIS_FEAT_S_W]};

  assign s_axis_feat_tready = 1'b1;
  assign head_marker_o      = head[E_MARK_LSB];
  assign head_x_o           = head[E_X_LSB +: HARRIS_FEAT_X_W];
  assign head_y_o           = head[E_Y_LSB +: HARRIS_FEAT_Y_W];
  assign marker_lost_o      = marker_lost_q;

`ifdef FORMAL
  // Proven by `make formal` (docs/robustness.md), with any words at all on the input and any
  // pops, by induction over every state (also with 255 markers owed, which no simulation
  // reaches): every marker that arrives is written into the FIFO exactly once, at once or
  // owed, unless 255 are already owed; no word is written ahead of an owed marker; an owed
  // marker goes in as soon as the FIFO has a free entry; a feature is written only into the
  // second-last free entry or an earlier one, so a marker always finds the last; no write is
  // refused. That the FIFO hands its entries out
  // in order is sync_fifo's; the simulations check every marker on the output.
  reg f_past_valid = 1'b0;
  always @(posedge clk) f_past_valid <= 1'b1;
  initial assume (rst);

  // Markers arrived, written into the FIFO and truly lost since reset (modulo 2^10).
  reg [9:0] f_in_q, f_entered_q, f_lost_q;
  wire      f_write = push_feat || push_mark || push_owed;

  always @(posedge clk) begin
    if (rst) begin
      f_in_q      <= 10'd0;
      f_entered_q <= 10'd0;
      f_lost_q    <= 10'd0;
    end else begin
      f_in_q      <= f_in_q + {9'd0, in_marker};
      f_entered_q <= f_entered_q + {9'd0, push_mark || push_owed};
      f_lost_q    <= f_lost_q + {9'd0, mark_lost};
    end
  end

  always @(*) begin
    if (f_past_valid && !rst) begin
      assert (f_in_q == f_entered_q + {2'd0, owed_q} + f_lost_q);
      if (mark_lost) assert (owed_q == OWED_MAX);
      if (owing) assert (!push_feat && !push_mark);
      if (owing && !full) assert (push_owed);
      if (push_feat) assert (level < FEAT_ROOM);
      if (f_write) assert (!full);
      assert ((push_mark || push_owed) == (f_write && entry[E_MARK_LSB]));
    end
  end

  always @(posedge clk) begin
    if (f_past_valid && !$past(rst) && !rst) begin
      // A marker that did not go in sets the flag, which only a clear takes down.
      if ($past(in_marker && !push_mark)) assert (marker_lost_q);
      if (!$past(err_clear_i) && $past(marker_lost_q)) assert (marker_lost_q);
    end
  end
`endif

endmodule

`default_nettype wire
