// SPDX-License-Identifier: Apache-2.0
// Synchronous FIFO with registered level, so producers can derive a registered "has room" from it.
`default_nettype none
`include "helios_check.vh"

module sync_fifo #(
  parameter integer DATA_W  = 8,  // bits per entry
  parameter integer DEPTH_LOG2 = 5 // log2 of the number of entries (2..16)
) (
  input  wire              clk,
  input  wire              rst,
  input  wire              wr_en_i,   // push; ignored when full
  input  wire [DATA_W-1:0] wr_data_i,
  input  wire              rd_en_i,   // pop; ignored when empty
  output wire [DATA_W-1:0] rd_data_o, // head entry, valid while !empty_o
  output wire              empty_o,
  output wire              full_o,
  output wire [DEPTH_LOG2:0] level_o  // number of entries held
);

  localparam integer DEPTH = 1 << DEPTH_LOG2;

  generate
    if (DATA_W < 1) begin : gen_bad_width
      `HELIOS_PARAM_ERROR("sync_fifo: DATA_W must be at least 1")
    end
    if (DEPTH_LOG2 < 2 || DEPTH_LOG2 > 16) begin : gen_bad_depth
      `HELIOS_PARAM_ERROR("sync_fifo: DEPTH_LOG2 must be in 2..16")
    end
  endgenerate

  // Storage is not reset: only the pointers decide what is valid.
  reg [DATA_W-1:0] mem_q [0:DEPTH-1];
  reg [DEPTH_LOG2-1:0] wr_ptr_q, wr_ptr_d;
  reg [DEPTH_LOG2-1:0] rd_ptr_q, rd_ptr_d;
  reg [DEPTH_LOG2:0]   level_q, level_d;

  wire do_wr = wr_en_i && (level_q != DEPTH[DEPTH_LOG2:0]);
  wire do_rd = rd_en_i && (level_q != {(DEPTH_LOG2+1){1'b0}});

  // Pointer and level update: push and pop may happen in the same cycle.
  always @(*) begin
    wr_ptr_d = wr_ptr_q;
    rd_ptr_d = rd_ptr_q;
    level_d  = level_q;
    if (do_wr) wr_ptr_d = wr_ptr_q + 1'b1;
    if (do_rd) rd_ptr_d = rd_ptr_q + 1'b1;
    if (do_wr && !do_rd) level_d = level_q + 1'b1;
    if (!do_wr && do_rd) level_d = level_q - 1'b1;
  end

  always @(posedge clk) begin
    if (rst) begin
      wr_ptr_q <= {DEPTH_LOG2{1'b0}};
      rd_ptr_q <= {DEPTH_LOG2{1'b0}};
      level_q  <= {(DEPTH_LOG2+1){1'b0}};
    end else begin
      wr_ptr_q <= wr_ptr_d;
      rd_ptr_q <= rd_ptr_d;
      level_q  <= level_d;
    end
  end

  always @(posedge clk) begin
    if (do_wr) mem_q[wr_ptr_q] <= wr_data_i;
  end

  assign rd_data_o = mem_q[rd_ptr_q];
  assign empty_o   = (level_q == {(DEPTH_LOG2+1){1'b0}});
  assign full_o    = (level_q == DEPTH[DEPTH_LOG2:0]);
  assign level_o   = level_q;

`ifdef FORMAL
  // Proven by `make formal` (docs/robustness.md): the level never passes DEPTH nor wraps below
  // zero, it moves by the accepted pushes and pops only, and the pointers agree with it. The
  // input side needs no assumption: a push when full and a pop when empty are ignored.
  reg f_past_valid = 1'b0;
  always @(posedge clk) f_past_valid <= 1'b1;
  initial assume (rst);

  wire [DEPTH_LOG2-1:0] f_used = wr_ptr_q - rd_ptr_q;

  always @(*) begin
    if (f_past_valid) begin
      assert (level_q <= DEPTH[DEPTH_LOG2:0]);
      assert (f_used == level_q[DEPTH_LOG2-1:0]);
    end
  end

  always @(posedge clk) begin
    if (f_past_valid && !$past(rst)) begin
      if ($past(full_o) && !$past(do_rd)) assert (level_q == DEPTH[DEPTH_LOG2:0]);
      if ($past(empty_o) && !$past(do_wr)) assert (level_q == {(DEPTH_LOG2+1){1'b0}});
      assert (level_q == $past(level_q) + $past(do_wr) - $past(do_rd));
    end
  end
`endif

endmodule

`default_nettype wire
