// SPDX-License-Identifier: Apache-2.0
// Image address manager: writes incoming gray frames into a ring of SRAM images and maps (image, y, x) to word addresses.
`default_nettype none
`include "helios_check.vh"

// docs/tm.md section 4. Frames are counted from reset; frame n lives in slot n mod 2^RING_LOG2
// (8 slots fill the 4 MiB SRAM; the system top keeps 4 and leaves the upper half to its result
// banks). The
// manager publishes how many frames are complete and how many rows of the one in progress
// are, so the dispatcher can start on a feature as soon as its search rows are in SRAM. A
// row counts as written when its last word is handed to the controller: writes win the SRAM
// port, so any read issued from then on is served after it. The framing is raster_framer's
// (docs/framing.md); a frame cut short by a tuser counts as complete, so nothing waits for
// the rows it never got.
module tm_addr_mgr #(
  parameter integer MAX_W     = 640, // fallback width for an illegal width_i/height_i, 8..1024
  parameter integer MAX_H     = 480, // fallback height, 8..512
  parameter integer RING_LOG2 = 3    // log2 of the image slots in the ring, 1..3
) (
  input  wire                   clk,
  input  wire                   rst,

  input  wire [7:0]             s_axis_tdata,
  input  wire                   s_axis_tvalid,
  output wire                   s_axis_tready,
  input  wire                   s_axis_tlast,  // checked, not used: the size comes from width_i/height_i
  input  wire                   s_axis_tuser,

  input  wire [10:0]            width_i,       // sampled with a frame's first pixel, 8..1024
  input  wire [9:0]             height_i,      // 8..512

  // Write client of the SRAM controller.
  output wire                   wr_valid_o,
  input  wire                   wr_ready_i,
  output wire [19:0]            wr_addr_o,
  output wire [31:0]            wr_data_o,

  // Ring state for the dispatcher.
  input  wire [7:0]             disp_frame_i,  // feature frame being dispatched: its image must survive
  output wire [7:0]             frames_done_o, // frames completely written since reset (wraps)
  output wire                   cur_active_o,  // frame number frames_done_o is being written
  output wire [9:0]             cur_rows_o,    // its rows completely written
  output wire [9:0]             tmpl_x_last_o, // width - 1 of frame disp_frame_i
  output wire [8:0]             tmpl_y_last_o, // height - 1 of frame disp_frame_i
  output wire [9:0]             srch_x_last_o, // width - 1 of frame disp_frame_i + 1
  output wire [8:0]             srch_y_last_o, // height - 1 of frame disp_frame_i + 1

  // Address translation for reads (combinational).
  input  wire [7:0]             tr_frame_i,
  input  wire [8:0]             tr_y_i,
  input  wire [7:0]             tr_k_i,        // word column, x / 4
  output wire [19:0]            tr_addr_o,

  input  wire                   err_clear_i,
  output wire [FRAME_ERR_W-1:0] frame_err_o    // sticky FRAME_ERR_* flags (docs/framing.md)
);

  `include "helios_formats.vh"

  generate
    if (MAX_W < 8 || MAX_W > 1024 || MAX_H < 8 || MAX_H > 512) begin : gen_bad_max
      `HELIOS_PARAM_ERROR("tm_addr_mgr: MAX_W must be in 8..1024 and MAX_H in 8..512")
    end
    if (RING_LOG2 < 1 || RING_LOG2 > 3) begin : gen_bad_ring
      `HELIOS_PARAM_ERROR("tm_addr_mgr: RING_LOG2 must be in 1..3 (two to eight image slots)")
    end
  endgenerate

  reg [31:0] word_q, word_d;
  reg [7:0]  done_q, done_d;
  reg [9:0]  rows_q, rows_d;
  reg        wr_valid_q, wr_valid_d;
  reg [19:0] wr_addr_q, wr_addr_d;
  reg [31:0] wr_data_q, wr_data_d;
  reg [9:0]  slot_x_last_q [0:7];
  reg [8:0]  slot_y_last_q [0:7];

  wire       active;    // a frame is being written
  wire       fr_start;
  wire       fr_cut;
  wire       fr_pixel;
  wire       fr_eol;
  wire       fr_eof;
  wire [9:0] px;        // position and geometry of the pixel taken now
  wire [8:0] py;
  wire [9:0] pxl;
  wire [8:0] pyl;

  // A new frame may start only while it cannot overwrite the dispatcher's template image:
  // frame n goes to slot n mod SLOTS, so n - f must stay below SLOTS (signed: f may run
  // ahead). A tuser inside a frame starts frame done + 1, the cut one counting as complete.
  localparam integer SLOTS_I   = 1 << RING_LOG2;
  localparam [7:0]   SLOTS     = SLOTS_I[7:0];
  localparam [2:0]   SLOT_MASK = SLOTS_I[2:0] - 3'd1;
  wire [7:0] start_no = done_q + {7'd0, active};
  wire [7:0] ahead    = start_no - disp_frame_i;
  wire       ring_ok  = $signed(ahead) < $signed(SLOTS);
  wire       stalled  = wr_valid_q && !wr_ready_i;
  wire       can_take = !stalled && ((active && !s_axis_tuser) || ring_ok);
  wire       beat     = s_axis_tvalid && can_take;

  raster_framer #(
    .MIN_W     (8),
    .MIN_H     (8),
    .MAX_W     (1024),
    .MAX_H     (512),
    .FALLBACK_W(MAX_W),
    .FALLBACK_H(MAX_H)
  ) u_framer (
    .clk        (clk),
    .rst        (rst),
    .beat_i     (beat),
    .tuser_i    (s_axis_tuser),
    .tlast_i    (s_axis_tlast),
    .width_i    (width_i),
    .height_i   (height_i),
    .err_clear_i(err_clear_i),
    .in_frame_o (active),
    .next_x_o   (),
    .next_y_o   (),
    .start_o    (fr_start),
    .cut_o      (fr_cut),
    .pixel_o    (fr_pixel),
    .x_o        (px),
    .y_o        (py),
    .x_last_o   (pxl),
    .y_last_o   (pyl),
    .eol_o      (fr_eol),
    .eof_o      (fr_eof),
    .frame_err_o(frame_err_o)
  );

  // docs/tm.md section 4: word address {slot, y, x / 4}, for the writes here and the reads
  // the dispatcher translates.
  function [19:0] sram_addr(input [2:0] slot_a, input [8:0] y_a, input [7:0] k_a);
    sram_addr = {slot_a, y_a, k_a};
  endfunction

  // The slot of the frame the pixel belongs to.
  wire [2:0] slot = (fr_cut ? done_q[2:0] + 3'd1 : done_q[2:0]) & SLOT_MASK;

  reg [31:0] packed_word;

  always @(*) begin
    word_d     = word_q;
    done_d     = done_q;
    rows_d     = rows_q;
    wr_valid_d = stalled;
    wr_addr_d  = wr_addr_q;
    wr_data_d  = wr_data_q;
    // Lane 0 starts a word from zero, so the last word of a row is zero-padded.
    packed_word = (px[1:0] == 2'd0) ? 32'd0 : word_q;
    packed_word[{px[1:0], 3'b000} +: 8] = s_axis_tdata;

    if (fr_start) rows_d = 10'd0;
    if (fr_pixel) begin
      word_d = packed_word;
      if (fr_eol || px[1:0] == 2'd3) begin
        wr_valid_d = 1'b1;
        wr_addr_d  = sram_addr(slot, py, px[9:2]);
        wr_data_d  = packed_word;
      end
      if (fr_eol) rows_d = {1'b0, py} + 10'd1;
    end
    // A frame is complete after its last pixel, or when a tuser cuts it short.
    if ((fr_pixel && fr_eof) || fr_cut) done_d = done_q + 8'd1;
  end

  always @(posedge clk) begin
    if (rst) begin
      done_q     <= 8'd0;
      rows_q     <= 10'd0;
      wr_valid_q <= 1'b0;
    end else begin
      done_q     <= done_d;
      rows_q     <= rows_d;
      wr_valid_q <= wr_valid_d;
    end
  end

  // Data registers are qualified by the framer's position and wr_valid_q; a slot's size is
  // written with its frame's first pixel.
  always @(posedge clk) begin
    word_q    <= word_d;
    wr_addr_q <= wr_addr_d;
    wr_data_q <= wr_data_d;
    if (fr_start) begin
      slot_x_last_q[slot] <= pxl;
      slot_y_last_q[slot] <= pyl;
    end
  end

  wire [2:0] tmpl_slot = disp_frame_i[2:0] & SLOT_MASK;
  wire [2:0] srch_slot = (disp_frame_i[2:0] + 3'd1) & SLOT_MASK;

  assign s_axis_tready = can_take;
  assign wr_valid_o    = wr_valid_q;
  assign wr_addr_o     = wr_addr_q;
  assign wr_data_o     = wr_data_q;
  assign frames_done_o = done_q;
  assign cur_active_o  = active;
  assign cur_rows_o    = rows_q;
  assign tmpl_x_last_o = slot_x_last_q[tmpl_slot];
  assign tmpl_y_last_o = slot_y_last_q[tmpl_slot];
  assign srch_x_last_o = slot_x_last_q[srch_slot];
  assign srch_y_last_o = slot_y_last_q[srch_slot];
  assign tr_addr_o     = sram_addr(tr_frame_i[2:0] & SLOT_MASK, tr_y_i, tr_k_i);

  wire unused_tr = ^{s_axis_tlast, tr_frame_i[7:3]};

endmodule

`default_nettype wire
