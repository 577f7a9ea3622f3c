// SPDX-License-Identifier: Apache-2.0
// Word formats that cross a core boundary, as localparams: generated from formats/ by helios_gen_formats, do not edit.
//
// `include inside a module body (no include guard: each module needs its own copy).
// A field NAME is word[NAME_LSB +: NAME_W]; a word NAME has NAME_W bits; a constant NAME is a code.

// frame_err_o of every raster framer: sticky stream-error flags; overflow_count_o of every core that drops words (docs/framing.md)
localparam integer FRAME_ERR_W = 5;
localparam integer FRAME_ERR_SOF_EARLY_LSB = 0;
localparam integer FRAME_ERR_SOF_EARLY_W = 1;
localparam integer FRAME_ERR_EOL_EARLY_LSB = 1;
localparam integer FRAME_ERR_EOL_EARLY_W = 1;
localparam integer FRAME_ERR_EOL_LATE_LSB = 2;
localparam integer FRAME_ERR_EOL_LATE_W = 1;
localparam integer FRAME_ERR_SOF_LATE_LSB = 3;
localparam integer FRAME_ERR_SOF_LATE_W = 1;
localparam integer FRAME_ERR_SIZE_LSB = 4;
localparam integer FRAME_ERR_SIZE_W = 1;
localparam integer OVERFLOW_COUNT_W = 24;

// harris_core m_axis_feat: {strength, x, y}, then the marker {0, count} (docs/harris.md section 2); m_axis_strength: {0, strength}
localparam integer HARRIS_FEAT_W = 32;
localparam integer HARRIS_FEAT_Y_LSB = 0;
localparam integer HARRIS_FEAT_Y_W = 9;
localparam integer HARRIS_FEAT_X_LSB = 9;
localparam integer HARRIS_FEAT_X_W = 10;
localparam integer HARRIS_FEAT_S_LSB = 19;
localparam integer HARRIS_FEAT_S_W = 13;
localparam integer HARRIS_MARKER_COUNT_LSB = 0;
localparam integer HARRIS_MARKER_COUNT_W = 19;
localparam integer HARRIS_STRENGTH_W = 16;
localparam integer HARRIS_STRENGTH_S_LSB = 0;
localparam integer HARRIS_STRENGTH_S_W = 13;

// Inside harris_core: the tag of every pipeline item {in_image, y, x}
localparam integer HARRIS_TAG_W = 21;
localparam integer HARRIS_TAG_X_LSB = 0;
localparam integer HARRIS_TAG_X_W = 10;
localparam integer HARRIS_TAG_Y_LSB = 10;
localparam integer HARRIS_TAG_Y_W = 10;
localparam integer HARRIS_TAG_IN_LSB = 20;
localparam integer HARRIS_TAG_IN_W = 1;

// tm_core m_axis_pair: three 64-bit beats per pair, then the marker (docs/tm.md section 3)
localparam integer TM_BEAT_W = 64;
localparam integer TM_PAIR_NBRV_LSB = 0;
localparam integer TM_PAIR_NBRV_W = 4;
localparam integer TM_PAIR_SSD_LSB = 4;
localparam integer TM_PAIR_SSD_W = 22;
localparam integer TM_PAIR_Y2_LSB = 26;
localparam integer TM_PAIR_Y2_W = 9;
localparam integer TM_PAIR_X2_LSB = 35;
localparam integer TM_PAIR_X2_W = 10;
localparam integer TM_PAIR_Y_LSB = 45;
localparam integer TM_PAIR_Y_W = 9;
localparam integer TM_PAIR_X_LSB = 54;
localparam integer TM_PAIR_X_W = 10;
localparam integer TM_PAIR_NBR_LO_LSB = 0;
localparam integer TM_PAIR_NBR_LO_W = 22;
localparam integer TM_PAIR_NBR_HI_LSB = 22;
localparam integer TM_PAIR_NBR_HI_W = 22;
localparam integer TM_MARKER_PAIRS_LSB = 0;
localparam integer TM_MARKER_PAIRS_W = 19;
localparam integer TM_MARKER_DROPPED_LSB = 19;
localparam integer TM_MARKER_DROPPED_W = 19;

