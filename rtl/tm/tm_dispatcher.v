// SPDX-License-Identifier: Apache-2.0
// Dispatcher of the template matcher: feature FIFO, search geometry, fetch into the PEs, collection of their results, interrupt.
`default_nettype none
`include "helios_check.vh"

// docs/tm.md sections 1, 3, 4 and 5. Structure only: each concern is its own block.
//   tm_feat_fifo  features and markers from Harris, never back-pressured, losses counted
//   tm_predict    the FIFO head's search offset: global plus predicted (combinational)
//   tm_geometry   the FIFO head's search area and valid windows (combinational)
//   tm_fetch      waits for the images, hands each job to the next PE, reads its words
//   tm_collect    PE results round-robin into three beats per pair, the frame's marker
//   tm_irq        the done pulse once a frame's marker has left
// Jobs go to the PEs round-robin and results are collected round-robin, so pairs leave in
// feature order without any reordering buffer. While a PE computes, the SRAM port loads the
// next job, into another PE or into the same PE's second slot: with enough PEs the dispatcher
// issues a read every clock the writes leave free.
module tm_dispatcher #(
  parameter integer P              = 4,  // processing elements, 1..8
  parameter integer FEAT_FIFO_LOG2 = 12, // log2 of the feature FIFO depth, 2..16
  parameter integer OUT_FIFO_LOG2  = 4   // log2 of the output FIFO depth (64-bit beats), 2..10
) (
  input  wire                         clk,
  input  wire                         rst,

  input  wire [HARRIS_FEAT_W-1:0]     s_axis_feat_tdata,  // Harris word {strength, x, y}, or the marker
  input  wire                         s_axis_feat_tvalid,
  output wire                         s_axis_feat_tready, // always 1: overflow is counted, not back-pressured
  input  wire                         s_axis_feat_tlast,  // end-of-frame marker
  input  wire                         s_axis_feat_tuser,  // not used

  input  wire [10:0]                  search_dx_i,        // signed search-centre offset, sampled per feature
  input  wire [9:0]                   search_dy_i,
  input  wire [15:0]                  pred_a_i,           // signed Q0.16 per-feature prediction (tm_predict), sampled per feature
  input  wire [15:0]                  pred_b_i,

  // Address manager.
  output wire [7:0]                   frame_o,            // feature frame f being dispatched
  input  wire [7:0]                   frames_done_i,
  input  wire                         cur_active_i,
  input  wire [9:0]                   cur_rows_i,
  input  wire [9:0]                   tmpl_x_last_i,
  input  wire [8:0]                   tmpl_y_last_i,
  input  wire [9:0]                   srch_x_last_i,
  input  wire [8:0]                   srch_y_last_i,
  output wire [7:0]                   tr_frame_o,
  output wire [8:0]                   tr_y_o,
  output wire [7:0]                   tr_k_o,
  input  wire [19:0]                  tr_addr_i,

  // SRAM controller read client.
  output wire                         rd_valid_o,
  input  wire                         rd_ready_i,
  output wire [19:0]                  rd_addr_o,
  output wire [TM_TAG_W-1:0]          rd_tag_o,           // TM_TAG_*
  input  wire                         rd_valid_i,
  input  wire [31:0]                  rd_data_i,
  input  wire [TM_TAG_W-1:0]          rd_tag_i,

  // Processing elements: per-PE strobes, shared job and load buses.
  output wire [P-1:0]                 pe_cfg_valid_o,
  output wire [5:0]                   pe_cfg_u_lo_o,
  output wire [5:0]                   pe_cfg_u_hi_o,
  output wire [4:0]                   pe_cfg_v_lo_o,
  output wire [4:0]                   pe_cfg_v_hi_o,
  output wire [TM_PE_META_W-1:0]      pe_cfg_meta_o,      // TM_PE_META_*
  output wire [P-1:0]                 pe_ld_valid_o,
  output wire                         pe_ld_tmpl_o,
  output wire [4:0]                   pe_ld_row_o,
  output wire [3:0]                   pe_ld_word_o,
  output wire [31:0]                  pe_ld_data_o,
  output wire                         pe_ld_last_o,       // with a job's last word
  input  wire [P-1:0]                 pe_free_i,          // the PE takes a job now
  input  wire [P-1:0]                 pe_res_valid_i,
  output wire [P-1:0]                 pe_res_ready_o,
  input  wire [P*TM_PE_RES_W-1:0]     pe_res_i,           // per PE, TM_PE_RES_*

  output wire [TM_BEAT_W-1:0]         m_axis_tdata,
  output wire                         m_axis_tvalid,
  input  wire                         m_axis_tready,
  output wire                         m_axis_tlast,       // end-of-frame marker
  output wire                         m_axis_tuser,       // first beat of a frame's list

  input  wire                         err_clear_i,
  output wire                         done_o,             // one-cycle pulse after the marker left: the interrupt
  output wire [TM_MARKER_PAIRS_W-1:0] done_pairs_o,       // pairs of that frame, held until the next
  output wire                         overflow_o,         // sticky: a feature was lost to a full FIFO
  output wire [OVERFLOW_COUNT_W-1:0]  overflow_count_o,   // features lost (saturating), cleared by err_clear_i
  output wire                         marker_lost_o       // sticky: an end-of-frame marker was lost
);

  `include "helios_formats.vh"

  generate
    if (P < 1 || P > 8) begin : gen_bad_p
      `HELIOS_PARAM_ERROR("tm_dispatcher: P must be in 1..8 (3-bit PE index in the read tag)")
    end
    if (FEAT_FIFO_LOG2 < 2 || FEAT_FIFO_LOG2 > 16 || OUT_FIFO_LOG2 < 2 || OUT_FIFO_LOG2 > 10) begin : gen_bad_fifo
      `HELIOS_PARAM_ERROR("tm_dispatcher: FEAT_FIFO_LOG2 must be in 2..16, OUT_FIFO_LOG2 in 2..10")
    end
  endgenerate

  // Feature FIFO.
  wire                       fifo_pop;
  wire                       fifo_empty;
  wire                       head_marker;
  wire [HARRIS_FEAT_X_W-1:0] head_x;
  wire [HARRIS_FEAT_Y_W-1:0] head_y;

  tm_feat_fifo #(
    .FEAT_FIFO_LOG2(FEAT_FIFO_LOG2)
  ) u_feat_fifo (
    .clk               (clk),
    .rst               (rst),
    .s_axis_feat_tdata (s_axis_feat_tdata),
    .s_axis_feat_tvalid(s_axis_feat_tvalid),
    .s_axis_feat_tready(s_axis_feat_tready),
    .s_axis_feat_tlast (s_axis_feat_tlast),
    .s_axis_feat_tuser (s_axis_feat_tuser),
    .pop_i             (fifo_pop),
    .empty_o           (fifo_empty),
    .head_marker_o     (head_marker),
    .head_x_o          (head_x),
    .head_y_o          (head_y),
    .err_clear_i       (err_clear_i),
    .overflow_o        (overflow_o),
    .overflow_count_o  (overflow_count_o),
    .marker_lost_o     (marker_lost_o)
  );

  // The head feature's search offset.
  wire [10:0] feat_dx;
  wire [9:0]  feat_dy;

  tm_predict u_predict (
    .x_i        (head_x),
    .y_i        (head_y),
    .search_dx_i(search_dx_i),
    .search_dy_i(search_dy_i),
    .pred_a_i   (pred_a_i),
    .pred_b_i   (pred_b_i),
    .dx_o       (feat_dx),
    .dy_o       (feat_dy)
  );

  // Geometry of the head feature, against the sizes of its two images.
  wire signed [13:0] geo_sx0;
  wire signed [13:0] geo_sy0;
  wire [5:0]         geo_u_lo;
  wire [5:0]         geo_u_hi;
  wire [4:0]         geo_v_lo;
  wire [4:0]         geo_v_hi;
  wire               geo_ok;

  tm_geometry u_geometry (
    .x_i          (head_x),
    .y_i          (head_y),
    .search_dx_i  (feat_dx),
    .search_dy_i  (feat_dy),
    .tmpl_x_last_i(tmpl_x_last_i),
    .tmpl_y_last_i(tmpl_y_last_i),
    .srch_x_last_i(srch_x_last_i),
    .srch_y_last_i(srch_y_last_i),
    .sx0_o        (geo_sx0),
    .sy0_o        (geo_sy0),
    .u_lo_o       (geo_u_lo),
    .u_hi_o       (geo_u_hi),
    .v_lo_o       (geo_v_lo),
    .v_hi_o       (geo_v_hi),
    .tmpl_ok_o    (),
    .ok_o         (geo_ok)
  );

  // Fetch: jobs to the PEs and their SRAM reads.
  wire                           coll_pop;
  wire                           out_full;
  wire                           mark_push;
  wire [TM_MARKER_DROPPED_W-1:0] dropped;

  tm_fetch #(
    .P(P)
  ) u_fetch (
    .clk           (clk),
    .rst           (rst),
    .fifo_empty_i  (fifo_empty),
    .head_marker_i (head_marker),
    .head_x_i      (head_x),
    .head_y_i      (head_y),
    .fifo_pop_o    (fifo_pop),
    .geo_sx0_i     (geo_sx0),
    .geo_sy0_i     (geo_sy0),
    .geo_u_lo_i    (geo_u_lo),
    .geo_u_hi_i    (geo_u_hi),
    .geo_v_lo_i    (geo_v_lo),
    .geo_v_hi_i    (geo_v_hi),
    .geo_ok_i      (geo_ok),
    .frame_o       (frame_o),
    .frames_done_i (frames_done_i),
    .cur_active_i  (cur_active_i),
    .cur_rows_i    (cur_rows_i),
    .tr_frame_o    (tr_frame_o),
    .tr_y_o        (tr_y_o),
    .tr_k_o        (tr_k_o),
    .tr_addr_i     (tr_addr_i),
    .rd_valid_o    (rd_valid_o),
    .rd_ready_i    (rd_ready_i),
    .rd_addr_o     (rd_addr_o),
    .rd_tag_o      (rd_tag_o),
    .rd_valid_i    (rd_valid_i),
    .rd_data_i     (rd_data_i),
    .rd_tag_i      (rd_tag_i),
    .pe_cfg_valid_o(pe_cfg_valid_o),
    .pe_cfg_u_lo_o (pe_cfg_u_lo_o),
    .pe_cfg_u_hi_o (pe_cfg_u_hi_o),
    .pe_cfg_v_lo_o (pe_cfg_v_lo_o),
    .pe_cfg_v_hi_o (pe_cfg_v_hi_o),
    .pe_cfg_meta_o (pe_cfg_meta_o),
    .pe_ld_valid_o (pe_ld_valid_o),
    .pe_ld_tmpl_o  (pe_ld_tmpl_o),
    .pe_ld_row_o   (pe_ld_row_o),
    .pe_ld_word_o  (pe_ld_word_o),
    .pe_ld_data_o  (pe_ld_data_o),
    .pe_ld_last_o  (pe_ld_last_o),
    .pe_free_i     (pe_free_i),
    .coll_pop_i    (coll_pop),
    .out_full_i    (out_full),
    .mark_push_o   (mark_push),
    .dropped_o     (dropped)
  );

  // Collect: results into pair beats and markers.
  tm_collect #(
    .P            (P),
    .OUT_FIFO_LOG2(OUT_FIFO_LOG2)
  ) u_collect (
    .clk           (clk),
    .rst           (rst),
    .pe_res_valid_i(pe_res_valid_i),
    .pe_res_ready_o(pe_res_ready_o),
    .pe_res_i      (pe_res_i),
    .coll_pop_o    (coll_pop),
    .out_full_o    (out_full),
    .mark_push_i   (mark_push),
    .dropped_i     (dropped),
    .m_axis_tdata  (m_axis_tdata),
    .m_axis_tvalid (m_axis_tvalid),
    .m_axis_tready (m_axis_tready),
    .m_axis_tlast  (m_axis_tlast),
    .m_axis_tuser  (m_axis_tuser)
  );

  // Interrupt.
  tm_irq u_irq (
    .clk          (clk),
    .rst          (rst),
    .m_axis_tdata (m_axis_tdata),
    .m_axis_tvalid(m_axis_tvalid),
    .m_axis_tready(m_axis_tready),
    .m_axis_tlast (m_axis_tlast),
    .done_o       (done_o),
    .done_pairs_o (done_pairs_o)
  );

endmodule

`default_nettype wire
