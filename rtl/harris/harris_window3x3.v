// SPDX-License-Identifier: Apache-2.0
// 3x3 sliding window over a raster stream: two rows in block RAM plus the incoming row.
`default_nettype none
`include "helios_check.vh"

// Items are keyed by their column tag, not by clock cycles: the window shifts only on a
// valid item, so source idles and pipeline bubbles never disturb the geometry. The window
// for an item at linear raster position i is centred on position i - WIDTH - 1; column
// wrap-around at the image edge only ever reaches centres that the core defines as border.
module harris_window3x3 #(
  parameter integer DATA_W = 8,   // bits per item
  parameter integer WIDTH  = 640, // items per row
  parameter integer TAG_W  = 21   // tag carried alongside; tag[ADDR_W-1:0] is the item's column
) (
  input  wire                  clk,
  input  wire                  rst,
  input  wire                  ce_i,        // pipeline advance
  input  wire                  in_valid_i,
  input  wire [DATA_W-1:0]     in_data_i,
  input  wire [TAG_W-1:0]      in_tag_i,
  output wire                  out_valid_o,
  // Window word (r, c) at [(3*r + c)*DATA_W +: DATA_W]; r = 0 is the oldest row (top),
  // c = 2 the newest column (right). The centre is (1, 1).
  output wire [9*DATA_W-1:0]   out_window_o,
  output wire [TAG_W-1:0]      out_tag_o
);

  localparam integer ADDR_W = (WIDTH <= 2) ? 1 : $clog2(WIDTH);

  generate
    if (WIDTH < 3) begin : gen_bad_width
      `HELIOS_PARAM_ERROR("harris_window3x3: WIDTH must be at least 3")
    end
    if (TAG_W < ADDR_W) begin : gen_bad_tag
      `HELIOS_PARAM_ERROR("harris_window3x3: the tag must hold the column address")
    end
  endgenerate

  // Stage 1: the line buffer read for the incoming column, and the item itself.
  reg              s1_valid_q;
  reg [DATA_W-1:0] s1_data_q;
  reg [TAG_W-1:0]  s1_tag_q;

  wire [2*DATA_W-1:0] lb_rd_data;   // {row y-2, row y-1} at this column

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
    end
  end

  // The column moves up one row as it is written back: the RAM always holds the two rows
  // above the incoming one.
  sdp_ram #(
    .DATA_W(2 * DATA_W),
    .DEPTH (WIDTH),
    .ADDR_W(ADDR_W)
  ) u_line_buffer (
    .clk      (clk),
    .wr_en_i  (ce_i && s1_valid_q),
    .wr_addr_i(s1_tag_q[ADDR_W-1:0]),
    .wr_data_i({lb_rd_data[DATA_W-1:0], s1_data_q}),
    .rd_en_i  (ce_i && in_valid_i),
    .rd_addr_i(in_tag_i[ADDR_W-1:0]),
    .rd_data_o(lb_rd_data)
  );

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
      win_q[2] <= lb_rd_data[2*DATA_W-1:DATA_W];
      win_q[5] <= lb_rd_data[DATA_W-1:0];
      win_q[8] <= s1_data_q;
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
