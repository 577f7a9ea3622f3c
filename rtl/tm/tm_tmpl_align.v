// SPDX-License-Identifier: Apache-2.0
// Return path of the template matcher's SRAM reads: aligns each template row to its first pixel and registers the words for the PEs.
`default_nettype none

// docs/tm.md sections 4 and 5. A template row (columns x-3 .. x+4) starts at byte
// off = (x-3) mod 4 of its first word, so it is read as 2 words (off = 0) or 3. Every PE needs
// the row from byte 0, so the shift is done here, once for all PEs: the row's word w >= 1 and
// the word before it make aligned half w - 1. Search words pass unchanged. One register stage
// for every word, so the order of the return stream is kept.
module tm_tmpl_align (
  input  wire                clk,
  input  wire                rst,

  // Words from the SRAM controller, in request order, with their tags (TM_TAG_*).
  input  wire                rd_valid_i,
  input  wire [31:0]         rd_data_i,
  input  wire [TM_TAG_W-1:0] rd_tag_i,

  // To the PEs: template halves 0..1 of rows 0..7, search words as read.
  output wire                ld_valid_o,
  output wire [2:0]          ld_pe_o,
  output wire                ld_tmpl_o,
  output wire [4:0]          ld_row_o,
  output wire [3:0]          ld_word_o,
  output wire [31:0]         ld_data_o,
  output wire                ld_last_o
);

  `include "helios_formats.vh"

  wire       tmpl = rd_tag_i[TM_TAG_TMPL_LSB];
  wire [1:0] off  = rd_tag_i[TM_TAG_OFF_LSB +: TM_TAG_OFF_W];
  wire [3:0] word = rd_tag_i[TM_TAG_WORD_LSB +: TM_TAG_WORD_W];

  reg [31:8] prev_q;  // bytes 1..3 of the template word before this one (byte 0 never leaves)

  // Bytes off .. off+3 of {this word, the one before}.
  reg [31:0] shifted;
  always @(*) begin
    case (off)
      2'd1:    shifted = {rd_data_i[7:0], prev_q[31:8]};
      2'd2:    shifted = {rd_data_i[15:0], prev_q[31:16]};
      2'd3:    shifted = {rd_data_i[23:0], prev_q[31:24]};
      default: shifted = rd_data_i;
    endcase
  end

  wire aligned = !tmpl || (off == 2'd0);

  reg        valid_q;
  reg [2:0]  pe_q;
  reg        tmpl_q;
  reg [4:0]  row_q;
  reg [3:0]  word_q;
  reg [31:0] data_q;
  reg        last_q;

  always @(posedge clk) begin
    if (rst) begin
      valid_q <= 1'b0;
    end else begin
      valid_q <= rd_valid_i && (aligned || word != 4'd0);
    end
  end

  // Data and tag fields are qualified by valid_q.
  always @(posedge clk) begin
    if (rd_valid_i && tmpl) prev_q <= rd_data_i[31:8];
    pe_q   <= rd_tag_i[TM_TAG_PE_LSB +: TM_TAG_PE_W];
    tmpl_q <= tmpl;
    row_q  <= rd_tag_i[TM_TAG_ROW_LSB +: TM_TAG_ROW_W];
    word_q <= aligned ? word : word - 4'd1;
    data_q <= aligned ? rd_data_i : shifted;
    last_q <= rd_tag_i[TM_TAG_LAST_LSB];
  end

  assign ld_valid_o = valid_q;
  assign ld_pe_o    = pe_q;
  assign ld_tmpl_o  = tmpl_q;
  assign ld_row_o   = row_q;
  assign ld_word_o  = word_q;
  assign ld_data_o  = data_q;
  assign ld_last_o  = last_q;

endmodule

`default_nettype wire
