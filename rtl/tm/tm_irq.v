// SPDX-License-Identifier: Apache-2.0
// Interrupt of the template matcher: a one-cycle done pulse after each frame's marker leaves, with the frame's pair count.
`default_nettype none

// docs/tm.md section 3. Registered from the output handshake itself, so the pulse means the
// whole list has been taken by the consumer, not merely produced.
module tm_irq (
  input  wire                         clk,
  input  wire                         rst,
  input  wire [TM_BEAT_W-1:0]         m_axis_tdata,  // the pair stream, observed
  input  wire                         m_axis_tvalid,
  input  wire                         m_axis_tready,
  input  wire                         m_axis_tlast,
  output wire                         done_o,        // one cycle, the cycle after the marker's handshake
  output wire [TM_MARKER_PAIRS_W-1:0] done_pairs_o   // pairs of that frame, held until the next
);

  `include "helios_formats.vh"

  wire marker_hs = m_axis_tvalid && m_axis_tready && m_axis_tlast;

  reg                         done_q;
  reg [TM_MARKER_PAIRS_W-1:0] done_pairs_q;

  always @(posedge clk) begin
    if (rst) begin
      done_q       <= 1'b0;
      done_pairs_q <= {TM_MARKER_PAIRS_W{1'b0}};
    end else begin
      done_q <= marker_hs;
      if (marker_hs) done_pairs_q <= m_axis_tdata[TM_MARKER_PAIRS_LSB +: TM_MARKER_PAIRS_W];
    end
  end

  // The rest of the marker (the dropped count) and the pair beats are not the interrupt's.
  wire unused_data = ^m_axis_tdata[TM_BEAT_W-1:TM_MARKER_PAIRS_LSB + TM_MARKER_PAIRS_W];

  assign done_o       = done_q;
  assign done_pairs_o = done_pairs_q;

endmodule

`default_nettype wire
