// SPDX-License-Identifier: Apache-2.0
// The system top's register map and SRAM map, as localparams: generated from formats/ by helios_gen_formats, do not edit.
//
// `include inside a module body. REG_<NAME> is a byte offset; a field is
// REG_<NAME>_<FIELD>_LSB +: _W, and _RST is its reset value where that is a constant.

localparam integer REG_ADDR_W = 12;
localparam integer REG_COLOR_BASE = 128;
localparam integer REG_COLOR_STRIDE = 16;
localparam integer REG_MAX_COLORS = 8;
localparam integer REG_IRQ_CAUSES = 7;
localparam integer REG_MODE_HOVER = 0;
localparam integer REG_MODE_TARGET = 1;
localparam integer REG_MODE_BOTH = 2;
localparam integer REG_SOURCE_RGB565 = 0;
localparam integer REG_SOURCE_SENSOR = 1;

// ID (RO): identification
localparam integer REG_ID = 'h0;
localparam integer REG_ID_ID_LSB = 0;
localparam integer REG_ID_ID_W = 32;
localparam [31:0] REG_ID_ID_RST = 32'd1212501065;

// VERSION (RO): register-map version
localparam integer REG_VERSION = 'h4;
localparam integer REG_VERSION_PATCH_LSB = 0;
localparam integer REG_VERSION_PATCH_W = 16;
localparam [15:0] REG_VERSION_PATCH_RST = 16'd0;
localparam integer REG_VERSION_MINOR_LSB = 16;
localparam integer REG_VERSION_MINOR_W = 8;
localparam [7:0] REG_VERSION_MINOR_RST = 8'd3;
localparam integer REG_VERSION_MAJOR_LSB = 24;
localparam integer REG_VERSION_MAJOR_W = 8;
localparam [7:0] REG_VERSION_MAJOR_RST = 8'd1;

// BUILD (RO): build parameters
localparam integer REG_BUILD = 'h8;
localparam integer REG_BUILD_PES_LSB = 0;
localparam integer REG_BUILD_PES_W = 4;
localparam integer REG_BUILD_COLORS_LSB = 4;
localparam integer REG_BUILD_COLORS_W = 4;
localparam integer REG_BUILD_PQ_N_LSB = 8;
localparam integer REG_BUILD_PQ_N_W = 8;
localparam integer REG_BUILD_SRAM_LAT_LSB = 16;
localparam integer REG_BUILD_SRAM_LAT_W = 4;
localparam integer REG_BUILD_CAMERA_LSB = 20;
localparam integer REG_BUILD_CAMERA_W = 1;

// MAX_SIZE (RO): largest frame the build takes
localparam integer REG_MAX_SIZE = 'hc;
localparam integer REG_MAX_SIZE_MAX_W_LSB = 0;
localparam integer REG_MAX_SIZE_MAX_W_W = 11;
localparam integer REG_MAX_SIZE_MAX_H_LSB = 16;
localparam integer REG_MAX_SIZE_MAX_H_W = 10;

// CONTROL (RW): core enables, mode, soft reset; enables and mode are sampled with each frame's first pixel
localparam integer REG_CONTROL = 'h10;
localparam integer REG_CONTROL_HARRIS_EN_LSB = 0;
localparam integer REG_CONTROL_HARRIS_EN_W = 1;
localparam [0:0] REG_CONTROL_HARRIS_EN_RST = 1'd1;
localparam integer REG_CONTROL_TM_EN_LSB = 1;
localparam integer REG_CONTROL_TM_EN_W = 1;
localparam [0:0] REG_CONTROL_TM_EN_RST = 1'd1;
localparam integer REG_CONTROL_PQ_EN_LSB = 2;
localparam integer REG_CONTROL_PQ_EN_W = 1;
localparam [0:0] REG_CONTROL_PQ_EN_RST = 1'd0;
localparam integer REG_CONTROL_COLOR_EN_LSB = 3;
localparam integer REG_CONTROL_COLOR_EN_W = 1;
localparam [0:0] REG_CONTROL_COLOR_EN_RST = 1'd1;
localparam integer REG_CONTROL_MASK_EN_LSB = 4;
localparam integer REG_CONTROL_MASK_EN_W = 1;
localparam [0:0] REG_CONTROL_MASK_EN_RST = 1'd0;
localparam integer REG_CONTROL_MODE_LSB = 8;
localparam integer REG_CONTROL_MODE_W = 2;
localparam [1:0] REG_CONTROL_MODE_RST = 2'd2;
localparam integer REG_CONTROL_SOFT_RESET_LSB = 31;
localparam integer REG_CONTROL_SOFT_RESET_W = 1;
localparam [0:0] REG_CONTROL_SOFT_RESET_RST = 1'd0;

