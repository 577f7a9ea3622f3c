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
// auxiliary port; a word that finds it full is dropped and counted, never waited for. The
// labels are framed by raster_framer (docs/framing.md) with width_i x height_i, never by tlast,
// so a broken line cannot move a pixel's byte or keep a mask from completing. A frame is
// written only if en_i is high on its first pixel; its mask is complete at the frame's last
// pixel, and done_o pulses once that pixel's word has gone to the controller. A frame start in
// mid-frame restarts the bank; beats outside a frame are not written.
module mask_writer #(
  parameter integer COLORS     = 2,    // label bits per pixel, 1..8
  parameter integer FIFO_LOG2  = 2,    // log2 of the word FIFO's entries, 2..8
  parameter integer MAX_W      = 640,  // largest frame width, 2..1024 (x is 10 bits in the layout)
  parameter integer MAX_H      = 480   // largest frame height, 1..512 (y is 9 bits in the layout)
) (
  input  wire              clk,
  input  wire              rst,

  // The thresholds' labels, one pixel per pulse of label_valid_i.
  input  wire [COLORS-1:0] label_i,
  input  wire              label_valid_i,
  input  wire              label_last_i,   // end of line: checked by the framer, never used
  input  wire              label_user_i,   // first pixel of a frame
  input  wire              en_i,           // CONTROL.MASK_EN, sampled with the first pixel
  input  wire [10:0]       width_i,        // sampled with the first pixel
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
    if (MAX_W < 2 || MAX_W > 1024 || MAX_H < 1 || MAX_H > 512) begin : gen_bad_size
      `HELIOS_PARAM_ERROR("mask_writer: need 2 <= MAX_W <= 1024 and 1 <= MAX_H <= 512")
    end
  endgenerate

  localparam [19:0] BANK0      = SRAM_MASK_BANK0[19:0];
  localparam [19:0] BANK_WORDS = SRAM_MASK_BANK_WORDS[19:0];
  localparam integer ENTRY_W   = 1 + 20 + 32;  // {last word of a mask, address, data}

  reg        active_q, active_d;   // this frame is being written
  reg        bank_q, bank_d;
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

  // The labels' position, line and frame ends from the frame size, as every raster core has
  // them (its error flags are the color path's and the top's to report).
  wire       f_start, f_pixel, f_eol, f_eof;
  wire [9:0] f_x;
  wire [8:0] f_y;
  raster_framer #(
    .MIN_W(2),
    .MIN_H(1),
    .MAX_W(MAX_W),
    .MAX_H(MAX_H)
  ) u_framer (
    .clk        (clk),
    .rst        (rst),
    .beat_i     (label_valid_i),
    .tuser_i    (label_user_i),
    .tlast_i    (label_last_i),
    .width_i    (width_i),
    .height_i   (height_i),
    .err_clear_i(1'b0),
    .in_frame_o (),
    .next_x_o   (),
    .next_y_o   (),
    .start_o    (f_start),
    .cut_o      (),
    .pixel_o    (f_pixel),
    .x_o        (f_x),
    .y_o        (f_y),
    .x_last_o   (),
    .y_last_o   (),
    .eol_o      (f_eol),
    .eof_o      (f_eof),
    .frame_err_o()
  );

  reg  [7:0]  label_byte;
  always @(*) begin
    label_byte             = 8'd0;
    label_byte[COLORS-1:0] = label_i;
  end
  // A frame's first pixel starts it whatever came before.
  wire        live      = f_start ? en_i : active_q;
  wire [23:0] acc_now   = f_start ? 24'd0 : acc_q;
  wire        word_end  = (f_x[1:0] == 2'd3) || f_eol;
  wire [31:0] word_now  = {8'd0, acc_now} | ({24'd0, label_byte} << {f_x[1:0], 3'd0});

  always @(*) begin
    active_d    = active_q;
    bank_d      = bank_q;
    acc_d       = acc_q;
    done_d      = 1'b0;
    pend_addr_d = pend_addr_q;
    out_addr_d  = out_addr_q;
    dropped_d   = 1'b0;
    push        = 1'b0;
    // Bytes of a word build up from the low end (acc is zero above the pixel's slot), so a
    // short word at a line end leaves its upper bytes zero.
    push_entry  = {1'b0, bank_base + {3'd0, f_y, f_x[9:2]}, word_now};

    if (label_valid_i && f_pixel && live) begin
      acc_d = word_end ? 24'd0 : word_now[23:0];
      if (word_end) begin
        push                  = 1'b1;
        push_entry[ENTRY_W-1] = f_eof;
        dropped_d             = fifo_full;
      end
      active_d = !f_eof;
      if (f_eof) begin
        bank_d = !bank_q;
        // The mask is complete when its last word leaves the FIFO; if that word could not be
        // queued, now.
        if (!fifo_full) begin
          pend_addr_d = bank_base;
        end else begin
          done_d     = 1'b1;
          out_addr_d = bank_base;
        end
      end
    end else if (label_valid_i && f_start) begin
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
      acc_q       <= 24'd0;
      done_q      <= 1'b0;
      pend_addr_q <= BANK0;
      out_addr_q  <= 20'd0;
      dropped_q   <= 1'b0;
    end else begin
      active_q    <= active_d;
      bank_q      <= bank_d;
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
