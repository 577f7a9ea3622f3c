// SPDX-License-Identifier: Apache-2.0
// SSD processing element: one 8x8 template against every 8x8 window of a 64x32 search area, keeping the minimum and its neighbours.
`default_nettype none
`include "helios_check.vh"

// docs/tm.md sections 2 and 5. Two job slots: while one job's search area is scanned, the
// next one's words load into the other half of the row banks, so the PE computes back to back
// and a job costs its scan only: 25 bands x 58 clocks = 1450.
//
// The search area sits in eight row banks (row r in bank r mod 8, each bank holding both
// slots), so one clock reads a 32-bit word of every row of a band. The 8x8 window register
// keeps one row per bank; a band starts by loading two whole words per row (columns 0..7,
// two clocks) and then takes one column per clock, so a complete window leaves the register on
// 57 of the band's 58 clocks. Because register row b is bank b, window row i sits in register
// row (v + i) mod 8 in band v: the template is rotated by one row per band instead of the
// search data (a shift, where the data would need an 8:1 multiplexer per bit).
//
// Each window's 64 differences are squared (tm_sq_pair, the resource choice of SQ) and summed
// by a six-level adder tree with a register per level, which keeps every addition on its own
// carry chain. The minimum is tracked on the fly, strictly smaller winning so ties keep the
// first window in (v, u) order, and so are its four neighbours: left is the window before it,
// right the one after, up comes from a one-band line buffer of SSDs and down passes 58 clocks
// later; no second pass over the SSDs is needed.
module tm_pe #(
  parameter integer SQ = 0 // squarer kind (tm_sq_pair KIND): 0 DSP48, 1 block-RAM table, 2 LUT logic
) (
  input  wire                        clk,
  input  wire                        rst,

  // Job set-up, accepted only while free_o.
  input  wire                        cfg_valid_i,
  input  wire [5:0]                  cfg_u_lo_i,      // valid windows u_lo..u_hi (0..56), v_lo..v_hi (0..24)
  input  wire [5:0]                  cfg_u_hi_i,
  input  wire [4:0]                  cfg_v_lo_i,
  input  wire [4:0]                  cfg_v_hi_i,
  input  wire [TM_PE_META_W-1:0]     cfg_meta_i,      // the dispatcher's tag, returned with the result

  // Words of the job last accepted: template rows 0..7, aligned halves 0..1 (byte j of the row
  // is template column j); search area rows 0..31, words 0..15.
  input  wire                        ld_valid_i,
  input  wire                        ld_tmpl_i,
  input  wire [4:0]                  ld_row_i,
  input  wire [3:0]                  ld_word_i,
  input  wire [31:0]                 ld_data_i,
  input  wire                        ld_last_i,       // with the job's last word

  output wire                        free_o,          // a job may be accepted now
  output wire                        res_valid_o,
  input  wire                        res_ready_i,
  output wire [TM_PE_RES_U_W-1:0]    res_u_o,
  output wire [TM_PE_RES_V_W-1:0]    res_v_o,
  output wire [TM_PE_RES_SSD_W-1:0]  res_ssd_o,
  output wire [TM_PE_RES_NBR_W-1:0]  res_nbr_o,       // {left, right, up, down} (TM_PE_NBR_*), 0 where not valid
  output wire [TM_PE_RES_NBRV_W-1:0] res_nbr_valid_o, // bit 0 left, 1 right, 2 up, 3 down
  output wire [TM_PE_RES_META_W-1:0] res_meta_o
);

  `include "helios_formats.vh"

  generate
    if (SQ < 0 || SQ > 2) begin : gen_bad_sq
      `HELIOS_PARAM_ERROR("tm_pe: SQ must be 0 (DSP48), 1 (block-RAM table) or 2 (LUT logic)")
    end
  endgenerate

  localparam integer META_W = TM_PE_META_W;   // opaque here: carried from the job to its result
  localparam integer CFG_W  = 22 + META_W;    // {u_lo, u_hi, v_lo, v_hi, meta}
  localparam integer RES_W  = TM_PE_RES_W;
  localparam [4:0]   LAST_BAND = 5'd24;
  localparam [5:0]   LAST_K    = 6'd57;       // clocks 0, 1 load columns 0..7; clock k >= 1 completes window k - 1

  // Pipeline tag, from the scan counters to the tracker.
  localparam integer TG_V      = 0;   // 5 bits: band
  localparam integer TG_U      = 5;   // 6 bits: window column (k - 1)
  localparam integer TG_VALID  = 11;  // a scan clock
  localparam integer TG_WIN    = 12;  // a window completes (k >= 1)
  localparam integer TG_IN     = 13;  // ... and it is one of the job's valid windows
  localparam integer TG_BFIRST = 14;  // the band's first clock (k = 0)
  localparam integer TG_JFIRST = 15;  // the job's first clock
  localparam integer TG_JLAST  = 16;  // the job's last clock (itself a window)
  localparam integer TG_W      = 17;

  // ---- Job slots ---------------------------------------------------------------------------
  reg              job_q;        // a job accepted and not yet scanning
  reg              loaded_q;     // its last word has arrived
  reg              ld_slot_q;    // its half of the banks
  reg              copy_pend_q;  // a scan began and its template is not yet in the rotator
  reg [CFG_W-1:0]  cfg_wait_q;   // the waiting job's set-up
  reg [CFG_W-1:0]  cfg_scan_q;   // the scanning job's
  reg [CFG_W-1:0]  cfg_trk_q;    // the job whose windows the tracker sees
  reg [31:0]       tmpl_load_q [0:15]; // the waiting job's template, row i half h at 2i + h

  reg              scan_q;
  reg              sc_slot_q;
  reg [4:0]        band_q;
  reg [5:0]        k_q;
  reg [1:0]        in_pipe_q;    // jobs scanning or draining, result not yet queued
  reg [1:0]        held_q;       // results queued

  wire             a_last   = scan_q && (band_q == LAST_BAND) && (k_q == LAST_K);
  // A new scan needs a loaded job, the scanner, and room for its result: the queue holds two,
  // counting the job still draining.
  wire             start    = job_q && loaded_q && (!scan_q || a_last) &&
                              ({1'b0, in_pipe_q} + {1'b0, held_q} < 3'd2);
  wire             push;         // the tracker queues a result
  wire             pop      = res_ready_i && (held_q != 2'd0);
  wire             copy_now;     // the scanned job's template enters the rotator

  always @(posedge clk) begin
    if (rst) begin
      job_q       <= 1'b0;
      loaded_q    <= 1'b0;
      ld_slot_q   <= 1'b0;
      copy_pend_q <= 1'b0;
      scan_q      <= 1'b0;
      sc_slot_q   <= 1'b0;
      band_q      <= 5'd0;
      k_q         <= 6'd0;
      in_pipe_q   <= 2'd0;
    end else begin
      if (cfg_valid_i) begin
        job_q     <= 1'b1;
        loaded_q  <= 1'b0;
        ld_slot_q <= ~ld_slot_q;
      end
      if (ld_valid_i && ld_last_i) loaded_q <= 1'b1;
      if (copy_now) copy_pend_q <= 1'b0;
      if (start) begin
        job_q       <= 1'b0;
        copy_pend_q <= 1'b1;
        scan_q      <= 1'b1;
        sc_slot_q   <= ld_slot_q;
        band_q      <= 5'd0;
        k_q         <= 6'd0;
      end else if (a_last) begin
        scan_q <= 1'b0;
      end else if (scan_q) begin
        k_q <= (k_q == LAST_K) ? 6'd0 : k_q + 6'd1;
        if (k_q == LAST_K) band_q <= band_q + 5'd1;
      end
      in_pipe_q <= in_pipe_q + {1'b0, start} - {1'b0, push};
    end
  end

  // Set-up registers: written as the job is accepted, passed on as it starts and as its first
  // clock reaches the tracker (each copy outlives the job's windows in the stage that uses it).
  always @(posedge clk) begin
    if (cfg_valid_i) cfg_wait_q <= {cfg_u_lo_i, cfg_u_hi_i, cfg_v_lo_i, cfg_v_hi_i, cfg_meta_i};
    if (start) cfg_scan_q <= cfg_wait_q;
    if (ld_valid_i && ld_tmpl_i) tmpl_load_q[{ld_row_i[2:0], ld_word_i[0]}] <= ld_data_i;
  end

  wire [5:0] sc_u_lo = cfg_scan_q[META_W+16 +: 6];
  wire [5:0] sc_u_hi = cfg_scan_q[META_W+10 +: 6];
  wire [4:0] sc_v_lo = cfg_scan_q[META_W+5 +: 5];
  wire [4:0] sc_v_hi = cfg_scan_q[META_W +: 5];

  // ---- Stage A: scan counters and bank addresses --------------------------------------------
  // Clock k of a band reads word k (k < 2) or the word of column k + 6.
  wire [5:0] col    = k_q + 6'd6;
  wire [3:0] a_word = (k_q < 6'd2) ? k_q[3:0] : col[5:2];
  wire [5:0] a_u    = k_q - 6'd1;
  wire       a_win  = (k_q != 6'd0);

  reg [TG_W-1:0] a_tag;
  always @(*) begin
    a_tag                 = {TG_W{1'b0}};
    a_tag[TG_V +: 5]      = band_q;
    a_tag[TG_U +: 6]      = a_u;
    a_tag[TG_VALID]       = scan_q;
    a_tag[TG_WIN]         = scan_q && a_win;
    a_tag[TG_IN]          = scan_q && a_win && (a_u >= sc_u_lo) && (a_u <= sc_u_hi) &&
                            (band_q >= sc_v_lo) && (band_q <= sc_v_hi);
    a_tag[TG_BFIRST]      = scan_q && (k_q == 6'd0);
    a_tag[TG_JFIRST]      = scan_q && (k_q == 6'd0) && (band_q == 5'd0);
    a_tag[TG_JLAST]       = a_last;
  end

  // Bank b holds rows b, b+8, b+16, b+24 of both slots; in band v it serves row
  // v + ((b - v) mod 8).
  wire [255:0] bank_data;

  genvar gb;
  generate
    for (gb = 0; gb < 8; gb = gb + 1) begin : gen_bank
      wire [2:0] rel = gb[2:0] - band_q[2:0];
      wire [4:0] row = band_q + {2'b00, rel};
      wire       we  = ld_valid_i && !ld_tmpl_i && (ld_row_i[2:0] == gb[2:0]);
      wire       unused_row = ^row[2:0];

      sdp_ram #(
        .DATA_W(32),
        .DEPTH (128),
        .ADDR_W(7)
      ) u_bank (
        .clk      (clk),
        .wr_en_i  (we),
        .wr_addr_i({ld_slot_q, ld_row_i[4:3], ld_word_i}),
        .wr_data_i(ld_data_i),
        .rd_en_i  (scan_q),
        .rd_addr_i({sc_slot_q, row[4:3], a_word}),
        .rd_data_o(bank_data[32*gb +: 32])
      );
    end
  endgenerate

  // ---- Stage B: bank words into the window register -----------------------------------------
  reg [TG_W-1:0] b_tag_q;
  reg            b_fill_q;     // load a whole word (k < 2)
  reg [1:0]      b_byte_q;     // else take this byte of it
  reg [63:0]     win_q [0:7];  // register row b = bank b; byte j is window column j
  integer        r;

  always @(posedge clk) begin
    if (rst) begin
      b_tag_q <= {TG_W{1'b0}};
    end else begin
      b_tag_q <= a_tag;
    end
  end

  always @(posedge clk) begin
    b_fill_q <= (k_q < 6'd2);
    b_byte_q <= col[1:0];
    for (r = 0; r < 8; r = r + 1) begin
      if (b_fill_q) win_q[r] <= {bank_data[32*r +: 32], win_q[r][63:32]};
      else          win_q[r] <= {bank_data[32*r + 8*b_byte_q +: 8], win_q[r][63:8]};
    end
  end

  // ---- Stage C: the window against the rotated template --------------------------------------
  reg [TG_W-1:0] c_tag_q;
  reg [63:0]     trot_q [0:7];  // trot_q[b] is the template row that register row b meets
  reg [8:0]      diff_q [0:63]; // T - S of register row b, column j at 8b + j

  assign copy_now = c_tag_q[TG_JFIRST];

  always @(posedge clk) begin
    if (rst) begin
      c_tag_q <= {TG_W{1'b0}};
    end else begin
      c_tag_q <= b_tag_q;
    end
  end

  // The band's first clock completes no window, so the template changes there: the next job's
  // template on its first band, else rotated by one row (bank b then holds window row
  // (b - v) mod 8).
  integer rt;
  always @(posedge clk) begin
    for (rt = 0; rt < 8; rt = rt + 1) begin
      if (c_tag_q[TG_JFIRST]) trot_q[rt] <= {tmpl_load_q[2*rt+1], tmpl_load_q[2*rt]};
      else if (c_tag_q[TG_BFIRST]) trot_q[rt] <= trot_q[(rt + 7) % 8];
    end
  end

  integer rd, cd;
  always @(posedge clk) begin
    for (rd = 0; rd < 8; rd = rd + 1)
      for (cd = 0; cd < 8; cd = cd + 1)
        diff_q[8*rd+cd] <= {1'b0, trot_q[rd][8*cd +: 8]} - {1'b0, win_q[rd][8*cd +: 8]};
  end

  // ---- Stage D: squares ---------------------------------------------------------------------
  reg  [TG_W-1:0] d_tag_q;
  wire [TG_W-1:0] e_tag;
  wire [15:0]     sq [0:63];

  always @(posedge clk) begin
    if (rst) begin
      d_tag_q <= {TG_W{1'b0}};
    end else begin
      d_tag_q <= c_tag_q;
    end
  end

  genvar gs;
  generate
    for (gs = 0; gs < 32; gs = gs + 1) begin : gen_sq
      wire [TG_W-1:0] tag_out;

      tm_sq_pair #(
        .KIND (SQ),
        .TAG_W(TG_W)
      ) u_sq (
        .clk  (clk),
        .rst  (rst),
        .d0_i (diff_q[2*gs]),
        .d1_i (diff_q[2*gs+1]),
        .tag_i(d_tag_q),
        .sq0_o(sq[2*gs]),
        .sq1_o(sq[2*gs+1]),
        .tag_o(tag_out)
      );

      // Every pair delays the tag alike; the first one's copy is used.
      if (gs == 0) begin : gen_tag
        assign e_tag = tag_out;
      end else begin : gen_no_tag
        wire unused_tag = ^tag_out;
      end
    end
  endgenerate

  // ---- Adder tree: 64 squares to one SSD, a register per level -------------------------------
  reg [16:0]     l1_q [0:31];
  reg [17:0]     l2_q [0:15];
  reg [18:0]     l3_q [0:7];
  reg [19:0]     l4_q [0:3];
  reg [20:0]     l5_q [0:1];
  reg [21:0]     ssd_q;
  reg [TG_W-1:0] tree_tag_q [1:6];
  integer        n, nt;

  always @(posedge clk) begin
    for (n = 0; n < 32; n = n + 1) l1_q[n] <= {1'b0, sq[2*n]} + {1'b0, sq[2*n+1]};
    for (n = 0; n < 16; n = n + 1) l2_q[n] <= {1'b0, l1_q[2*n]} + {1'b0, l1_q[2*n+1]};
    for (n = 0; n < 8; n = n + 1)  l3_q[n] <= {1'b0, l2_q[2*n]} + {1'b0, l2_q[2*n+1]};
    for (n = 0; n < 4; n = n + 1)  l4_q[n] <= {1'b0, l3_q[2*n]} + {1'b0, l3_q[2*n+1]};
    for (n = 0; n < 2; n = n + 1)  l5_q[n] <= {1'b0, l4_q[2*n]} + {1'b0, l4_q[2*n+1]};
    ssd_q <= {1'b0, l5_q[0]} + {1'b0, l5_q[1]};
  end

  always @(posedge clk) begin
    if (rst) begin
      for (nt = 1; nt <= 6; nt = nt + 1) tree_tag_q[nt] <= {TG_W{1'b0}};
    end else begin
      tree_tag_q[1] <= e_tag;
      for (nt = 2; nt <= 6; nt = nt + 1) tree_tag_q[nt] <= tree_tag_q[nt-1];
    end
  end

  // ---- Tracker: running minimum and its neighbours ------------------------------------------
  wire [TG_W-1:0] t_tag   = tree_tag_q[6];
  wire [TG_W-1:0] pre_tag = tree_tag_q[5];   // the window one clock behind
  wire            t_win   = t_tag[TG_WIN];
  wire [5:0]      t_u     = t_tag[TG_U +: 6];
  wire [4:0]      t_v     = t_tag[TG_V +: 5];
  wire [21:0]     up_rd;

  // SSDs of the previous band by column: read one clock ahead, written as each window passes.
  sdp_ram #(
    .DATA_W(22),
    .DEPTH (64),
    .ADDR_W(6)
  ) u_line (
    .clk      (clk),
    .wr_en_i  (t_win),
    .wr_addr_i(t_u),
    .wr_data_i(ssd_q),
    .rd_en_i  (1'b1),
    .rd_addr_i(pre_tag[TG_U +: 6]),
    .rd_data_o(up_rd)
  );

  reg        have_q, have_d;
  reg [21:0] best_q, best_d;
  reg [5:0]  bu_q, bu_d;
  reg [4:0]  bv_q, bv_d;
  reg [21:0] left_q, left_d, right_q, right_d, up_q, up_d, down_q, down_d;
  reg [21:0] prev_q;

  always @(*) begin
    have_d  = have_q;
    best_d  = best_q;
    bu_d    = bu_q;
    bv_d    = bv_q;
    left_d  = left_q;
    right_d = right_q;
    up_d    = up_q;
    down_d  = down_q;
    // A job's first clock is never a window, so the reset and an update never meet.
    if (t_tag[TG_JFIRST]) have_d = 1'b0;
    if (t_win) begin
      if (t_tag[TG_IN] && (!have_q || ssd_q < best_q)) begin
        have_d = 1'b1;
        best_d = ssd_q;
        bu_d   = t_u;
        bv_d   = t_v;
        left_d = prev_q;
        up_d   = up_rd;
      end else begin
        // The windows right of and below the minimum pass after it; a later minimum takes
        // its own. What they capture before the minimum exists is overwritten or masked.
        if (t_v == bv_q && t_u == bu_q + 6'd1) right_d = ssd_q;
        if (t_v == bv_q + 5'd1 && t_u == bu_q) down_d = ssd_q;
      end
    end
  end

  always @(posedge clk) begin
    if (rst) begin
      have_q <= 1'b0;
    end else begin
      have_q <= have_d;
    end
  end

  always @(posedge clk) begin
    best_q  <= best_d;
    bu_q    <= bu_d;
    bv_q    <= bv_d;
    left_q  <= left_d;
    right_q <= right_d;
    up_q    <= up_d;
    down_q  <= down_d;
    if (t_win) prev_q <= ssd_q;
    if (t_tag[TG_JFIRST]) cfg_trk_q <= cfg_scan_q;
  end

  // ---- Results: a two-entry queue ----------------------------------------------------------
  wire [5:0] tr_u_lo = cfg_trk_q[META_W+16 +: 6];
  wire [5:0] tr_u_hi = cfg_trk_q[META_W+10 +: 6];
  wire [4:0] tr_v_lo = cfg_trk_q[META_W+5 +: 5];
  wire [4:0] tr_v_hi = cfg_trk_q[META_W +: 5];
  wire [3:0] nbr_ok  = {bv_d < tr_v_hi, bv_d > tr_v_lo, bu_d < tr_u_hi, bu_d > tr_u_lo};

  reg [RES_W-1:0] result;
  always @(*) begin
    result = {RES_W{1'b0}};
    result[TM_PE_RES_U_LSB +: TM_PE_RES_U_W]       = bu_d;
    result[TM_PE_RES_V_LSB +: TM_PE_RES_V_W]       = bv_d;
    result[TM_PE_RES_SSD_LSB +: TM_PE_RES_SSD_W]   = best_d;
    result[TM_PE_RES_NBRV_LSB +: TM_PE_RES_NBRV_W] = nbr_ok;
    result[TM_PE_RES_META_LSB +: TM_PE_RES_META_W] = cfg_trk_q[META_W-1:0];
    result[TM_PE_RES_NBR_LSB + TM_PE_NBR_LEFT_LSB +: TM_PE_NBR_LEFT_W]   = nbr_ok[0] ? left_d : 22'd0;
    result[TM_PE_RES_NBR_LSB + TM_PE_NBR_RIGHT_LSB +: TM_PE_NBR_RIGHT_W] = nbr_ok[1] ? right_d : 22'd0;
    result[TM_PE_RES_NBR_LSB + TM_PE_NBR_UP_LSB +: TM_PE_NBR_UP_W]       = nbr_ok[2] ? up_d : 22'd0;
    result[TM_PE_RES_NBR_LSB + TM_PE_NBR_DOWN_LSB +: TM_PE_NBR_DOWN_W]   = nbr_ok[3] ? down_d : 22'd0;
  end

  assign push = t_tag[TG_JLAST];

  reg [RES_W-1:0] res_q [0:1];  // res_q[0] is the head

  always @(posedge clk) begin
    if (rst) begin
      held_q <= 2'd0;
    end else begin
      held_q <= held_q + {1'b0, push} - {1'b0, pop};
    end
  end

  // The head moves up on a pop; a push lands behind whatever stays.
  always @(posedge clk) begin
    if (pop) res_q[0] <= res_q[1];
    if (push) begin
      if (held_q == 2'd0 || (held_q == 2'd1 && pop)) res_q[0] <= result;
      else res_q[1] <= result;
    end
  end

  assign free_o          = !job_q && !copy_pend_q;
  assign res_valid_o     = (held_q != 2'd0);
  assign res_u_o         = res_q[0][TM_PE_RES_U_LSB +: TM_PE_RES_U_W];
  assign res_v_o         = res_q[0][TM_PE_RES_V_LSB +: TM_PE_RES_V_W];
  assign res_ssd_o       = res_q[0][TM_PE_RES_SSD_LSB +: TM_PE_RES_SSD_W];
  assign res_nbr_o       = res_q[0][TM_PE_RES_NBR_LSB +: TM_PE_RES_NBR_W];
  assign res_nbr_valid_o = res_q[0][TM_PE_RES_NBRV_LSB +: TM_PE_RES_NBRV_W];
  assign res_meta_o      = res_q[0][TM_PE_RES_META_LSB +: TM_PE_RES_META_W];

  wire unused_tag = ^{t_tag[TG_BFIRST], t_tag[TG_VALID], pre_tag[TG_W-1:TG_U+6], pre_tag[TG_U-1:0]};

endmodule

`default_nettype wire