// STATUS (RO): what is in progress
localparam integer REG_STATUS = 'h14;
localparam integer REG_STATUS_CAM_ACTIVE_LSB = 0;
localparam integer REG_STATUS_CAM_ACTIVE_W = 1;
localparam [0:0] REG_STATUS_CAM_ACTIVE_RST = 1'd0;
localparam integer REG_STATUS_UART_BUSY_LSB = 1;
localparam integer REG_STATUS_UART_BUSY_W = 1;
localparam [0:0] REG_STATUS_UART_BUSY_RST = 1'd0;

// FRAME_WIDTH (RW): frame size
localparam integer REG_FRAME_WIDTH = 'h18;
localparam integer REG_FRAME_WIDTH_WIDTH_LSB = 0;
localparam integer REG_FRAME_WIDTH_WIDTH_W = 11;

// FRAME_HEIGHT (RW): frame size
localparam integer REG_FRAME_HEIGHT = 'h1c;
localparam integer REG_FRAME_HEIGHT_HEIGHT_LSB = 0;
localparam integer REG_FRAME_HEIGHT_HEIGHT_W = 10;

// IRQ_STATUS (W1C): interrupt causes, set by the event whether enabled or not
localparam integer REG_IRQ_STATUS = 'h20;
localparam integer REG_IRQ_STATUS_FRAME_DONE_LSB = 0;
localparam integer REG_IRQ_STATUS_FRAME_DONE_W = 1;
localparam [0:0] REG_IRQ_STATUS_FRAME_DONE_RST = 1'd0;
localparam integer REG_IRQ_STATUS_FEATURES_DONE_LSB = 1;
localparam integer REG_IRQ_STATUS_FEATURES_DONE_W = 1;
localparam [0:0] REG_IRQ_STATUS_FEATURES_DONE_RST = 1'd0;
localparam integer REG_IRQ_STATUS_PAIRS_DONE_LSB = 2;
localparam integer REG_IRQ_STATUS_PAIRS_DONE_W = 1;
localparam [0:0] REG_IRQ_STATUS_PAIRS_DONE_RST = 1'd0;
localparam integer REG_IRQ_STATUS_LIST_READY_LSB = 3;
localparam integer REG_IRQ_STATUS_LIST_READY_W = 1;
localparam [0:0] REG_IRQ_STATUS_LIST_READY_RST = 1'd0;
localparam integer REG_IRQ_STATUS_STREAKS_READY_LSB = 4;
localparam integer REG_IRQ_STATUS_STREAKS_READY_W = 1;
localparam [0:0] REG_IRQ_STATUS_STREAKS_READY_RST = 1'd0;
localparam integer REG_IRQ_STATUS_ERROR_LSB = 5;
localparam integer REG_IRQ_STATUS_ERROR_W = 1;
localparam [0:0] REG_IRQ_STATUS_ERROR_RST = 1'd0;
localparam integer REG_IRQ_STATUS_MASK_READY_LSB = 6;
localparam integer REG_IRQ_STATUS_MASK_READY_W = 1;
localparam [0:0] REG_IRQ_STATUS_MASK_READY_RST = 1'd0;

