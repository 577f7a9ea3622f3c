// SPDX-License-Identifier: Apache-2.0
// RGB565 to RGB888 by bit replication: the one expansion rgb565_to_gray and rgb565_to_hsv both use.
`default_nettype none

// docs/rgb565_to_gray.md section 1.1: each channel is widened to 8 bits by repeating its top
// bits below it, so 0 stays 0 and full scale becomes 255 (OpenCV's COLOR_BGR5652RGB would
// zero-fill instead). Combinational: the caller registers the result where its pipeline needs.
module rgb565_expand (
  input  wire [RGB565_W-1:0] rgb565_i, // {R, G, B} (RGB565_*)
  output wire [7:0]          r8_o,
  output wire [7:0]          g8_o,
  output wire [7:0]          b8_o
);

  `include "helios_formats.vh"

  wire [RGB565_R_W-1:0] r = rgb565_i[RGB565_R_LSB +: RGB565_R_W];
  wire [RGB565_G_W-1:0] g = rgb565_i[RGB565_G_LSB +: RGB565_G_W];
  wire [RGB565_B_W-1:0] b = rgb565_i[RGB565_B_LSB +: RGB565_B_W];

  assign r8_o = {r, r[RGB565_R_W-1 -: 8 - RGB565_R_W]};
  assign g8_o = {g, g[RGB565_G_W-1 -: 8 - RGB565_G_W]};
  assign b8_o = {b, b[RGB565_B_W-1 -: 8 - RGB565_B_W]};

endmodule

`default_nettype wire
