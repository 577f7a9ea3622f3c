// SPDX-License-Identifier: Apache-2.0
// Harris response det(G) - k*trace(G)^2 in fixed point, truncated to the 13-bit strength.
`default_nettype none

// docs/harris.md section 1.4: the window sums are brought back to 12 bits so that det fits
// in 24 bits and trace^2 in 26 bits (the thesis's widths), k = 41/1024, and the strength is
// R[23:11] of the positive responses. Border positions (section 1.5) are forced to 0 here,
// from the item's tag: a response leaves this stage for raster position i - 2W - 2 when the
// item at position i = (x, y) entered the core, so the centre is inside the border exactly
// when x >= 4, y >= 4 and the item was still inside the image (not a flush item).
module harris_response (
  input  wire                    clk,
  input  wire                    rst,
  input  wire                    ce_i,
  input  wire                    in_valid_i,
  input  wire [16:0]             in_sxx_i,
  input  wire [16:0]             in_syy_i,
  input  wire [17:0]             in_sxy_i,       // signed
  input  wire [HARRIS_TAG_W-1:0] in_tag_i,       // {in_image, y, x} of the item that entered the core
  output wire                    out_valid_o,
  output wire [12:0]             out_strength_o,
  output wire [HARRIS_TAG_W-1:0] out_tag_o
);

  `include "helios_formats.vh"

  localparam integer TAG_W = HARRIS_TAG_W;

  // Stage 1: the three products (three DSP multipliers).
  wire        [11:0] a  = in_sxx_i[16:5];
  wire        [11:0] b  = in_syy_i[16:5];
  // c = Sxy / 32 rounded toward zero (docs/harris.md 1.2: mirror symmetry).
  wire        [17:0] sxy_r = in_sxy_i + {13'd0, {5{in_sxy_i[17]}}};
  wire signed [12:0] c  = sxy_r[17:5];
  wire        [12:0] tr = {1'b0, a} + {1'b0, b};

  reg             s1_valid_q;
  reg [TAG_W-1:0] s1_tag_q;
  reg [23:0]      ab_q;
  reg [23:0]      cc_q;      // c*c < 2^24 for |c| <= 4096
  reg [25:0]      trsq_q;

  wire signed [25:0] cc_full = c * c;

  always @(posedge clk) begin
    if (ce_i) begin
      ab_q     <= a * b;
      cc_q     <= cc_full[23:0];
      trsq_q   <= tr * tr;
      s1_tag_q <= in_tag_i;
    end
  end

  // Stage 2: det and k * trace^2 (a constant multiply: shifts and adds).
  reg             s2_valid_q;
  reg [TAG_W-1:0] s2_tag_q;
  reg [25:0]      det_q;     // signed
  reg [21:0]      ktr_q;     // (41 * trace^2) >> 10 < 2^21

  wire [31:0] ktr_full = trsq_q * 32'd41;

  always @(posedge clk) begin
    if (ce_i) begin
      det_q    <= {2'b00, ab_q} - {2'b00, cc_q};
      ktr_q    <= ktr_full[31:10];
      s2_tag_q <= s1_tag_q;
    end
  end

  // Stage 3: the response, its top 13 positive bits, and the border mask.
  reg             s3_valid_q;
  reg [TAG_W-1:0] s3_tag_q;
  reg [12:0]      strength_q;

  wire signed [25:0] resp = $signed(det_q) - $signed({4'b0000, ktr_q});
  wire [9:0] tag_x = s2_tag_q[HARRIS_TAG_X_LSB +: HARRIS_TAG_X_W];
  wire [9:0] tag_y = s2_tag_q[HARRIS_TAG_Y_LSB +: HARRIS_TAG_Y_W];
  wire interior = (tag_x >= 10'd4) && (tag_y >= 10'd4) && s2_tag_q[HARRIS_TAG_IN_LSB];

  always @(posedge clk) begin
    if (ce_i) begin
      strength_q <= (interior && (resp > 26'sd0)) ? resp[23:11] : 13'd0;
      s3_tag_q   <= s2_tag_q;
    end
  end

  always @(posedge clk) begin
    if (rst) begin
      s1_valid_q <= 1'b0;
      s2_valid_q <= 1'b0;
      s3_valid_q <= 1'b0;
    end else if (ce_i) begin
      s1_valid_q <= in_valid_i;
      s2_valid_q <= s1_valid_q;
      s3_valid_q <= s2_valid_q;
    end
  end

  // Bits the fixed-point spec drops on purpose (section 1.4).
  wire unused_bits = ^{in_sxx_i[4:0], in_syy_i[4:0], sxy_r[4:0], cc_full[25:24],
                       ktr_full[9:0], resp[25:24], resp[10:0]};

  assign out_valid_o    = s3_valid_q;
  assign out_strength_o = strength_q;
  assign out_tag_o      = s3_tag_q;

endmodule

`default_nettype wire