// IRQ_ENABLE (RW): irq_o is the OR of IRQ_STATUS AND IRQ_ENABLE
localparam integer REG_IRQ_ENABLE = 'h24;
localparam integer REG_IRQ_ENABLE_FRAME_DONE_LSB = 0;
localparam integer REG_IRQ_ENABLE_FRAME_DONE_W = 1;
localparam [0:0] REG_IRQ_ENABLE_FRAME_DONE_RST = 1'd0;
localparam integer REG_IRQ_ENABLE_FEATURES_DONE_LSB = 1;
localparam integer REG_IRQ_ENABLE_FEATURES_DONE_W = 1;
localparam [0:0] REG_IRQ_ENABLE_FEATURES_DONE_RST = 1'd0;
localparam integer REG_IRQ_ENABLE_PAIRS_DONE_LSB = 2;
localparam integer REG_IRQ_ENABLE_PAIRS_DONE_W = 1;
localparam [0:0] REG_IRQ_ENABLE_PAIRS_DONE_RST = 1'd0;
localparam integer REG_IRQ_ENABLE_LIST_READY_LSB = 3;
localparam integer REG_IRQ_ENABLE_LIST_READY_W = 1;
localparam [0:0] REG_IRQ_ENABLE_LIST_READY_RST = 1'd0;
localparam integer REG_IRQ_ENABLE_STREAKS_READY_LSB = 4;
localparam integer REG_IRQ_ENABLE_STREAKS_READY_W = 1;
localparam [0:0] REG_IRQ_ENABLE_STREAKS_READY_RST = 1'd0;
localparam integer REG_IRQ_ENABLE_ERROR_LSB = 5;
localparam integer REG_IRQ_ENABLE_ERROR_W = 1;
localparam [0:0] REG_IRQ_ENABLE_ERROR_RST = 1'd0;
localparam integer REG_IRQ_ENABLE_MASK_READY_LSB = 6;
localparam integer REG_IRQ_ENABLE_MASK_READY_W = 1;
localparam [0:0] REG_IRQ_ENABLE_MASK_READY_RST = 1'd0;

// HARRIS_THRESHOLD (RW): Harris threshold_i
localparam integer REG_HARRIS_THRESHOLD = 'h30;
localparam integer REG_HARRIS_THRESHOLD_THRESHOLD_LSB = 0;
localparam integer REG_HARRIS_THRESHOLD_THRESHOLD_W = 13;
localparam [12:0] REG_HARRIS_THRESHOLD_THRESHOLD_RST = 13'd0;

// HARRIS_NMS (RW): Harris nms_en_i
localparam integer REG_HARRIS_NMS = 'h34;
localparam integer REG_HARRIS_NMS_NMS_LSB = 0;
localparam integer REG_HARRIS_NMS_NMS_W = 1;
localparam [0:0] REG_HARRIS_NMS_NMS_RST = 1'd1;

// HARRIS_FEATURES (RO): Harris end-of-frame count
localparam integer REG_HARRIS_FEATURES = 'h38;
localparam integer REG_HARRIS_FEATURES_COUNT_LSB = 0;
localparam integer REG_HARRIS_FEATURES_COUNT_W = 19;
localparam [18:0] REG_HARRIS_FEATURES_COUNT_RST = 19'd0;

// PQ_MIN_DIST (RW): priority queue D
localparam integer REG_PQ_MIN_DIST = 'h40;
localparam integer REG_PQ_MIN_DIST_MIN_DIST_LSB = 0;
localparam integer REG_PQ_MIN_DIST_MIN_DIST_W = 11;
localparam [10:0] REG_PQ_MIN_DIST_MIN_DIST_RST = 11'd12;

// TM_SEARCH_DX (RW): the dispatcher's search-address register, x
localparam integer REG_TM_SEARCH_DX = 'h50;
localparam integer REG_TM_SEARCH_DX_DX_LSB = 0;
localparam integer REG_TM_SEARCH_DX_DX_W = 11;
localparam [10:0] REG_TM_SEARCH_DX_DX_RST = 11'd0;

// TM_SEARCH_DY (RW): the dispatcher's search-address register, y
localparam integer REG_TM_SEARCH_DY = 'h54;
localparam integer REG_TM_SEARCH_DY_DY_LSB = 0;
localparam integer REG_TM_SEARCH_DY_DY_W = 10;
localparam [9:0] REG_TM_SEARCH_DY_DY_RST = 10'd0;

// PAIRS_COUNT (RO): last pair list
localparam integer REG_PAIRS_COUNT = 'h58;
localparam integer REG_PAIRS_COUNT_COUNT_LSB = 0;
localparam integer REG_PAIRS_COUNT_COUNT_W = 19;
localparam [18:0] REG_PAIRS_COUNT_COUNT_RST = 19'd0;

// PAIRS_DROPPED (RO): last pair list
localparam integer REG_PAIRS_DROPPED = 'h5c;
localparam integer REG_PAIRS_DROPPED_COUNT_LSB = 0;
localparam integer REG_PAIRS_DROPPED_COUNT_W = 19;
localparam [18:0] REG_PAIRS_DROPPED_COUNT_RST = 19'd0;

// PAIRS_ADDR (RO): last pair list
localparam integer REG_PAIRS_ADDR = 'h60;
localparam integer REG_PAIRS_ADDR_ADDR_LSB = 0;
localparam integer REG_PAIRS_ADDR_ADDR_W = 20;
localparam [19:0] REG_PAIRS_ADDR_ADDR_RST = 20'd0;

