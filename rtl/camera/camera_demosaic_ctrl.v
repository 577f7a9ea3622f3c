// SPDX-License-Identifier: Apache-2.0
// Input side of the demosaicer: framing (broken frames are cut), the slot raster with its end-of-frame flush, and each slot's tag.
`default_nettype none

// docs/camera.md sections 4.1 and 4.3. A frame is (H + 2) * W + 2 slots in raster order
// (sx, sy): the first W * H carry the frame's pixels, the rest (the flush) are generated here
// while s_axis_tready is 0. Each slot leaves with a tag computed once from its position and the
// frame's settings, so later stages need no counters and a new frame's settings never reach an
// older frame's slots. The geometry comes from width_i/height_i, sampled with the tuser beat; a
// beat that breaks the framing cuts the frame: it produces no more slots, and no flush.
module camera_demosaic_ctrl #(
  parameter integer WIDTH  = 752, // largest frame width, 3..1024 (line buffer depth)
  parameter integer HEIGHT = 480, // largest frame height, 3..1021
  parameter integer DATA_W = 10,  // bits per raw pixel
  parameter integer ADDR_W = 10,  // column bits, $clog2(WIDTH)
  parameter integer ROW_W  = 9    // slot row bits, $clog2(HEIGHT + 3)
) (
  input  wire              clk,
  input  wire              rst,
  input  wire              ce_i,          // pipeline advance

  input  wire [DATA_W-1:0] s_axis_tdata,
  input  wire              s_axis_tvalid,
  output wire              s_axis_tready,
  input  wire              s_axis_tlast,
  input  wire              s_axis_tuser,

  input  wire [10:0]       width_i,       // 3..WIDTH, sampled with tuser
  input  wire [9:0]        height_i,      // 3..HEIGHT
  input  wire [1:0]        pattern_i,     // formats::camera pattern code: {red row, red column}
  input  wire              err_clear_i,

  output wire              item_valid_o,  // one slot
  output wire [DATA_W-1:0] item_pix_o,    // its pixel (slots of the flush carry none)
  output wire [ADDR_W-1:0] item_addr_o,   // its column sx: the line-buffer address
  output wire              item_wr_o,     // sy < H: the pixel goes into the line buffer
  output wire              item_top_o,    // sy = 2: the window column is (y-2, y-1, incoming)
  output wire              item_col_red_o, // the window centre (sx - 1, row) is in a red column
  output wire              item_row_red_o, // ... in a red row
  output wire              item_out_o,    // the slot sends output pixel (sy*W + sx) - 2W - 2
  output wire              item_user_o,   // ... which is (0, 0)
  output wire              item_last_o,   // ... which ends its line
  output wire              item_fresh_o,  // ... whose value is this slot's result (x' = 0)
  output wire              item_keep_o,   // this slot's result is kept for the next outputs
  output wire [4:0]        frame_err_o    // sticky, formats::framing layout
);

  `include "helios_formats.vh"

  localparam [1:0] S_IDLE  = 2'd0; // waiting for a tuser beat
  localparam [1:0] S_RECV  = 2'd1; // receiving the frame's pixels
  localparam [1:0] S_FLUSH = 2'd2; // the 2W + 2 slots after the last pixel
  localparam [1:0] S_DROP  = 2'd3; // the frame was cut: dropping beats until tuser

  localparam integer WIDTH_M1_I  = WIDTH - 1;
  localparam integer HEIGHT_M1_I = HEIGHT - 1;
  localparam [ADDR_W-1:0] X_LAST_MAX = WIDTH_M1_I[ADDR_W-1:0];
  localparam [ROW_W-1:0]  Y_LAST_MAX = HEIGHT_M1_I[ROW_W-1:0];
  localparam [10:0]       WIDTH_MAX  = WIDTH[10:0];
  localparam [9:0]        HEIGHT_MAX = HEIGHT[9:0];
  localparam [ROW_W-1:0]  ROW_2      = 2;
  localparam [ROW_W-1:0]  ROW_3      = 3;
  localparam [ADDR_W-1:0] COL_1      = 1;
  localparam [ADDR_W-1:0] COL_2      = 2;

  // The tag of slot (sx, sy) of a frame with x_last = W - 1, y_last = H - 1 and red at
  // (rx, ry): {wr, top, col_red, row_red, out, user, last, fresh, keep}.
  function [8:0] slot_tag(input [ADDR_W-1:0] sx, input [ROW_W-1:0] sy,
                          input [ROW_W-1:0] y_last, input rx, input ry);
    reg cy0;      // parity of the centre row clamp(sy - 2, 1, H - 2)
    reg out;
    begin
      if (sy <= ROW_3)       cy0 = 1'b1;
      else if (sy > y_last)  cy0 = ~y_last[0];
      else                   cy0 = sy[0];
      // Output (x', y') leaves at slot (y' + 2) * W + x' + 2: columns 0 and 1 of a slot row
      // carry the last two pixels of the output row before.
      if (sx >= COL_2) out = (sy >= ROW_2) && (sy <= y_last + ROW_2);
      else             out = (sy >= ROW_3) && (sy <= y_last + ROW_3);
      slot_tag = {sy <= y_last,              // wr
                  sy == ROW_2,               // top
                  (~sx[0]) == rx,            // centre column sx - 1 is red's
                  cy0 == ry,                 // centre row is red's
                  out,
                  (sx == COL_2) && (sy == ROW_2),
                  (sx == COL_1) && out,
                  sx == COL_2,
                  sx >= COL_2};
    end
  endfunction

  reg [1:0]        state_q, state_d;
  reg [ADDR_W-1:0] sx_q, sx_d;          // the next slot
  reg [ROW_W-1:0]  sy_q, sy_d;
  reg [ADDR_W-1:0] x_last_q, x_last_d;  // this frame's W - 1
  reg [ROW_W-1:0]  y_last_q, y_last_d;  // this frame's H - 1
  reg              rx_q, rx_d;
  reg              ry_q, ry_d;
  reg [4:0]        err_q, err_d;
  reg [4:0]        err_set;

  reg              item_valid_q, item_valid_d;
  reg [DATA_W-1:0] item_pix_q, item_pix_d;
  reg [ADDR_W-1:0] item_addr_q, item_addr_d;
  reg [8:0]        item_tag_q, item_tag_d;

  wire accepting = (state_q != S_FLUSH);
  wire hs        = s_axis_tvalid && ce_i && accepting;

  wire       size_ok   = (width_i >= 11'd3) && (width_i <= WIDTH_MAX) &&
                         (height_i >= 10'd3) && (height_i <= HEIGHT_MAX);
  wire [10:0] w_m1     = width_i - 11'd1;
  wire [9:0]  h_m1     = height_i - 10'd1;
  wire [ADDR_W-1:0] x_last_in = size_ok ? w_m1[ADDR_W-1:0] : X_LAST_MAX;
  wire [ROW_W-1:0]  y_last_in = size_ok ? h_m1[ROW_W-1:0] : Y_LAST_MAX;
  // Bits above the build's column and row widths: zero whenever size_ok.
  wire unused_m1 = ^{w_m1, h_m1};

  wire at_x_last = (sx_q == x_last_q);
  wire [ADDR_W-1:0] sx_next = at_x_last ? {ADDR_W{1'b0}} : sx_q + 1'b1;
  wire [ROW_W-1:0]  sy_next = at_x_last ? sy_q + 1'b1 : sy_q;
  wire last_pixel = at_x_last && (sy_q == y_last_q);
  wire last_slot  = (sx_q == COL_1) && (sy_q == y_last_q + ROW_3);

  reg emit;  // the slot (sx_q, sy_q) of the open frame leaves, and the raster advances

  always @(*) begin
    state_d      = state_q;
    sx_d         = sx_q;
    sy_d         = sy_q;
    x_last_d     = x_last_q;
    y_last_d     = y_last_q;
    rx_d         = rx_q;
    ry_d         = ry_q;
    err_set      = 5'b00000;
    emit         = 1'b0;
    item_valid_d = 1'b0;
    item_pix_d   = item_pix_q;
    item_addr_d  = item_addr_q;
    item_tag_d   = item_tag_q;

    case (state_q)
      S_FLUSH: begin
        if (ce_i) begin
          emit = 1'b1;
          if (last_slot) state_d = S_IDLE;
        end
      end

      default: begin // S_IDLE, S_RECV, S_DROP
        if (hs) begin
          if (s_axis_tuser) begin
            // A frame starts (in S_RECV the open frame is cut short by it).
            if (state_q == S_RECV) err_set[FRAME_ERR_SOF_EARLY_LSB] = 1'b1;
            if (!size_ok) err_set[FRAME_ERR_SIZE_LSB] = 1'b1;
            x_last_d = x_last_in;
            y_last_d = y_last_in;
            rx_d     = pattern_i[CAM_PATTERN_RED_X_LSB];
            ry_d     = pattern_i[CAM_PATTERN_RED_Y_LSB];
            if (s_axis_tlast) begin
              // Pixel (0, 0) cannot end a line of W >= 3: the new frame is cut at once.
              err_set[FRAME_ERR_EOL_EARLY_LSB] = 1'b1;
              state_d = S_DROP;
            end else begin
              // Slot (0, 0) of the new frame, tagged with its settings.
              item_valid_d = 1'b1;
              item_pix_d   = s_axis_tdata;
              item_addr_d  = {ADDR_W{1'b0}};
              item_tag_d   = slot_tag({ADDR_W{1'b0}}, {ROW_W{1'b0}}, y_last_in,
                                      pattern_i[CAM_PATTERN_RED_X_LSB],
                                      pattern_i[CAM_PATTERN_RED_Y_LSB]);
              sx_d         = {{(ADDR_W-1){1'b0}}, 1'b1};
              sy_d         = {ROW_W{1'b0}};
              state_d      = S_RECV;
            end
          end else if (state_q == S_IDLE) begin
            err_set[FRAME_ERR_SOF_LATE_LSB] = 1'b1;
          end else if (state_q == S_RECV) begin
            if (s_axis_tlast != at_x_last) begin
              err_set[FRAME_ERR_EOL_EARLY_LSB] = s_axis_tlast;
              err_set[FRAME_ERR_EOL_LATE_LSB]  = !s_axis_tlast;
              state_d = S_DROP;
            end else begin
              emit       = 1'b1;
              item_pix_d = s_axis_tdata;
              if (last_pixel) state_d = S_FLUSH;
            end
          end
        end
      end
    endcase

    if (emit) begin
      item_valid_d = 1'b1;
      item_addr_d  = sx_q;
      item_tag_d   = slot_tag(sx_q, sy_q, y_last_q, rx_q, ry_q);
      sx_d         = sx_next;
      sy_d         = sy_next;
    end

    err_d = (err_clear_i ? 5'b00000 : err_q) | err_set;
  end

  // Control state is reset; the item's data, column and tag are qualified by item_valid_q.
  always @(posedge clk) begin
    if (rst) begin
      state_q      <= S_IDLE;
      sx_q         <= {ADDR_W{1'b0}};
      sy_q         <= {ROW_W{1'b0}};
      x_last_q     <= X_LAST_MAX;
      y_last_q     <= Y_LAST_MAX;
      rx_q         <= 1'b0;
      ry_q         <= 1'b0;
      err_q        <= 5'b00000;
      item_valid_q <= 1'b0;
    end else begin
      state_q      <= state_d;
      sx_q         <= sx_d;
      sy_q         <= sy_d;
      x_last_q     <= x_last_d;
      y_last_q     <= y_last_d;
      rx_q         <= rx_d;
      ry_q         <= ry_d;
      err_q        <= err_d;
      if (ce_i) item_valid_q <= item_valid_d;
    end
  end

  always @(posedge clk) begin
    if (ce_i) begin
      item_pix_q  <= item_pix_d;
      item_addr_q <= item_addr_d;
      item_tag_q  <= item_tag_d;
    end
  end

  assign s_axis_tready  = ce_i && accepting;
  assign item_valid_o   = item_valid_q;
  assign item_pix_o     = item_pix_q;
  assign item_addr_o    = item_addr_q;
  assign {item_wr_o, item_top_o, item_col_red_o, item_row_red_o, item_out_o, item_user_o,
          item_last_o, item_fresh_o, item_keep_o} = item_tag_q;
  assign frame_err_o    = err_q;

`ifdef FORMAL
  // Proven by `make formal` inside camera_demosaic's job (docs/robustness.md): the error flags
  // stay set until cleared, and a clear keeps the errors of its own cycle.
  `include "helios_formal.vh"
  `HELIOS_FORMAL_RESET
  `HELIOS_FORMAL_STICKY(frame_err_o, err_clear_i)
  `HELIOS_FORMAL_CLEAR_KEEPS(frame_err_o, err_clear_i, err_set)
`endif

endmodule

`default_nettype wire
