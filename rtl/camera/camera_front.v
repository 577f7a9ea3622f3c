// SPDX-License-Identifier: Apache-2.0
// The camera front end of thesis 2.5.2: MT9V022 sensor bus in, demosaiced, colour-balanced RGB565 AXI4-Stream out.
`default_nettype none
`include "helios_check.vh"

// docs/camera.md: camera_sensor_if -> camera_demosaic -> camera_balance -> camera_rgb565.
// The demosaicer takes its frame size from the sensor interface's frame_w_o/frame_h_o (sampled
// at FRAME_VALID's rise and held for the whole frame), so the two always agree on a frame's
// geometry; the pattern and the gains are sampled by their cores with the frame's first pixel.
// Every stage after the sensor interface takes one pixel per clock; s_axis_tready of each
// depends combinationally on the next stage's, back to the sensor interface's FIFO.
module camera_front #(
  parameter integer WIDTH           = 752, // largest frame width, 3..1024
  parameter integer HEIGHT          = 480, // largest frame height, 3..1021
  parameter integer DATA_W          = 10,  // pixel bits through the chain: 10, or 8 (DOUT[9:2])
  parameter integer FIFO_DEPTH_LOG2 = 5    // log2 of the sensor interface's FIFO entries, 2..10
) (
  input  wire        clk,
  input  wire        rst,

  input  wire        pix_ce_i,        // one cycle per sensor pixel clock
  input  wire        fv_i,            // FRAME_VALID
  input  wire        lv_i,            // LINE_VALID
  input  wire [9:0]  data_i,          // DOUT[9:0]

  input  wire [10:0] width_i,         // expected frame width, 3..WIDTH
  input  wire [9:0]  height_i,        // expected frame height, 3..HEIGHT
  input  wire [1:0]  pattern_i,       // Bayer pattern code (CAM_BAYER_*)
  input  wire [11:0] gain_r_i,        // U4.8 gains (256 = 1.0)
  input  wire [11:0] gain_g_i,
  input  wire [11:0] gain_b_i,
  input  wire        err_clear_i,     // clears every flag and error count

  output wire [15:0] m_axis_tdata,    // RGB565
  output wire        m_axis_tvalid,
  input  wire        m_axis_tready,
  output wire        m_axis_tlast,
  output wire        m_axis_tuser,

  // Sticky stream-error flags (formats::framing layout, FRAME_ERR_W bits) of the two framers.
  output wire [4:0]  sensor_err_o,
  output wire [4:0]  demosaic_err_o,
  output wire        overflow_o,      // the sensor interface's FIFO lost a pixel
  output wire [15:0] frames_o,        // frames the sensor interface delivered whole
  output wire [15:0] bad_frames_o,
  output wire [15:0] bad_lines_o,
  output wire [10:0] size_w_o,        // the size the sensor really sent in its last frame
  output wire [9:0]  size_h_o
);

  generate
    if (WIDTH < 3 || HEIGHT < 3) begin : gen_bad_size
      `HELIOS_PARAM_ERROR("camera_front: the demosaicer needs WIDTH and HEIGHT of at least 3")
    end
  endgenerate

  wire [DATA_W-1:0]   raw_tdata;
  wire                raw_tvalid;
  wire                raw_tready;
  wire                raw_tlast;
  wire                raw_tuser;
  wire [10:0]         frame_w;
  wire [9:0]          frame_h;

  camera_sensor_if #(
    .WIDTH          (WIDTH),
    .HEIGHT         (HEIGHT),
    .DATA_W         (DATA_W),
    .FIFO_DEPTH_LOG2(FIFO_DEPTH_LOG2)
  ) u_sensor (
    .clk          (clk),
    .rst          (rst),
    .pix_ce_i     (pix_ce_i),
    .fv_i         (fv_i),
    .lv_i         (lv_i),
    .data_i       (data_i),
    .width_i      (width_i),
    .height_i     (height_i),
    .err_clear_i  (err_clear_i),
    .m_axis_tdata (raw_tdata),
    .m_axis_tvalid(raw_tvalid),
    .m_axis_tready(raw_tready),
    .m_axis_tlast (raw_tlast),
    .m_axis_tuser (raw_tuser),
    .frame_w_o    (frame_w),
    .frame_h_o    (frame_h),
    .frame_err_o  (sensor_err_o),
    .overflow_o   (overflow_o),
    .frames_o     (frames_o),
    .bad_frames_o (bad_frames_o),
    .bad_lines_o  (bad_lines_o),
    .size_w_o     (size_w_o),
    .size_h_o     (size_h_o)
  );

  wire [3*DATA_W-1:0] rgb_tdata;
  wire                rgb_tvalid;
  wire                rgb_tready;
  wire                rgb_tlast;
  wire                rgb_tuser;

  camera_demosaic #(
    .WIDTH (WIDTH),
    .HEIGHT(HEIGHT),
    .DATA_W(DATA_W)
  ) u_demosaic (
    .clk          (clk),
    .rst          (rst),
    .s_axis_tdata (raw_tdata),
    .s_axis_tvalid(raw_tvalid),
    .s_axis_tready(raw_tready),
    .s_axis_tlast (raw_tlast),
    .s_axis_tuser (raw_tuser),
    .m_axis_tdata (rgb_tdata),
    .m_axis_tvalid(rgb_tvalid),
    .m_axis_tready(rgb_tready),
    .m_axis_tlast (rgb_tlast),
    .m_axis_tuser (rgb_tuser),
    .width_i      (frame_w),
    .height_i     (frame_h),
    .pattern_i    (pattern_i),
    .err_clear_i  (err_clear_i),
    .frame_err_o  (demosaic_err_o)
  );

  wire [3*DATA_W-1:0] bal_tdata;
  wire                bal_tvalid;
  wire                bal_tready;
  wire                bal_tlast;
  wire                bal_tuser;

  camera_balance #(
    .DATA_W(DATA_W)
  ) u_balance (
    .clk          (clk),
    .rst          (rst),
    .s_axis_tdata (rgb_tdata),
    .s_axis_tvalid(rgb_tvalid),
    .s_axis_tready(rgb_tready),
    .s_axis_tlast (rgb_tlast),
    .s_axis_tuser (rgb_tuser),
    .m_axis_tdata (bal_tdata),
    .m_axis_tvalid(bal_tvalid),
    .m_axis_tready(bal_tready),
    .m_axis_tlast (bal_tlast),
    .m_axis_tuser (bal_tuser),
    .gain_r_i     (gain_r_i),
    .gain_g_i     (gain_g_i),
    .gain_b_i     (gain_b_i)
  );

  camera_rgb565 #(
    .DATA_W(DATA_W)
  ) u_rgb565 (
    .clk          (clk),
    .rst          (rst),
    .s_axis_tdata (bal_tdata),
    .s_axis_tvalid(bal_tvalid),
    .s_axis_tready(bal_tready),
    .s_axis_tlast (bal_tlast),
    .s_axis_tuser (bal_tuser),
    .m_axis_tdata (m_axis_tdata),
    .m_axis_tvalid(m_axis_tvalid),
    .m_axis_tready(m_axis_tready),
    .m_axis_tlast (m_axis_tlast),
    .m_axis_tuser (m_axis_tuser)
  );

endmodule

`default_nettype wire