// PAIRS_LOST (RO): last pair list
localparam integer REG_PAIRS_LOST = 'h64;
localparam integer REG_PAIRS_LOST_COUNT_LSB = 0;
localparam integer REG_PAIRS_LOST_COUNT_W = 19;
localparam [18:0] REG_PAIRS_LOST_COUNT_RST = 19'd0;

// PAIRS_FRAME (RO): last pair list
localparam integer REG_PAIRS_FRAME = 'h68;
localparam integer REG_PAIRS_FRAME_LISTS_LSB = 0;
localparam integer REG_PAIRS_FRAME_LISTS_W = 32;
localparam [31:0] REG_PAIRS_FRAME_LISTS_RST = 32'd0;

// TM_PRED_A (RW): per-feature search prediction: each feature's offset adds (A x - B y) / 2^16
localparam integer REG_TM_PRED_A = 'h6c;
localparam integer REG_TM_PRED_A_A_LSB = 0;
localparam integer REG_TM_PRED_A_A_W = 16;
localparam [15:0] REG_TM_PRED_A_A_RST = 16'd0;

// TM_PRED_B (RW): per-feature search prediction: each feature's offset adds (B x + A y) / 2^16
localparam integer REG_TM_PRED_B = 'h70;
localparam integer REG_TM_PRED_B_B_LSB = 0;
localparam integer REG_TM_PRED_B_B_W = 16;
localparam [15:0] REG_TM_PRED_B_B_RST = 16'd0;

// MASK_ADDR (RO): last color mask
localparam integer REG_MASK_ADDR = 'h74;
localparam integer REG_MASK_ADDR_ADDR_LSB = 0;
localparam integer REG_MASK_ADDR_ADDR_W = 20;
localparam [19:0] REG_MASK_ADDR_ADDR_RST = 20'd0;

// COLOR0_H (RW): color box: hue and enable
localparam integer REG_COLOR_H = 'h80;
localparam integer REG_COLOR_H_H_LO_LSB = 0;
localparam integer REG_COLOR_H_H_LO_W = 8;
localparam [7:0] REG_COLOR_H_H_LO_RST = 8'd0;
localparam integer REG_COLOR_H_H_HI_LSB = 8;
localparam integer REG_COLOR_H_H_HI_W = 8;
localparam [7:0] REG_COLOR_H_H_HI_RST = 8'd179;
localparam integer REG_COLOR_H_EN_LSB = 31;
localparam integer REG_COLOR_H_EN_W = 1;
localparam [0:0] REG_COLOR_H_EN_RST = 1'd0;

// COLOR0_S (RW): color box: saturation
localparam integer REG_COLOR_S = 'h84;
localparam integer REG_COLOR_S_S_LO_LSB = 0;
localparam integer REG_COLOR_S_S_LO_W = 8;
localparam [7:0] REG_COLOR_S_S_LO_RST = 8'd0;
localparam integer REG_COLOR_S_S_HI_LSB = 8;
localparam integer REG_COLOR_S_S_HI_W = 8;
localparam [7:0] REG_COLOR_S_S_HI_RST = 8'd255;

// COLOR0_V (RW): color box: value
localparam integer REG_COLOR_V = 'h88;
localparam integer REG_COLOR_V_V_LO_LSB = 0;
localparam integer REG_COLOR_V_V_LO_W = 8;
localparam [7:0] REG_COLOR_V_V_LO_RST = 8'd0;
localparam integer REG_COLOR_V_V_HI_LSB = 8;
localparam integer REG_COLOR_V_V_HI_W = 8;
localparam [7:0] REG_COLOR_V_V_HI_RST = 8'd255;

// ERR_HARRIS (RO): Harris frame_err_o
localparam integer REG_ERR_HARRIS = 'h100;
localparam integer REG_ERR_HARRIS_FRAME_LSB = 0;
localparam integer REG_ERR_HARRIS_FRAME_W = 5;
localparam [4:0] REG_ERR_HARRIS_FRAME_RST = 5'd0;

// ERR_TM (RO): template matcher errors
localparam integer REG_ERR_TM = 'h104;
localparam integer REG_ERR_TM_FRAME_LSB = 0;
localparam integer REG_ERR_TM_FRAME_W = 5;
localparam [4:0] REG_ERR_TM_FRAME_RST = 5'd0;
localparam integer REG_ERR_TM_MARKER_LOST_LSB = 5;
localparam integer REG_ERR_TM_MARKER_LOST_W = 1;
localparam [0:0] REG_ERR_TM_MARKER_LOST_RST = 1'd0;