// Inside tm_core: a PE's result bus and the job tag it carries (docs/tm.md section 5)
localparam integer TM_PE_RES_W = 163;
localparam integer TM_PE_RES_META_LSB = 0;
localparam integer TM_PE_RES_META_W = 38;
localparam integer TM_PE_RES_NBRV_LSB = 38;
localparam integer TM_PE_RES_NBRV_W = 4;
localparam integer TM_PE_RES_NBR_LSB = 42;
localparam integer TM_PE_RES_NBR_W = 88;
localparam integer TM_PE_RES_SSD_LSB = 130;
localparam integer TM_PE_RES_SSD_W = 22;
localparam integer TM_PE_RES_V_LSB = 152;
localparam integer TM_PE_RES_V_W = 5;
localparam integer TM_PE_RES_U_LSB = 157;
localparam integer TM_PE_RES_U_W = 6;
localparam integer TM_PE_NBR_DOWN_LSB = 0;
localparam integer TM_PE_NBR_DOWN_W = 22;
localparam integer TM_PE_NBR_UP_LSB = 22;
localparam integer TM_PE_NBR_UP_W = 22;
localparam integer TM_PE_NBR_RIGHT_LSB = 44;
localparam integer TM_PE_NBR_RIGHT_W = 22;
localparam integer TM_PE_NBR_LEFT_LSB = 66;
localparam integer TM_PE_NBR_LEFT_W = 22;
localparam integer TM_PE_META_W = 38;
localparam integer TM_PE_META_BY_LSB = 0;
localparam integer TM_PE_META_BY_W = 9;
localparam integer TM_PE_META_BX_LSB = 9;
localparam integer TM_PE_META_BX_W = 10;
localparam integer TM_PE_META_Y_LSB = 19;
localparam integer TM_PE_META_Y_W = 9;
localparam integer TM_PE_META_X_LSB = 28;
localparam integer TM_PE_META_X_W = 10;

// Inside tm_core: the dispatcher's SRAM read tag
localparam integer TM_TAG_W = 16;
localparam integer TM_TAG_WORD_LSB = 0;
localparam integer TM_TAG_WORD_W = 4;
localparam integer TM_TAG_ROW_LSB = 4;
localparam integer TM_TAG_ROW_W = 5;
localparam integer TM_TAG_TMPL_LSB = 9;
localparam integer TM_TAG_TMPL_W = 1;
localparam integer TM_TAG_PE_LSB = 10;
localparam integer TM_TAG_PE_W = 3;
localparam integer TM_TAG_LAST_LSB = 13;
localparam integer TM_TAG_LAST_W = 1;
localparam integer TM_TAG_OFF_LSB = 14;
localparam integer TM_TAG_OFF_W = 2;

// Camera pixel RGB565 {R, G, B}; rgb565_to_hsv output {V, S, H} (docs/color.md)
localparam integer RGB565_W = 16;
localparam integer RGB565_B_LSB = 0;
localparam integer RGB565_B_W = 5;
localparam integer RGB565_G_LSB = 5;
localparam integer RGB565_G_W = 6;
localparam integer RGB565_R_LSB = 11;
localparam integer RGB565_R_W = 5;
localparam integer HSV_W = 24;
localparam integer HSV_H_LSB = 0;
localparam integer HSV_H_W = 8;
localparam integer HSV_S_LSB = 8;
localparam integer HSV_S_W = 8;
localparam integer HSV_V_LSB = 16;
localparam integer HSV_V_W = 8;

// streak_finder m_axis: records {color, y, x_start, x_end}, then the frame's end {dropped, 0, count} (docs/color.md section 3.3)
localparam integer STREAK_W = 32;
localparam integer STREAK_XE_LSB = 0;
localparam integer STREAK_XE_W = 10;
localparam integer STREAK_XS_LSB = 10;
localparam integer STREAK_XS_W = 10;
localparam integer STREAK_Y_LSB = 20;
localparam integer STREAK_Y_W = 9;
localparam integer STREAK_COLOR_LSB = 29;
localparam integer STREAK_COLOR_W = 3;
localparam integer STREAK_END_COUNT_LSB = 0;
localparam integer STREAK_END_COUNT_W = 24;
localparam integer STREAK_END_DROPPED_LSB = 31;
localparam integer STREAK_END_DROPPED_W = 1;

// Camera front end (docs/camera.md): the sensor word, pattern_i {red row, red column}, the channel index c of an {R, G, B} word (channel c at [c*DATA_W +: DATA_W]), U4.8 gains
localparam integer CAM_SENSOR_W = 10;
localparam integer CAM_PATTERN_W = 2;
localparam integer CAM_PATTERN_RED_X_LSB = 0;
localparam integer CAM_PATTERN_RED_X_W = 1;
localparam integer CAM_PATTERN_RED_Y_LSB = 1;
localparam integer CAM_PATTERN_RED_Y_W = 1;
localparam integer CAM_BAYER_RGGB = 0;
localparam integer CAM_BAYER_GRBG = 1;
localparam integer CAM_BAYER_GBRG = 2;
localparam integer CAM_BAYER_BGGR = 3;
localparam integer CAM_RGB_B = 0;
localparam integer CAM_RGB_G = 1;
localparam integer CAM_RGB_R = 2;
localparam integer CAM_GAIN_W = 12;
localparam integer CAM_GAIN_FRAC = 8;
localparam integer CAM_GAIN_ONE = 256;
