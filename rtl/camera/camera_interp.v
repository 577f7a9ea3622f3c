// SPDX-License-Identifier: Apache-2.0
// Bilinear demosaicing arithmetic on a 3x3 window: the four rounded means, then R, G, B by the centre's site (OpenCV's Bayer2RGB_).
`default_nettype none

// docs/camera.md section 3.2. One register stage holds the means and the centre; the site
// select after it is combinational (the demosaicer's output stage registers it).
module camera_interp #(
  parameter integer DATA_W = 10, // bits per raw pixel and per output channel
  parameter integer TAG_W  = 5   // tag carried alongside, unchanged
) (
  input  wire                clk,
  input  wire                rst,
  input  wire                ce_i,          // pipeline advance

  input  wire                in_valid_i,
  input  wire [9*DATA_W-1:0] in_window_i,   // window3x3's layout, centre (1, 1)
  input  wire                in_col_red_i,  // the centre is in a column with red
  input  wire                in_row_red_i,  // the centre is in a row with red
  input  wire [TAG_W-1:0]    in_tag_i,

  output wire                out_valid_o,
  // {R, G, B}: channel c at [c*DATA_W +: DATA_W] (CAM_RGB_*)
  output wire [3*DATA_W-1:0] out_rgb_o,
  output wire [TAG_W-1:0]    out_tag_o
);

  `include "helios_formats.vh"

  function [DATA_W-1:0] at(input [9*DATA_W-1:0] w, input integer r, input integer c);
    at = w[(3*r + c)*DATA_W +: DATA_W];
  endfunction

  wire [DATA_W-1:0] nw = at(in_window_i, 0, 0);
  wire [DATA_W-1:0] n  = at(in_window_i, 0, 1);
  wire [DATA_W-1:0] ne = at(in_window_i, 0, 2);
  wire [DATA_W-1:0] wv = at(in_window_i, 1, 0);
  wire [DATA_W-1:0] c  = at(in_window_i, 1, 1);
  wire [DATA_W-1:0] e  = at(in_window_i, 1, 2);
  wire [DATA_W-1:0] sw = at(in_window_i, 2, 0);
  wire [DATA_W-1:0] s  = at(in_window_i, 2, 1);
  wire [DATA_W-1:0] se = at(in_window_i, 2, 2);

  // Sums with the rounding term; DATA_W + 2 bits hold four values plus 2.
  localparam [DATA_W+1:0] HALF4 = 2; // half of the divisor 4
  localparam [DATA_W:0]   HALF2 = 1; // half of the divisor 2
  wire [DATA_W+1:0] cross_sum = {2'b00, n} + {2'b00, s} + {2'b00, wv} + {2'b00, e} + HALF4;
  wire [DATA_W+1:0] diag_sum  = {2'b00, nw} + {2'b00, ne} + {2'b00, sw} + {2'b00, se} + HALF4;
  wire [DATA_W:0]   horiz_sum = {1'b0, wv} + {1'b0, e} + HALF2;
  wire [DATA_W:0]   vert_sum  = {1'b0, n} + {1'b0, s} + HALF2;

  reg              valid_q;
  reg [DATA_W-1:0] cross_q;
  reg [DATA_W-1:0] diag_q;
  reg [DATA_W-1:0] horiz_q;
  reg [DATA_W-1:0] vert_q;
  reg [DATA_W-1:0] centre_q;
  reg              col_red_q;
  reg              row_red_q;
  reg [TAG_W-1:0]  tag_q;

  always @(posedge clk) begin
    if (rst) begin
      valid_q <= 1'b0;
    end else if (ce_i) begin
      valid_q <= in_valid_i;
    end
  end

  always @(posedge clk) begin
    if (ce_i) begin
      cross_q   <= cross_sum[DATA_W+1:2];
      diag_q    <= diag_sum[DATA_W+1:2];
      horiz_q   <= horiz_sum[DATA_W:1];
      vert_q    <= vert_sum[DATA_W:1];
      centre_q  <= c;
      col_red_q <= in_col_red_i;
      row_red_q <= in_row_red_i;
      tag_q     <= in_tag_i;
    end
  end

  // The dropped fraction bits of the means.
  wire unused_frac = ^{cross_sum[1:0], diag_sum[1:0], horiz_sum[0], vert_sum[0]};

  // Section 3.2's table.
  reg [DATA_W-1:0] r_ch;
  reg [DATA_W-1:0] g_ch;
  reg [DATA_W-1:0] b_ch;
  always @(*) begin
    case ({row_red_q, col_red_q})
      2'b11: begin // red site
        r_ch = centre_q;  g_ch = cross_q;  b_ch = diag_q;
      end
      2'b00: begin // blue site
        r_ch = diag_q;    g_ch = cross_q;  b_ch = centre_q;
      end
      2'b10: begin // green in a red row
        r_ch = horiz_q;   g_ch = centre_q; b_ch = vert_q;
      end
      default: begin // green in a blue row
        r_ch = vert_q;    g_ch = centre_q; b_ch = horiz_q;
      end
    endcase
  end

  assign out_valid_o = valid_q;
  assign out_rgb_o[CAM_RGB_R*DATA_W +: DATA_W] = r_ch;
  assign out_rgb_o[CAM_RGB_G*DATA_W +: DATA_W] = g_ch;
  assign out_rgb_o[CAM_RGB_B*DATA_W +: DATA_W] = b_ch;
  assign out_tag_o = tag_q;

endmodule

`default_nettype wire