// ERR_STREAK (RO): streak finder frame_err_o
localparam integer REG_ERR_STREAK = 'h108;
localparam integer REG_ERR_STREAK_FRAME_LSB = 0;
localparam integer REG_ERR_STREAK_FRAME_W = 5;
localparam [4:0] REG_ERR_STREAK_FRAME_RST = 5'd0;

// ERR_PQ (RO): priority queue frame_err_o
localparam integer REG_ERR_PQ = 'h10c;
localparam integer REG_ERR_PQ_FRAME_LSB = 0;
localparam integer REG_ERR_PQ_FRAME_W = 3;
localparam [2:0] REG_ERR_PQ_FRAME_RST = 3'd0;

// ERR_CLEAR (WO): err_clear_i pulses
localparam integer REG_ERR_CLEAR = 'h110;
localparam integer REG_ERR_CLEAR_HARRIS_LSB = 0;
localparam integer REG_ERR_CLEAR_HARRIS_W = 1;
localparam [0:0] REG_ERR_CLEAR_HARRIS_RST = 1'd0;
localparam integer REG_ERR_CLEAR_TM_LSB = 1;
localparam integer REG_ERR_CLEAR_TM_W = 1;
localparam [0:0] REG_ERR_CLEAR_TM_RST = 1'd0;
localparam integer REG_ERR_CLEAR_STREAK_LSB = 2;
localparam integer REG_ERR_CLEAR_STREAK_W = 1;
localparam [0:0] REG_ERR_CLEAR_STREAK_RST = 1'd0;
localparam integer REG_ERR_CLEAR_PQ_LSB = 3;
localparam integer REG_ERR_CLEAR_PQ_W = 1;
localparam [0:0] REG_ERR_CLEAR_PQ_RST = 1'd0;
localparam integer REG_ERR_CLEAR_TOP_LSB = 4;
localparam integer REG_ERR_CLEAR_TOP_W = 1;
localparam [0:0] REG_ERR_CLEAR_TOP_RST = 1'd0;
localparam integer REG_ERR_CLEAR_CAM_LSB = 5;
localparam integer REG_ERR_CLEAR_CAM_W = 1;
localparam [0:0] REG_ERR_CLEAR_CAM_RST = 1'd0;

// ERR_TOP (RO): the top's own sticky errors: camera stream, lost lists, lost UART bytes
localparam integer REG_ERR_TOP = 'h114;
localparam integer REG_ERR_TOP_CAMERA_LSB = 0;
localparam integer REG_ERR_TOP_CAMERA_W = 5;
localparam [4:0] REG_ERR_TOP_CAMERA_RST = 5'd0;
localparam integer REG_ERR_TOP_LIST_LOST_LSB = 8;
localparam integer REG_ERR_TOP_LIST_LOST_W = 1;
localparam [0:0] REG_ERR_TOP_LIST_LOST_RST = 1'd0;
localparam integer REG_ERR_TOP_UART_LOST_LSB = 9;
localparam integer REG_ERR_TOP_UART_LOST_W = 1;
localparam [0:0] REG_ERR_TOP_UART_LOST_RST = 1'd0;
localparam integer REG_ERR_TOP_STREAK_LOST_LSB = 10;
localparam integer REG_ERR_TOP_STREAK_LOST_W = 1;
localparam [0:0] REG_ERR_TOP_STREAK_LOST_RST = 1'd0;

// CNT_FRAMES (RO): camera frames taken
localparam integer REG_CNT_FRAMES = 'h120;
localparam integer REG_CNT_FRAMES_COUNT_LSB = 0;
localparam integer REG_CNT_FRAMES_COUNT_W = 32;
localparam [31:0] REG_CNT_FRAMES_COUNT_RST = 32'd0;

// CNT_FEATURES (RO): Harris features
localparam integer REG_CNT_FEATURES = 'h124;
localparam integer REG_CNT_FEATURES_COUNT_LSB = 0;
localparam integer REG_CNT_FEATURES_COUNT_W = 32;
localparam [31:0] REG_CNT_FEATURES_COUNT_RST = 32'd0;

