// SPDX-License-Identifier: Apache-2.0
// RGB565 to 8-bit HSV in five stages, bit-exact with OpenCV's cvtColor(COLOR_RGB2HSV) on the RGB888 expansion.
`default_nettype none

// docs/color.md section 1 is the specification. OpenCV's 8-bit RGB2HSV divides with two
// 256-entry reciprocal tables (hsv_shift = 12); here they are two small ROMs, so the
// datapath is compares, adds and two multipliers. The five stages (the thesis's count):
//   1  V = max, m = min, which channel is the max, the three channel differences
//   2  d = V - m, the hue numerator n; ROM read sdiv[V]
//   3  d * sdiv[V]; ROM read hdiv[d]
//   4  S = rounded (d * sdiv[V]) >> 12; n * hdiv[d]
//   5  H = rounded (n * hdiv[d]) >> 12, + 180 when negative
// All stages advance on one enable, ce = m_axis_tready || !m_axis_tvalid, which is also
// s_axis_tready (as in rgb565_to_gray): a stalled sink freezes the pipeline, nothing is lost.
module rgb565_to_hsv (
  input  wire                clk,
  input  wire                rst,

  input  wire [RGB565_W-1:0] s_axis_tdata,  // {R, G, B} (RGB565_*)
  input  wire                s_axis_tvalid,
  output wire                s_axis_tready,
  input  wire                s_axis_tlast,
  input  wire                s_axis_tuser,

  output wire [HSV_W-1:0]    m_axis_tdata,  // {V, S, H} (HSV_*), H in 0..179
  output wire                m_axis_tvalid,
  input  wire                m_axis_tready,
  output wire                m_axis_tlast,
  output wire                m_axis_tuser
);

  `include "helios_formats.vh"

  localparam [1:0] MAX_R = 2'd0;
  localparam [1:0] MAX_G = 2'd1;
  localparam [1:0] MAX_B = 2'd2;

  // round(N / i) = (2N + i) / (2i); docs/color.md 1.2 shows no entry is an exact half.
  function [19:0] sdiv_val(input integer i);
    integer unused_quot; // the quotient; only its low 20 bits can be non-zero
    begin
      unused_quot = (i == 0) ? 0 : (2 * 1044480 + i) / (2 * i); // round((255 << 12) / i)
      sdiv_val = unused_quot[19:0];
    end
  endfunction

  function [16:0] hdiv_val(input integer i);
    integer unused_quot; // the quotient; only its low 17 bits can be non-zero
    begin
      unused_quot = (i == 0) ? 0 : (2 * 122880 + i) / (2 * i);  // round((180 << 12) / (6 i))
      hdiv_val = unused_quot[16:0];
    end
  endfunction

  // Constant tables: synthesis maps them to LUT ROM (or block RAM), never written.
  reg [19:0] sdiv_rom [0:255];
  reg [16:0] hdiv_rom [0:255];
  integer i;
  initial begin
    for (i = 0; i < 256; i = i + 1) begin
      sdiv_rom[i] = sdiv_val(i);
      hdiv_rom[i] = hdiv_val(i);
    end
  end

  wire ce = m_axis_tready || !m_axis_tvalid;

  wire [7:0] r8;
  wire [7:0] g8;
  wire [7:0] b8;

  rgb565_expand u_expand (
    .rgb565_i(s_axis_tdata),
    .r8_o    (r8),
    .g8_o    (g8),
    .b8_o    (b8)
  );

  // Stage 1. Ties resolve as in OpenCV: R before G before B.
  wire       r_ge_g = (r8 >= g8);
  wire       r_ge_b = (r8 >= b8);
  wire       g_ge_b = (g8 >= b8);
  wire [1:0] max_sel = (r_ge_g && r_ge_b) ? MAX_R : (g_ge_b ? MAX_G : MAX_B);
  wire [7:0] max_c   = (max_sel == MAX_R) ? r8 : ((max_sel == MAX_G) ? g8 : b8);
  wire [7:0] min_c   = (!r_ge_g && !r_ge_b) ? r8 : (!g_ge_b ? g8 : b8);

  reg              s1_valid_q, s1_last_q, s1_user_q;
  reg        [7:0] s1_v_q;
  reg        [7:0] s1_m_q;
  reg        [1:0] s1_sel_q;
  reg signed [8:0] s1_gb_q;  // G - B
  reg signed [8:0] s1_br_q;  // B - R
  reg signed [8:0] s1_rg_q;  // R - G

  always @(posedge clk) begin
    if (ce) begin
      s1_last_q <= s_axis_tlast;
      s1_user_q <= s_axis_tuser;
      s1_v_q    <= max_c;
      s1_m_q    <= min_c;
      s1_sel_q  <= max_sel;
      s1_gb_q   <= $signed({1'b0, g8}) - $signed({1'b0, b8});
      s1_br_q   <= $signed({1'b0, b8}) - $signed({1'b0, r8});
      s1_rg_q   <= $signed({1'b0, r8}) - $signed({1'b0, g8});
    end
  end

  // Stage 2: n in -255..1275 needs 12 signed bits.
  wire        [7:0]  d1 = s1_v_q - s1_m_q;
  wire signed [11:0] d1_s = $signed({4'b0, d1});
  reg  signed [11:0] n1;

  always @(*) begin
    case (s1_sel_q)
      MAX_R:   n1 = {{3{s1_gb_q[8]}}, s1_gb_q};
      MAX_G:   n1 = {{3{s1_br_q[8]}}, s1_br_q} + (d1_s <<< 1);
      default: n1 = {{3{s1_rg_q[8]}}, s1_rg_q} + (d1_s <<< 2);
    endcase
  end

  reg               s2_valid_q, s2_last_q, s2_user_q;
  reg        [7:0]  s2_v_q;
  reg        [7:0]  s2_d_q;
  reg signed [11:0] s2_n_q;
  reg        [19:0] s2_sdiv_q;

  always @(posedge clk) begin
    if (ce) begin
      s2_last_q <= s1_last_q;
      s2_user_q <= s1_user_q;
      s2_v_q    <= s1_v_q;
      s2_d_q    <= d1;
      s2_n_q    <= n1;
      s2_sdiv_q <= sdiv_rom[s1_v_q];
    end
  end

  // Stage 3: d * sdiv[V] <= 1044480 (d <= V), 21 bits of the 28-bit product.
  reg               s3_valid_q, s3_last_q, s3_user_q;
  reg        [7:0]  s3_v_q;
  reg signed [11:0] s3_n_q;
  reg        [27:0] s3_sprod_q;
  reg        [16:0] s3_hdiv_q;

  always @(posedge clk) begin
    if (ce) begin
      s3_last_q  <= s2_last_q;
      s3_user_q  <= s2_user_q;
      s3_v_q     <= s2_v_q;
      s3_n_q     <= s2_n_q;
      s3_sprod_q <= s2_d_q * s2_sdiv_q;
      s3_hdiv_q  <= hdiv_rom[s2_d_q];
    end
  end

  // Stage 4: |n * hdiv[d]| < 2^21 (|n| <= 5d, hdiv[d] ~ 122880 / d), kept in 30 signed bits.
  wire [27:0] s_sum = s3_sprod_q + 28'd2048;

  reg               s4_valid_q, s4_last_q, s4_user_q;
  reg        [7:0]  s4_v_q;
  reg        [7:0]  s4_s_q;
  reg signed [29:0] s4_hprod_q;

  always @(posedge clk) begin
    if (ce) begin
      s4_last_q  <= s3_last_q;
      s4_user_q  <= s3_user_q;
      s4_v_q     <= s3_v_q;
      s4_s_q     <= s_sum[19:12];
      s4_hprod_q <= s3_n_q * $signed({1'b0, s3_hdiv_q});
    end
  end

  // Stage 5: floor((n * hdiv + 2048) / 4096) is -30..150; a negative hue wraps by 180.
  wire signed [29:0] h_sum = s4_hprod_q + 30'sd2048;
  wire        [7:0]  h_q   = h_sum[19:12];
  wire        [7:0]  h_out = h_sum[29] ? h_q + 8'd180 : h_q;

  reg       s5_valid_q, s5_last_q, s5_user_q;
  reg [7:0] s5_h_q;
  reg [7:0] s5_s_q;
  reg [7:0] s5_v_q;

  always @(posedge clk) begin
    if (ce) begin
      s5_last_q <= s4_last_q;
      s5_user_q <= s4_user_q;
      s5_h_q    <= h_out;
      s5_s_q    <= s4_s_q;
      s5_v_q    <= s4_v_q;
    end
  end

  reg [HSV_W-1:0] hsv_word;
  always @(*) begin
    hsv_word                        = {HSV_W{1'b0}};
    hsv_word[HSV_H_LSB +: HSV_H_W] = s5_h_q;
    hsv_word[HSV_S_LSB +: HSV_S_W] = s5_s_q;
    hsv_word[HSV_V_LSB +: HSV_V_W] = s5_v_q;
  end

  // Only the valid bits are control state; the data registers are qualified by them.
  always @(posedge clk) begin
    if (rst) begin
      s1_valid_q <= 1'b0;
      s2_valid_q <= 1'b0;
      s3_valid_q <= 1'b0;
      s4_valid_q <= 1'b0;
      s5_valid_q <= 1'b0;
    end else if (ce) begin
      s1_valid_q <= s_axis_tvalid;
      s2_valid_q <= s1_valid_q;
      s3_valid_q <= s2_valid_q;
      s4_valid_q <= s3_valid_q;
      s5_valid_q <= s4_valid_q;
    end
  end

  // Range facts of docs/color.md 1.3: S < 256 so s_sum[27:20] is 0; h_sum lies in
  // [-30 * 4096, 151 * 4096), so bits 28:20 only repeat the sign; the fractions are dropped.
  wire unused_bits = ^{s_sum[27:20], s_sum[11:0], h_sum[28:20], h_sum[11:0]};

  assign s_axis_tready = ce;
  assign m_axis_tdata  = hsv_word;
  assign m_axis_tvalid = s5_valid_q;
  assign m_axis_tlast  = s5_last_q;
  assign m_axis_tuser  = s5_user_q;

`ifdef FORMAL
  // Proven by `make formal` (docs/robustness.md) with free inputs: the output beat is held,
  // unchanged, until taken, and every input beat, tlast and tuser comes out exactly once.
  `include "helios_formal.vh"
  `HELIOS_FORMAL_RESET
  `HELIOS_FORMAL_AXIS_PIPE({s5_valid_q, s4_valid_q, s3_valid_q, s2_valid_q, s1_valid_q},
                          {s5_last_q, s4_last_q, s3_last_q, s2_last_q, s1_last_q},
                          {s5_user_q, s4_user_q, s3_user_q, s2_user_q, s1_user_q})
`endif

endmodule

`default_nettype wire
