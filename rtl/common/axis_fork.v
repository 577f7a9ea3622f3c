// SPDX-License-Identifier: Apache-2.0
// AXI4-Stream fork: every beat goes to all N outputs, each taking it when it is ready.
`default_nettype none
`include "helios_check.vh"

// A beat is presented on every output that has not taken it yet and leaves the input once all
// have, so a slow consumer holds the stream back without the others seeing a beat twice or an
// output's tvalid ever falling before its handshake (the AXI4-Stream rule). Each output's
// tvalid depends on registers and s_axis_tvalid only, never on another output's tready.
module axis_fork #(
  parameter integer N      = 2,  // outputs, 2..8
  parameter integer DATA_W = 8   // tdata bits, 1..64
) (
  input  wire              clk,
  input  wire              rst,

  input  wire [DATA_W-1:0] s_axis_tdata,
  input  wire              s_axis_tvalid,
  output wire              s_axis_tready,
  input  wire              s_axis_tlast,
  input  wire              s_axis_tuser,

  output wire [DATA_W-1:0] m_axis_tdata,   // shared by every output
  output wire [N-1:0]      m_axis_tvalid,  // bit i: output i
  input  wire [N-1:0]      m_axis_tready,
  output wire              m_axis_tlast,
  output wire              m_axis_tuser
);

  generate
    if (N < 2 || N > 8) begin : gen_bad_n
      `HELIOS_PARAM_ERROR("axis_fork: N must be in 2..8")
    end
    if (DATA_W < 1 || DATA_W > 64) begin : gen_bad_width
      `HELIOS_PARAM_ERROR("axis_fork: DATA_W must be in 1..64")
    end
  endgenerate

  // Outputs that already took the current beat.
  reg  [N-1:0] taken_q, taken_d;
  wire [N-1:0] hs   = m_axis_tvalid & m_axis_tready;
  wire [N-1:0] done = taken_q | hs;
  wire         all  = &done;

  always @(*) begin
    taken_d = taken_q;
    if (s_axis_tvalid) taken_d = all ? {N{1'b0}} : done;
  end

  always @(posedge clk) begin
    if (rst) taken_q <= {N{1'b0}};
    else     taken_q <= taken_d;
  end

  assign m_axis_tvalid = {N{s_axis_tvalid}} & ~taken_q;
  assign s_axis_tready = all;
  assign m_axis_tdata  = s_axis_tdata;
  assign m_axis_tlast  = s_axis_tlast;
  assign m_axis_tuser  = s_axis_tuser;

`ifdef FORMAL
  // Proven by `make formal` (docs/robustness.md), assuming the input follows AXI4-Stream: every
  // output keeps its beat offered, unchanged, until it takes it, takes each beat once, and the
  // input beat leaves only when every output has taken it.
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

  genvar fi;
  for (fi = 0; fi < N; fi = fi + 1) begin : gen_f_out
    always @(posedge clk) begin
      if (f_past_valid && !$past(rst) && !rst &&
          $past(m_axis_tvalid[fi] && !m_axis_tready[fi])) begin
        assert (m_axis_tvalid[fi]);
        assert ($stable(m_axis_tdata));
        assert ($stable(m_axis_tlast));
        assert ($stable(m_axis_tuser));
      end
      // A beat an output took is not offered to it again.
      if (f_past_valid && !$past(rst) && !rst && $past(hs[fi] && !s_axis_tready))
        assert (!m_axis_tvalid[fi]);
    end
  end

  always @(*) begin
    if (f_past_valid) begin
      assert (s_axis_tready == &(taken_q | hs));
      assert (!(&taken_q));
      if (!s_axis_tvalid) assert (taken_q == {N{1'b0}});
    end
  end
`endif

endmodule

`default_nettype wire
