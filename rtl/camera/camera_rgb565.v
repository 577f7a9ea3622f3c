// SPDX-License-Identifier: Apache-2.0
// Packs {R, G, B} pixels of DATA_W bits per channel into RGB565 by truncation (the top 5, 6, 5 bits), one pixel per clock.
`default_nettype none
`include "helios_check.vh"

// docs/camera.md section 6: round toward zero, the conversion the RGB runs of the system use
// (golden::rgb888_to_rgb565), so an exactly demosaiced 8-bit pixel packs into the same word.
// One register stage; a stalled sink holds it.
module camera_rgb565 #(
  parameter integer DATA_W = 10  // bits per input channel, 8..16
) (
  input  wire                clk,
  input  wire                rst,

  input  wire [3*DATA_W-1:0] s_axis_tdata,  // {R, G, B}, channel c at [c*DATA_W +: DATA_W]
  input  wire                s_axis_tvalid,
  output wire                s_axis_tready,
  input  wire                s_axis_tlast,
  input  wire                s_axis_tuser,

  output wire [15:0]         m_axis_tdata,  // RGB565 (RGB565_R/G/B fields)
  output wire                m_axis_tvalid,
  input  wire                m_axis_tready,
  output wire                m_axis_tlast,
  output wire                m_axis_tuser
);

  `include "helios_formats.vh"

  generate
    if (DATA_W < 8 || DATA_W > 16) begin : gen_bad_data
      `HELIOS_PARAM_ERROR("camera_rgb565: DATA_W must be in 8..16")
    end
    if (RGB565_W != 16) begin : gen_bad_word
      `HELIOS_PARAM_ERROR("camera_rgb565: m_axis_tdata is declared for a 16-bit RGB565 word")
    end
  endgenerate

  wire ce = m_axis_tready || !m_axis_tvalid;

  wire [DATA_W-1:0] r = s_axis_tdata[CAM_RGB_R*DATA_W +: DATA_W];
  wire [DATA_W-1:0] g = s_axis_tdata[CAM_RGB_G*DATA_W +: DATA_W];
  wire [DATA_W-1:0] b = s_axis_tdata[CAM_RGB_B*DATA_W +: DATA_W];

  reg        valid_q;
  reg        last_q;
  reg        user_q;
  reg [15:0] word_q;

  always @(posedge clk) begin
    if (ce) begin
      word_q[RGB565_R_LSB +: RGB565_R_W] <= r[DATA_W-1 -: RGB565_R_W];
      word_q[RGB565_G_LSB +: RGB565_G_W] <= g[DATA_W-1 -: RGB565_G_W];
      word_q[RGB565_B_LSB +: RGB565_B_W] <= b[DATA_W-1 -: RGB565_B_W];
      last_q <= s_axis_tlast;
      user_q <= s_axis_tuser;
    end
  end

  always @(posedge clk) begin
    if (rst) begin
      valid_q <= 1'b0;
    end else if (ce) begin
      valid_q <= s_axis_tvalid;
    end
  end

  // The truncated low bits.
  wire unused_low = ^{r[DATA_W-RGB565_R_W-1:0], g[DATA_W-RGB565_G_W-1:0], b[DATA_W-RGB565_B_W-1:0]};

  assign s_axis_tready = ce;
  assign m_axis_tdata  = word_q;
  assign m_axis_tvalid = valid_q;
  assign m_axis_tlast  = last_q;
  assign m_axis_tuser  = user_q;

`ifdef FORMAL
  // Proven by `make formal` (docs/robustness.md) with free inputs: the output beat is held,
  // unchanged, until taken, and every input beat, tlast and tuser comes out exactly once.
  `include "helios_formal.vh"
  `HELIOS_FORMAL_RESET
  `HELIOS_FORMAL_AXIS_PIPE(valid_q, last_q, user_q)
`endif

endmodule

`default_nettype wire