// CNT_PAIRS (RO): pairs written to SRAM
localparam integer REG_CNT_PAIRS = 'h128;
localparam integer REG_CNT_PAIRS_COUNT_LSB = 0;
localparam integer REG_CNT_PAIRS_COUNT_W = 32;
localparam [31:0] REG_CNT_PAIRS_COUNT_RST = 32'd0;

// CNT_TM_DROPPED (RO): features the matcher dropped (geometry)
localparam integer REG_CNT_TM_DROPPED = 'h12c;
localparam integer REG_CNT_TM_DROPPED_COUNT_LSB = 0;
localparam integer REG_CNT_TM_DROPPED_COUNT_W = 32;
localparam [31:0] REG_CNT_TM_DROPPED_COUNT_RST = 32'd0;

// CNT_TM_OVERFLOW (RO): features lost to the matcher's full FIFO
localparam integer REG_CNT_TM_OVERFLOW = 'h130;
localparam integer REG_CNT_TM_OVERFLOW_COUNT_LSB = 0;
localparam integer REG_CNT_TM_OVERFLOW_COUNT_W = 24;
localparam [23:0] REG_CNT_TM_OVERFLOW_COUNT_RST = 24'd0;

// CNT_STREAKS (RO): streak records into STREAK_DATA
localparam integer REG_CNT_STREAKS = 'h134;
localparam integer REG_CNT_STREAKS_COUNT_LSB = 0;
localparam integer REG_CNT_STREAKS_COUNT_W = 32;
localparam [31:0] REG_CNT_STREAKS_COUNT_RST = 32'd0;

// CNT_STREAK_DROPPED (RO): streak words lost to full FIFOs: the color path's and STREAK_DATA's
localparam integer REG_CNT_STREAK_DROPPED = 'h138;
localparam integer REG_CNT_STREAK_DROPPED_COUNT_LSB = 0;
localparam integer REG_CNT_STREAK_DROPPED_COUNT_W = 24;
localparam [23:0] REG_CNT_STREAK_DROPPED_COUNT_RST = 24'd0;

// CNT_CAM_STALL (RO): cycles the camera offered a pixel the top could not take
localparam integer REG_CNT_CAM_STALL = 'h13c;
localparam integer REG_CNT_CAM_STALL_COUNT_LSB = 0;
localparam integer REG_CNT_CAM_STALL_COUNT_W = 32;
localparam [31:0] REG_CNT_CAM_STALL_COUNT_RST = 32'd0;

// CNT_CLEAR (WO): counter reset
localparam integer REG_CNT_CLEAR = 'h140;
localparam integer REG_CNT_CLEAR_ALL_LSB = 0;
localparam integer REG_CNT_CLEAR_ALL_W = 1;
localparam [0:0] REG_CNT_CLEAR_ALL_RST = 1'd0;

// CNT_LIST_LOST (RO): priority-queue lists dropped: LIST_DATA had no room for a whole list
localparam integer REG_CNT_LIST_LOST = 'h144;
localparam integer REG_CNT_LIST_LOST_COUNT_LSB = 0;
localparam integer REG_CNT_LIST_LOST_COUNT_W = 32;
localparam [31:0] REG_CNT_LIST_LOST_COUNT_RST = 32'd0;

// CNT_CAM_ERRORS (RO): camera beats that broke a framing rule (ERR_TOP.CAMERA)
localparam integer REG_CNT_CAM_ERRORS = 'h148;
localparam integer REG_CNT_CAM_ERRORS_COUNT_LSB = 0;
localparam integer REG_CNT_CAM_ERRORS_COUNT_W = 32;
localparam [31:0] REG_CNT_CAM_ERRORS_COUNT_RST = 32'd0;

// CNT_UART_LOST (RO): UART_TX writes lost to a full byte queue
localparam integer REG_CNT_UART_LOST = 'h14c;
localparam integer REG_CNT_UART_LOST_COUNT_LSB = 0;
localparam integer REG_CNT_UART_LOST_COUNT_W = 32;
localparam [31:0] REG_CNT_UART_LOST_COUNT_RST = 32'd0;

// CNT_MASK_DROPPED (RO): color-mask words lost
localparam integer REG_CNT_MASK_DROPPED = 'h150;
localparam integer REG_CNT_MASK_DROPPED_COUNT_LSB = 0;
localparam integer REG_CNT_MASK_DROPPED_COUNT_W = 32;
localparam [31:0] REG_CNT_MASK_DROPPED_COUNT_RST = 32'd0;

