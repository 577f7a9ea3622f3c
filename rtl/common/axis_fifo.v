// SPDX-License-Identifier: Apache-2.0
// AXI4-Stream FIFO (tdata, tlast, tuser); also the harness's own self-test target.
`default_nettype none

module axis_fifo #(
  parameter integer DATA_W     = 16, // tdata width
  parameter integer DEPTH_LOG2 = 4   // log2 of the number of entries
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
  output wire              m_axis_tuser
);

  wire fifo_empty;
  wire fifo_full;

  // The sideband bits travel with their beat.
  sync_fifo #(
    .DATA_W    (DATA_W + 2),
    .DEPTH_LOG2(DEPTH_LOG2)
  ) u_fifo (
    .clk      (clk),
    .rst      (rst),
    .wr_en_i  (s_axis_tvalid && !fifo_full),
    .wr_data_i({s_axis_tuser, s_axis_tlast, s_axis_tdata}),
    .rd_en_i  (m_axis_tready && !fifo_empty),
    .rd_data_o({m_axis_tuser, m_axis_tlast, m_axis_tdata}),
    .empty_o  (fifo_empty),
    .full_o   (fifo_full),
    .level_o  ()
  );

  assign s_axis_tready = !fifo_full;
  assign m_axis_tvalid = !fifo_empty;

`ifdef FORMAL
  // Proven by `make formal` with no assumption on either side: a beat offered on the output
  // stays offered, unchanged, until it is taken, and the input's tready is registered (it
  // never follows m_axis_tready in the same cycle).
  reg f_past_valid = 1'b0;
  always @(posedge clk) f_past_valid <= 1'b1;

  always @(posedge clk) begin
    if (f_past_valid && !$past(rst) && !rst && $past(m_axis_tvalid && !m_axis_tready)) begin
      assert (m_axis_tvalid);
      assert ($stable(m_axis_tdata));
      assert ($stable(m_axis_tlast));
      assert ($stable(m_axis_tuser));
    end
    if (f_past_valid && !$past(rst) && $past(!s_axis_tready) && !$past(m_axis_tready))
      assert (!s_axis_tready);
  end
`endif

endmodule

`default_nettype wire
