// SPDX-License-Identifier: Apache-2.0
// The system top's register block: AXI4-Lite in, settings and pulses out, status and FIFOs read back.
`default_nettype none
`include "helios_check.vh"

// docs/registers.md (generated, like helios_regs.vh, from formats/include/helios/formats/
// registers.hpp) is the specification. Settings are plain registers; the cores sample them
// with each frame's first pixel, so software may write them at any time and a frame never
// sees half of a change. Interrupt causes are set by their events whether enabled or not; a
// W1C write in the same cycle as a new event leaves the event set. Counters saturate.
module helios_regs #(
  parameter integer MAX_W    = 640, // build maxima and sizes, read back in BUILD and MAX_SIZE
  parameter integer MAX_H    = 480,
  parameter integer P        = 3,
  parameter integer COLORS   = 2,   // color boxes that exist (1..8); the others are unmapped
  parameter integer PQ_N     = 20,
  parameter integer SRAM_LAT = 3,
  parameter integer CAMERA   = 1    // the camera front end is built in (BUILD.CAMERA), 0 or 1
) (
  input  wire                clk,
  input  wire                rst,

  input  wire [11:0]         s_axil_awaddr,
  input  wire [2:0]          s_axil_awprot,
  input  wire                s_axil_awvalid,
  output wire                s_axil_awready,
  input  wire [31:0]         s_axil_wdata,
  input  wire [3:0]          s_axil_wstrb,
  input  wire                s_axil_wvalid,
  output wire                s_axil_wready,
  output wire [1:0]          s_axil_bresp,
  output wire                s_axil_bvalid,
  input  wire                s_axil_bready,
  input  wire [11:0]         s_axil_araddr,
  input  wire [2:0]          s_axil_arprot,
  input  wire                s_axil_arvalid,
  output wire                s_axil_arready,
  output wire [31:0]         s_axil_rdata,
  output wire [1:0]          s_axil_rresp,
  output wire                s_axil_rvalid,
  input  wire                s_axil_rready,

  // Settings.
  output wire                harris_en_o,
  output wire                tm_en_o,
  output wire                pq_en_o,
  output wire                color_en_o,
  output wire                mask_en_o,
  output wire [1:0]          mode_o,
  output wire                soft_reset_o,     // one-cycle pulse
  output wire [10:0]         width_o,
  output wire [9:0]          height_o,
  output wire [12:0]         harris_threshold_o,
  output wire                harris_nms_o,
  output wire [10:0]         pq_min_dist_o,
  output wire [10:0]         search_dx_o,
  output wire [9:0]          search_dy_o,
  output wire [15:0]         pred_a_o,         // TM_PRED_A / TM_PRED_B: the per-feature prediction
  output wire [15:0]         pred_b_o,
  output wire [COLORS-1:0]   box_en_o,
  output wire [8*COLORS-1:0] h_lo_o,
  output wire [8*COLORS-1:0] h_hi_o,
  output wire [8*COLORS-1:0] s_lo_o,
  output wire [8*COLORS-1:0] s_hi_o,
  output wire [8*COLORS-1:0] v_lo_o,
  output wire [8*COLORS-1:0] v_hi_o,
  output wire [5:0]          err_clear_o,      // pulses: {cam, top, pq, streak, tm, harris}; ERR_TOP is cleared here
  output wire [15:0]         uart_div_o,
  output wire                cam_source_o,     // CAM_CONTROL: REG_SOURCE_*
  output wire [1:0]          cam_pattern_o,
  output wire [11:0]         cam_gain_r_o,     // CAM_GAIN_*: U4.8
  output wire [11:0]         cam_gain_g_o,
  output wire [11:0]         cam_gain_b_o,
  output wire                irq_o,

  // Events and status.
  input  wire [REG_IRQ_CAUSES-1:0] irq_set_i,        // IRQ_STATUS bits, one-cycle pulses
  input  wire                cam_active_i,
  input  wire                uart_busy_i,
  input  wire [18:0]         harris_features_i,
  input  wire [18:0]         pairs_count_i,
  input  wire [18:0]         pairs_dropped_i,
  input  wire [19:0]         pairs_addr_i,
  input  wire [18:0]         pairs_lost_i,
  input  wire [31:0]         pairs_frame_i,
  input  wire [19:0]         mask_addr_i,
  input  wire [4:0]          err_harris_i,
  input  wire [5:0]          err_tm_i,
  input  wire [4:0]          err_streak_i,
  input  wire [2:0]          err_pq_i,
  input  wire                cnt_frame_i,      // counter increments (pulses, or an amount)
  input  wire [18:0]         cnt_features_i,
  input  wire                cnt_pair_i,
  input  wire [18:0]         cnt_tm_dropped_i,
  input  wire [23:0]         tm_overflow_i,    // the cores' own counts, read as they are
  input  wire                cnt_streak_i,
  input  wire [23:0]         streak_dropped_i,
  input  wire                cnt_cam_stall_i,
  input  wire                cnt_list_lost_i,
  input  wire                cnt_mask_dropped_i,
  input  wire [4:0]          cam_err_i,        // framing errors the last camera beat raised
  input  wire                streak_lost_i,    // a frame's streaks dropped whole (STREAK_END full)
  input  wire [4:0]          err_cam_sensor_i, // the camera front end's status, read as it is
  input  wire                err_cam_overflow_i,
  input  wire [4:0]          err_cam_demosaic_i,
  input  wire [10:0]         cam_size_w_i,
  input  wire [9:0]          cam_size_h_i,
  input  wire [15:0]         cam_frames_i,
  input  wire [15:0]         cam_bad_frames_i,
  input  wire [15:0]         cam_bad_lines_i,

  // FIFOs read through the bus.
  input  wire [31:0]         list_data_i,
  input  wire [7:0]          list_level_i,
  output wire                list_pop_o,
  input  wire [31:0]         streak_data_i,
  input  wire [15:0]         streak_level_i,
  output wire                streak_pop_o,
  input  wire [31:0]         streak_end_i,
  input  wire [15:0]         streak_end_words_i,
  input  wire [7:0]          streak_end_level_i,
  output wire                streak_end_pop_o,

  // The UART's byte queue.
  output wire [7:0]          uart_data_o,
  output wire                uart_push_o,
  input  wire [5:0]          uart_level_i,
  input  wire                uart_full_i
);

  `include "helios_regs.vh"

  localparam integer IRQ_W = REG_IRQ_CAUSES;

  generate
    if (COLORS < 1 || COLORS > REG_MAX_COLORS) begin : gen_bad_colors
      `HELIOS_PARAM_ERROR("helios_regs: COLORS must be in 1..8")
    end
    if (MAX_W < 8 || MAX_W > 1024 || MAX_H < 8 || MAX_H > 512) begin : gen_bad_size
      `HELIOS_PARAM_ERROR("helios_regs: MAX_W must be in 8..1024 and MAX_H in 8..512")
    end
    if (CAMERA < 0 || CAMERA > 1) begin : gen_bad_camera
      `HELIOS_PARAM_ERROR("helios_regs: CAMERA must be 0 or 1")
    end
  endgenerate

  localparam [10:0] MAX_W_11 = MAX_W[10:0];
  localparam [9:0]  MAX_H_10 = MAX_H[9:0];
  localparam [3:0]  P_4      = P[3:0];
  localparam [3:0]  COLORS_4 = COLORS[3:0];
  localparam [7:0]  COLORS_8 = COLORS[7:0];
  localparam [7:0]  PQ_N_8   = PQ_N[7:0];
  localparam [3:0]  LAT_4    = SRAM_LAT[3:0];
  localparam [0:0]  CAMERA_1 = CAMERA[0:0];

  // ---- Bus -----------------------------------------------------------------------------------
  wire        wr;
  wire [11:0] wr_addr;
  wire [31:0] wr_data;
  wire [3:0]  wr_strb;
  reg         wr_err;
  wire        rd;
  wire [11:0] rd_addr;
  reg  [31:0] rd_data;
  reg         rd_err;

  axil_slave #(
    .ADDR_W(12)
  ) u_axil (
    .clk           (clk),
    .rst           (rst),
    .s_axil_awaddr (s_axil_awaddr),
    .s_axil_awprot (s_axil_awprot),
    .s_axil_awvalid(s_axil_awvalid),
    .s_axil_awready(s_axil_awready),
    .s_axil_wdata  (s_axil_wdata),
    .s_axil_wstrb  (s_axil_wstrb),
    .s_axil_wvalid (s_axil_wvalid),
    .s_axil_wready (s_axil_wready),
    .s_axil_bresp  (s_axil_bresp),
    .s_axil_bvalid (s_axil_bvalid),
    .s_axil_bready (s_axil_bready),
    .s_axil_araddr (s_axil_araddr),
    .s_axil_arprot (s_axil_arprot),
    .s_axil_arvalid(s_axil_arvalid),
    .s_axil_arready(s_axil_arready),
    .s_axil_rdata  (s_axil_rdata),
    .s_axil_rresp  (s_axil_rresp),
    .s_axil_rvalid (s_axil_rvalid),
    .s_axil_rready (s_axil_rready),
    .reg_wr_o      (wr),
    .reg_wr_addr_o (wr_addr),
    .reg_wr_data_o (wr_data),
    .reg_wr_strb_o (wr_strb),
    .reg_wr_err_i  (wr_err),
    .reg_rd_o      (rd),
    .reg_rd_addr_o (rd_addr),
    .reg_rd_data_i (rd_data),
    .reg_rd_err_i  (rd_err)
  );

  // The bits of a 32-bit write its byte strobes allow.
  wire [31:0] strb_mask = {{8{wr_strb[3]}}, {8{wr_strb[2]}}, {8{wr_strb[1]}}, {8{wr_strb[0]}}};

  function [31:0] merge(input [31:0] old, input [31:0] new_bits, input [31:0] mask);
    merge = (old & ~mask) | (new_bits & mask);
  endfunction

  function [31:0] ext(input integer a);
    ext = a;
  endfunction

  // Color register decode: which box, which of its three registers.
  wire [11:0] wr_cofs   = wr_addr - REG_COLOR_BASE[11:0];
  wire [11:0] rd_cofs   = rd_addr - REG_COLOR_BASE[11:0];
  wire        wr_is_col = (wr_addr >= REG_COLOR_BASE[11:0]) &&
                          (wr_cofs[11:4] < COLORS_8) && (wr_cofs[3:2] != 2'd3);
  wire        rd_is_col = (rd_addr >= REG_COLOR_BASE[11:0]) &&
                          (rd_cofs[11:4] < COLORS_8) && (rd_cofs[3:2] != 2'd3);
  wire [2:0]  wr_box    = wr_cofs[6:4];
  wire [2:0]  rd_box    = rd_cofs[6:4];

  // ---- Settings registers ----------------------------------------------------------------------
  reg [31:0] control_q, control_d;
  reg [31:0] width_q, width_d;
  reg [31:0] height_q, height_d;
  reg [31:0] irq_en_q, irq_en_d;
  reg [31:0] thr_q, thr_d;
  reg [31:0] nms_q, nms_d;
  reg [31:0] dist_q, dist_d;
  reg [31:0] dx_q, dx_d;
  reg [31:0] dy_q, dy_d;
  reg [31:0] pa_q, pa_d;
  reg [31:0] pb_q, pb_d;
  reg [31:0] div_q, div_d;
  reg [31:0] cam_ctl_q, cam_ctl_d;
  reg [31:0] gain_r_q, gain_r_d;
  reg [31:0] gain_g_q, gain_g_d;
  reg [31:0] gain_b_q, gain_b_d;
  reg [31:0] col_h_q [0:7];
  reg [31:0] col_s_q [0:7];
  reg [31:0] col_v_q [0:7];

  localparam [31:0] CONTROL_MASK = (32'd1 << REG_CONTROL_HARRIS_EN_LSB) |
                                   (32'd1 << REG_CONTROL_TM_EN_LSB) |
                                   (32'd1 << REG_CONTROL_PQ_EN_LSB) |
                                   (32'd1 << REG_CONTROL_COLOR_EN_LSB) |
                                   (32'd1 << REG_CONTROL_MASK_EN_LSB) |
                                   (32'd3 << REG_CONTROL_MODE_LSB);
  localparam [31:0] CONTROL_RST  = ({31'd0, REG_CONTROL_HARRIS_EN_RST} << REG_CONTROL_HARRIS_EN_LSB) |
                                   ({31'd0, REG_CONTROL_TM_EN_RST} << REG_CONTROL_TM_EN_LSB) |
                                   ({31'd0, REG_CONTROL_PQ_EN_RST} << REG_CONTROL_PQ_EN_LSB) |
                                   ({31'd0, REG_CONTROL_COLOR_EN_RST} << REG_CONTROL_COLOR_EN_LSB) |
                                   ({31'd0, REG_CONTROL_MASK_EN_RST} << REG_CONTROL_MASK_EN_LSB) |
                                   ({30'd0, REG_CONTROL_MODE_RST} << REG_CONTROL_MODE_LSB);
  localparam [31:0] IRQ_MASK     = (32'd1 << IRQ_W) - 32'd1;
  localparam [31:0] CAM_CTL_MASK = (32'd1 << REG_CAM_CONTROL_SOURCE_LSB) |
                                   (32'd3 << REG_CAM_CONTROL_PATTERN_LSB);
  localparam [31:0] CAM_CTL_RST  = ({31'd0, REG_CAM_CONTROL_SOURCE_RST} << REG_CAM_CONTROL_SOURCE_LSB) |
                                   ({30'd0, REG_CAM_CONTROL_PATTERN_RST} << REG_CAM_CONTROL_PATTERN_LSB);
  localparam [31:0] GAIN_MASK    = (32'd1 << REG_CAM_GAIN_R_GAIN_W) - 32'd1;
  localparam [31:0] GAIN_RST     = {20'd0, REG_CAM_GAIN_R_GAIN_RST};
  localparam [31:0] COL_H_MASK   = 32'h8000FFFF;
  localparam [31:0] COL_LH_MASK  = 32'h0000FFFF;
  localparam [31:0] COL_H_RST    = ({24'd0, REG_COLOR_H_H_HI_RST} << REG_COLOR_H_H_HI_LSB) |
                                   ({24'd0, REG_COLOR_H_H_LO_RST} << REG_COLOR_H_H_LO_LSB);
  localparam [31:0] COL_S_RST    = ({24'd0, REG_COLOR_S_S_HI_RST} << REG_COLOR_S_S_HI_LSB) |
                                   ({24'd0, REG_COLOR_S_S_LO_RST} << REG_COLOR_S_S_LO_LSB);
  localparam [31:0] COL_V_RST    = ({24'd0, REG_COLOR_V_V_HI_RST} << REG_COLOR_V_V_HI_LSB) |
                                   ({24'd0, REG_COLOR_V_V_LO_RST} << REG_COLOR_V_V_LO_LSB);

  wire wr_control = wr && (wr_addr == REG_CONTROL[11:0]);

  always @(*) begin
    control_d = control_q;
    width_d   = width_q;
    height_d  = height_q;
    irq_en_d  = irq_en_q;
    thr_d     = thr_q;
    nms_d     = nms_q;
    dist_d    = dist_q;
    dx_d      = dx_q;
    dy_d      = dy_q;
    pa_d      = pa_q;
    pb_d      = pb_q;
    div_d     = div_q;
    cam_ctl_d = cam_ctl_q;
    gain_r_d  = gain_r_q;
    gain_g_d  = gain_g_q;
    gain_b_d  = gain_b_q;
    if (wr) begin
      case (ext({20'd0, wr_addr}))
        REG_CONTROL:          control_d = merge(control_q, wr_data, strb_mask & CONTROL_MASK);
        REG_FRAME_WIDTH:      width_d   = merge(width_q, wr_data, strb_mask & 32'h7FF);
        REG_FRAME_HEIGHT:     height_d  = merge(height_q, wr_data, strb_mask & 32'h3FF);
        REG_IRQ_ENABLE:       irq_en_d  = merge(irq_en_q, wr_data, strb_mask & IRQ_MASK);
        REG_HARRIS_THRESHOLD: thr_d     = merge(thr_q, wr_data, strb_mask & 32'h1FFF);
        REG_HARRIS_NMS:       nms_d     = merge(nms_q, wr_data, strb_mask & 32'h1);
        REG_PQ_MIN_DIST:      dist_d    = merge(dist_q, wr_data, strb_mask & 32'h7FF);
        REG_TM_SEARCH_DX:     dx_d      = merge(dx_q, wr_data, strb_mask & 32'h7FF);
        REG_TM_SEARCH_DY:     dy_d      = merge(dy_q, wr_data, strb_mask & 32'h3FF);
        REG_TM_PRED_A:        pa_d      = merge(pa_q, wr_data, strb_mask & 32'hFFFF);
        REG_TM_PRED_B:        pb_d      = merge(pb_q, wr_data, strb_mask & 32'hFFFF);
        REG_UART_DIV:         div_d     = merge(div_q, wr_data, strb_mask & 32'hFFFF);
        REG_CAM_CONTROL:      cam_ctl_d = merge(cam_ctl_q, wr_data, strb_mask & CAM_CTL_MASK);
        REG_CAM_GAIN_R:       gain_r_d  = merge(gain_r_q, wr_data, strb_mask & GAIN_MASK);
        REG_CAM_GAIN_G:       gain_g_d  = merge(gain_g_q, wr_data, strb_mask & GAIN_MASK);
        REG_CAM_GAIN_B:       gain_b_d  = merge(gain_b_q, wr_data, strb_mask & GAIN_MASK);
        default: ;
      endcase
    end
  end

  integer c;

  always @(posedge clk) begin
    if (rst) begin
      control_q <= CONTROL_RST;
      width_q   <= {21'd0, MAX_W_11};
      height_q  <= {22'd0, MAX_H_10};
      irq_en_q  <= 32'd0;
      thr_q     <= {19'd0, REG_HARRIS_THRESHOLD_THRESHOLD_RST};
      nms_q     <= {31'd0, REG_HARRIS_NMS_NMS_RST};
      dist_q    <= {21'd0, REG_PQ_MIN_DIST_MIN_DIST_RST};
      dx_q      <= 32'd0;
      dy_q      <= 32'd0;
      pa_q      <= 32'd0;
      pb_q      <= 32'd0;
      div_q     <= {16'd0, REG_UART_DIV_DIV_RST};
      cam_ctl_q <= CAM_CTL_RST;
      gain_r_q  <= GAIN_RST;
      gain_g_q  <= GAIN_RST;
      gain_b_q  <= GAIN_RST;
      for (c = 0; c < 8; c = c + 1) begin
        col_h_q[c] <= COL_H_RST;
        col_s_q[c] <= COL_S_RST;
        col_v_q[c] <= COL_V_RST;
      end
    end else begin
      control_q <= control_d;
      width_q   <= width_d;
      height_q  <= height_d;
      irq_en_q  <= irq_en_d;
      thr_q     <= thr_d;
      nms_q     <= nms_d;
      dist_q    <= dist_d;
      dx_q      <= dx_d;
      dy_q      <= dy_d;
      pa_q      <= pa_d;
      pb_q      <= pb_d;
      div_q     <= div_d;
      cam_ctl_q <= cam_ctl_d;
      gain_r_q  <= gain_r_d;
      gain_g_q  <= gain_g_d;
      gain_b_q  <= gain_b_d;
      if (wr && wr_is_col) begin
        case (wr_cofs[3:2])
          2'd0:    col_h_q[wr_box] <= merge(col_h_q[wr_box], wr_data, strb_mask & COL_H_MASK);
          2'd1:    col_s_q[wr_box] <= merge(col_s_q[wr_box], wr_data, strb_mask & COL_LH_MASK);
          default: col_v_q[wr_box] <= merge(col_v_q[wr_box], wr_data, strb_mask & COL_LH_MASK);
        endcase
      end
    end
  end

  // ---- Pulses: soft reset, error clears, counter clear, UART pushes ---------------------------
  reg       soft_reset_q;
  reg [5:0] err_clear_q;
  reg       cnt_clear_q;
  reg       uart_push_q;
  reg [7:0] uart_data_q;

  wire strb0 = wr_strb[0];
  wire strb3 = wr_strb[3];

  always @(posedge clk) begin
    if (rst) begin
      soft_reset_q <= 1'b0;
      err_clear_q  <= 6'd0;
      cnt_clear_q  <= 1'b0;
      uart_push_q  <= 1'b0;
    end else begin
      soft_reset_q <= wr_control && strb3 && wr_data[REG_CONTROL_SOFT_RESET_LSB];
      err_clear_q  <= (wr && strb0 && (wr_addr == REG_ERR_CLEAR[11:0])) ? wr_data[5:0] : 6'd0;
      cnt_clear_q  <= wr && strb0 && (wr_addr == REG_CNT_CLEAR[11:0]) &&
                      wr_data[REG_CNT_CLEAR_ALL_LSB];
      uart_push_q  <= wr && strb0 && (wr_addr == REG_UART_TX[11:0]);
    end
  end

  always @(posedge clk) begin
    uart_data_q <= wr_data[7:0];
  end

  // ---- The top's own errors: ERR_TOP ---------------------------------------------------------
  // Sticky, and a clear in the cycle of a new error leaves it set (docs/framing.md section 2).
  wire       uart_lost = uart_push_q && uart_full_i;
  wire [10:0] top_err_set = ({10'd0, streak_lost_i} << REG_ERR_TOP_STREAK_LOST_LSB) |
                            ({10'd0, uart_lost} << REG_ERR_TOP_UART_LOST_LSB) |
                            ({10'd0, cnt_list_lost_i} << REG_ERR_TOP_LIST_LOST_LSB) |
                            {6'd0, cam_err_i};
  reg  [10:0] err_top_q;
  always @(posedge clk) begin
    if (rst) err_top_q <= 11'd0;
    else     err_top_q <= (err_clear_q[REG_ERR_CLEAR_TOP_LSB] ? 11'd0 : err_top_q) | top_err_set;
  end

  // ---- Interrupts ---------------------------------------------------------------------------
  reg  [IRQ_W-1:0] irq_q, irq_d;
  // An error register that goes from clear to set raises ERROR (its bits are sticky).
  reg  [5:0] err_seen_q;
  wire       err_cam  = |{err_cam_sensor_i, err_cam_overflow_i, err_cam_demosaic_i};
  wire [5:0] err_now  = {err_cam, |err_top_q, |err_pq_i, |err_streak_i, |err_tm_i, |err_harris_i};
  wire       err_rise = |(err_now & ~err_seen_q);

  always @(*) begin
    irq_d = irq_q;
    if (wr && (wr_addr == REG_IRQ_STATUS[11:0]) && strb0) irq_d = irq_q & ~wr_data[IRQ_W-1:0];
    irq_d = irq_d | irq_set_i;
    irq_d[REG_IRQ_STATUS_ERROR_LSB] = irq_d[REG_IRQ_STATUS_ERROR_LSB] | err_rise;
  end

  always @(posedge clk) begin
    if (rst) begin
      irq_q      <= {IRQ_W{1'b0}};
      err_seen_q <= 6'd0;
    end else begin
      irq_q      <= irq_d;
      err_seen_q <= err_now;
    end
  end

  // ---- Counters -----------------------------------------------------------------------------
  reg [31:0] cnt_frames_q, cnt_features_q, cnt_pairs_q, cnt_tm_dropped_q, cnt_streaks_q;
  reg [31:0] cnt_cam_stall_q, cnt_list_lost_q, cnt_cam_errors_q, cnt_uart_lost_q;
  reg [31:0] cnt_mask_dropped_q;

  function [31:0] sat_add(input [31:0] a, input [31:0] b);
    reg [32:0] s;
    begin
      s       = {1'b0, a} + {1'b0, b};
      sat_add = s[32] ? 32'hFFFFFFFF : s[31:0];
    end
  endfunction

  always @(posedge clk) begin
    if (rst || cnt_clear_q) begin
      cnt_frames_q     <= 32'd0;
      cnt_features_q   <= 32'd0;
      cnt_pairs_q      <= 32'd0;
      cnt_tm_dropped_q <= 32'd0;
      cnt_streaks_q    <= 32'd0;
      cnt_cam_stall_q  <= 32'd0;
      cnt_list_lost_q  <= 32'd0;
      cnt_mask_dropped_q <= 32'd0;
      cnt_cam_errors_q <= 32'd0;
      cnt_uart_lost_q  <= 32'd0;
    end else begin
      cnt_frames_q     <= sat_add(cnt_frames_q, {31'd0, cnt_frame_i});
      cnt_features_q   <= sat_add(cnt_features_q, {13'd0, cnt_features_i});
      cnt_pairs_q      <= sat_add(cnt_pairs_q, {31'd0, cnt_pair_i});
      cnt_tm_dropped_q <= sat_add(cnt_tm_dropped_q, {13'd0, cnt_tm_dropped_i});
      cnt_streaks_q    <= sat_add(cnt_streaks_q, {31'd0, cnt_streak_i});
      cnt_cam_stall_q  <= sat_add(cnt_cam_stall_q, {31'd0, cnt_cam_stall_i});
      cnt_list_lost_q  <= sat_add(cnt_list_lost_q, {31'd0, cnt_list_lost_i});
      cnt_mask_dropped_q <= sat_add(cnt_mask_dropped_q, {31'd0, cnt_mask_dropped_i});
      cnt_cam_errors_q <= sat_add(cnt_cam_errors_q, {31'd0, |cam_err_i});
      cnt_uart_lost_q  <= sat_add(cnt_uart_lost_q, {31'd0, uart_lost});
    end
  end

  // The frame whose end STREAK_END returned last: its record count.
  reg [15:0] end_words_q;
  always @(posedge clk) begin
    if (rst) end_words_q <= 16'd0;
    else if (streak_end_pop_o) end_words_q <= streak_end_words_i;
  end

  // ---- Reads --------------------------------------------------------------------------------
  reg list_pop, streak_pop, end_pop;

  always @(*) begin
    rd_data    = 32'd0;
    rd_err     = 1'b0;
    list_pop   = 1'b0;
    streak_pop = 1'b0;
    end_pop    = 1'b0;
    if (rd_is_col) begin
      case (rd_cofs[3:2])
        2'd0:    rd_data = col_h_q[rd_box];
        2'd1:    rd_data = col_s_q[rd_box];
        default: rd_data = col_v_q[rd_box];
      endcase
    end else begin
      case (ext({20'd0, rd_addr}))
        REG_ID:               rd_data = REG_ID_ID_RST;
        REG_VERSION:          rd_data = ({24'd0, REG_VERSION_MAJOR_RST} << REG_VERSION_MAJOR_LSB) |
                                        ({24'd0, REG_VERSION_MINOR_RST} << REG_VERSION_MINOR_LSB) |
                                        {16'd0, REG_VERSION_PATCH_RST};
        REG_BUILD:            rd_data = ({28'd0, LAT_4} << REG_BUILD_SRAM_LAT_LSB) |
                                        ({24'd0, PQ_N_8} << REG_BUILD_PQ_N_LSB) |
                                        ({28'd0, COLORS_4} << REG_BUILD_COLORS_LSB) |
                                        ({28'd0, P_4} << REG_BUILD_PES_LSB) |
                                        ({31'd0, CAMERA_1} << REG_BUILD_CAMERA_LSB);
        REG_MAX_SIZE:         rd_data = ({22'd0, MAX_H_10} << REG_MAX_SIZE_MAX_H_LSB) |
                                        {21'd0, MAX_W_11};
        REG_CONTROL:          rd_data = control_q;
        REG_STATUS:           rd_data = ({31'd0, uart_busy_i} << REG_STATUS_UART_BUSY_LSB) |
                                        ({31'd0, cam_active_i} << REG_STATUS_CAM_ACTIVE_LSB);
        REG_FRAME_WIDTH:      rd_data = width_q;
        REG_FRAME_HEIGHT:     rd_data = height_q;
        REG_IRQ_STATUS:       rd_data = {{(32 - IRQ_W){1'b0}}, irq_q};
        REG_IRQ_ENABLE:       rd_data = irq_en_q;
        REG_HARRIS_THRESHOLD: rd_data = thr_q;
        REG_HARRIS_NMS:       rd_data = nms_q;
        REG_HARRIS_FEATURES:  rd_data = {13'd0, harris_features_i};
        REG_PQ_MIN_DIST:      rd_data = dist_q;
        REG_TM_SEARCH_DX:     rd_data = dx_q;
        REG_TM_SEARCH_DY:     rd_data = dy_q;
        REG_TM_PRED_A:        rd_data = pa_q;
        REG_TM_PRED_B:        rd_data = pb_q;
        REG_PAIRS_COUNT:      rd_data = {13'd0, pairs_count_i};
        REG_PAIRS_DROPPED:    rd_data = {13'd0, pairs_dropped_i};
        REG_PAIRS_ADDR:       rd_data = {12'd0, pairs_addr_i};
        REG_PAIRS_LOST:       rd_data = {13'd0, pairs_lost_i};
        REG_PAIRS_FRAME:      rd_data = pairs_frame_i;
        REG_MASK_ADDR:        rd_data = {12'd0, mask_addr_i};
        REG_ERR_HARRIS:       rd_data = {27'd0, err_harris_i};
        REG_ERR_TM:           rd_data = {26'd0, err_tm_i};
        REG_ERR_STREAK:       rd_data = {27'd0, err_streak_i};
        REG_ERR_PQ:           rd_data = {29'd0, err_pq_i};
        REG_ERR_CLEAR:        rd_data = 32'd0;
        REG_ERR_TOP:          rd_data = {21'd0, err_top_q};
        REG_CNT_FRAMES:       rd_data = cnt_frames_q;
        REG_CNT_FEATURES:     rd_data = cnt_features_q;
        REG_CNT_PAIRS:        rd_data = cnt_pairs_q;
        REG_CNT_TM_DROPPED:   rd_data = cnt_tm_dropped_q;
        REG_CNT_TM_OVERFLOW:  rd_data = {8'd0, tm_overflow_i};
        REG_CNT_STREAKS:      rd_data = cnt_streaks_q;
        REG_CNT_STREAK_DROPPED: rd_data = {8'd0, streak_dropped_i};
        REG_CNT_CAM_STALL:    rd_data = cnt_cam_stall_q;
        REG_CNT_CLEAR:        rd_data = 32'd0;
        REG_CNT_LIST_LOST:    rd_data = cnt_list_lost_q;
        REG_CNT_MASK_DROPPED: rd_data = cnt_mask_dropped_q;
        REG_CNT_CAM_ERRORS:   rd_data = cnt_cam_errors_q;
        REG_CNT_UART_LOST:    rd_data = cnt_uart_lost_q;
        REG_LIST_DATA: begin
          rd_data  = list_data_i;
          rd_err   = (list_level_i == 8'd0);
          list_pop = rd && !rd_err;
        end
        REG_LIST_LEVEL:       rd_data = {24'd0, list_level_i};
        REG_STREAK_DATA: begin
          rd_data    = streak_data_i;
          rd_err     = (streak_level_i == 16'd0);
          streak_pop = rd && !rd_err;
        end
        REG_STREAK_END: begin
          rd_data = streak_end_i;
          rd_err  = (streak_end_level_i == 8'd0);
          end_pop = rd && !rd_err;
        end
        REG_STREAK_END_WORDS: rd_data = {16'd0, end_words_q};
        REG_STREAK_LEVEL:     rd_data = ({24'd0, streak_end_level_i} << REG_STREAK_LEVEL_ENDS_LSB) |
                                        {16'd0, streak_level_i};
        REG_UART_TX:          rd_data = 32'd0;
        REG_UART_STATUS:      rd_data = ({31'd0, uart_busy_i} << REG_UART_STATUS_BUSY_LSB) |
                                        ({31'd0, uart_full_i} << REG_UART_STATUS_FULL_LSB) |
                                        {26'd0, uart_level_i};
        REG_UART_DIV:         rd_data = div_q;
        REG_CAM_CONTROL:      rd_data = cam_ctl_q;
        REG_CAM_GAIN_R:       rd_data = gain_r_q;
        REG_CAM_GAIN_G:       rd_data = gain_g_q;
        REG_CAM_GAIN_B:       rd_data = gain_b_q;
        REG_ERR_CAM:          rd_data = ({27'd0, err_cam_demosaic_i} << REG_ERR_CAM_DEMOSAIC_LSB) |
                                        ({31'd0, err_cam_overflow_i} << REG_ERR_CAM_OVERFLOW_LSB) |
                                        {27'd0, err_cam_sensor_i};
        REG_CAM_SIZE:         rd_data = ({22'd0, cam_size_h_i} << REG_CAM_SIZE_H_LSB) |
                                        {21'd0, cam_size_w_i};
        REG_CAM_FRAMES:       rd_data = {16'd0, cam_frames_i};
        REG_CAM_BAD:          rd_data = {cam_bad_lines_i, cam_bad_frames_i};
        default:              rd_err  = 1'b1;
      endcase
    end
  end

  // Every register a write may name; the others answer SLVERR.
  always @(*) begin
    wr_err = 1'b0;
    if (!wr_is_col) begin
      case (ext({20'd0, wr_addr}))
        REG_ID, REG_VERSION, REG_BUILD, REG_MAX_SIZE, REG_CONTROL, REG_STATUS, REG_FRAME_WIDTH,
        REG_FRAME_HEIGHT, REG_IRQ_STATUS, REG_IRQ_ENABLE, REG_HARRIS_THRESHOLD, REG_HARRIS_NMS,
        REG_HARRIS_FEATURES, REG_PQ_MIN_DIST, REG_TM_SEARCH_DX, REG_TM_SEARCH_DY,
        REG_PAIRS_COUNT, REG_PAIRS_DROPPED, REG_PAIRS_ADDR, REG_PAIRS_LOST, REG_PAIRS_FRAME,
        REG_TM_PRED_A, REG_TM_PRED_B, REG_MASK_ADDR,
        REG_ERR_HARRIS,
        REG_ERR_TM, REG_ERR_STREAK, REG_ERR_PQ, REG_ERR_CLEAR, REG_ERR_TOP, REG_CNT_FRAMES,
        REG_CNT_FEATURES, REG_CNT_PAIRS, REG_CNT_TM_DROPPED, REG_CNT_TM_OVERFLOW,
        REG_CNT_STREAKS, REG_CNT_STREAK_DROPPED, REG_CNT_CAM_STALL, REG_CNT_CLEAR,
        REG_CNT_LIST_LOST, REG_CNT_CAM_ERRORS, REG_CNT_UART_LOST, REG_CNT_MASK_DROPPED,
        REG_LIST_DATA, REG_LIST_LEVEL, REG_STREAK_DATA, REG_STREAK_END,
        REG_STREAK_END_WORDS, REG_STREAK_LEVEL, REG_UART_TX, REG_UART_STATUS,
        REG_UART_DIV, REG_CAM_CONTROL, REG_CAM_GAIN_R, REG_CAM_GAIN_G, REG_CAM_GAIN_B,
        REG_ERR_CAM, REG_CAM_SIZE, REG_CAM_FRAMES, REG_CAM_BAD: wr_err = 1'b0;
        default:      wr_err = 1'b1;
      endcase
    end
  end

  // ---- Outputs ------------------------------------------------------------------------------
  genvar gc;
  generate
    for (gc = 0; gc < COLORS; gc = gc + 1) begin : gen_box
      assign box_en_o[gc]         = col_h_q[gc][REG_COLOR_H_EN_LSB];
      assign h_lo_o[8*gc +: 8]    = col_h_q[gc][REG_COLOR_H_H_LO_LSB +: 8];
      assign h_hi_o[8*gc +: 8]    = col_h_q[gc][REG_COLOR_H_H_HI_LSB +: 8];
      assign s_lo_o[8*gc +: 8]    = col_s_q[gc][REG_COLOR_S_S_LO_LSB +: 8];
      assign s_hi_o[8*gc +: 8]    = col_s_q[gc][REG_COLOR_S_S_HI_LSB +: 8];
      assign v_lo_o[8*gc +: 8]    = col_v_q[gc][REG_COLOR_V_V_LO_LSB +: 8];
      assign v_hi_o[8*gc +: 8]    = col_v_q[gc][REG_COLOR_V_V_HI_LSB +: 8];
    end
  endgenerate

  assign harris_en_o        = control_q[REG_CONTROL_HARRIS_EN_LSB];
  assign tm_en_o            = control_q[REG_CONTROL_TM_EN_LSB];
  assign pq_en_o            = control_q[REG_CONTROL_PQ_EN_LSB];
  assign color_en_o         = control_q[REG_CONTROL_COLOR_EN_LSB];
  assign mask_en_o          = control_q[REG_CONTROL_MASK_EN_LSB];
  assign mode_o             = control_q[REG_CONTROL_MODE_LSB +: 2];
  assign soft_reset_o       = soft_reset_q;
  assign width_o            = width_q[10:0];
  assign height_o           = height_q[9:0];
  assign harris_threshold_o = thr_q[12:0];
  assign harris_nms_o       = nms_q[0];
  assign pq_min_dist_o      = dist_q[10:0];
  assign search_dx_o        = dx_q[10:0];
  assign search_dy_o        = dy_q[9:0];
  assign pred_a_o           = pa_q[15:0];
  assign pred_b_o           = pb_q[15:0];
  assign err_clear_o        = err_clear_q;
  assign uart_div_o         = div_q[15:0];
  assign cam_source_o       = cam_ctl_q[REG_CAM_CONTROL_SOURCE_LSB];
  assign cam_pattern_o      = cam_ctl_q[REG_CAM_CONTROL_PATTERN_LSB +: 2];
  assign cam_gain_r_o       = gain_r_q[11:0];
  assign cam_gain_g_o       = gain_g_q[11:0];
  assign cam_gain_b_o       = gain_b_q[11:0];
  assign irq_o              = |(irq_q & irq_en_q[IRQ_W-1:0]);
  assign list_pop_o         = list_pop;
  assign streak_pop_o       = streak_pop;
  assign streak_end_pop_o   = end_pop;
  assign uart_data_o        = uart_data_q;
  assign uart_push_o        = uart_push_q;

  wire unused_regs = ^{control_q[31:10], control_q[7:5], width_q[31:11], height_q[31:10],
                       irq_en_q[31:IRQ_W], thr_q[31:13], nms_q[31:1], dist_q[31:11], dx_q[31:11],
                       dy_q[31:10], pa_q[31:16], pb_q[31:16], div_q[31:16], cam_ctl_q[31:10],
                       cam_ctl_q[7:1], gain_r_q[31:12], gain_g_q[31:12], gain_b_q[31:12], wr_cofs[1:0], rd_cofs[1:0], wr_cofs[11:7],
                       rd_cofs[11:7]};

endmodule

`default_nettype wire