// LIST_DATA (RO, pop): priority-queue lists
localparam integer REG_LIST_DATA = 'h180;
localparam integer REG_LIST_DATA_WORD_LSB = 0;
localparam integer REG_LIST_DATA_WORD_W = 32;
localparam [31:0] REG_LIST_DATA_WORD_RST = 32'd0;

// LIST_LEVEL (RO): priority-queue lists
localparam integer REG_LIST_LEVEL = 'h184;
localparam integer REG_LIST_LEVEL_LEVEL_LSB = 0;
localparam integer REG_LIST_LEVEL_LEVEL_W = 8;
localparam [7:0] REG_LIST_LEVEL_LEVEL_RST = 8'd0;

// STREAK_DATA (RO, pop): streak records
localparam integer REG_STREAK_DATA = 'h190;
localparam integer REG_STREAK_DATA_RECORD_LSB = 0;
localparam integer REG_STREAK_DATA_RECORD_W = 32;
localparam [31:0] REG_STREAK_DATA_RECORD_RST = 32'd0;

// STREAK_END (RO, pop): frame ends of the streak finder
localparam integer REG_STREAK_END = 'h194;
localparam integer REG_STREAK_END_COUNT_LSB = 0;
localparam integer REG_STREAK_END_COUNT_W = 24;
localparam [23:0] REG_STREAK_END_COUNT_RST = 24'd0;
localparam integer REG_STREAK_END_DROPPED_LSB = 31;
localparam integer REG_STREAK_END_DROPPED_W = 1;
localparam [0:0] REG_STREAK_END_DROPPED_RST = 1'd0;

// STREAK_END_WORDS (RO): records per frame
localparam integer REG_STREAK_END_WORDS = 'h198;
localparam integer REG_STREAK_END_WORDS_WORDS_LSB = 0;
localparam integer REG_STREAK_END_WORDS_WORDS_W = 16;
localparam [15:0] REG_STREAK_END_WORDS_WORDS_RST = 16'd0;

// STREAK_LEVEL (RO): streak FIFOs
localparam integer REG_STREAK_LEVEL = 'h19c;
localparam integer REG_STREAK_LEVEL_RECORDS_LSB = 0;
localparam integer REG_STREAK_LEVEL_RECORDS_W = 16;
localparam [15:0] REG_STREAK_LEVEL_RECORDS_RST = 16'd0;
localparam integer REG_STREAK_LEVEL_ENDS_LSB = 16;
localparam integer REG_STREAK_LEVEL_ENDS_W = 8;
localparam [7:0] REG_STREAK_LEVEL_ENDS_RST = 8'd0;

// UART_TX (WO): autopilot link
localparam integer REG_UART_TX = 'h1a0;
localparam integer REG_UART_TX_BYTE_LSB = 0;
localparam integer REG_UART_TX_BYTE_W = 8;
localparam [7:0] REG_UART_TX_BYTE_RST = 8'd0;

// UART_STATUS (RO): autopilot link
localparam integer REG_UART_STATUS = 'h1a4;
localparam integer REG_UART_STATUS_LEVEL_LSB = 0;
localparam integer REG_UART_STATUS_LEVEL_W = 6;
localparam [5:0] REG_UART_STATUS_LEVEL_RST = 6'd0;
localparam integer REG_UART_STATUS_FULL_LSB = 8;
localparam integer REG_UART_STATUS_FULL_W = 1;
localparam [0:0] REG_UART_STATUS_FULL_RST = 1'd0;
localparam integer REG_UART_STATUS_BUSY_LSB = 9;
localparam integer REG_UART_STATUS_BUSY_W = 1;
localparam [0:0] REG_UART_STATUS_BUSY_RST = 1'd0;

// UART_DIV (RW): autopilot link baud rate
localparam integer REG_UART_DIV = 'h1a8;
localparam integer REG_UART_DIV_DIV_LSB = 0;
localparam integer REG_UART_DIV_DIV_W = 16;
localparam [15:0] REG_UART_DIV_DIV_RST = 16'd868;

// CAM_CONTROL (RW): camera source and Bayer pattern; sampled at FRAME_VALID's rise (pattern) and used between frames (source)
localparam integer REG_CAM_CONTROL = 'h1b0;
localparam integer REG_CAM_CONTROL_SOURCE_LSB = 0;
localparam integer REG_CAM_CONTROL_SOURCE_W = 1;
localparam [0:0] REG_CAM_CONTROL_SOURCE_RST = 1'd0;
localparam integer REG_CAM_CONTROL_PATTERN_LSB = 8;
localparam integer REG_CAM_CONTROL_PATTERN_W = 2;
localparam [1:0] REG_CAM_CONTROL_PATTERN_RST = 2'd0;

