// SPDX-License-Identifier: Apache-2.0
// Fetch side of the template-matcher dispatcher: takes features from the FIFO, hands each job to a PE and reads its template and search area.
`default_nettype none
`include "helios_check.vh"

// docs/tm.md sections 1, 4 and 6. A feature leaves the FIFO once its template image f is
// complete and its search image f+1 has begun; it is then dropped, or waits until the search
// rows its valid windows need are in SRAM and the next PE (round-robin) is idle, and the job
// goes to that PE. The reads follow, one per clock the SRAM port grants: the template's 2 or 3
// words per row from the word holding x - 3, then the search words covering the valid
// windows only (the area's x start is aligned down to a word, the thesis's 4-byte boundary).
// Each read carries a tag (TM_TAG_*) that steers its word into the right PE on return, through
// tm_tmpl_align, which shifts the template rows to their first pixel. A PE takes a job while
// it scans the one before (tm_pe), so with enough PEs the reads go out back to back. A
// frame's marker leaves once every job of the frame has been collected and its images are as
// ready as a feature's would have to be.
module tm_fetch #(
  parameter integer P = 4 // processing elements, 1..8
) (
  input  wire                           clk,
  input  wire                           rst,

  // Feature FIFO head and its geometry (tm_feat_fifo, tm_geometry).
  input  wire                           fifo_empty_i,
  input  wire                           head_marker_i,
  input  wire [9:0]                     head_x_i,
  input  wire [8:0]                     head_y_i,
  output wire                           fifo_pop_o,
  input  wire signed [13:0]       geo_sx0_i,
  input  wire signed [13:0]       geo_sy0_i,
  input  wire [5:0]                     geo_u_lo_i,
  input  wire [5:0]                     geo_u_hi_i,
  input  wire [4:0]                     geo_v_lo_i,
  input  wire [4:0]                     geo_v_hi_i,
  input  wire                           geo_ok_i,

  // Address manager.
  output wire [7:0]                     frame_o,        // feature frame f being dispatched
  input  wire [7:0]                     frames_done_i,
  input  wire                           cur_active_i,
  input  wire [9:0]                     cur_rows_i,
  output wire [7:0]                     tr_frame_o,
  output wire [8:0]                     tr_y_o,
  output wire [7:0]                     tr_k_o,
  input  wire [19:0]                    tr_addr_i,

  // SRAM controller read client.
  output wire                           rd_valid_o,
  input  wire                           rd_ready_i,
  output wire [19:0]                    rd_addr_o,
  output wire [TM_TAG_W-1:0]            rd_tag_o,
  input  wire                           rd_valid_i,
  input  wire [31:0]                    rd_data_i,
  input  wire [TM_TAG_W-1:0]            rd_tag_i,

  // Processing elements: per-PE strobes, shared job and load buses.
  output wire [P-1:0]                   pe_cfg_valid_o,
  output wire [5:0]                     pe_cfg_u_lo_o,
  output wire [5:0]                     pe_cfg_u_hi_o,
  output wire [4:0]                     pe_cfg_v_lo_o,
  output wire [4:0]                     pe_cfg_v_hi_o,
  output wire [TM_PE_META_W-1:0]        pe_cfg_meta_o,
  output wire [P-1:0]                   pe_ld_valid_o,
  output wire                           pe_ld_tmpl_o,
  output wire [4:0]                     pe_ld_row_o,
  output wire [3:0]                     pe_ld_word_o,
  output wire [31:0]                    pe_ld_data_o,
  output wire                           pe_ld_last_o,   // with a job's last word
  input  wire [P-1:0]                   pe_free_i,      // the PE takes a job now

  // Collector (tm_collect).
  input  wire                           coll_pop_i,     // a job's result was collected
  input  wire                           out_full_i,
  output wire                           mark_push_o,    // the frame's marker goes out now
  output wire [TM_MARKER_DROPPED_W-1:0] dropped_o       // features of this frame dropped so far
);

  `include "helios_formats.vh"

  generate
    if (P < 1 || P > 8) begin : gen_bad_p
      `HELIOS_PARAM_ERROR("tm_fetch: P must be in 1..8 (3-bit PE index in the read tag)")
    end
  endgenerate

  localparam [2:0] S_HEAD = 3'd0; // look at the FIFO head
  localparam [2:0] S_CALC = 3'd1; // geometry known: drop, or wait for rows and a free PE
  localparam [2:0] S_TMPL = 3'd2; // reading the template
  localparam [2:0] S_SRCH = 3'd3; // reading the search area

  localparam integer P_LAST_I = P - 1;
  localparam [2:0]   P_LAST   = P_LAST_I[2:0];

  // The free bits padded to eight, so the 3-bit pointer can index them for any P.
  wire [7:0] free8;

  genvar gq;
  generate
    for (gq = 0; gq < 8; gq = gq + 1) begin : gen_pad
      if (gq < P) begin : gen_real
        assign free8[gq] = pe_free_i[gq];
      end else begin : gen_absent
        assign free8[gq] = 1'b0;
      end
    end
  endgenerate

  // Image readiness: template image f complete, search image f+1 begun (its size known)
  // and, per feature, written down to the last row the valid windows need.
  reg  [7:0] f_q, f_d;
  wire [7:0] f_next       = f_q + 8'd1;
  wire [7:0] tmpl_behind  = frames_done_i - f_q;
  wire [7:0] srch_behind  = frames_done_i - f_next;
  wire       tmpl_ready   = $signed(tmpl_behind) > $signed(8'd0);
  wire       srch_done    = $signed(srch_behind) > $signed(8'd0);
  wire       srch_started = srch_done || ((srch_behind == 8'd0) && cur_active_i);

  reg [2:0]                     state_q, state_d;
  reg [9:0]                     fx_q, fx_d;
  reg [8:0]                     fy_q, fy_d;
  reg signed [13:0]             sx0_q, sx0_d;
  reg signed [13:0]             sy0_q, sy0_d;
  reg [5:0]                     u_lo_q, u_lo_d, u_hi_q, u_hi_d;
  reg [4:0]                     v_lo_q, v_lo_d, v_hi_q, v_hi_d;
  reg                           ok_q, ok_d;
  reg [2:0]                     dptr_q, dptr_d;
  reg [4:0]                     row_q, row_d;
  reg [3:0]                     word_q, word_d;
  // Jobs handed out and not yet collected: at most three per PE (tm_pe: a waiting job, and two
  // scanning or in its result queue), 24 for P = 8, so five bits.
  reg [4:0]                     outst_q, outst_d;
  reg [TM_MARKER_DROPPED_W-1:0] dropped_q, dropped_d;
  reg                           fifo_pop;
  reg                           mark_push;
  reg                           rd_req;

  wire signed [13:0] last_row   = sy0_q + $signed({9'd0, v_hi_q}) + 14'sd7;
  wire               rows_ready = srch_done || ($signed({4'd0, cur_rows_i}) > last_row);

  // Template words: 2 or 3 per row, starting at the word holding x - 3.
  wire [9:0]  tx0        = fx_q - 10'd3;
  wire [8:0]  ty0        = fy_q - 9'd3;
  wire [3:0]  tw_last    = (tx0[1:0] == 2'd0) ? 4'd1 : 4'd2;
  // Search words: those covering columns u_lo .. u_hi + 7 of the area.
  wire [6:0]  u_hi7      = {1'b0, u_hi_q} + 7'd7;
  wire [3:0]  sw_lo      = u_lo_q[5:2];
  wire [3:0]  sw_hi      = u_hi7[5:2];
  wire [4:0]  sr_lo      = v_lo_q;
  wire [4:0]  sr_hi      = v_hi_q + 5'd7;
  wire [13:0] srch_y     = sy0_q + $signed({9'd0, row_q});
  wire [13:0] srch_kb    = sx0_q >>> 2;
  wire [7:0]  srch_k     = srch_kb[7:0] + {4'd0, word_q};
  wire        srch_last  = (row_q == sr_hi) && (word_q == sw_hi);

  always @(*) begin
    state_d   = state_q;
    f_d       = f_q;
    fx_d      = fx_q;
    fy_d      = fy_q;
    sx0_d     = sx0_q;
    sy0_d     = sy0_q;
    u_lo_d    = u_lo_q;
    u_hi_d    = u_hi_q;
    v_lo_d    = v_lo_q;
    v_hi_d    = v_hi_q;
    ok_d      = ok_q;
    dptr_d    = dptr_q;
    row_d     = row_q;
    word_d    = word_q;
    outst_d   = outst_q;
    dropped_d = dropped_q;
    fifo_pop  = 1'b0;
    mark_push = 1'b0;
    rd_req    = 1'b0;

    case (state_q)
      S_HEAD: begin
        if (!fifo_empty_i) begin
          if (head_marker_i) begin
            // The frame ends once every job of it has been collected, and never before its
            // search image has begun: a frame without features would otherwise announce the
            // next image's (empty) list before that image exists.
            if (outst_q == 5'd0 && !out_full_i && tmpl_ready && srch_started) begin
              mark_push = 1'b1;
              fifo_pop  = 1'b1;
              f_d       = f_next;
              dropped_d = {TM_MARKER_DROPPED_W{1'b0}};
            end
          end else if (tmpl_ready && srch_started) begin
            fifo_pop = 1'b1;
            fx_d     = head_x_i;
            fy_d     = head_y_i;
            sx0_d    = geo_sx0_i;
            sy0_d    = geo_sy0_i;
            u_lo_d   = geo_u_lo_i;
            u_hi_d   = geo_u_hi_i;
            v_lo_d   = geo_v_lo_i;
            v_hi_d   = geo_v_hi_i;
            ok_d     = geo_ok_i;
            state_d  = S_CALC;
          end
        end
      end

      S_CALC: begin
        if (!ok_q) begin
          dropped_d = dropped_q + 1'b1;
          state_d   = S_HEAD;
        end else if (rows_ready && free8[dptr_q]) begin
          outst_d = outst_q + 5'd1;
          row_d   = 5'd0;
          word_d  = 4'd0;
          state_d = S_TMPL;
        end
      end

      S_TMPL: begin
        rd_req = 1'b1;
        if (rd_ready_i) begin
          word_d = word_q + 4'd1;
          if (word_q == tw_last) begin
            word_d = 4'd0;
            row_d  = row_q + 5'd1;
            if (row_q == 5'd7) begin
              row_d   = sr_lo;
              word_d  = sw_lo;
              state_d = S_SRCH;
            end
          end
        end
      end

      S_SRCH: begin
        rd_req = 1'b1;
        if (rd_ready_i) begin
          word_d = word_q + 4'd1;
          if (word_q == sw_hi) begin
            word_d = sw_lo;
            row_d  = row_q + 5'd1;
          end
          if (srch_last) begin
            dptr_d  = (dptr_q == P_LAST) ? 3'd0 : dptr_q + 3'd1;
            state_d = S_HEAD;
          end
        end
      end

      default: begin
        state_d = S_HEAD;
      end
    endcase

    if (coll_pop_i) outst_d = outst_d - 5'd1;
  end

  always @(posedge clk) begin
    if (rst) begin
      state_q   <= S_HEAD;
      f_q       <= 8'd0;
      dptr_q    <= 3'd0;
      outst_q   <= 5'd0;
      dropped_q <= {TM_MARKER_DROPPED_W{1'b0}};
      row_q     <= 5'd0;
      word_q    <= 4'd0;
    end else begin
      state_q   <= state_d;
      f_q       <= f_d;
      dptr_q    <= dptr_d;
      outst_q   <= outst_d;
      dropped_q <= dropped_d;
      row_q     <= row_d;
      word_q    <= word_d;
    end
  end

  // The feature's geometry, qualified by state_q.
  always @(posedge clk) begin
    fx_q   <= fx_d;
    fy_q   <= fy_d;
    sx0_q  <= sx0_d;
    sy0_q  <= sy0_d;
    u_lo_q <= u_lo_d;
    u_hi_q <= u_hi_d;
    v_lo_q <= v_lo_d;
    v_hi_q <= v_hi_d;
    ok_q   <= ok_d;
  end

  wire        in_srch = (state_q == S_SRCH);
  wire [13:0] sx3     = sx0_q + 14'sd3;
  wire [13:0] sy3     = sy0_q + 14'sd3;

  // The read's tag: which PE, template or search, which row and word, and whether it is the
  // job's last word (the PE starts scanning when that one arrives).
  reg [TM_TAG_W-1:0] tag;
  always @(*) begin
    tag = {TM_TAG_W{1'b0}};
    tag[TM_TAG_LAST_LSB]                  = in_srch && srch_last;
    tag[TM_TAG_PE_LSB +: TM_TAG_PE_W]     = dptr_q;
    tag[TM_TAG_TMPL_LSB]                  = !in_srch;
    tag[TM_TAG_ROW_LSB +: TM_TAG_ROW_W]   = row_q;
    tag[TM_TAG_WORD_LSB +: TM_TAG_WORD_W] = word_q;
    tag[TM_TAG_OFF_LSB +: TM_TAG_OFF_W]   = in_srch ? 2'd0 : tx0[1:0];
  end

  // The job's tag through its PE: {x, y, sx0 + 3, sy0 + 3} (TM_PE_META_*).
  reg [TM_PE_META_W-1:0] meta;
  always @(*) begin
    meta = {TM_PE_META_W{1'b0}};
    meta[TM_PE_META_X_LSB +: TM_PE_META_X_W]   = fx_q;
    meta[TM_PE_META_Y_LSB +: TM_PE_META_Y_W]   = fy_q;
    meta[TM_PE_META_BX_LSB +: TM_PE_META_BX_W] = sx3[TM_PE_META_BX_W-1:0];
    meta[TM_PE_META_BY_LSB +: TM_PE_META_BY_W] = sy3[TM_PE_META_BY_W-1:0];
  end

  assign tr_frame_o = in_srch ? f_next : f_q;
  assign tr_y_o     = in_srch ? srch_y[8:0] : ty0 + {4'd0, row_q};
  assign tr_k_o     = in_srch ? srch_k : tx0[9:2] + {4'd0, word_q};
  assign rd_valid_o = rd_req;
  assign rd_addr_o  = tr_addr_i;
  assign rd_tag_o   = tag;
  assign frame_o    = f_q;
  assign fifo_pop_o = fifo_pop;

  // The job goes to PE dptr as S_CALC hands it over; its words follow on the return path.
  wire       cfg_fire = (state_q == S_CALC) && ok_q && rows_ready && free8[dptr_q];
  wire       ld_valid;
  wire [2:0] ld_pe;

  tm_tmpl_align u_align (
    .clk       (clk),
    .rst       (rst),
    .rd_valid_i(rd_valid_i),
    .rd_data_i (rd_data_i),
    .rd_tag_i  (rd_tag_i),
    .ld_valid_o(ld_valid),
    .ld_pe_o   (ld_pe),
    .ld_tmpl_o (pe_ld_tmpl_o),
    .ld_row_o  (pe_ld_row_o),
    .ld_word_o (pe_ld_word_o),
    .ld_data_o (pe_ld_data_o),
    .ld_last_o (pe_ld_last_o)
  );

  genvar gp;
  generate
    for (gp = 0; gp < P; gp = gp + 1) begin : gen_pe_strobes
      assign pe_cfg_valid_o[gp] = cfg_fire && (dptr_q == gp[2:0]);
      assign pe_ld_valid_o[gp]  = ld_valid && (ld_pe == gp[2:0]);
    end
  endgenerate

  assign pe_cfg_u_lo_o = u_lo_q;
  assign pe_cfg_u_hi_o = u_hi_q;
  assign pe_cfg_v_lo_o = v_lo_q;
  assign pe_cfg_v_hi_o = v_hi_q;
  assign pe_cfg_meta_o = meta;
  assign mark_push_o   = mark_push;
  assign dropped_o     = dropped_q;

  wire unused_bits = ^{srch_kb[13:8], srch_y[13:9], sx3[13:10], sy3[13:9], u_hi7[6], u_hi7[1:0]};

endmodule

`default_nettype wire
