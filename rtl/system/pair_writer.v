// SPDX-License-Identifier: Apache-2.0
// Writes the template matcher's pair lists into SRAM banks for software, and announces each finished list.
`default_nettype none

// Thesis 3.4.2: "the list of paired feature indices are stored in SRAM and an interrupt is
// asserted". Each pair's three 64-bit beats become six 32-bit words, low word first, at
// bank_base + 6 * pair (helios/formats/sram.hpp). Lists alternate between two banks so software
// reads one while the next is written. A list longer than a bank keeps its first
// SRAM_PAIRS_PER_BANK pairs and counts the rest as lost. On the marker the list's figures are
// latched and done_o pulses; the marker is taken only once every word of the list has been
// handed to the SRAM controller, so software reading after the interrupt sees the whole list.
module pair_writer (
  input  wire        clk,
  input  wire        rst,

  input  wire [63:0] s_axis_tdata,   // tm_core m_axis_pair: beats, then the marker
  input  wire        s_axis_tvalid,
  output wire        s_axis_tready,
  input  wire        s_axis_tlast,   // the marker
  input  wire        s_axis_tuser,   // not used: the marker ends a list

  // Write client of the SRAM controller.
  output wire        wr_valid_o,
  input  wire        wr_ready_i,
  output wire [19:0] wr_addr_o,
  output wire [31:0] wr_data_o,

  output wire        done_o,         // one-cycle pulse: a list is complete in SRAM
  output wire        pair_o,         // one-cycle pulse: a pair was stored
  output wire [18:0] list_pairs_o,   // figures of the last complete list, held until the next
  output wire [18:0] list_dropped_o,
  output wire [18:0] list_lost_o,
  output wire [19:0] list_addr_o,
  output wire [31:0] lists_o         // lists completed since reset (saturating)
);

  `include "helios_formats.vh"
  `include "helios_regs.vh"

  localparam [19:0] BANK0      = SRAM_PAIR_BANK0[19:0];
  localparam [19:0] BANK_WORDS = SRAM_PAIR_BANK_WORDS[19:0];
  localparam [18:0] CAPACITY   = SRAM_PAIRS_PER_BANK[18:0];

  reg        bank_q, bank_d;
  reg [19:0] addr_q, addr_d;      // next word of this list
  reg [18:0] pairs_q, pairs_d;    // pairs of this list so far
  reg [1:0]  beat_q, beat_d;      // beat of the current pair
  reg        hi_q, hi_d;          // the beat's high word is next
  reg        busy_q, busy_d;      // a beat's words are being written
  reg [31:0] hi_word_q, hi_word_d;
  reg        keep_q, keep_d;      // the current pair fits the bank
  reg        wr_valid_q, wr_valid_d;
  reg [31:0] wr_data_q, wr_data_d;
  reg [19:0] wr_addr_q, wr_addr_d;
  reg        done_q, done_d;
  reg        pair_q, pair_d;
  reg [18:0] out_pairs_q, out_pairs_d;
  reg [18:0] out_dropped_q, out_dropped_d;
  reg [18:0] out_lost_q, out_lost_d;
  reg [19:0] out_addr_q, out_addr_d;
  reg [31:0] lists_q, lists_d;

  wire [19:0] bank_base = bank_q ? BANK0 + BANK_WORDS : BANK0;
  wire        wr_free   = !wr_valid_q || wr_ready_i;
  // A beat is taken when nothing of the previous one is left to write.
  wire        take      = s_axis_tvalid && !busy_q && wr_free;
  wire [18:0] m_pairs   = s_axis_tdata[TM_MARKER_PAIRS_LSB +: TM_MARKER_PAIRS_W];
  wire [18:0] m_dropped = s_axis_tdata[TM_MARKER_DROPPED_LSB +: TM_MARKER_DROPPED_W];

  always @(*) begin
    bank_d        = bank_q;
    addr_d        = addr_q;
    pairs_d       = pairs_q;
    beat_d        = beat_q;
    hi_d          = hi_q;
    busy_d        = busy_q;
    hi_word_d     = hi_word_q;
    keep_d        = keep_q;
    wr_valid_d    = wr_valid_q && !wr_ready_i;
    wr_data_d     = wr_data_q;
    wr_addr_d     = wr_addr_q;
    done_d        = 1'b0;
    pair_d        = 1'b0;
    out_pairs_d   = out_pairs_q;
    out_dropped_d = out_dropped_q;
    out_lost_d    = out_lost_q;
    out_addr_d    = out_addr_q;
    lists_d       = lists_q;

    if (take && s_axis_tlast) begin
      if (lists_q != 32'hFFFFFFFF) lists_d = lists_q + 32'd1;
      // The list is complete: every word has gone to the controller.
      done_d        = 1'b1;
      out_pairs_d   = m_pairs;
      out_dropped_d = m_dropped;
      out_lost_d    = (m_pairs > CAPACITY) ? m_pairs - CAPACITY : 19'd0;
      out_addr_d    = bank_base;
      bank_d        = !bank_q;
      addr_d        = bank_q ? BANK0 : BANK0 + BANK_WORDS;
      pairs_d       = 19'd0;
      beat_d        = 2'd0;
    end else if (take) begin
      // A beat: its low word now (if the pair fits), its high word next.
      if (beat_q == 2'd0) keep_d = (pairs_q < CAPACITY);
      if ((beat_q == 2'd0) ? (pairs_q < CAPACITY) : keep_q) begin
        wr_valid_d = 1'b1;
        wr_addr_d  = addr_q;
        wr_data_d  = s_axis_tdata[31:0];
        hi_word_d  = s_axis_tdata[63:32];
        addr_d     = addr_q + 20'd1;
        busy_d     = 1'b1;
        hi_d       = 1'b1;
      end
      if (beat_q == 2'd2) begin
        beat_d  = 2'd0;
        pairs_d = pairs_q + 19'd1;
        pair_d  = keep_d;
      end else begin
        beat_d = beat_q + 2'd1;
      end
    end else if (busy_q && hi_q && wr_free) begin
      wr_valid_d = 1'b1;
      wr_addr_d  = addr_q;
      wr_data_d  = hi_word_q;
      addr_d     = addr_q + 20'd1;
      busy_d     = 1'b0;
      hi_d       = 1'b0;
    end
  end

  // Control state and the latched list figures are reset; the data registers are qualified by
  // wr_valid_q and busy_q.
  always @(posedge clk) begin
    if (rst) begin
      bank_q        <= 1'b0;
      addr_q        <= BANK0;
      pairs_q       <= 19'd0;
      beat_q        <= 2'd0;
      hi_q          <= 1'b0;
      busy_q        <= 1'b0;
      keep_q        <= 1'b0;
      wr_valid_q    <= 1'b0;
      done_q        <= 1'b0;
      pair_q        <= 1'b0;
      out_pairs_q   <= 19'd0;
      out_dropped_q <= 19'd0;
      out_lost_q    <= 19'd0;
      out_addr_q    <= 20'd0;
      lists_q       <= 32'd0;
    end else begin
      bank_q        <= bank_d;
      addr_q        <= addr_d;
      pairs_q       <= pairs_d;
      beat_q        <= beat_d;
      hi_q          <= hi_d;
      busy_q        <= busy_d;
      keep_q        <= keep_d;
      wr_valid_q    <= wr_valid_d;
      done_q        <= done_d;
      pair_q        <= pair_d;
      out_pairs_q   <= out_pairs_d;
      out_dropped_q <= out_dropped_d;
      out_lost_q    <= out_lost_d;
      out_addr_q    <= out_addr_d;
      lists_q       <= lists_d;
    end
  end

  always @(posedge clk) begin
    hi_word_q <= hi_word_d;
    wr_data_q <= wr_data_d;
    wr_addr_q <= wr_addr_d;
  end

  assign s_axis_tready  = !busy_q && wr_free;
  assign wr_valid_o     = wr_valid_q;
  assign wr_addr_o      = wr_addr_q;
  assign wr_data_o      = wr_data_q;
  assign done_o         = done_q;
  assign pair_o         = pair_q;
  assign list_pairs_o   = out_pairs_q;
  assign list_dropped_o = out_dropped_q;
  assign list_lost_o    = out_lost_q;
  assign list_addr_o    = out_addr_q;
  assign lists_o        = lists_q;

  wire unused_in = s_axis_tuser;

endmodule

`default_nettype wire