// CAM_GAIN_R (RW): camera_balance gain_r_i, sampled with a frame's first pixel
localparam integer REG_CAM_GAIN_R = 'h1b4;
localparam integer REG_CAM_GAIN_R_GAIN_LSB = 0;
localparam integer REG_CAM_GAIN_R_GAIN_W = 12;
localparam [11:0] REG_CAM_GAIN_R_GAIN_RST = 12'd256;

// CAM_GAIN_G (RW): camera_balance gain_g_i
localparam integer REG_CAM_GAIN_G = 'h1b8;
localparam integer REG_CAM_GAIN_G_GAIN_LSB = 0;
localparam integer REG_CAM_GAIN_G_GAIN_W = 12;
localparam [11:0] REG_CAM_GAIN_G_GAIN_RST = 12'd256;

// CAM_GAIN_B (RW): camera_balance gain_b_i
localparam integer REG_CAM_GAIN_B = 'h1bc;
localparam integer REG_CAM_GAIN_B_GAIN_LSB = 0;
localparam integer REG_CAM_GAIN_B_GAIN_W = 12;
localparam [11:0] REG_CAM_GAIN_B_GAIN_RST = 12'd256;

// ERR_CAM (RO): camera front end errors (docs/camera.md section 2.2)
localparam integer REG_ERR_CAM = 'h1c0;
localparam integer REG_ERR_CAM_SENSOR_LSB = 0;
localparam integer REG_ERR_CAM_SENSOR_W = 5;
localparam [4:0] REG_ERR_CAM_SENSOR_RST = 5'd0;
localparam integer REG_ERR_CAM_OVERFLOW_LSB = 5;
localparam integer REG_ERR_CAM_OVERFLOW_W = 1;
localparam [0:0] REG_ERR_CAM_OVERFLOW_RST = 1'd0;
localparam integer REG_ERR_CAM_DEMOSAIC_LSB = 8;
localparam integer REG_ERR_CAM_DEMOSAIC_W = 5;
localparam [4:0] REG_ERR_CAM_DEMOSAIC_RST = 5'd0;

// CAM_SIZE (RO): the size the sensor really sent (docs/camera.md section 2.3)
localparam integer REG_CAM_SIZE = 'h1c4;
localparam integer REG_CAM_SIZE_W_LSB = 0;
localparam integer REG_CAM_SIZE_W_W = 11;
localparam [10:0] REG_CAM_SIZE_W_RST = 11'd0;
localparam integer REG_CAM_SIZE_H_LSB = 16;
localparam integer REG_CAM_SIZE_H_W = 10;
localparam [9:0] REG_CAM_SIZE_H_RST = 10'd0;

// CAM_FRAMES (RO): sensor frames
localparam integer REG_CAM_FRAMES = 'h1c8;
localparam integer REG_CAM_FRAMES_COUNT_LSB = 0;
localparam integer REG_CAM_FRAMES_COUNT_W = 16;
localparam [15:0] REG_CAM_FRAMES_COUNT_RST = 16'd0;

// CAM_BAD (RO): sensor faults; cleared by ERR_CLEAR.CAM
localparam integer REG_CAM_BAD = 'h1cc;
localparam integer REG_CAM_BAD_FRAMES_LSB = 0;
localparam integer REG_CAM_BAD_FRAMES_W = 16;
localparam [15:0] REG_CAM_BAD_FRAMES_RST = 16'd0;
localparam integer REG_CAM_BAD_LINES_LSB = 16;
localparam integer REG_CAM_BAD_LINES_W = 16;
localparam [15:0] REG_CAM_BAD_LINES_RST = 16'd0;

// SRAM map (docs/system.md): the image ring and the pair-list banks.
localparam integer SRAM_ADDR_W = 20;
localparam integer SRAM_RING_SLOTS_LOG2 = 2;
localparam integer SRAM_PAIR_BANK0 = 524288;
localparam integer SRAM_PAIR_BANK_WORDS = 65536;
localparam integer SRAM_PAIR_WORDS = 6;
localparam integer SRAM_PAIRS_PER_BANK = 10922;
localparam integer SRAM_MASK_BANK0 = 655360;
localparam integer SRAM_MASK_BANK_WORDS = 131072;
localparam integer SRAM_ROW_WORDS = 256;
