// SPDX-License-Identifier: Apache-2.0
// Passes or swallows a stream whole frames at a time, as an enable sampled with each frame's first beat says.
`default_nettype none
`include "helios_check.vh"

// A consumer switched on or off in mid-frame would see half a frame; here the decision is
// taken with the tuser beat and kept until the next one. A swallowed frame is accepted at full
// rate and never reaches the output. The decision for a tuser beat that waits for m_axis_tready
// is frozen when it is first presented, so en_i changing under a stalled beat cannot withdraw
// it (AXI4-Stream). sof_o marks the tuser handshake, for a caller that pops en_i from a queue.
// With PASS_LAST a swallowed frame still passes its tlast beats: a consumer that counts frames
// by their end-of-frame markers then sees every frame, the swallowed ones empty.
module axis_frame_gate #(
  parameter integer DATA_W    = 8, // tdata bits, 1..64
  parameter integer PASS_LAST = 0  // 1: tlast beats pass whatever the decision
) (
  input  wire              clk,
  input  wire              rst,

  input  wire [DATA_W-1:0] s_axis_tdata,
  input  wire              s_axis_tvalid,
  output wire              s_axis_tready,
  input  wire              s_axis_tlast,
  input  wire              s_axis_tuser,

  output wire [DATA_W-1:0] m_axis_tdata,
  output wire              m_axis_tvalid,
  input  wire              m_axis_tready,
  output wire              m_axis_tlast,
  output wire              m_axis_tuser,

  input  wire              en_i,   // pass the frame whose first beat is presented now
  output wire              sof_o,  // a frame's first beat was taken (passed or swallowed)
  output wire              pass_o  // the decision for the beat presented now
);

  generate
    if (DATA_W < 1 || DATA_W > 64) begin : gen_bad_width
      `HELIOS_PARAM_ERROR("axis_frame_gate: DATA_W must be in 1..64")
    end
    if (PASS_LAST != 0 && PASS_LAST != 1) begin : gen_bad_pass_last
      `HELIOS_PARAM_ERROR("axis_frame_gate: PASS_LAST must be 0 or 1")
    end
  endgenerate

  reg pass_q, pass_d;       // decision for the frame in progress
  reg held_q, held_d;       // a tuser beat is waiting with its decision frozen
  reg held_pass_q, held_pass_d;

  wire sof_beat = s_axis_tvalid && s_axis_tuser;
  wire pass     = sof_beat ? (held_q ? held_pass_q : en_i) : pass_q;
  wire through  = pass || ((PASS_LAST != 0) && s_axis_tlast);
  wire hs       = s_axis_tvalid && s_axis_tready;

  always @(*) begin
    pass_d      = pass_q;
    held_d      = held_q;
    held_pass_d = held_pass_q;
    if (sof_beat && hs) begin
      pass_d = pass;
      held_d = 1'b0;
    end else if (sof_beat) begin
      held_d      = 1'b1;
      held_pass_d = pass;
    end
  end

  always @(posedge clk) begin
    if (rst) begin
      pass_q      <= 1'b0;
      held_q      <= 1'b0;
      held_pass_q <= 1'b0;
    end else begin
      pass_q      <= pass_d;
      held_q      <= held_d;
      held_pass_q <= held_pass_d;
    end
  end

  assign m_axis_tvalid = s_axis_tvalid && through;
  assign s_axis_tready = through ? m_axis_tready : 1'b1;
  assign m_axis_tdata  = s_axis_tdata;
  assign m_axis_tlast  = s_axis_tlast;
  assign m_axis_tuser  = s_axis_tuser;
  assign sof_o         = sof_beat && hs;
  assign pass_o        = pass;

`ifdef FORMAL
  // Proven by `make formal` (docs/robustness.md), assuming the input follows AXI4-Stream and
  // with en_i free to change every cycle: a beat offered on the output stays offered,
  // unchanged, until it is taken, and a frame is passed or swallowed whole.
  reg f_past_valid = 1'b0;
  always @(posedge clk) f_past_valid <= 1'b1;
  initial assume (rst);

  // The input rule, as a combinational assumption on registered copies, so that it binds the
  // inputs of the same step (a clocked assume would bind them one step late).
  reg              f_stall_q = 1'b0;
  reg [DATA_W+1:0] f_beat_q;
  always @(posedge clk) begin
    f_stall_q <= !rst && s_axis_tvalid && !s_axis_tready;
    f_beat_q  <= {s_axis_tuser, s_axis_tlast, s_axis_tdata};
  end
  always @(*) begin
    if (f_stall_q) assume (s_axis_tvalid && {s_axis_tuser, s_axis_tlast, s_axis_tdata} == f_beat_q);
  end

  always @(posedge clk) begin
    if (f_past_valid && !$past(rst) && !rst && $past(m_axis_tvalid && !m_axis_tready)) begin
      assert (m_axis_tvalid);
      assert ($stable(m_axis_tdata));
      assert ($stable(m_axis_tlast));
      assert ($stable(m_axis_tuser));
    end
    // Between two frame starts the decision does not change.
    if (f_past_valid && !$past(rst) && !rst && !$past(sof_beat && hs))
      assert (pass_q == $past(pass_q));
  end

  always @(*) begin
    if (f_past_valid && held_q) assert (s_axis_tvalid && s_axis_tuser);
  end
`endif

endmodule

`default_nettype wire
