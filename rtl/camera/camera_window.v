// SPDX-License-Identifier: Apache-2.0
// 3x3 window over the demosaicer's slots: three stored rows in one block RAM, and the row choice OpenCV's border needs.
`default_nettype none

// docs/camera.md section 4.3; the item-keyed approach of harris_window3x3, with a third stored
// row. The RAM word at column x holds {row y-3, row y-2, row y-1}; a slot reads its column,
// and, if it carries a pixel of the frame (wr), writes it back one row older with its own
// pixel as row y-1. The column that enters the window is (y-3, y-2, y-1), or, for slot row 2,
// (y-2, y-1, incoming): the window centred on row 1 then serves output rows 0 and 1. The
// window shifts only on a valid item, so stalls and idles never disturb it.
module camera_window #(
  parameter integer DATA_W = 10,  // bits per raw pixel
  parameter integer WIDTH  = 752, // line buffer depth (largest frame width)
  parameter integer ADDR_W = 10,  // column bits, at least $clog2(WIDTH)
  parameter integer TAG_W  = 7    // tag carried alongside, unchanged
) (
  input  wire                clk,
  input  wire                rst,
  input  wire                ce_i,         // pipeline advance

  input  wire                in_valid_i,
  input  wire [DATA_W-1:0]   in_pix_i,
  input  wire [ADDR_W-1:0]   in_addr_i,    // the slot's column
  input  wire                in_wr_i,      // write the pixel into the line buffer
  input  wire                in_top_i,     // take (y-2, y-1, incoming) instead of (y-3, y-2, y-1)
  input  wire [TAG_W-1:0]    in_tag_i,

  output wire                out_valid_o,
  // Window word (r, c) at [(3*r + c)*DATA_W +: DATA_W]; r = 0 is the top row, c = 2 the newest
  // column. The centre is (1, 1).
  output wire [9*DATA_W-1:0] out_window_o,
  output wire [TAG_W-1:0]    out_tag_o
);

  generate
    if (WIDTH < 3) begin : gen_bad_width
      $error("camera_window: WIDTH must be at least 3");
    end
    if ((1 << ADDR_W) < WIDTH) begin : gen_bad_addr
      $error("camera_window: ADDR_W must hold a column of WIDTH");
    end
  endgenerate

  // Stage 1: the stored rows at this column, and the item itself.
  reg              s1_valid_q;
  reg [DATA_W-1:0] s1_pix_q;
  reg [ADDR_W-1:0] s1_addr_q;
  reg              s1_wr_q;
  reg              s1_top_q;
  reg [TAG_W-1:0]  s1_tag_q;

  wire [3*DATA_W-1:0] lb_rd_data;   // {row y-3, row y-2, row y-1} at this column

  always @(posedge clk) begin
    if (rst) begin
      s1_valid_q <= 1'b0;
    end else if (ce_i) begin
      s1_valid_q <= in_valid_i;
    end
  end

  always @(posedge clk) begin
    if (ce_i) begin
      s1_pix_q  <= in_pix_i;
      s1_addr_q <= in_addr_i;
      s1_wr_q   <= in_wr_i;
      s1_top_q  <= in_top_i;
      s1_tag_q  <= in_tag_i;
    end
  end

  // Each column moves up one row as it is written back.
  sdp_ram #(
    .DATA_W(3 * DATA_W),
    .DEPTH (WIDTH),
    .ADDR_W(ADDR_W)
  ) u_line_buffer (
    .clk      (clk),
    .wr_en_i  (ce_i && s1_valid_q && s1_wr_q),
    .wr_addr_i(s1_addr_q),
    .wr_data_i({lb_rd_data[2*DATA_W-1:0], s1_pix_q}),
    .rd_en_i  (ce_i && in_valid_i),
    .rd_addr_i(in_addr_i),
    .rd_data_o(lb_rd_data)
  );

  wire [DATA_W-1:0] row_m3 = lb_rd_data[3*DATA_W-1:2*DATA_W];
  wire [DATA_W-1:0] row_m2 = lb_rd_data[2*DATA_W-1:DATA_W];
  wire [DATA_W-1:0] row_m1 = lb_rd_data[DATA_W-1:0];
  wire [DATA_W-1:0] col_top = s1_top_q ? row_m2 : row_m3;
  wire [DATA_W-1:0] col_mid = s1_top_q ? row_m1 : row_m2;
  wire [DATA_W-1:0] col_bot = s1_top_q ? s1_pix_q : row_m1;

  // Stage 2: shift the new column {top, middle, bottom} into the window.
  reg              out_valid_q;
  reg [TAG_W-1:0]  out_tag_q;
  reg [DATA_W-1:0] win_q [0:8];

  always @(posedge clk) begin
    if (rst) begin
      out_valid_q <= 1'b0;
    end else if (ce_i) begin
      out_valid_q <= s1_valid_q;
    end
  end

  integer r;
  always @(posedge clk) begin
    if (ce_i && s1_valid_q) begin
      for (r = 0; r < 3; r = r + 1) begin
        win_q[3*r + 0] <= win_q[3*r + 1];
        win_q[3*r + 1] <= win_q[3*r + 2];
      end
      win_q[2] <= col_top;
      win_q[5] <= col_mid;
      win_q[8] <= col_bot;
    end
    if (ce_i) out_tag_q <= s1_tag_q;
  end

  genvar g;
  generate
    for (g = 0; g < 9; g = g + 1) begin : gen_out
      assign out_window_o[g*DATA_W +: DATA_W] = win_q[g];
    end
  endgenerate

  assign out_valid_o = out_valid_q;
  assign out_tag_o   = out_tag_q;

endmodule

`default_nettype wire
