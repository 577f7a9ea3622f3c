// SPDX-License-Identifier: Apache-2.0
// Sticky overflow flag and saturating count of the words a core dropped to a full FIFO.
`default_nettype none
`include "helios_check.vh"

// docs/framing.md section 4. Every core that drops words instead of stalling its input reports
// them with this pair, so the flag, the count's width (OVERFLOW_COUNT_W), its saturation and
// the clear-versus-set rule are the same everywhere: a clear in the same cycle as a loss
// leaves that loss counted.
module overflow_counter #(
  parameter integer LOST_W = 1 // bits of lost_i, 1..OVERFLOW_COUNT_W - 1
) (
  input  wire                        clk,
  input  wire                        rst,
  input  wire [LOST_W-1:0]           lost_i,     // words lost this cycle (0: none)
  input  wire                        clear_i,    // err_clear_i of the core
  output wire                        overflow_o, // sticky: some word was lost
  output wire [OVERFLOW_COUNT_W-1:0] count_o     // words lost since the last clear, saturating
);

  `include "helios_formats.vh"

  generate
    if (LOST_W < 1 || LOST_W >= OVERFLOW_COUNT_W) begin : gen_bad_lost_w
      `HELIOS_PARAM_ERROR("overflow_counter: LOST_W must be in 1..OVERFLOW_COUNT_W - 1")
    end
  endgenerate

  reg                        ovf_q, ovf_d;
  reg [OVERFLOW_COUNT_W-1:0] count_q, count_d;

  wire                      lost = (lost_i != {LOST_W{1'b0}});
  wire [OVERFLOW_COUNT_W:0] sum  = {1'b0, count_q} + {{(OVERFLOW_COUNT_W + 1 - LOST_W){1'b0}}, lost_i};

  // Saturating, so a flood never wraps to a small number.
  always @(*) begin
    ovf_d   = (clear_i ? 1'b0 : ovf_q) | lost;
    count_d = clear_i ? {OVERFLOW_COUNT_W{1'b0}} : count_q;
    if (lost) begin
      if (clear_i) count_d = {{(OVERFLOW_COUNT_W - LOST_W){1'b0}}, lost_i};
      else         count_d = sum[OVERFLOW_COUNT_W] ? {OVERFLOW_COUNT_W{1'b1}} : sum[OVERFLOW_COUNT_W-1:0];
    end
  end

  always @(posedge clk) begin
    if (rst) begin
      ovf_q   <= 1'b0;
      count_q <= {OVERFLOW_COUNT_W{1'b0}};
    end else begin
      ovf_q   <= ovf_d;
      count_q <= count_d;
    end
  end

  assign overflow_o = ovf_q;
  assign count_o    = count_q;

`ifdef FORMAL
  // Proven by `make formal` (docs/robustness.md), by induction over every state, so also at a
  // saturation no simulation reaches: the flag is set exactly while the count is non-zero, the
  // count never falls but on a clear, stays saturated, and a clear in the cycle of a loss
  // leaves that loss counted.
  reg f_past_valid = 1'b0;
  always @(posedge clk) f_past_valid <= 1'b1;
  initial assume (rst);

  localparam [OVERFLOW_COUNT_W-1:0] F_MAX = {OVERFLOW_COUNT_W{1'b1}};

  always @(*) begin
    if (f_past_valid) assert (ovf_q == (count_q != {OVERFLOW_COUNT_W{1'b0}}));
  end

  always @(posedge clk) begin
    if (f_past_valid && !$past(rst) && !rst) begin
      if (!$past(clear_i)) begin
        assert (count_q >= $past(count_q));
        if ($past(count_q) == F_MAX) assert (count_q == F_MAX);
        if ($past(lost) && $past(count_q) != F_MAX) assert (count_q > $past(count_q));
      end else begin
        assert (count_q == {{(OVERFLOW_COUNT_W - LOST_W){1'b0}}, $past(lost_i)});
      end
    end
  end
`endif

endmodule

`default_nettype wire
