// SPDX-License-Identifier: Apache-2.0
// The whole vision system of thesis Figures 3.2 and 5.1: camera pixels in, pairs, lists, streaks and setpoint bytes out, driven over AXI4-Lite.
`default_nettype none
`include "helios_check.vh"

// docs/system.md is the description and docs/registers.md the register map. The camera's
// RGB565 stream feeds, at one pixel per clock and in parallel, RGB565-to-gray -> Harris ->
// (template matcher | priority queue) and the color path (HSV -> thresholds -> streak finder).
// Results reach software as in the thesis: the matcher's pair lists are written into the SRAM
// (pair_writer, through the matcher's SRAM controller) and announced by PAIRS_DONE; the
// priority queue's lists and the streak records wait in FIFOs read through the register bus,
// announced by LIST_READY and STREAKS_READY. Every core is switched per frame: the enables and
// the mode are sampled with a camera frame's first pixel, and the decision for the feature
// consumers travels with the frame through a small queue, so the matcher never gets an image
// without its features or features without their image. With CAMERA = 1 the frames may come
// from the MT9V022's bus instead, through the camera front end (docs/camera.md section 10),
// as CAM_CONTROL.SOURCE selects.
module helios_top #(
  parameter integer MAX_W              = 640, // largest frame, 8..1024 x 8..480 (the pair banks
  parameter integer MAX_H              = 480, //   live above the image ring's 512 rows)
  parameter integer P                  = 3,   // template-matcher processing elements, 1..8
  parameter integer SQ_DSP             = 1,   // of them squaring with DSP48s (docs/tm.md section 6)
  parameter integer SQ_ROM             = 1,   // ... with block-RAM tables; the rest with LUTs
  parameter integer SRAM_LAT           = 3,   // SRAM read latency, 1..8
  parameter integer COLORS             = 2,   // color boxes of the color path, 1..8
  parameter integer PQ_N               = 20,  // priority-queue depth, 1..64
  parameter integer FEAT_FIFO_LOG2     = 13,  // matcher feature FIFO (8192 hold a frame's, waiting for its search image)
  parameter integer LIST_FIFO_LOG2     = 6,   // LIST_DATA words
  parameter integer STREAK_FIFO_LOG2   = 10,  // STREAK_DATA records
  parameter integer UART_FIFO_LOG2     = 5,   // UART byte queue, 2..5 (a setpoint packet is 19 bytes)
  parameter integer CAMERA             = 1,   // 1: the camera front end (docs/camera.md) takes the
                                              //   sensor bus cam_*_i, selected by CAM_CONTROL.SOURCE
  parameter integer CAM_FIFO_LOG2      = 5    // the front end's sensor FIFO, 2..10 entries (log2)
) (
  input  wire        clk,
  input  wire        rst,

  // Camera: RGB565 {R, G, B}, tuser on a frame's first pixel, tlast at each line's end.
  input  wire [15:0] s_axis_cam_tdata,
  input  wire        s_axis_cam_tvalid,
  output wire        s_axis_cam_tready,
  input  wire        s_axis_cam_tlast,
  input  wire        s_axis_cam_tuser,

  // Camera: the MT9V022's parallel bus (docs/camera.md section 1), used with CAMERA = 1 and
  // CAM_CONTROL.SOURCE = 1; one sample per cycle with cam_pix_ce_i high.
  input  wire        cam_pix_ce_i,
  input  wire        cam_fv_i,       // FRAME_VALID
  input  wire        cam_lv_i,       // LINE_VALID
  input  wire [9:0]  cam_data_i,     // DOUT[9:0]

  // Register bus.
  input  wire [11:0] s_axil_awaddr,
  input  wire [2:0]  s_axil_awprot,
  input  wire        s_axil_awvalid,
  output wire        s_axil_awready,
  input  wire [31:0] s_axil_wdata,
  input  wire [3:0]  s_axil_wstrb,
  input  wire        s_axil_wvalid,
  output wire        s_axil_wready,
  output wire [1:0]  s_axil_bresp,
  output wire        s_axil_bvalid,
  input  wire        s_axil_bready,
  input  wire [11:0] s_axil_araddr,
  input  wire [2:0]  s_axil_arprot,
  input  wire        s_axil_arvalid,
  output wire        s_axil_arready,
  output wire [31:0] s_axil_rdata,
  output wire [1:0]  s_axil_rresp,
  output wire        s_axil_rvalid,
  input  wire        s_axil_rready,

  // External SRAM, 32-bit words (helios/formats/sram.hpp has the map).
  output wire        sram_rd_o,
  output wire        sram_wr_o,
  output wire [19:0] sram_addr_o,
  output wire [31:0] sram_wdata_o,
  input  wire [31:0] sram_rdata_i,

  output wire        irq_o,      // level: an enabled IRQ_STATUS bit is set
  output wire        uart_tx_o   // the autopilot's serial line, 8N1
);

  `include "helios_formats.vh"
  `include "helios_regs.vh"

  generate
    if (MAX_H > 480) begin : gen_bad_height
      `HELIOS_PARAM_ERROR("helios_top: MAX_H must be at most 480 (docs/system.md: SRAM map)")
    end
    if (UART_FIFO_LOG2 < 2 || UART_FIFO_LOG2 > 5) begin : gen_bad_uart
      `HELIOS_PARAM_ERROR("helios_top: UART_FIFO_LOG2 must be in 2..5 (UART_STATUS.LEVEL is 6 bits)")
    end
    if (STREAK_FIFO_LOG2 < 2 || STREAK_FIFO_LOG2 > 14) begin : gen_bad_streak_fifo
      `HELIOS_PARAM_ERROR("helios_top: STREAK_FIFO_LOG2 must be in 2..14 (STREAK_LEVEL.RECORDS is 16 bits)")
    end
    if (CAMERA < 0 || CAMERA > 1) begin : gen_bad_camera
      `HELIOS_PARAM_ERROR("helios_top: CAMERA must be 0 or 1")
    end
    if (LIST_FIFO_LOG2 < 2 || LIST_FIFO_LOG2 > 7 || (1 << LIST_FIFO_LOG2) < PQ_N + 1) begin : gen_bad_list_fifo
      `HELIOS_PARAM_ERROR("helios_top: LIST_FIFO_LOG2 must be in 2..7 and hold a whole list (PQ_N + 1 words)")
    end
  endgenerate

  // ---- Register block -------------------------------------------------------------------------
  wire                harris_en, tm_en, pq_en, color_en, mask_en;
  wire [1:0]          mode;
  wire                soft_reset;
  wire [10:0]         width;
  wire [9:0]          height;
  wire [12:0]         harris_threshold;
  wire                harris_nms;
  wire [10:0]         pq_min_dist;
  wire [10:0]         search_dx;
  wire [9:0]          search_dy;
  wire [15:0]         pred_a;
  wire [15:0]         pred_b;
  wire [COLORS-1:0]   box_en;
  wire [8*COLORS-1:0] h_lo, h_hi, s_lo, s_hi, v_lo, v_hi;
  wire [5:0]          err_clear;
  wire                cam_source;
  wire [1:0]          cam_pattern;
  wire [11:0]         cam_gain_r, cam_gain_g, cam_gain_b;
  wire [4:0]          err_cam_sensor, err_cam_demosaic;
  wire                err_cam_overflow;
  wire [10:0]         cam_size_w;
  wire [9:0]          cam_size_h;
  wire [15:0]         cam_frames, cam_bad_frames, cam_bad_lines;
  wire [15:0]         uart_div;

  wire [REG_IRQ_CAUSES-1:0] irq_set;
  wire        cam_active;
  wire        uart_busy;
  wire [5:0]  uart_level;
  wire        uart_full;
  reg  [18:0] harris_features_q;
  wire [18:0] pairs_count, pairs_dropped, pairs_lost;
  wire [19:0] pairs_addr;
  wire [31:0] pairs_frame;
  wire        pair_stored;
  wire [4:0]  err_harris, err_streak;
  wire [5:0]  err_tm;
  wire [2:0]  err_pq;
  wire        cnt_frame;
  wire [18:0] cnt_features;
  wire [18:0] cnt_tm_dropped;
  wire [23:0] tm_overflow;
  wire        cnt_streak;
  wire [23:0] streak_dropped;
  wire        cnt_list_lost;
  wire [19:0] mask_addr;
  wire        mask_done, mask_dropped;
  wire        cnt_streak_lost;

  wire [31:0] list_data, streak_data, streak_end;
  wire [7:0]  list_level;
  wire [15:0] streak_level, streak_end_words;
  wire [7:0]  streak_end_level;
  wire        list_pop, streak_pop, streak_end_pop;
  wire [7:0]  uart_data;
  wire        uart_push;

  helios_regs #(
    .MAX_W   (MAX_W),
    .MAX_H   (MAX_H),
    .P       (P),
    .COLORS  (COLORS),
    .PQ_N    (PQ_N),
    .SRAM_LAT(SRAM_LAT),
    .CAMERA  (CAMERA)
  ) u_regs (
    .clk               (clk),
    .rst               (rst),
    .s_axil_awaddr     (s_axil_awaddr),
    .s_axil_awprot     (s_axil_awprot),
    .s_axil_awvalid    (s_axil_awvalid),
    .s_axil_awready    (s_axil_awready),
    .s_axil_wdata      (s_axil_wdata),
    .s_axil_wstrb      (s_axil_wstrb),
    .s_axil_wvalid     (s_axil_wvalid),
    .s_axil_wready     (s_axil_wready),
    .s_axil_bresp      (s_axil_bresp),
    .s_axil_bvalid     (s_axil_bvalid),
    .s_axil_bready     (s_axil_bready),
    .s_axil_araddr     (s_axil_araddr),
    .s_axil_arprot     (s_axil_arprot),
    .s_axil_arvalid    (s_axil_arvalid),
    .s_axil_arready    (s_axil_arready),
    .s_axil_rdata      (s_axil_rdata),
    .s_axil_rresp      (s_axil_rresp),
    .s_axil_rvalid     (s_axil_rvalid),
    .s_axil_rready     (s_axil_rready),
    .harris_en_o       (harris_en),
    .tm_en_o           (tm_en),
    .pq_en_o           (pq_en),
    .color_en_o        (color_en),
    .mask_en_o         (mask_en),
    .mode_o            (mode),
    .soft_reset_o      (soft_reset),
    .width_o           (width),
    .height_o          (height),
    .harris_threshold_o(harris_threshold),
    .harris_nms_o      (harris_nms),
    .pq_min_dist_o     (pq_min_dist),
    .search_dx_o       (search_dx),
    .search_dy_o       (search_dy),
    .pred_a_o          (pred_a),
    .pred_b_o          (pred_b),
    .box_en_o          (box_en),
    .h_lo_o            (h_lo),
    .h_hi_o            (h_hi),
    .s_lo_o            (s_lo),
    .s_hi_o            (s_hi),
    .v_lo_o            (v_lo),
    .v_hi_o            (v_hi),
    .err_clear_o       (err_clear),
    .uart_div_o        (uart_div),
    .cam_source_o      (cam_source),
    .cam_pattern_o     (cam_pattern),
    .cam_gain_r_o      (cam_gain_r),
    .cam_gain_g_o      (cam_gain_g),
    .cam_gain_b_o      (cam_gain_b),
    .irq_o             (irq_o),
    .irq_set_i         (irq_set),
    .cam_active_i      (cam_active),
    .uart_busy_i       (uart_busy),
    .harris_features_i (harris_features_q),
    .pairs_count_i     (pairs_count),
    .pairs_dropped_i   (pairs_dropped),
    .pairs_addr_i      (pairs_addr),
    .pairs_lost_i      (pairs_lost),
    .pairs_frame_i     (pairs_frame),
    .mask_addr_i       (mask_addr),
    .err_harris_i      (err_harris),
    .err_tm_i          (err_tm),
    .err_streak_i      (err_streak),
    .err_pq_i          (err_pq),
    .cnt_frame_i       (cnt_frame),
    .cnt_features_i    (cnt_features),
    .cnt_pair_i        (pair_stored),
    .cnt_tm_dropped_i  (cnt_tm_dropped),
    .tm_overflow_i     (tm_overflow),
    .cnt_streak_i      (cnt_streak),
    .streak_dropped_i  (streak_dropped),
    .cnt_cam_stall_i   (cam_in_valid && !cam_in_ready),
    .cnt_list_lost_i   (cnt_list_lost),
    .cnt_mask_dropped_i(mask_dropped),
    .cam_err_i         (cam_err_beat),
    .streak_lost_i     (cnt_streak_lost),
    .err_cam_sensor_i  (err_cam_sensor),
    .err_cam_overflow_i(err_cam_overflow),
    .err_cam_demosaic_i(err_cam_demosaic),
    .cam_size_w_i      (cam_size_w),
    .cam_size_h_i      (cam_size_h),
    .cam_frames_i      (cam_frames),
    .cam_bad_frames_i  (cam_bad_frames),
    .cam_bad_lines_i   (cam_bad_lines),
    .list_data_i       (list_data),
    .list_level_i      (list_level),
    .list_pop_o        (list_pop),
    .streak_data_i     (streak_data),
    .streak_level_i    (streak_level),
    .streak_pop_o      (streak_pop),
    .streak_end_i      (streak_end),
    .streak_end_words_i(streak_end_words),
    .streak_end_level_i(streak_end_level),
    .streak_end_pop_o  (streak_end_pop),
    .uart_data_o       (uart_data),
    .uart_push_o       (uart_push),
    .uart_level_i      (uart_level),
    .uart_full_i       (uart_full)
  );

  // A soft reset resets every core and FIFO, not the settings; registered so it is one clean
  // cycle for everything.
  reg core_rst_q;
  always @(posedge clk) core_rst_q <= rst || soft_reset;
  wire core_rst = core_rst_q;

  // ---- Per-frame decisions --------------------------------------------------------------------
  // What the mode lets run, combined with each core's enable.
  wire harris_run = harris_en && (mode != REG_MODE_TARGET[1:0]);
  wire tm_run     = harris_run && tm_en;   // the matcher's features; it always takes images
  wire pq_run     = harris_run && pq_en;
  wire color_run  = color_en && (mode != REG_MODE_HOVER[1:0]);

  // ---- Camera source: the RGB565 stream, or the sensor bus through the front end -------------
  // The front end (thesis 2.5.2: the Spartan-3's demosaicing, balance and RGB565) turns the
  // sensor's frames into the same RGB565 stream, so everything behind the source select is the
  // same for both. While the RGB565 stream is selected the front end's frames are taken and
  // dropped, so its FIFO never overflows; while the sensor is selected s_axis_cam waits.
  wire [15:0] cam_in_data;
  wire        cam_in_valid, cam_in_ready, cam_in_last, cam_in_user;
  wire        cam_fork_in_ready;
  wire        use_sensor;

  generate
    if (CAMERA == 1) begin : gen_camera
      wire [15:0] front_data;
      wire        front_valid, front_last, front_user;

      assign use_sensor = (cam_source == REG_SOURCE_SENSOR[0]);

      camera_front #(
        .WIDTH          (MAX_W),
        .HEIGHT         (MAX_H),
        .DATA_W         (10),
        .FIFO_DEPTH_LOG2(CAM_FIFO_LOG2)
      ) u_camera (
        .clk           (clk),
        .rst           (core_rst),
        .pix_ce_i      (cam_pix_ce_i),
        .fv_i          (cam_fv_i),
        .lv_i          (cam_lv_i),
        .data_i        (cam_data_i),
        .width_i       (width),
        .height_i      (height),
        .pattern_i     (cam_pattern),
        .gain_r_i      (cam_gain_r),
        .gain_g_i      (cam_gain_g),
        .gain_b_i      (cam_gain_b),
        .err_clear_i   (err_clear[REG_ERR_CLEAR_CAM_LSB]),
        .m_axis_tdata  (front_data),
        .m_axis_tvalid (front_valid),
        .m_axis_tready (use_sensor ? cam_in_ready : 1'b1),
        .m_axis_tlast  (front_last),
        .m_axis_tuser  (front_user),
        .sensor_err_o  (err_cam_sensor),
        .demosaic_err_o(err_cam_demosaic),
        .overflow_o    (err_cam_overflow),
        .frames_o      (cam_frames),
        .bad_frames_o  (cam_bad_frames),
        .bad_lines_o   (cam_bad_lines),
        .size_w_o      (cam_size_w),
        .size_h_o      (cam_size_h)
      );

      assign cam_in_data  = use_sensor ? front_data : s_axis_cam_tdata;
      assign cam_in_valid = use_sensor ? front_valid : s_axis_cam_tvalid;
      assign cam_in_last  = use_sensor ? front_last : s_axis_cam_tlast;
      assign cam_in_user  = use_sensor ? front_user : s_axis_cam_tuser;
    end else begin : gen_no_camera
      assign use_sensor       = 1'b0;
      assign cam_in_data      = s_axis_cam_tdata;
      assign cam_in_valid     = s_axis_cam_tvalid;
      assign cam_in_last      = s_axis_cam_tlast;
      assign cam_in_user      = s_axis_cam_tuser;
      assign err_cam_sensor   = 5'd0;
      assign err_cam_demosaic = 5'd0;
      assign err_cam_overflow = 1'b0;
      assign cam_frames       = 16'd0;
      assign cam_bad_frames   = 16'd0;
      assign cam_bad_lines    = 16'd0;
      assign cam_size_w       = 11'd0;
      assign cam_size_h       = 10'd0;
      wire unused_camera = ^{cam_pix_ce_i, cam_fv_i, cam_lv_i, cam_data_i, cam_source,
                             cam_pattern, cam_gain_r, cam_gain_g, cam_gain_b,
                             err_clear[REG_ERR_CLEAR_CAM_LSB]};
    end
  endgenerate

  // ---- Camera input: frame accounting and the fork to the two paths ---------------------------
  // Nothing is taken while the cores are in reset, so no pixel is swallowed by a stage that
  // forgets it.
  assign cam_in_ready      = cam_fork_in_ready && !core_rst;
  assign s_axis_cam_tready = cam_in_ready && !use_sensor;
  wire        cam_hs = cam_in_valid && cam_in_ready;
  // The camera stream framed by the rules every core follows (docs/framing.md): the top's own
  // frame (STATUS.CAM_ACTIVE, FRAME_DONE at the frame's W * H-th pixel, never at a tlast a
  // broken stream may not send) and its errors. With err_clear_i held high the framer's flags
  // are the errors of the previous beat alone; helios_regs keeps them sticky (ERR_TOP.CAMERA)
  // and counts the beats (CNT_CAM_ERRORS). The limits are the system's: 8 x 8 (the template)
  // to MAX_W x MAX_H.
  wire                   cam_pixel, cam_frame_end, cam_sof;
  wire [FRAME_ERR_W-1:0] cam_err_beat;

  raster_framer #(
    .MIN_W(8),
    .MIN_H(8),
    .MAX_W(MAX_W),
    .MAX_H(MAX_H)
  ) u_cam_framer (
    .clk        (clk),
    .rst        (core_rst),
    .beat_i     (cam_hs),
    .tuser_i    (cam_in_user),
    .tlast_i    (cam_in_last),
    .width_i    (width),
    .height_i   (height),
    .err_clear_i(1'b1),
    .in_frame_o (cam_active),
    .next_x_o   (),
    .next_y_o   (),
    .start_o    (cam_sof),
    .cut_o      (),
    .pixel_o    (cam_pixel),
    .x_o        (),
    .y_o        (),
    .x_last_o   (),
    .y_last_o   (),
    .eol_o      (),
    .eof_o      (cam_frame_end),
    .frame_err_o(cam_err_beat)
  );

  wire cam_eof = cam_pixel && cam_frame_end;
  assign cnt_frame = cam_sof;

  wire [1:0]  cam_fork_valid, cam_fork_ready;
  wire [15:0] cam_fork_data;
  wire        cam_fork_last, cam_fork_user;

  axis_fork #(
    .N     (2),
    .DATA_W(16)
  ) u_cam_fork (
    .clk          (clk),
    .rst          (core_rst),
    .s_axis_tdata (cam_in_data),
    .s_axis_tvalid(cam_in_valid && !core_rst),
    .s_axis_tready(cam_fork_in_ready),
    .s_axis_tlast (cam_in_last),
    .s_axis_tuser (cam_in_user),
    .m_axis_tdata (cam_fork_data),
    .m_axis_tvalid(cam_fork_valid),
    .m_axis_tready(cam_fork_ready),
    .m_axis_tlast (cam_fork_last),
    .m_axis_tuser (cam_fork_user)
  );

  // ---- Feature path: gray, Harris, then the matcher and the queue ------------------------------
  wire [15:0] fp_data;
  wire        fp_valid, fp_ready, fp_last, fp_user;
  wire        fp_sof, fp_pass;

  axis_frame_gate #(
    .DATA_W(16)
  ) u_feature_gate (
    .clk          (clk),
    .rst          (core_rst),
    .s_axis_tdata (cam_fork_data),
    .s_axis_tvalid(cam_fork_valid[0]),
    .s_axis_tready(cam_fork_ready[0]),
    .s_axis_tlast (cam_fork_last),
    .s_axis_tuser (cam_fork_user),
    .m_axis_tdata (fp_data),
    .m_axis_tvalid(fp_valid),
    .m_axis_tready(fp_ready),
    .m_axis_tlast (fp_last),
    .m_axis_tuser (fp_user),
    .en_i         (harris_run),
    .sof_o        (fp_sof),
    .pass_o       (fp_pass)
  );

  // Each frame Harris takes leaves its decision for the matcher and the queue here, and the
  // queue's D (PQ_MIN_DIST) as it was at the frame's first pixel; the two feature consumers
  // take them with that frame's first feature word, which comes lines later (a write of
  // PQ_MIN_DIST in between is the next frame's, as for every setting). Four frames can be in
  // flight between the camera and Harris's last feature word.
  wire fp_pass_sof = fp_sof && fp_pass;
  wire feat_tm_dec, feat_pq_dec;
  wire [10:0] feat_pq_dist;
  wire feat_pop;
  wire feat_empty;

  sync_fifo #(
    .DATA_W    (13),
    .DEPTH_LOG2(2)
  ) u_feat_decisions (
    .clk      (clk),
    .rst      (core_rst),
    .wr_en_i  (fp_pass_sof),
    .wr_data_i({pq_min_dist, pq_run, tm_run}),
    .rd_en_i  (feat_pop),
    .rd_data_o({feat_pq_dist, feat_pq_dec, feat_tm_dec}),
    .empty_o  (feat_empty),
    .full_o   (),
    .level_o  ()
  );

  wire [7:0] gray_data;
  wire       gray_valid, gray_ready, gray_last, gray_user;

  rgb565_to_gray u_gray (
    .clk          (clk),
    .rst          (core_rst),
    .s_axis_tdata (fp_data),
    .s_axis_tvalid(fp_valid),
    .s_axis_tready(fp_ready),
    .s_axis_tlast (fp_last),
    .s_axis_tuser (fp_user),
    .m_axis_tdata (gray_data),
    .m_axis_tvalid(gray_valid),
    .m_axis_tready(gray_ready),
    .m_axis_tlast (gray_last),
    .m_axis_tuser (gray_user)
  );

  wire [1:0] gray_fork_valid, gray_fork_ready;
  wire [7:0] gray_fork_data;
  wire       gray_fork_last, gray_fork_user;

  axis_fork #(
    .N     (2),
    .DATA_W(8)
  ) u_gray_fork (
    .clk          (clk),
    .rst          (core_rst),
    .s_axis_tdata (gray_data),
    .s_axis_tvalid(gray_valid),
    .s_axis_tready(gray_ready),
    .s_axis_tlast (gray_last),
    .s_axis_tuser (gray_user),
    .m_axis_tdata (gray_fork_data),
    .m_axis_tvalid(gray_fork_valid),
    .m_axis_tready(gray_fork_ready),
    .m_axis_tlast (gray_fork_last),
    .m_axis_tuser (gray_fork_user)
  );

  // Harris (no strength stream: nothing in the system reads it).
  wire [31:0] feat_data;
  wire        feat_valid, feat_ready, feat_last, feat_user;
  wire [FRAME_ERR_W-1:0] harris_frame_err;

  harris_core #(
    .WIDTH      (MAX_W),
    .HEIGHT     (MAX_H),
    .STRENGTH_EN(0)
  ) u_harris (
    .clk                   (clk),
    .rst                   (core_rst),
    .s_axis_tdata          (gray_fork_data),
    .s_axis_tvalid         (gray_fork_valid[0]),
    .s_axis_tready         (gray_fork_ready[0]),
    .s_axis_tlast          (gray_fork_last),
    .s_axis_tuser          (gray_fork_user),
    .m_axis_feat_tdata     (feat_data),
    .m_axis_feat_tvalid    (feat_valid),
    .m_axis_feat_tready    (feat_ready),
    .m_axis_feat_tlast     (feat_last),
    .m_axis_feat_tuser     (feat_user),
    .m_axis_strength_tdata (),
    .m_axis_strength_tvalid(),
    .m_axis_strength_tready(1'b1),
    .m_axis_strength_tlast (),
    .m_axis_strength_tuser (),
    .width_i               (width),
    .height_i              (height),
    .threshold_i           (harris_threshold),
    .nms_en_i              (harris_nms),
    .err_clear_i           (err_clear[REG_ERR_CLEAR_HARRIS_LSB]),
    .frame_err_o           (harris_frame_err)
  );

  assign err_harris = harris_frame_err;

  // The feature word's end-of-frame marker: the count for software and the counters.
  wire feat_hs     = feat_valid && feat_ready;
  wire feat_marker = feat_hs && feat_last;

  always @(posedge clk) begin
    if (core_rst) harris_features_q <= 19'd0;
    else if (feat_marker) harris_features_q <= feat_data[HARRIS_MARKER_COUNT_LSB +: HARRIS_MARKER_COUNT_W];
  end

  assign cnt_features = feat_marker ? feat_data[HARRIS_MARKER_COUNT_LSB +: HARRIS_MARKER_COUNT_W]
                                    : 19'd0;

  wire [1:0]  feat_fork_valid, feat_fork_ready;
  wire [31:0] feat_fork_data;
  wire        feat_fork_last, feat_fork_user;

  axis_fork #(
    .N     (2),
    .DATA_W(32)
  ) u_feat_fork (
    .clk          (clk),
    .rst          (core_rst),
    .s_axis_tdata (feat_data),
    .s_axis_tvalid(feat_valid),
    .s_axis_tready(feat_ready),
    .s_axis_tlast (feat_last),
    .s_axis_tuser (feat_user),
    .m_axis_tdata (feat_fork_data),
    .m_axis_tvalid(feat_fork_valid),
    .m_axis_tready(feat_fork_ready),
    .m_axis_tlast (feat_fork_last),
    .m_axis_tuser (feat_fork_user)
  );

  // The decisions of a Harris frame are popped with its first feature word (tuser), once both
  // feature gates have taken it.
  wire tm_feat_sof, pq_feat_sof;
  reg  tm_feat_seen_q, pq_feat_seen_q;
  wire tm_feat_done = tm_feat_sof || tm_feat_seen_q;
  wire pq_feat_done = pq_feat_sof || pq_feat_seen_q;
  assign feat_pop = tm_feat_done && pq_feat_done && !feat_empty;

  always @(posedge clk) begin
    if (core_rst || feat_pop) begin
      tm_feat_seen_q <= 1'b0;
      pq_feat_seen_q <= 1'b0;
    end else begin
      if (tm_feat_sof) tm_feat_seen_q <= 1'b1;
      if (pq_feat_sof) pq_feat_seen_q <= 1'b1;
    end
  end

  wire [31:0] tm_feat_data;
  wire        tm_feat_valid, tm_feat_ready, tm_feat_last, tm_feat_user;

  axis_frame_gate #(
    .DATA_W   (32),
    .PASS_LAST(1)
  ) u_tm_feat_gate (
    .clk          (clk),
    .rst          (core_rst),
    .s_axis_tdata (feat_fork_data),
    .s_axis_tvalid(feat_fork_valid[0]),
    .s_axis_tready(feat_fork_ready[0]),
    .s_axis_tlast (feat_fork_last),
    .s_axis_tuser (feat_fork_user),
    .m_axis_tdata (tm_feat_data),
    .m_axis_tvalid(tm_feat_valid),
    .m_axis_tready(tm_feat_ready),
    .m_axis_tlast (tm_feat_last),
    .m_axis_tuser (tm_feat_user),
    .en_i         (feat_tm_dec && !feat_empty),
    .sof_o        (tm_feat_sof),
    .pass_o       ()
  );

  wire [31:0] pq_in_data;
  wire        pq_in_valid, pq_in_ready, pq_in_last, pq_in_user;

  axis_frame_gate #(
    .DATA_W(32)
  ) u_pq_gate (
    .clk          (clk),
    .rst          (core_rst),
    .s_axis_tdata (feat_fork_data),
    .s_axis_tvalid(feat_fork_valid[1]),
    .s_axis_tready(feat_fork_ready[1]),
    .s_axis_tlast (feat_fork_last),
    .s_axis_tuser (feat_fork_user),
    .m_axis_tdata (pq_in_data),
    .m_axis_tvalid(pq_in_valid),
    .m_axis_tready(pq_in_ready),
    .m_axis_tlast (pq_in_last),
    .m_axis_tuser (pq_in_user),
    .en_i         (feat_pq_dec && !feat_empty),
    .sof_o        (pq_feat_sof),
    .pass_o       ()
  );

  // ---- Template matcher ---------------------------------------------------------------------
  // The matcher takes every image Harris takes and every frame's end-of-frame marker; a frame
  // whose features it is not to match reaches it as an empty list (u_tm_feat_gate passes the
  // marker). So its n-th feature frame is always camera frame n's, pairs always join
  // consecutive camera frames, and PAIRS_FRAME counts camera frames.

  wire [63:0] pair_data;
  wire        pair_valid, pair_ready, pair_last, pair_user;
  wire        aux_wr_valid, aux_wr_ready;
  wire [19:0] aux_wr_addr;
  wire [31:0] aux_wr_data;
  wire        pw_wr_valid, pw_wr_ready;
  wire [19:0] pw_wr_addr;
  wire [31:0] pw_wr_data;
  wire        mw_wr_valid;
  wire [19:0] mw_wr_addr;
  wire [31:0] mw_wr_data;

  // The SRAM controller's auxiliary port serves the mask writer first: its labels never wait,
  // so it has a small FIFO and a deadline; the pair writer holds its word until it is taken
  // (and with it, if it must, the matcher's output).
  assign aux_wr_valid = mw_wr_valid || pw_wr_valid;
  assign aux_wr_addr  = mw_wr_valid ? mw_wr_addr : pw_wr_addr;
  assign aux_wr_data  = mw_wr_valid ? mw_wr_data : pw_wr_data;
  assign pw_wr_ready  = aux_wr_ready && !mw_wr_valid;
  wire [FRAME_ERR_W-1:0] tm_frame_err;
  wire                   tm_marker_lost;

  tm_core #(
    .P             (P),
    .SQ_DSP        (SQ_DSP),
    .SQ_ROM        (SQ_ROM),
    .SRAM_LAT      (SRAM_LAT),
    .FEAT_FIFO_LOG2(FEAT_FIFO_LOG2),
    .MAX_W         (MAX_W),
    .MAX_H         (MAX_H),
    .RING_LOG2     (SRAM_RING_SLOTS_LOG2)
  ) u_tm (
    .clk               (clk),
    .rst               (core_rst),
    .s_axis_pix_tdata  (gray_fork_data),
    .s_axis_pix_tvalid (gray_fork_valid[1]),
    .s_axis_pix_tready (gray_fork_ready[1]),
    .s_axis_pix_tlast  (gray_fork_last),
    .s_axis_pix_tuser  (gray_fork_user),
    .s_axis_feat_tdata (tm_feat_data),
    .s_axis_feat_tvalid(tm_feat_valid),
    .s_axis_feat_tready(tm_feat_ready),
    .s_axis_feat_tlast (tm_feat_last),
    .s_axis_feat_tuser (tm_feat_user),
    .m_axis_pair_tdata (pair_data),
    .m_axis_pair_tvalid(pair_valid),
    .m_axis_pair_tready(pair_ready),
    .m_axis_pair_tlast (pair_last),
    .m_axis_pair_tuser (pair_user),
    .sram_rd_o         (sram_rd_o),
    .sram_wr_o         (sram_wr_o),
    .sram_addr_o       (sram_addr_o),
    .sram_wdata_o      (sram_wdata_o),
    .sram_rdata_i      (sram_rdata_i),
    .aux_wr_valid_i    (aux_wr_valid),
    .aux_wr_ready_o    (aux_wr_ready),
    .aux_wr_addr_i     (aux_wr_addr),
    .aux_wr_data_i     (aux_wr_data),
    .width_i           (width),
    .height_i          (height),
    .search_dx_i       (search_dx),
    .search_dy_i       (search_dy),
    .pred_a_i          (pred_a),
    .pred_b_i          (pred_b),
    .err_clear_i       (err_clear[REG_ERR_CLEAR_TM_LSB]),
    .done_o            (),
    .done_pairs_o      (),
    .overflow_o        (),
    .overflow_count_o  (tm_overflow),
    .frame_err_o       (tm_frame_err),
    .marker_lost_o     (tm_marker_lost)
  );

  assign err_tm = {tm_marker_lost, tm_frame_err};

  wire pairs_done;

  pair_writer u_pair_writer (
    .clk           (clk),
    .rst           (core_rst),
    .s_axis_tdata  (pair_data),
    .s_axis_tvalid (pair_valid),
    .s_axis_tready (pair_ready),
    .s_axis_tlast  (pair_last),
    .s_axis_tuser  (pair_user),
    .wr_valid_o    (pw_wr_valid),
    .wr_ready_i    (pw_wr_ready),
    .wr_addr_o     (pw_wr_addr),
    .wr_data_o     (pw_wr_data),
    .done_o        (pairs_done),
    .pair_o        (pair_stored),
    .list_pairs_o  (pairs_count),
    .list_dropped_o(pairs_dropped),
    .list_lost_o   (pairs_lost),
    .list_addr_o   (pairs_addr),
    .lists_o       (pairs_frame)
  );

  // The dropped count reaches the counter when the list is announced.
  assign cnt_tm_dropped = pairs_done ? pairs_dropped : 19'd0;

  // ---- Priority queue and its list FIFO --------------------------------------------------------
  wire [31:0] pq_out_data;
  wire        pq_out_valid, pq_out_last, pq_out_user;
  wire [2:0]  pq_err;

  pq_core #(
    .N  (PQ_N),
    .S_W(HARRIS_FEAT_S_W),
    .X_W(HARRIS_FEAT_X_W),
    .Y_W(HARRIS_FEAT_Y_W)
  ) u_pq (
    .clk          (clk),
    .rst          (core_rst),
    .s_axis_tdata (pq_in_data),
    .s_axis_tvalid(pq_in_valid),
    .s_axis_tready(pq_in_ready),
    .s_axis_tlast (pq_in_last),
    .s_axis_tuser (pq_in_user),
    .m_axis_tdata (pq_out_data),
    .m_axis_tvalid(pq_out_valid),
    .m_axis_tready(1'b1),
    .m_axis_tlast (pq_out_last),
    .m_axis_tuser (pq_out_user),
    .min_dist_i   (feat_pq_dist),
    .err_clear_i  (err_clear[REG_ERR_CLEAR_PQ_LSB]),
    .frame_err_o  (pq_err)
  );

  assign err_pq = pq_err;

  // A list is kept whole or dropped whole: it goes in only if the FIFO has room for PQ_N + 1
  // words when its first word arrives, so software never reads a list without its marker and
  // the queue never waits for software.
  localparam integer LIST_DEPTH = 1 << LIST_FIFO_LOG2;
  localparam integer            LIST_NEED_I = PQ_N + 1;
  localparam [LIST_FIFO_LOG2:0] LIST_NEED   = LIST_NEED_I[LIST_FIFO_LOG2:0];
  wire [LIST_FIFO_LOG2:0] list_fill;
  reg  list_keep_q;
  wire list_first = pq_out_valid && pq_out_user;
  wire list_room  = (LIST_DEPTH[LIST_FIFO_LOG2:0] - list_fill) >= LIST_NEED;
  wire list_keep  = list_first ? list_room : list_keep_q;
  wire list_push  = pq_out_valid && list_keep;

  always @(posedge clk) begin
    if (core_rst) list_keep_q <= 1'b0;
    else if (list_first) list_keep_q <= list_room;
  end

  assign cnt_list_lost = list_first && !list_room;

  sync_fifo #(
    .DATA_W    (32),
    .DEPTH_LOG2(LIST_FIFO_LOG2)
  ) u_list_fifo (
    .clk      (clk),
    .rst      (core_rst),
    .wr_en_i  (list_push),
    .wr_data_i(pq_out_data),
    .rd_en_i  (list_pop),
    .rd_data_o(list_data),
    .empty_o  (),
    .full_o   (),
    .level_o  (list_fill)
  );

  wire [31:0] list_fill32 = {{(31 - LIST_FIFO_LOG2){1'b0}}, list_fill};
  assign list_level = list_fill32[7:0];
  wire unused_list_fill = ^list_fill32[31:8];
  wire list_ready = list_push && pq_out_last;

  // ---- Color path and its streak FIFOs ---------------------------------------------------------
  wire [15:0] cp_data;
  wire        cp_valid, cp_ready, cp_last, cp_user;

  axis_frame_gate #(
    .DATA_W(16)
  ) u_color_gate (
    .clk          (clk),
    .rst          (core_rst),
    .s_axis_tdata (cam_fork_data),
    .s_axis_tvalid(cam_fork_valid[1]),
    .s_axis_tready(cam_fork_ready[1]),
    .s_axis_tlast (cam_fork_last),
    .s_axis_tuser (cam_fork_user),
    .m_axis_tdata (cp_data),
    .m_axis_tvalid(cp_valid),
    .m_axis_tready(cp_ready),
    .m_axis_tlast (cp_last),
    .m_axis_tuser (cp_user),
    .en_i         (color_run),
    .sof_o        (),
    .pass_o       ()
  );

  wire [31:0] st_data;
  wire        st_valid, st_ready, st_last, st_user;
  wire [COLORS-1:0] label;
  wire              label_valid, label_last, label_user;
  wire [OVERFLOW_COUNT_W-1:0] color_dropped;
  wire [FRAME_ERR_W-1:0] streak_frame_err;

  color_path #(
    .COLORS(COLORS),
    .WIDTH (MAX_W),
    .HEIGHT(MAX_H)
  ) u_color (
    .clk          (clk),
    .rst          (core_rst),
    .s_axis_tdata (cp_data),
    .s_axis_tvalid(cp_valid),
    .s_axis_tready(cp_ready),
    .s_axis_tlast (cp_last),
    .s_axis_tuser (cp_user),
    .m_axis_tdata (st_data),
    .m_axis_tvalid(st_valid),
    .m_axis_tready(st_ready),
    .m_axis_tlast (st_last),
    .m_axis_tuser (st_user),
    .label_o      (label),
    .label_valid_o(label_valid),
    .label_last_o (label_last),
    .label_user_o (label_user),
    .color_en_i   (box_en),
    .h_lo_i       (h_lo),
    .h_hi_i       (h_hi),
    .s_lo_i       (s_lo),
    .s_hi_i       (s_hi),
    .v_lo_i       (v_lo),
    .v_hi_i       (v_hi),
    .width_i      (width),
    .height_i     (height),
    .err_clear_i  (err_clear[REG_ERR_CLEAR_STREAK_LSB]),
    .frame_err_o  (streak_frame_err),
    .overflow_o      (),
    .overflow_count_o(color_dropped)
  );

  assign err_streak = streak_frame_err;

  // The thresholded labels into SRAM for software (CONTROL.MASK_EN, sampled with each frame's
  // first pixel like every setting).
  mask_writer #(
    .COLORS(COLORS),
    .MAX_W (MAX_W),
    .MAX_H (MAX_H)
  ) u_mask_writer (
    .clk          (clk),
    .rst          (core_rst),
    .label_i      (label),
    .label_valid_i(label_valid),
    .label_last_i (label_last),
    .label_user_i (label_user),
    .en_i         (mask_en),
    .width_i      (width),
    .height_i     (height),
    .wr_valid_o   (mw_wr_valid),
    .wr_ready_i   (aux_wr_ready),
    .wr_addr_o    (mw_wr_addr),
    .wr_data_o    (mw_wr_data),
    .done_o       (mask_done),
    .addr_o       (mask_addr),
    .dropped_o    (mask_dropped)
  );
  wire unused_streak_user = st_user;  // frames are delimited by the end words

  // Records into STREAK_DATA; each frame end, with the number of that frame's records waiting
  // there, into STREAK_END. The color path is never held back: software reads records only
  // once their frame's end is announced, so a stall on a full STREAK_DATA would keep that end
  // from ever arriving. A frame is taken only if STREAK_END has room for its end when its first
  // word arrives (ends leave only when software reads them, so the room stays), else it is
  // dropped whole (ERR_TOP.STREAK_LOST); a record that finds STREAK_DATA full is dropped and
  // marks its frame's end DROPPED. Every word lost here is counted with the color path's own
  // (CNT_STREAK_DROPPED).
  wire [STREAK_FIFO_LOG2:0] rec_fill;
  wire                      rec_full, end_full;
  wire [3:0]                end_fill;
  reg  [15:0]               frame_recs_q;
  reg                       st_first_q;  // the next word is a frame's first
  reg                       st_keep_q;   // the frame in progress is taken
  reg                       st_cut_q;    // a record of it was dropped here
  wire st_keep  = st_first_q ? !end_full : st_keep_q;
  wire rec_push = st_valid && !st_last && st_keep && !rec_full;
  wire end_push = st_valid && st_last && st_keep;
  wire st_lost  = st_valid && !rec_push && !end_push;

  assign st_ready = 1'b1;

  always @(posedge clk) begin
    if (core_rst) begin
      st_first_q <= 1'b1;
      st_keep_q  <= 1'b0;
      st_cut_q   <= 1'b0;
    end else if (st_valid) begin
      st_first_q <= st_last;
      st_keep_q  <= st_keep;
      st_cut_q   <= !st_last && ((st_first_q ? 1'b0 : st_cut_q) || (st_keep && rec_full));
    end
  end

  always @(posedge clk) begin
    if (core_rst || end_push) frame_recs_q <= 16'd0;
    else if (rec_push) frame_recs_q <= frame_recs_q + 16'd1;
  end

  assign cnt_streak       = rec_push;
  assign cnt_streak_lost  = st_valid && st_first_q && !st_keep;

  // The losses here, counted as the color path counts its own; the register shows the sum.
  wire [OVERFLOW_COUNT_W-1:0] top_streak_dropped;

  overflow_counter #(
    .LOST_W(1)
  ) u_streak_lost (
    .clk       (clk),
    .rst       (core_rst),
    .lost_i    (st_lost),
    .clear_i   (err_clear[REG_ERR_CLEAR_STREAK_LSB]),
    .overflow_o(),
    .count_o   (top_streak_dropped)
  );

  wire [OVERFLOW_COUNT_W:0] dropped_sum = {1'b0, color_dropped} + {1'b0, top_streak_dropped};
  assign streak_dropped = dropped_sum[OVERFLOW_COUNT_W] ? {OVERFLOW_COUNT_W{1'b1}}
                                                        : dropped_sum[OVERFLOW_COUNT_W-1:0];

  // The end word, DROPPED also when a record of the frame was lost here.
  wire [31:0] end_word = st_data | ({31'd0, st_cut_q} << STREAK_END_DROPPED_LSB);

  sync_fifo #(
    .DATA_W    (32),
    .DEPTH_LOG2(STREAK_FIFO_LOG2)
  ) u_streak_fifo (
    .clk      (clk),
    .rst      (core_rst),
    .wr_en_i  (rec_push),
    .wr_data_i(st_data),
    .rd_en_i  (streak_pop),
    .rd_data_o(streak_data),
    .empty_o  (),
    .full_o   (rec_full),
    .level_o  (rec_fill)
  );

  sync_fifo #(
    .DATA_W    (48),
    .DEPTH_LOG2(3)
  ) u_streak_end_fifo (
    .clk      (clk),
    .rst      (core_rst),
    .wr_en_i  (end_push),
    .wr_data_i({frame_recs_q, end_word}),
    .rd_en_i  (streak_end_pop),
    .rd_data_o({streak_end_words, streak_end}),
    .empty_o  (),
    .full_o   (end_full),
    .level_o  (end_fill)
  );

  assign streak_level     = {{(15 - STREAK_FIFO_LOG2){1'b0}}, rec_fill};
  assign streak_end_level = {4'd0, end_fill};
  wire streaks_ready = end_push;

  // ---- UART -------------------------------------------------------------------------------
  wire [UART_FIFO_LOG2:0] uart_fill;
  wire                    uart_full_n;

  uart_tx #(
    .FIFO_DEPTH_LOG2(UART_FIFO_LOG2)
  ) u_uart (
    .clk          (clk),
    .rst          (core_rst),
    .s_axis_tdata (uart_data),
    .s_axis_tvalid(uart_push),
    .s_axis_tready(uart_full_n),
    .div_i        (uart_div),
    .tx_o         (uart_tx_o),
    .busy_o       (uart_busy),
    .level_o      (uart_fill)
  );

  assign uart_full  = !uart_full_n;
  wire [31:0] uart_fill32 = {{(31 - UART_FIFO_LOG2){1'b0}}, uart_fill};
  assign uart_level = uart_fill32[5:0];
  wire unused_uart_fill = ^uart_fill32[31:6];

  // ---- Interrupt causes ----------------------------------------------------------------------
  assign irq_set[REG_IRQ_STATUS_FRAME_DONE_LSB]    = cam_eof;
  assign irq_set[REG_IRQ_STATUS_FEATURES_DONE_LSB] = feat_marker;
  assign irq_set[REG_IRQ_STATUS_PAIRS_DONE_LSB]    = pairs_done;
  assign irq_set[REG_IRQ_STATUS_LIST_READY_LSB]    = list_ready;
  assign irq_set[REG_IRQ_STATUS_STREAKS_READY_LSB] = streaks_ready;
  assign irq_set[REG_IRQ_STATUS_ERROR_LSB]         = 1'b0;  // helios_regs raises ERROR itself
  assign irq_set[REG_IRQ_STATUS_MASK_READY_LSB]    = mask_done;



endmodule

`default_nettype wire
