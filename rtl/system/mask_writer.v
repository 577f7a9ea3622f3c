// SPDX-License-Identifier: Apache-2.0
// Writes the color thresholds' per-pixel labels into SRAM banks for software, and announces each complete mask.
`default_nettype none
`include "helios_check.vh"

// Thesis 5.3: the thresholded image goes to memory as well as to the streak finder. Each
// pixel's labels (bit c for color c) take one byte, in the image ring's layout (word
// {y[8:0], x[9:2]} of the bank, pixel x in byte x mod 4; helios/formats/sram.hpp), so software
// finds a pixel's label at the same offset as its gray value. Masks alternate between two banks
// so software reads one while the next is written. The label stream never waits (the streak
// finder does not stall it), so words go through a small FIFO to the SRAM controller's
// auxiliary port; a word that finds it full is dropped and counted, never waited for. A frame
// is written only if en_i is high on its first pixel; its mask is complete at the end of line
// height_i - 1, and done_o pulses once that line's last word has gone to the controller. A
// frame start in mid-frame restarts the bank; lines past the last and pixels past x = 1023 or
// y = 511 are not written.
module mask_writer #(
  parameter integer COLORS     = 2, // label bits per pixel, 1..8
  parameter integer FIFO_LOG2  = 2  // log2 of the word FIFO's entries, 2..8
) (
  input  wire              clk,
  input  wire              rst,

  // The thresholds' labels, one pixel per pulse of label_valid_i.
  input  wire [COLORS-1:0] label_i,
  input  wire              label_valid_i,
  input  wire              label_last_i,   // end of line
  input  wire              label_user_i,   // first pixel of a frame
  input  wire              en_i,           // CONTROL.MASK_EN, sampled with the first pixel
  input  wire [9:0]        height_i,       // sampled with the first pixel

  // Write client of the SRAM controller.
  output wire              wr_valid_o,
  input  wire              wr_ready_i,
  output wire [19:0]       wr_addr_o,
  output wire [31:0]       wr_data_o,

  output wire              done_o,         // one-cycle pulse: a mask is complete in SRAM
  output wire [19:0]       addr_o,         // bank of the last complete mask, held until the next
  output wire              dropped_o       // one-cycle pulse: a word was lost to a full FIFO
);

  `include "helios_regs.vh"

  generate
    if (COLORS < 1 || COLORS > 8) begin : gen_bad_colors
      `HELIOS_PARAM_ERROR("mask_writer: COLORS must be in 1..8")
    end
    if (FIFO_LOG2 < 2 || FIFO_LOG2 > 8) begin : gen_bad_fifo
      `HELIOS_PARAM_ERROR("mask_writer: FIFO_LOG2 must be in 2..8")
    end
  endgenerate

  localparam [19:0] BANK0      = SRAM_MASK_BANK0[19:0];
  localparam [19:0] BANK_WORDS = SRAM_MASK_BANK_WORDS[19:0];
  localparam integer ENTRY_W   = 1 + 20 + 32;  // {last word of a mask, address, data}

  reg        active_q, active_d;   // this frame is being written
  reg        bank_q, bank_d;
  reg [10:0] x_q, x_d;             // pixel of the line (saturates at 1024)
  reg [9:0]  y_q, y_d;             // line of the frame
  reg [9:0]  height_q, height_d;
  reg [23:0] acc_q, acc_d;         // the bytes of the word before this pixel
  reg        done_q, done_d;
  reg [19:0] pend_addr_q, pend_addr_d;  // bank of the mask whose last word is in the FIFO
  reg [19:0] out_addr_q, out_addr_d;
  reg        dropped_q, dropped_d;

  reg                push;
  reg  [ENTRY_W-1:0] push_entry;
  wire [ENTRY_W-1:0] head;
  wire               fifo_empty, fifo_full;
  wire               pop = wr_ready_i && !fifo_empty;

  wire [19:0] bank_base = bank_q ? BANK0 + BANK_WORDS : BANK0;
  reg  [7:0]  label_byte;
  always @(*) begin
    label_byte             = 8'd0;
    label_byte[COLORS-1:0] = label_i;
  end
  // A frame's first pixel starts it whatever came before.
  wire        first     = label_valid_i && label_user_i;
  wire        live      = first ? en_i : active_q;
  wire [10:0] x_now     = first ? 11'd0 : x_q;
  wire [9:0]  y_now     = first ? 10'd0 : y_q;
  wire [9:0]  h_now     = first ? height_i : height_q;
  wire [23:0] acc_now   = first ? 24'd0 : acc_q;
  wire        in_map    = !x_now[10] && !y_now[9];
  wire        word_end  = (x_now[1:0] == 2'd3) || label_last_i;
  wire        last_line = label_last_i && (y_now == h_now - 10'd1);
  wire [31:0] word_now  = {8'd0, acc_now} | ({24'd0, label_byte} << {x_now[1:0], 3'd0});

  always @(*) begin
    active_d    = active_q;
    bank_d      = bank_q;
    x_d         = x_q;
    y_d         = y_q;
    height_d    = height_q;
    acc_d       = acc_q;
    done_d      = 1'b0;
    pend_addr_d = pend_addr_q;
    out_addr_d  = out_addr_q;
    dropped_d   = 1'b0;
    push        = 1'b0;
    // Bytes of a word build up from the low end (acc is zero above the pixel's slot), so a
    // short word at a line end leaves its upper bytes zero.
    push_entry  = {1'b0, bank_base + {3'd0, y_now[8:0], x_now[9:2]}, word_now};

    if (first) height_d = height_i;

    if (label_valid_i && live) begin
      acc_d = (x_now[1:0] == 2'd3) ? 24'd0 : word_now[23:0];
      if (word_end && in_map) begin
        push                  = 1'b1;
        push_entry[ENTRY_W-1] = last_line;
        dropped_d             = fifo_full;
      end
      if (label_last_i) begin
        acc_d = 24'd0;
        x_d   = 11'd0;
        y_d   = y_now + 10'd1;
      end else begin
        x_d = x_now[10] ? x_now : x_now + 11'd1;
        y_d = y_now;
      end
      active_d = !last_line;
      if (last_line) begin
        bank_d = !bank_q;
        // The mask is complete when its last word leaves the FIFO; if that word could not be
        // queued (or lies off the map), now.
        if (word_end && in_map && !fifo_full) begin
          pend_addr_d = bank_base;
        end else begin
          done_d     = 1'b1;
          out_addr_d = bank_base;
        end
      end
    end else if (label_valid_i) begin
      active_d = 1'b0;
    end

    if (pop && head[ENTRY_W-1]) begin
      done_d     = 1'b1;
      out_addr_d = pend_addr_q;
    end
  end

  always @(posedge clk) begin
    if (rst) begin
      active_q    <= 1'b0;
      bank_q      <= 1'b0;
      x_q         <= 11'd0;
      y_q         <= 10'd0;
      height_q    <= 10'd0;
      acc_q       <= 24'd0;
      done_q      <= 1'b0;
      pend_addr_q <= BANK0;
      out_addr_q  <= 20'd0;
      dropped_q   <= 1'b0;
    end else begin
      active_q    <= active_d;
      bank_q      <= bank_d;
      x_q         <= x_d;
      y_q         <= y_d;
      height_q    <= height_d;
      acc_q       <= acc_d;
      done_q      <= done_d;
      pend_addr_q <= pend_addr_d;
      out_addr_q  <= out_addr_d;
      dropped_q   <= dropped_d;
    end
  end

  sync_fifo #(
    .DATA_W    (ENTRY_W),
    .DEPTH_LOG2(FIFO_LOG2)
  ) u_fifo (
    .clk      (clk),
    .rst      (rst),
    .wr_en_i  (push),
    .wr_data_i(push_entry),
    .rd_en_i  (pop),
    .rd_data_o(head),
    .empty_o  (fifo_empty),
    .full_o   (fifo_full),
    .level_o  ()
  );

  assign wr_valid_o = !fifo_empty;
  assign wr_addr_o  = head[32 +: 20];
  assign wr_data_o  = head[31:0];
  assign done_o     = done_q;
  assign addr_o     = out_addr_q;
  assign dropped_o  = dropped_q;

endmodule

`default_nettype wire
