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

endmodule

`default_nettype wire
