// SPDX-License-Identifier: Apache-2.0
// Feature priority queue (thesis 3.4.1): keeps a frame's N strongest features, minimum-distance suppressed, and streams them out sorted.
`default_nettype none
`include "helios_check.vh"

// docs/pq.md is the specification. Candidates from the Harris core are applied to the queue
// one per clock; at the end of a frame (its marker, or a tuser in mid-frame) the queue is
// copied into the readout buffer and cleared in the same clock, so the next frame's first
// candidate finds an empty queue one clock later and nothing of it is lost. The readout hands
// its list on at one word per clock into an output FIFO that holds two lists, so a sink that
// takes each list within two frames never holds the input back. s_axis_tready depends on
// registers only; it drops only while a frame end waits for the readout buffer (section 7).
module pq_core #(
  parameter integer N   = 20, // features kept per frame, 1..64
  parameter integer S_W = 13, // strength bits of a word, 1..32
  parameter integer X_W = 10, // x bits, 1..16
  parameter integer Y_W = 9   // y bits, 1..16
) (
  input  wire                         clk,
  input  wire                         rst,

  input  wire [S_W+X_W+Y_W-1:0]       s_axis_tdata,  // {strength, x, y}, or a marker
  input  wire                         s_axis_tvalid,
  output wire                         s_axis_tready,
  input  wire                         s_axis_tlast,  // end-of-frame marker
  input  wire                         s_axis_tuser,  // first word of a frame

  output wire [S_W+X_W+Y_W-1:0]       m_axis_tdata,  // list entry, or the marker {0, count}
  output wire                         m_axis_tvalid,
  input  wire                         m_axis_tready,
  output wire                         m_axis_tlast,  // the marker
  output wire                         m_axis_tuser,  // first word of a list

  // Minimum Manhattan distance D (near: d < D), sampled with each frame's first word.
  input  wire [((X_W > Y_W) ? X_W : Y_W):0] min_dist_i,
  input  wire                         err_clear_i,
  // Sticky: {first word without tuser, tuser in mid-frame, zero-strength word}
  output wire [2:0]                   frame_err_o
);

  localparam integer W      = S_W + X_W + Y_W;
  localparam integer DIST_W = ((X_W > Y_W) ? X_W : Y_W) + 1;
  localparam integer C_W    = $clog2(N + 1);
  // Output FIFO: at least 2N + 1 words, a list and its marker waiting for the sink plus all
  // but the marker of the next list, so the readout can hand the next list over at full rate
  // while the previous one waits (docs/pq.md section 7).
  localparam integer OUT_LOG2 = ($clog2(2 * N + 1) < 2) ? 2 : $clog2(2 * N + 1);

  generate
    if (N < 1 || N > 64) begin : gen_bad_n
      `HELIOS_PARAM_ERROR("pq_core: N must be in 1..64")
    end
    if (S_W < 1 || S_W > 32) begin : gen_bad_s_w
      `HELIOS_PARAM_ERROR("pq_core: S_W must be in 1..32")
    end
    if (X_W < 1 || X_W > 16 || Y_W < 1 || Y_W > 16) begin : gen_bad_xy_w
      `HELIOS_PARAM_ERROR("pq_core: X_W and Y_W must be in 1..16")
    end
    if (C_W > X_W + Y_W) begin : gen_bad_count
      `HELIOS_PARAM_ERROR("pq_core: the marker's count (0..N) must fit the X_W + Y_W bits of x and y")
    end
  endgenerate

  // Input register: one word, taken whenever it is empty or its word is being consumed.
  reg              in_valid_q, in_valid_d;
  reg [W-1:0]      in_data_q, in_data_d;
  reg              in_last_q, in_last_d;
  reg              in_user_q, in_user_d;
  reg              in_first_q, in_first_d;   // the next input word starts a frame
  reg [DIST_W-1:0] dist_q, dist_d;           // D of the frame being received
  reg              frame_open_q, frame_open_d; // the current frame has had a word
  reg [2:0]        err_q, err_d;
  reg [2:0]        err_set;

  wire rd_busy;

  // The word in the input register ends a frame if it is a marker, or a tuser in mid-frame
  // (a cut: the frame ends before it, and the word is processed again as a first word).
  wire in_zero  = (in_data_q[W-1 -: S_W] == {S_W{1'b0}});
  wire is_cut   = in_user_q && frame_open_q;
  wire is_end   = in_last_q || is_cut;
  wire end_go   = in_valid_q && is_end && !rd_busy;
  wire consume  = in_valid_q && (!is_end || (end_go && !is_cut));
  wire cand     = in_valid_q && !is_end && !in_zero;
  wire in_ready = !in_valid_q || consume;
  wire hs       = s_axis_tvalid && in_ready;

  // Next state of the input side: take a word when there is room, note whether the following
  // word starts a frame, latch D with a frame's first word, and flag malformed streams.
  always @(*) begin
    in_valid_d   = in_valid_q;
    in_data_d    = in_data_q;
    in_last_d    = in_last_q;
    in_user_d    = in_user_q;
    in_first_d   = in_first_q;
    dist_d       = dist_q;
    frame_open_d = frame_open_q;
    err_set      = 3'b000;

    if (consume) in_valid_d = 1'b0;
    if (hs) begin
      in_valid_d = 1'b1;
      in_data_d  = s_axis_tdata;
      in_last_d  = s_axis_tlast;
      in_user_d  = s_axis_tuser;
      in_first_d = s_axis_tlast;
      // The word processed before this one still uses the old D: it leaves the input
      // register at this same edge.
      if (in_first_q || s_axis_tuser) dist_d = min_dist_i;
    end

    if (end_go) begin
      frame_open_d = 1'b0;
    end else if (consume) begin
      frame_open_d = 1'b1;
    end

    if (consume && !is_end && in_zero) err_set[0] = 1'b1;
    if (end_go && is_cut) err_set[1] = 1'b1;
    if (consume && !frame_open_q && !in_user_q) err_set[2] = 1'b1;

    err_d = (err_clear_i ? 3'b000 : err_q) | err_set;
  end

  // Control state and counters are reset; the word registers are qualified by in_valid_q.
  always @(posedge clk) begin
    if (rst) begin
      in_valid_q   <= 1'b0;
      in_first_q   <= 1'b1;
      dist_q       <= {DIST_W{1'b0}};
      frame_open_q <= 1'b0;
      err_q        <= 3'b000;
    end else begin
      in_valid_q   <= in_valid_d;
      in_first_q   <= in_first_d;
      dist_q       <= dist_d;
      frame_open_q <= frame_open_d;
      err_q        <= err_d;
    end
  end

  // The word itself needs no reset: in_valid_q says whether it means anything.
  always @(posedge clk) begin
    in_data_q <= in_data_d;
    in_last_q <= in_last_d;
    in_user_q <= in_user_d;
  end

  wire [N-1:0]   slot_valid;
  wire [N*W-1:0] slot_data;

  pq_queue #(
    .N  (N),
    .S_W(S_W),
    .X_W(X_W),
    .Y_W(Y_W)
  ) u_queue (
    .clk         (clk),
    .rst         (rst),
    .cand_valid_i(cand),
    .cand_i      (in_data_q),
    .dist_i      (dist_q),
    .clear_i     (end_go),
    .slot_valid_o(slot_valid),
    .slot_data_o (slot_data)
  );

  wire [W-1:0] rd_tdata;
  wire         rd_tvalid;
  wire         rd_tready;
  wire         rd_tlast;
  wire         rd_tuser;

  pq_readout #(
    .N  (N),
    .W  (W),
    .C_W(C_W)
  ) u_readout (
    .clk          (clk),
    .rst          (rst),
    .load_i       (end_go),
    .slot_valid_i (slot_valid),
    .slot_data_i  (slot_data),
    .busy_o       (rd_busy),
    .m_axis_tdata (rd_tdata),
    .m_axis_tvalid(rd_tvalid),
    .m_axis_tready(rd_tready),
    .m_axis_tlast (rd_tlast),
    .m_axis_tuser (rd_tuser)
  );

  // Output side: while the FIFO is empty the readout's output register drives m_axis itself
  // (the latency stays that of the register); a word the sink does not take at once goes into
  // the FIFO, which then feeds m_axis in order. The readout may hand a word on whenever the FIFO
  // is not full, a registered condition: nothing upstream depends on m_axis_tready.
  wire [W+1:0] out_head;
  wire         out_empty;
  wire         out_full;
  wire         out_wr = rd_tvalid && !out_full && !(out_empty && m_axis_tready);
  wire         out_rd = !out_empty && m_axis_tready;

  sync_fifo #(
    .DATA_W    (W + 2),
    .DEPTH_LOG2(OUT_LOG2)
  ) u_out_fifo (
    .clk      (clk),
    .rst      (rst),
    .wr_en_i  (out_wr),
    .wr_data_i({rd_tuser, rd_tlast, rd_tdata}),
    .rd_en_i  (out_rd),
    .rd_data_o(out_head),
    .empty_o  (out_empty),
    .full_o   (out_full),
    .level_o  ()
  );

  assign rd_tready     = !out_full;
  assign m_axis_tvalid = out_empty ? rd_tvalid : 1'b1;
  assign m_axis_tdata  = out_empty ? rd_tdata : out_head[W-1:0];
  assign m_axis_tlast  = out_empty ? rd_tlast : out_head[W];
  assign m_axis_tuser  = out_empty ? rd_tuser : out_head[W+1];
  assign s_axis_tready = in_ready;
  assign frame_err_o   = err_q;

`ifdef FORMAL
  // Proven by `make formal` (docs/robustness.md) with free inputs: the output beat is held,
  // unchanged, until taken; the output FIFO is never pushed full or popped empty; the error
  // flags stay set until cleared, and a clear keeps the errors of its own cycle. BMC only: each
  // frame end (a marker, or a cut) gives exactly one marker on m_axis.
  `include "helios_formal.vh"
  `HELIOS_FORMAL_RESET
  `HELIOS_FORMAL_AXIS_HELD(m_axis_tvalid, m_axis_tready, {m_axis_tuser, m_axis_tlast, m_axis_tdata})
  `HELIOS_FORMAL_NO_PUSH_FULL(out_wr, out_full)
  `HELIOS_FORMAL_NO_POP_EMPTY(out_rd, out_empty)
  `HELIOS_FORMAL_STICKY(frame_err_o, err_clear_i)
  `HELIOS_FORMAL_CLEAR_KEEPS(frame_err_o, err_clear_i, err_set)
`ifdef FORMAL_BMC
  `HELIOS_FORMAL_MARKERS(f_marks, end_go, m_axis_tvalid && m_axis_tready && m_axis_tlast,
                         !rd_busy && !rd_tvalid && out_empty)
`endif
`endif

endmodule

`default_nettype wire
