// SPDX-License-Identifier: Apache-2.0
// The sorted feature queue of pq_core: one candidate per clock, minimum-distance suppression and sorted insertion.
`default_nettype none
`include "helios_check.vh"

// docs/pq.md sections 3 and 6. The valid slots, in slot order, are the list L of the spec.
// Both of the thesis's passes happen in the cycle the candidate is presented: every slot
// compares itself with the candidate in parallel, slots that are near and weaker become
// holes, and the candidate (unless a near slot is at least as strong) moves into the hole
// nearest its place in the order, the slots in between shifting by one. Holes are never
// compacted otherwise: each slot loads itself, a neighbour or the candidate, so the queue
// costs a 4:1 multiplexer per slot instead of an N:1 compaction network.
module pq_queue #(
  parameter integer N   = 20, // slots, 1..64
  parameter integer S_W = 13, // strength bits, 1..32
  parameter integer X_W = 10, // x bits, 1..16
  parameter integer Y_W = 9   // y bits, 1..16
) (
  input  wire                        clk,
  input  wire                        rst,
  input  wire                        cand_valid_i, // apply cand_i this cycle (strength > 0)
  input  wire [S_W+X_W+Y_W-1:0]      cand_i,       // {strength, x, y}
  input  wire [((X_W > Y_W) ? X_W : Y_W):0] dist_i, // minimum distance D: near means d < D
  input  wire                        clear_i,      // empty the queue (end of frame); not with cand_valid_i
  output wire [N-1:0]                slot_valid_o, // the list: valid slots in slot order
  output wire [N*(S_W+X_W+Y_W)-1:0]  slot_data_o   // slot i at [i*W +: W]
);

  localparam integer W      = S_W + X_W + Y_W;
  localparam integer DIST_W = ((X_W > Y_W) ? X_W : Y_W) + 1;

  generate
    if (N < 1 || N > 64) begin : gen_bad_n
      `HELIOS_PARAM_ERROR("pq_queue: N must be in 1..64")
    end
    if (S_W < 1 || S_W > 32) begin : gen_bad_s_w
      `HELIOS_PARAM_ERROR("pq_queue: S_W must be in 1..32")
    end
    if (X_W < 1 || X_W > 16 || Y_W < 1 || Y_W > 16) begin : gen_bad_xy_w
      `HELIOS_PARAM_ERROR("pq_queue: X_W and Y_W must be in 1..16")
    end
  endgenerate

  reg [N-1:0]   slot_v_q, slot_v_d;
  reg [N*W-1:0] slot_q, slot_d;

  wire [S_W-1:0] f_s = cand_i[W-1 -: S_W];
  wire [X_W-1:0] f_x = cand_i[X_W+Y_W-1 -: X_W];
  wire [Y_W-1:0] f_y = cand_i[Y_W-1:0];

  // Distance pass, every slot at once: near = within D (d < D, docs/pq.md section 3), ge =
  // at least as strong as the candidate (the queued feature wins a tie).
  wire [N-1:0] near;
  wire [N-1:0] ge;

  genvar g;
  generate
    for (g = 0; g < N; g = g + 1) begin : gen_cmp
      wire [S_W-1:0]    q_s = slot_q[g*W + X_W + Y_W +: S_W];
      wire [X_W-1:0]    q_x = slot_q[g*W + Y_W +: X_W];
      wire [Y_W-1:0]    q_y = slot_q[g*W +: Y_W];
      wire [X_W-1:0]    dx  = (q_x >= f_x) ? q_x - f_x : f_x - q_x;
      wire [Y_W-1:0]    dy  = (q_y >= f_y) ? q_y - f_y : f_y - q_y;
      // DIST_W = max(X_W, Y_W) + 1 bits hold (2^X_W - 1) + (2^Y_W - 1): the sum is exact.
      wire [DIST_W-1:0] d   = {{(DIST_W - X_W){1'b0}}, dx} + {{(DIST_W - Y_W){1'b0}}, dy};

      assign near[g] = slot_v_q[g] && (d < dist_i);
      assign ge[g]   = (q_s >= f_s);
    end
  endgenerate

  wire         blocked = |(near & ge);
  wire [N-1:0] keep    = slot_v_q & ~(near & ~ge); // valid after the removals
  wire [N-1:0] g_ahead = keep & ge;                // kept entries that stay ahead of f

  // Strength pass. The kept slots are sorted, so the ones at least as strong as f come
  // first: ahead[i] says slot i lies before the boundary b where f belongs (some such slot
  // is at or after i). The down region runs from b to the first hole at or after it (or to
  // the end), the up region from the last hole before b up to b - 1; f takes the hole below
  // if there is one, else the hole above, else the queue is full and the last slot falls off.
  reg [N:0]   ahead;
  reg [N-1:0] down_rgn;
  reg [N-1:0] up_rgn;
  reg         acc;
  integer     i;

  always @(*) begin
    ahead    = {(N + 1){1'b0}};
    down_rgn = {N{1'b0}};
    up_rgn   = {N{1'b0}};
    acc      = 1'b0;
    for (i = N - 1; i >= 0; i = i - 1) begin
      acc      = acc | g_ahead[i];
      ahead[i] = acc;
    end
    acc = 1'b0; // a hole seen between b and slot i
    for (i = 0; i < N; i = i + 1) begin
      down_rgn[i] = !ahead[i] && !acc;
      if (!ahead[i] && !keep[i]) acc = 1'b1;
    end
    acc = 1'b0; // a hole seen between slot i and b
    for (i = N - 1; i >= 0; i = i - 1) begin
      up_rgn[i] = ahead[i] && !acc;
      if (ahead[i] && !keep[i]) acc = 1'b1;
    end
  end

  wire hole_down = |(down_rgn & ~keep);
  wire hole_up   = |(up_rgn & ~keep);
  wire insert    = cand_valid_i && !blocked;
  // Down into a hole, or down off the end when there is no hole at all; with b = N and no
  // hole, down_rgn is empty and f is dropped.
  wire go_down   = insert && (hole_down || !hole_up);
  wire go_up     = insert && !hole_down && hole_up;

  // Neighbours of slot i: above[i] = slot i - 1, below[i] = slot i + 1 (zero past the ends,
  // never selected there).
  wire [N*W-1:0] above;
  wire [N*W-1:0] below;
  wire [N:0]     ahead_prev = {ahead[N-1:0], 1'b1}; // ahead of slot i - 1; 1 before slot 0

  generate
    if (N == 1) begin : gen_one_slot
      assign above = {W{1'b0}};
      assign below = {W{1'b0}};
    end else begin : gen_slots
      assign above = {slot_q[(N-1)*W-1:0], {W{1'b0}}};
      assign below = {{W{1'b0}}, slot_q[N*W-1:W]};
    end
  endgenerate

  // Next state of every slot: by default the slot keeps its word and loses its valid bit if it
  // was removed; the regions of the chosen direction shift by one and take the candidate.
  always @(*) begin
    slot_d   = slot_q;
    slot_v_d = cand_valid_i ? keep : slot_v_q;
    for (i = 0; i < N; i = i + 1) begin
      if (go_down && down_rgn[i]) begin
        // Slot b takes f, the slots after it take their upper neighbour.
        slot_v_d[i]      = 1'b1;
        slot_d[i*W +: W] = ahead_prev[i] ? cand_i : above[i*W +: W];
      end else if (go_up && up_rgn[i]) begin
        // Slot b - 1 takes f, the slots before it take their lower neighbour.
        slot_v_d[i]      = 1'b1;
        slot_d[i*W +: W] = ahead[i + 1] ? below[i*W +: W] : cand_i;
      end
    end
    if (clear_i) slot_v_d = {N{1'b0}};
  end

  // Only the valid bits are control state; a slot's word is meaningless while it is invalid.
  always @(posedge clk) begin
    if (rst) begin
      slot_v_q <= {N{1'b0}};
    end else begin
      slot_v_q <= slot_v_d;
    end
  end

  // Slot words: not reset, like block RAM would not be (only valid slots are read).
  always @(posedge clk) begin
    slot_q <= slot_d;
  end

  assign slot_valid_o = slot_v_q;
  assign slot_data_o  = slot_q;

endmodule

`default_nettype wire
