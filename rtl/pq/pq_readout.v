// SPDX-License-Identifier: Apache-2.0
// Readout buffer of pq_core: holds one frame's list and streams it out strongest first, then the count marker.
`default_nettype none
`include "helios_check.vh"

// docs/pq.md section 6. The queue is copied here in one clock at the end of a frame, so the
// queue itself is free for the next frame at once. The buffer keeps the queue's holes; each
// clock the output register takes the first valid slot (lowest index: slot order is the
// sorted order) and that slot's valid bit is cleared, so a list of k entries leaves in k
// clocks, then the marker. m_axis_tready only gates the output register: nothing upstream
// depends on it combinationally.
module pq_readout #(
  parameter integer N   = 20, // slots, 1..64
  parameter integer W   = 32, // word bits, 3..64 (pq_core: S_W + X_W + Y_W)
  parameter integer C_W = 5   // bits of the count in the marker, $clog2(N + 1) .. W - 1
) (
  input  wire           clk,
  input  wire           rst,

  input  wire           load_i,       // take a list now (only while busy_o is low)
  input  wire [N-1:0]   slot_valid_i,
  input  wire [N*W-1:0] slot_data_i,
  output wire           busy_o,       // a list or its marker is still to be sent

  output wire [W-1:0]   m_axis_tdata, // list entry, or the marker {0, count}
  output wire           m_axis_tvalid,
  input  wire           m_axis_tready,
  output wire           m_axis_tlast, // the marker
  output wire           m_axis_tuser  // first word of a list
);

  generate
    if (N < 1 || N > 64) begin : gen_bad_n
      `HELIOS_PARAM_ERROR("pq_readout: N must be in 1..64")
    end
    if (W < 3 || W > 64) begin : gen_bad_w
      `HELIOS_PARAM_ERROR("pq_readout: W must be in 3..64")
    end
    if (C_W < $clog2(N + 1) || C_W >= W) begin : gen_bad_count
      `HELIOS_PARAM_ERROR("pq_readout: C_W must hold 0..N and leave the marker's strength bits (W - C_W >= 1)")
    end
  endgenerate

  reg [N-1:0]   rb_v_q, rb_v_d;
  reg [N*W-1:0] rb_q;
  reg           active_q, active_d;
  reg           first_q, first_d;
  reg [C_W-1:0] cnt_q, cnt_d;
  reg           out_valid_q, out_valid_d;
  reg [W-1:0]   out_data_q, out_data_d;
  reg           out_last_q, out_last_d;
  reg           out_user_q, out_user_d;

  // The lowest valid slot as a one-hot (x & -x), and its word by an AND-OR multiplexer.
  wire [N-1:0] sel = rb_v_q & (~rb_v_q + 1'b1);
  wire         any = |rb_v_q;
  reg  [W-1:0] head;
  integer      i;

  always @(*) begin
    head = {W{1'b0}};
    for (i = 0; i < N; i = i + 1) begin
      head = head | (rb_q[i*W +: W] & {W{sel[i]}});
    end
  end

  wire advance = active_q && (!out_valid_q || m_axis_tready);

  // One word per clock into the output register whenever it is free or being emptied: the
  // first valid slot, or the marker once none is left; a new list replaces an idle buffer.
  always @(*) begin
    rb_v_d      = rb_v_q;
    active_d    = active_q;
    first_d     = first_q;
    cnt_d       = cnt_q;
    out_valid_d = out_valid_q;
    out_data_d  = out_data_q;
    out_last_d  = out_last_q;
    out_user_d  = out_user_q;
    if (out_valid_q && m_axis_tready) out_valid_d = 1'b0;
    if (advance) begin
      out_valid_d = 1'b1;
      out_user_d  = first_q;
      first_d     = 1'b0;
      if (any) begin
        out_data_d = head;
        out_last_d = 1'b0;
        rb_v_d     = rb_v_q & ~sel;
        cnt_d      = cnt_q + 1'b1;
      end else begin
        out_data_d = {{(W - C_W){1'b0}}, cnt_q};
        out_last_d = 1'b1;
        active_d   = 1'b0;
      end
    end
    if (load_i) begin
      rb_v_d   = slot_valid_i;
      active_d = 1'b1;
      first_d  = 1'b1;
      cnt_d    = {C_W{1'b0}};
    end
  end

  // Control state and counters are reset.
  always @(posedge clk) begin
    if (rst) begin
      rb_v_q      <= {N{1'b0}};
      active_q    <= 1'b0;
      first_q     <= 1'b0;
      cnt_q       <= {C_W{1'b0}};
      out_valid_q <= 1'b0;
    end else begin
      rb_v_q      <= rb_v_d;
      active_q    <= active_d;
      first_q     <= first_d;
      cnt_q       <= cnt_d;
      out_valid_q <= out_valid_d;
    end
  end

  // Data registers are qualified by the valid bits above.
  always @(posedge clk) begin
    if (load_i) rb_q <= slot_data_i;
    out_data_q <= out_data_d;
    out_last_q <= out_last_d;
    out_user_q <= out_user_d;
  end

  assign busy_o        = active_q;
  assign m_axis_tdata  = out_data_q;
  assign m_axis_tvalid = out_valid_q;
  assign m_axis_tlast  = out_last_q;
  assign m_axis_tuser  = out_user_q;

endmodule

`default_nettype wire
