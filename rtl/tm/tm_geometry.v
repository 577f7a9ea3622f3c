// SPDX-License-Identifier: Apache-2.0
// Search geometry of one template-matcher feature: search area, valid windows, and whether it is matched or dropped.
`default_nettype none

// docs/tm.md section 1, combinational in 14-bit signed arithmetic (every intermediate value of
// the 10-bit positions, 11/10-bit offsets and 10/9-bit sizes fits). The dispatcher evaluates it
// on the feature FIFO's head and registers the result when it takes the feature; the golden
// model's tm_area is the same computation (tb/tm/test_tm_geometry.cpp compares the two).
module tm_geometry (
  input  wire [9:0]  x_i,           // the feature in template image f
  input  wire [8:0]  y_i,
  input  wire [10:0] search_dx_i,   // signed offset of the search centre
  input  wire [9:0]  search_dy_i,
  input  wire [9:0]  tmpl_x_last_i, // width - 1 and height - 1 of image f
  input  wire [8:0]  tmpl_y_last_i,
  input  wire [9:0]  srch_x_last_i, // of image f + 1
  input  wire [8:0]  srch_y_last_i,

  output wire signed [13:0] sx0_o,         // search area's top-left column (a multiple of 4)
  output wire signed [13:0] sy0_o,         // and row
  output wire [5:0]  u_lo_o,        // valid windows u_lo..u_hi (0..56), v_lo..v_hi (0..24);
  output wire [5:0]  u_hi_o,        //   meaningful when ok_o
  output wire [4:0]  v_lo_o,
  output wire [4:0]  v_hi_o,
  output wire        tmpl_ok_o,     // the 8x8 template lies inside image f
  output wire        ok_o           // ... and some window is valid: the feature is matched
);

  wire signed [13:0] cx      = $signed({4'd0, x_i}) + $signed({{3{search_dx_i[10]}}, search_dx_i});
  wire signed [13:0] cy      = $signed({5'd0, y_i}) + $signed({{4{search_dy_i[9]}}, search_dy_i});
  wire signed [13:0] cx_m31  = cx - 14'sd31;
  wire signed [13:0] sx0     = {cx_m31[13:2], 2'b00};
  wire signed [13:0] sy0     = cy - 14'sd15;
  wire signed [13:0] u_hi_r  = $signed({4'd0, srch_x_last_i}) - 14'sd7 - sx0;
  wire signed [13:0] v_hi_r  = $signed({5'd0, srch_y_last_i}) - 14'sd7 - sy0;
  wire signed [13:0] u_lo    = (sx0 < 0) ? -sx0 : 14'sd0;
  wire signed [13:0] u_hi    = (u_hi_r < 14'sd56) ? u_hi_r : 14'sd56;
  wire signed [13:0] v_lo    = (sy0 < 0) ? -sy0 : 14'sd0;
  wire signed [13:0] v_hi    = (v_hi_r < 14'sd24) ? v_hi_r : 14'sd24;
  wire               tmpl_ok = (x_i >= 10'd3) && (y_i >= 9'd3) &&
                               ({1'b0, x_i} + 11'd4 <= {1'b0, tmpl_x_last_i}) &&
                               ({1'b0, y_i} + 10'd4 <= {1'b0, tmpl_y_last_i});

  assign sx0_o     = sx0;
  assign sy0_o     = sy0;
  assign u_lo_o    = u_lo[5:0];
  assign u_hi_o    = u_hi[5:0];
  assign v_lo_o    = v_lo[4:0];
  assign v_hi_o    = v_hi[4:0];
  assign tmpl_ok_o = tmpl_ok;
  assign ok_o      = tmpl_ok && (u_lo <= u_hi) && (v_lo <= v_hi);

  // The floor to a multiple of 4 drops two bits; the bounds outside 0..56 / 0..24 only matter
  // through the comparisons above.
  wire unused_bits = ^{cx_m31[1:0], u_lo[13:6], u_hi[13:6], v_lo[13:5], v_hi[13:5]};

endmodule

`default_nettype wire
