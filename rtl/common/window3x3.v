// SPDX-License-Identifier: Apache-2.0
// 3x3 sliding window over a raster stream of items: the rows above the incoming one in block RAM, the window in registers.
`default_nettype none
`include "helios_check.vh"

// Items are keyed by their column tag, not by clock cycles: the window shifts only on a valid
// item, so source idles and pipeline bubbles never disturb the geometry. The RAM word at column
// x holds the ROWS rows above the incoming one; an item reads its column and, if in_wr_i, writes
// it back one row older with its own data as the newest row. The column that enters the window
// is (y-2, y-1, incoming): the window for an item at raster position i is centred on position
// i - WIDTH - 1 (harris_core: column wrap-around at the image edge only reaches centres it
// defines as border). With ROWS = 3 an item may instead take (y-3, y-2, y-1) (in_top_i low):
// camera_demosaic's window centred on the row above, which its OpenCV border rule needs.
module window3x3 #(
  parameter integer DATA_W = 8,   // bits per item
  parameter integer WIDTH  = 640, // items per row (line buffer depth)
  parameter integer ROWS   = 2,   // rows stored: 2, or 3 to choose the window's rows per item
  parameter integer TAG_W  = 21   // tag carried alongside; tag[ADDR_W-1:0] is the item's column
) (
  input  wire                  clk,
  input  wire                  rst,
  input  wire                  ce_i,        // pipeline advance
  input  wire                  in_valid_i,
  input  wire [DATA_W-1:0]     in_data_i,
  input  wire [TAG_W-1:0]      in_tag_i,
  input  wire                  in_wr_i,     // store this item in the line buffer
  input  wire                  in_top_i,    // ROWS = 3: window column (y-2, y-1, incoming), else (y-3, y-2, y-1)
  output wire                  out_valid_o,
  // Window word (r, c) at [(3*r + c)*DATA_W +: DATA_W]; r = 0 is the oldest row (top),
  // c = 2 the newest column (right). The centre is (1, 1).
  output wire [9*DATA_W-1:0]   out_window_o,
  output wire [TAG_W-1:0]      out_tag_o
);

  localparam integer ADDR_W = (WIDTH <= 2) ? 1 : $clog2(WIDTH);

  generate
    if (WIDTH < 3) begin : gen_bad_width
      `HELIOS_PARAM_ERROR("window3x3: WIDTH must be at least 3")
    end
    if (TAG_W < ADDR_W) begin : gen_bad_tag
      `HELIOS_PARAM_ERROR("window3x3: the tag must hold the column address")
    end
    if (ROWS != 2 && ROWS != 3) begin : gen_bad_rows
      `HELIOS_PARAM_ERROR("window3x3: ROWS must be 2 or 3")
    end
  endgenerate

  // Stage 1: the line buffer read for the incoming column, and the item itself.
  reg              s1_valid_q;
  reg [DATA_W-1:0] s1_data_q;
  reg [TAG_W-1:0]  s1_tag_q;
  reg              s1_wr_q;
  reg              s1_top_q;

  wire [ROWS*DATA_W-1:0] lb_rd_data;   // {row y-ROWS, ..., row y-1} at this column

  always @(posedge clk) begin
    if (rst) begin
      s1_valid_q <= 1'b0;
    end else if (ce_i) begin
      s1_valid_q <= in_valid_i;
    end
  end

  always @(posedge clk) begin
    if (ce_i) begin
      s1_data_q <= in_data_i;
      s1_tag_q  <= in_tag_i;
      s1_wr_q   <= in_wr_i;
      s1_top_q  <= in_top_i;
    end
  end

  // The column moves up one row as it is written back.
  sdp_ram #(
    .DATA_W(ROWS * DATA_W),
    .DEPTH (WIDTH),
    .ADDR_W(ADDR_W)
  ) u_line_buffer (
    .clk      (clk),
    .wr_en_i  (ce_i && s1_valid_q && s1_wr_q),
    .wr_addr_i(s1_tag_q[ADDR_W-1:0]),
    .wr_data_i({lb_rd_data[(ROWS-1)*DATA_W-1:0], s1_data_q}),
    .rd_en_i  (ce_i && in_valid_i),
    .rd_addr_i(in_tag_i[ADDR_W-1:0]),
    .rd_data_o(lb_rd_data)
  );

  // The column {top, middle, bottom} that enters the window.
  wire [DATA_W-1:0] col_top;
  wire [DATA_W-1:0] col_mid;
  wire [DATA_W-1:0] col_bot;

  generate
    if (ROWS == 3) begin : gen_three_rows
      assign col_top = s1_top_q ? lb_rd_data[2*DATA_W-1:DATA_W] : lb_rd_data[3*DATA_W-1:2*DATA_W];
      assign col_mid = s1_top_q ? lb_rd_data[DATA_W-1:0]        : lb_rd_data[2*DATA_W-1:DATA_W];
      assign col_bot = s1_top_q ? s1_data_q                     : lb_rd_data[DATA_W-1:0];
    end else begin : gen_two_rows
      assign col_top = lb_rd_data[2*DATA_W-1:DATA_W];
      assign col_mid = lb_rd_data[DATA_W-1:0];
      assign col_bot = s1_data_q;
      // With two rows every window column is (y-2, y-1, incoming).
      wire unused_top = s1_top_q;
    end
  endgenerate

  // Stage 2: shift the new column into the window.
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
