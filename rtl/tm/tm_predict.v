// SPDX-License-Identifier: Apache-2.0
// Per-feature search offset of the template matcher: the global offset plus a feature's displacement under a predicted similarity.
`default_nettype none

// docs/tm.md section 1. Software predicts the next frame's motion as a similarity with linear
// part I + [a -b; b a] / 2^16 and writes a, b (Q0.16) and the rounded translation (the global
// search_dx_i / search_dy_i); each feature at (x, y) is then searched about its predicted
// place, so a fast turn moves the corner features' areas with them:
//   dx = sat11(search_dx + ((a x - b y + 2^15) >>> 16)),
//   dy = sat10(search_dy + ((b x + a y + 2^15) >>> 16)).
// Combinational (four 16 x 11 products and their sums), between the feature FIFO's head and
// tm_geometry, so the dispatcher's cycles per feature do not change; with a = b = 0 the result
// is the global offset, as before this block existed. The golden model's tm_offset is the same
// computation (tb/tm/test_tm_predict.cpp compares the two).
module tm_predict (
  input  wire [9:0]  x_i,          // the feature in template image f
  input  wire [8:0]  y_i,
  input  wire [10:0] search_dx_i,  // signed global offset of the search centre
  input  wire [9:0]  search_dy_i,
  input  wire [15:0] pred_a_i,     // signed Q0.16: scale cos(theta) - 1 of the predicted step
  input  wire [15:0] pred_b_i,     // signed Q0.16: scale sin(theta)

  output wire [10:0] dx_o,         // signed offset of this feature's search centre
  output wire [9:0]  dy_o
);

  wire signed [15:0] a  = pred_a_i;
  wire signed [15:0] b  = pred_b_i;
  wire signed [10:0] xs = {1'b0, x_i};
  wire signed [9:0]  ys = {1'b0, y_i};

  // |a x| < 2^25 and |b y| < 2^24, so 28 bits hold each sum with its rounding constant.
  wire signed [27:0] ax = a * xs;
  wire signed [27:0] bx = b * xs;
  wire signed [27:0] ay = a * ys;
  wire signed [27:0] by = b * ys;
  wire signed [27:0] sum_x = ax - by + 28'sd32768;
  wire signed [27:0] sum_y = bx + ay + 28'sd32768;
  // Arithmetic shift: the floor of the rounded quotient, |.| <= 768.
  wire signed [11:0] px = sum_x[27:16];
  wire signed [11:0] py = sum_y[27:16];

  wire signed [12:0] tx = $signed({{2{search_dx_i[10]}}, search_dx_i}) + $signed({px[11], px});
  wire signed [12:0] ty = $signed({{3{search_dy_i[9]}}, search_dy_i}) + $signed({py[11], py});

  // Saturate to the offset inputs' ranges, so a large prediction cannot wrap to the far side.
  assign dx_o = (tx > 13'sd1023)  ? 11'h3FF :
                (tx < -13'sd1024) ? 11'h400 : tx[10:0];
  assign dy_o = (ty > 13'sd511)  ? 10'h1FF :
                (ty < -13'sd512) ? 10'h200 : ty[9:0];

  // The rounding dropped the fraction bits.
  wire unused_bits = ^{sum_x[15:0], sum_y[15:0]};

endmodule

`default_nettype wire
