// SPDX-License-Identifier: Apache-2.0
// Formal-property macros shared by the `ifdef FORMAL blocks of the cores (scripts/formal, docs/robustness.md).
//
// Used inside a module's `ifdef FORMAL block, with its clk and rst in scope, after HELIOS_FORMAL_RESET:
//   `HELIOS_FORMAL_RESET                                  f_past_valid, and the first step in reset
//   `HELIOS_FORMAL_AXIS_HELD(valid, ready, beat)          an output beat offered stays offered,
//                                                         unchanged, until taken
//   `HELIOS_FORMAL_STICKY(flags, clear)                   a set flag stays set until a clear
//   `HELIOS_FORMAL_CLEAR_KEEPS(flags, clear, set)         after a clear the flags are exactly the
//                                                         errors set in the clear's cycle (set)
//   `HELIOS_FORMAL_NO_PUSH_FULL(push, full)               a FIFO is never pushed while full
//   `HELIOS_FORMAL_NO_POP_EMPTY(pop, empty)               a FIFO is never popped while empty
//   `HELIOS_FORMAL_INFLIGHT(name, in, out, held)          name = (ins so far) - (outs so far) equals
//                                                         held, the number the core holds, so every
//                                                         in comes out exactly once (none lost, none
//                                                         made up); name is 8 bits
//   `HELIOS_FORMAL_AXIS_PIPE(valids, lasts, users)        for a pipeline from s_axis to m_axis whose
//                                                         stages hold the beats valids (one bit per
//                                                         stage) with the tlast bits lasts and the tuser
//                                                         bits users: every input beat, tlast and tuser
//                                                         comes out exactly once, and the output beat
//                                                         is held until taken
//   `HELIOS_FORMAL_MARKERS(name, in, out, idle)           name = (frames ended on the input) -
//                                                         (end-of-frame markers out): never a
//                                                         marker without a frame, and none owed
//                                                         while the core is idle (holds nothing),
//                                                         so none is lost; BMC only (inside
//                                                         `ifdef FORMAL_BMC): the core's storage
//                                                         hides how many it holds
// Every assertion holds only from the second step after reset (f_past_valid, !$past(rst)).
`ifndef HELIOS_FORMAL_VH
`define HELIOS_FORMAL_VH

`define HELIOS_FORMAL_RESET \
  reg f_past_valid = 1'b0; \
  always @(posedge clk) f_past_valid <= 1'b1; \
  initial assume (rst);

`define HELIOS_FORMAL_AXIS_HELD(valid, ready, beat) \
  always @(posedge clk) begin \
    if (f_past_valid && !$past(rst) && !rst && $past((valid) && !(ready))) begin \
      assert (valid); \
      assert ($stable(beat)); \
    end \
  end

`define HELIOS_FORMAL_STICKY(flags, clear) \
  always @(posedge clk) begin \
    if (f_past_valid && !$past(rst) && !rst && !$past(clear)) \
      assert (((flags) & $past(flags)) == $past(flags)); \
  end

`define HELIOS_FORMAL_CLEAR_KEEPS(flags, clear, set) \
  always @(posedge clk) begin \
    if (f_past_valid && !$past(rst) && !rst && $past(clear)) assert ((flags) == $past(set)); \
  end

`define HELIOS_FORMAL_NO_PUSH_FULL(push, full) \
  always @(*) begin \
    if (f_past_valid && !rst) assert (!((push) && (full))); \
  end

`define HELIOS_FORMAL_NO_POP_EMPTY(pop, empty) \
  always @(*) begin \
    if (f_past_valid && !rst) assert (!((pop) && (empty))); \
  end

`define HELIOS_FORMAL_INFLIGHT(name, in, out, held) \
  reg [7:0] name = 8'd0; \
  always @(posedge clk) begin \
    if (rst) name <= 8'd0; \
    else name <= name + {7'd0, (in)} - {7'd0, (out)}; \
  end \
  always @(*) begin \
    if (f_past_valid) assert (name == (held)); \
  end

`define HELIOS_FORMAL_AXIS_PIPE(valids, lasts, users) \
  wire f_in  = s_axis_tvalid && s_axis_tready; \
  wire f_out = m_axis_tvalid && m_axis_tready; \
  `HELIOS_FORMAL_AXIS_HELD(m_axis_tvalid, m_axis_tready, {m_axis_tuser, m_axis_tlast, m_axis_tdata}) \
  `HELIOS_FORMAL_INFLIGHT(f_beats, f_in, f_out, $countones(valids)) \
  `HELIOS_FORMAL_INFLIGHT(f_lasts, f_in && s_axis_tlast, f_out && m_axis_tlast, $countones((valids) & (lasts))) \
  `HELIOS_FORMAL_INFLIGHT(f_users, f_in && s_axis_tuser, f_out && m_axis_tuser, $countones((valids) & (users)))

`define HELIOS_FORMAL_MARKERS(name, in, out, idle) \
  reg [7:0] name = 8'd0; \
  always @(posedge clk) begin \
    if (rst) name <= 8'd0; \
    else name <= name + {7'd0, (in)} - {7'd0, (out)}; \
  end \
  always @(*) begin \
    if (f_past_valid && !rst) begin \
      assert (!(out) || name != 8'd0); \
      if (idle) assert (name == 8'd0); \
    end \
  end

`endif
