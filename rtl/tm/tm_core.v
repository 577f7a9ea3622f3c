// SPDX-License-Identifier: Apache-2.0
// Template-matching feature correlator (thesis 3.4.2): images into SRAM, Harris features in, SSD-matched pairs out.
`default_nettype none
`include "helios_check.vh"

// docs/tm.md is the specification. Four kinds of blocks, as in the thesis: the image address
// manager writes frames into the SRAM ring, the SRAM controller shares the one SRAM port
// between those writes and the dispatcher's reads, the dispatcher turns buffered features into
// template and search-area loads for P processing elements and collects their results, and
// each PE finds one feature's minimum-SSD window. Where a PE's 64 squares per clock come from
// is a resource choice (docs/tm.md section 6): the first SQ_DSP PEs use DSP48 multipliers, the
// next SQ_ROM block-RAM tables, the rest LUT logic.
module tm_core #(
  parameter integer P              = 3,   // processing elements, 1..8
  parameter integer SQ_DSP         = 1,   // PEs squaring with DSP48 multipliers (64 each)
  parameter integer SQ_ROM         = 1,   // PEs squaring with block-RAM tables (32 RAMs each); the rest use LUTs
  parameter integer SRAM_LAT       = 3,   // SRAM read latency in cycles, 1..8
  parameter integer FEAT_FIFO_LOG2 = 13,  // log2 of the feature FIFO depth (8192 hold the frame of features that waits for its search image)
  parameter integer OUT_FIFO_LOG2  = 4,   // log2 of the output FIFO depth, 64-bit beats
  parameter integer MAX_W          = 640, // fallback image width for an illegal width_i, 8..1024
  parameter integer MAX_H          = 480, // fallback image height, 8..512
  parameter integer RING_LOG2      = 3    // log2 of the image slots in the SRAM ring, 1..3
) (
  input  wire                         clk,
  input  wire                         rst,

  input  wire [7:0]                   s_axis_pix_tdata,   // gray pixels, raster order
  input  wire                         s_axis_pix_tvalid,
  output wire                         s_axis_pix_tready,
  input  wire                         s_axis_pix_tlast,   // checked, not used (the size comes from width_i/height_i)
  input  wire                         s_axis_pix_tuser,   // first pixel of a frame

  input  wire [HARRIS_FEAT_W-1:0]     s_axis_feat_tdata,  // Harris feature word, or its end-of-frame marker
  input  wire                         s_axis_feat_tvalid,
  output wire                         s_axis_feat_tready, // always 1
  input  wire                         s_axis_feat_tlast,
  input  wire                         s_axis_feat_tuser,

  output wire [TM_BEAT_W-1:0]         m_axis_pair_tdata,  // three beats per pair, then the marker (TM_PAIR_*, TM_MARKER_*)
  output wire                         m_axis_pair_tvalid,
  input  wire                         m_axis_pair_tready,
  output wire                         m_axis_pair_tlast,  // end-of-frame marker
  output wire                         m_axis_pair_tuser,  // first beat of a frame's list

  // External SRAM, 32-bit words: a read sampled at edge c returns for edge c + SRAM_LAT.
  output wire                         sram_rd_o,
  output wire                         sram_wr_o,
  output wire [19:0]                  sram_addr_o,
  output wire [31:0]                  sram_wdata_o,
  input  wire [31:0]                  sram_rdata_i,

  // A second writer of the SRAM (the system top's result write-back), served after the image
  // writes and before the dispatcher's reads; tie aux_wr_valid_i low when unused.
  input  wire                         aux_wr_valid_i,
  output wire                         aux_wr_ready_o,
  input  wire [19:0]                  aux_wr_addr_i,
  input  wire [31:0]                  aux_wr_data_i,

  input  wire [10:0]                  width_i,            // image size, sampled with its first pixel
  input  wire [9:0]                   height_i,
  input  wire [10:0]                  search_dx_i,        // signed offset of the search centre, per feature
  input  wire [9:0]                   search_dy_i,
  input  wire [15:0]                  pred_a_i,           // signed Q0.16 predicted step, per feature (docs/tm.md section 1); 0 = none
  input  wire [15:0]                  pred_b_i,
  input  wire                         err_clear_i,        // clears frame_err_o, overflow_*, marker_lost_o (an error of this cycle stays set)
  output wire                         done_o,             // interrupt: a frame's list has left
  output wire [TM_MARKER_PAIRS_W-1:0] done_pairs_o,
  output wire [FRAME_ERR_W-1:0]       frame_err_o,        // sticky FRAME_ERR_* flags of the pixel stream (docs/framing.md)
  output wire                         overflow_o,         // sticky: features lost to a full FIFO
  output wire [OVERFLOW_COUNT_W-1:0]  overflow_count_o,   // features lost (saturating)
  output wire                         marker_lost_o       // sticky: an end-of-frame marker was lost to a full FIFO
);

  `include "helios_formats.vh"

  localparam integer RES_W = TM_PE_RES_W;

  generate
    if (P < 1 || P > 8) begin : gen_bad_p
      `HELIOS_PARAM_ERROR("tm_core: P must be in 1..8")
    end
    if (SQ_DSP < 0 || SQ_ROM < 0 || SQ_DSP + SQ_ROM > P) begin : gen_bad_sq
      `HELIOS_PARAM_ERROR("tm_core: SQ_DSP and SQ_ROM must be at least 0 and add up to at most P")
    end
  endgenerate

  // Image address manager and its write client.
  wire        wr_valid;
  wire        wr_ready;
  wire [19:0] wr_addr;
  wire [31:0] wr_data;
  wire [7:0]  disp_frame;
  wire [7:0]  frames_done;
  wire        cur_active;
  wire [9:0]  cur_rows;
  wire [9:0]  tmpl_x_last;
  wire [8:0]  tmpl_y_last;
  wire [9:0]  srch_x_last;
  wire [8:0]  srch_y_last;
  wire [7:0]  tr_frame;
  wire [8:0]  tr_y;
  wire [7:0]  tr_k;
  wire [19:0] tr_addr;

  tm_addr_mgr #(
    .MAX_W    (MAX_W),
    .MAX_H    (MAX_H),
    .RING_LOG2(RING_LOG2)
  ) u_addr_mgr (
    .clk          (clk),
    .rst          (rst),
    .s_axis_tdata (s_axis_pix_tdata),
    .s_axis_tvalid(s_axis_pix_tvalid),
    .s_axis_tready(s_axis_pix_tready),
    .s_axis_tlast (s_axis_pix_tlast),
    .s_axis_tuser (s_axis_pix_tuser),
    .width_i      (width_i),
    .height_i     (height_i),
    .wr_valid_o   (wr_valid),
    .wr_ready_i   (wr_ready),
    .wr_addr_o    (wr_addr),
    .wr_data_o    (wr_data),
    .disp_frame_i (disp_frame),
    .frames_done_o(frames_done),
    .cur_active_o (cur_active),
    .cur_rows_o   (cur_rows),
    .tmpl_x_last_o(tmpl_x_last),
    .tmpl_y_last_o(tmpl_y_last),
    .srch_x_last_o(srch_x_last),
    .srch_y_last_o(srch_y_last),
    .tr_frame_i   (tr_frame),
    .tr_y_i       (tr_y),
    .tr_k_i       (tr_k),
    .tr_addr_o    (tr_addr),
    .err_clear_i  (err_clear_i),
    .frame_err_o  (frame_err_o)
  );

  // SRAM controller.
  wire        rd_valid;
  wire        rd_ready;
  wire [19:0] rd_addr;
  wire [TM_TAG_W-1:0] rd_tag;
  wire                ret_valid;
  wire [31:0]         ret_data;
  wire [TM_TAG_W-1:0] ret_tag;

  tm_sram_ctrl #(
    .ADDR_W  (20),
    .TAG_W   (TM_TAG_W),
    .SRAM_LAT(SRAM_LAT)
  ) u_sram_ctrl (
    .clk         (clk),
    .rst         (rst),
    .wr_valid_i  (wr_valid),
    .wr_ready_o  (wr_ready),
    .wr_addr_i   (wr_addr),
    .wr_data_i   (wr_data),
    .aux_wr_valid_i(aux_wr_valid_i),
    .aux_wr_ready_o(aux_wr_ready_o),
    .aux_wr_addr_i (aux_wr_addr_i),
    .aux_wr_data_i (aux_wr_data_i),
    .rd_valid_i  (rd_valid),
    .rd_ready_o  (rd_ready),
    .rd_addr_i   (rd_addr),
    .rd_tag_i    (rd_tag),
    .rd_valid_o  (ret_valid),
    .rd_data_o   (ret_data),
    .rd_tag_o    (ret_tag),
    .sram_rd_o   (sram_rd_o),
    .sram_wr_o   (sram_wr_o),
    .sram_addr_o (sram_addr_o),
    .sram_wdata_o(sram_wdata_o),
    .sram_rdata_i(sram_rdata_i)
  );

  // Dispatcher and the PEs.
  wire [P-1:0]       pe_cfg_valid;
  wire [5:0]         pe_cfg_u_lo;
  wire [5:0]         pe_cfg_u_hi;
  wire [4:0]         pe_cfg_v_lo;
  wire [4:0]         pe_cfg_v_hi;
  wire [TM_PE_META_W-1:0] pe_cfg_meta;
  wire [P-1:0]       pe_ld_valid;
  wire               pe_ld_tmpl;
  wire [4:0]         pe_ld_row;
  wire [3:0]         pe_ld_word;
  wire [31:0]        pe_ld_data;
  wire               pe_ld_last;
  wire [P-1:0]       pe_free;
  wire [P-1:0]       pe_res_valid;
  wire [P-1:0]       pe_res_ready;
  wire [P*RES_W-1:0] pe_res;

  tm_dispatcher #(
    .P             (P),
    .FEAT_FIFO_LOG2(FEAT_FIFO_LOG2),
    .OUT_FIFO_LOG2 (OUT_FIFO_LOG2)
  ) u_dispatcher (
    .clk               (clk),
    .rst               (rst),
    .s_axis_feat_tdata (s_axis_feat_tdata),
    .s_axis_feat_tvalid(s_axis_feat_tvalid),
    .s_axis_feat_tready(s_axis_feat_tready),
    .s_axis_feat_tlast (s_axis_feat_tlast),
    .s_axis_feat_tuser (s_axis_feat_tuser),
    .search_dx_i       (search_dx_i),
    .search_dy_i       (search_dy_i),
    .pred_a_i          (pred_a_i),
    .pred_b_i          (pred_b_i),
    .frame_o           (disp_frame),
    .frames_done_i     (frames_done),
    .cur_active_i      (cur_active),
    .cur_rows_i        (cur_rows),
    .tmpl_x_last_i     (tmpl_x_last),
    .tmpl_y_last_i     (tmpl_y_last),
    .srch_x_last_i     (srch_x_last),
    .srch_y_last_i     (srch_y_last),
    .tr_frame_o        (tr_frame),
    .tr_y_o            (tr_y),
    .tr_k_o            (tr_k),
    .tr_addr_i         (tr_addr),
    .rd_valid_o        (rd_valid),
    .rd_ready_i        (rd_ready),
    .rd_addr_o         (rd_addr),
    .rd_tag_o          (rd_tag),
    .rd_valid_i        (ret_valid),
    .rd_data_i         (ret_data),
    .rd_tag_i          (ret_tag),
    .pe_cfg_valid_o    (pe_cfg_valid),
    .pe_cfg_u_lo_o     (pe_cfg_u_lo),
    .pe_cfg_u_hi_o     (pe_cfg_u_hi),
    .pe_cfg_v_lo_o     (pe_cfg_v_lo),
    .pe_cfg_v_hi_o     (pe_cfg_v_hi),
    .pe_cfg_meta_o     (pe_cfg_meta),
    .pe_ld_valid_o     (pe_ld_valid),
    .pe_ld_tmpl_o      (pe_ld_tmpl),
    .pe_ld_row_o       (pe_ld_row),
    .pe_ld_word_o      (pe_ld_word),
    .pe_ld_data_o      (pe_ld_data),
    .pe_ld_last_o      (pe_ld_last),
    .pe_free_i         (pe_free),
    .pe_res_valid_i    (pe_res_valid),
    .pe_res_ready_o    (pe_res_ready),
    .pe_res_i          (pe_res),
    .m_axis_tdata      (m_axis_pair_tdata),
    .m_axis_tvalid     (m_axis_pair_tvalid),
    .m_axis_tready     (m_axis_pair_tready),
    .m_axis_tlast      (m_axis_pair_tlast),
    .m_axis_tuser      (m_axis_pair_tuser),
    .err_clear_i       (err_clear_i),
    .done_o            (done_o),
    .done_pairs_o      (done_pairs_o),
    .overflow_o        (overflow_o),
    .overflow_count_o  (overflow_count_o),
    .marker_lost_o     (marker_lost_o)
  );

  genvar gp;
  generate
    for (gp = 0; gp < P; gp = gp + 1) begin : gen_pe
      tm_pe #(
        .SQ((gp < SQ_DSP) ? 0 : (gp < SQ_DSP + SQ_ROM) ? 1 : 2)
      ) u_pe (
        .clk            (clk),
        .rst            (rst),
        .cfg_valid_i    (pe_cfg_valid[gp]),
        .cfg_u_lo_i     (pe_cfg_u_lo),
        .cfg_u_hi_i     (pe_cfg_u_hi),
        .cfg_v_lo_i     (pe_cfg_v_lo),
        .cfg_v_hi_i     (pe_cfg_v_hi),
        .cfg_meta_i     (pe_cfg_meta),
        .ld_valid_i     (pe_ld_valid[gp]),
        .ld_tmpl_i      (pe_ld_tmpl),
        .ld_row_i       (pe_ld_row),
        .ld_word_i      (pe_ld_word),
        .ld_data_i      (pe_ld_data),
        .ld_last_i      (pe_ld_last),
        .free_o         (pe_free[gp]),
        .res_valid_o    (pe_res_valid[gp]),
        .res_ready_i    (pe_res_ready[gp]),
        .res_u_o        (pe_res[RES_W*gp + TM_PE_RES_U_LSB +: TM_PE_RES_U_W]),
        .res_v_o        (pe_res[RES_W*gp + TM_PE_RES_V_LSB +: TM_PE_RES_V_W]),
        .res_ssd_o      (pe_res[RES_W*gp + TM_PE_RES_SSD_LSB +: TM_PE_RES_SSD_W]),
        .res_nbr_o      (pe_res[RES_W*gp + TM_PE_RES_NBR_LSB +: TM_PE_RES_NBR_W]),
        .res_nbr_valid_o(pe_res[RES_W*gp + TM_PE_RES_NBRV_LSB +: TM_PE_RES_NBRV_W]),
        .res_meta_o     (pe_res[RES_W*gp + TM_PE_RES_META_LSB +: TM_PE_RES_META_W])
      );
    end
  endgenerate


endmodule

`default_nettype wire
