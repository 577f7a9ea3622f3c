// SPDX-License-Identifier: Apache-2.0
// UART transmitter, 8N1, with a byte queue: the autopilot link of thesis 2.5.3.
`default_nettype none
`include "helios_check.vh"

// Bytes are queued by s_axis and sent LSB first, one start bit (0), eight data bits and one
// stop bit (1), each div_i clocks long; the line idles high. The divisor is sampled when a
// byte starts, so a change never stretches half a bit. A full queue drops s_axis_tready, so a
// writer that does not look sees its byte refused rather than a corrupted frame.
module uart_tx #(
  parameter integer FIFO_DEPTH_LOG2 = 4 // log2 of the byte queue's depth, 2..8
) (
  input  wire                     clk,
  input  wire                     rst,

  input  wire [7:0]               s_axis_tdata,
  input  wire                     s_axis_tvalid,
  output wire                     s_axis_tready,

  input  wire [15:0]              div_i,    // clocks per bit, at least 2
  output wire                     tx_o,     // the serial line
  output wire                     busy_o,   // a byte is on the line or queued
  output wire [FIFO_DEPTH_LOG2:0] level_o   // bytes queued
);

  generate
    if (FIFO_DEPTH_LOG2 < 2 || FIFO_DEPTH_LOG2 > 8) begin : gen_bad_depth
      `HELIOS_PARAM_ERROR("uart_tx: FIFO_DEPTH_LOG2 must be in 2..8")
    end
  endgenerate

  localparam [1:0] S_IDLE  = 2'd0; // line high, waiting for a byte
  localparam [1:0] S_START = 2'd1; // start bit
  localparam [1:0] S_DATA  = 2'd2; // eight data bits
  localparam [1:0] S_STOP  = 2'd3; // stop bit

  wire [7:0] q_data;
  wire       q_empty;
  wire       q_full;
  reg        q_pop;

  sync_fifo #(
    .DATA_W    (8),
    .DEPTH_LOG2(FIFO_DEPTH_LOG2)
  ) u_queue (
    .clk      (clk),
    .rst      (rst),
    .wr_en_i  (s_axis_tvalid && !q_full),
    .wr_data_i(s_axis_tdata),
    .rd_en_i  (q_pop),
    .rd_data_o(q_data),
    .empty_o  (q_empty),
    .full_o   (q_full),
    .level_o  (level_o)
  );

  reg [1:0]  state_q, state_d;
  reg [15:0] div_q, div_d;     // this byte's bit time
  reg [15:0] cnt_q, cnt_d;     // clocks left in the current bit, minus one
  reg [2:0]  bit_q, bit_d;     // data bit being sent
  reg [7:0]  shift_q, shift_d;
  reg        tx_q, tx_d;

  wire       bit_end = (cnt_q == 16'd0);
  wire [15:0] bit_len = (div_i < 16'd2) ? 16'd1 : div_i - 16'd1;

  always @(*) begin
    state_d = state_q;
    div_d   = div_q;
    cnt_d   = bit_end ? cnt_q : cnt_q - 16'd1;
    bit_d   = bit_q;
    shift_d = shift_q;
    tx_d    = tx_q;
    q_pop   = 1'b0;
    case (state_q)
      S_IDLE: begin
        tx_d = 1'b1;
        if (!q_empty) begin
          q_pop   = 1'b1;
          shift_d = q_data;
          div_d   = bit_len;
          cnt_d   = bit_len;
          tx_d    = 1'b0;
          state_d = S_START;
        end
      end
      S_START: begin
        if (bit_end) begin
          cnt_d   = div_q;
          bit_d   = 3'd0;
          tx_d    = shift_q[0];
          state_d = S_DATA;
        end
      end
      S_DATA: begin
        if (bit_end) begin
          cnt_d = div_q;
          if (bit_q == 3'd7) begin
            tx_d    = 1'b1;
            state_d = S_STOP;
          end else begin
            bit_d   = bit_q + 3'd1;
            shift_d = {1'b0, shift_q[7:1]};
            tx_d    = shift_q[1];
          end
        end
      end
      S_STOP: begin
        if (bit_end) begin
          tx_d    = 1'b1;
          state_d = S_IDLE;
        end
      end
      default: state_d = S_IDLE;
    endcase
  end

  // The line and the state are reset (the line to idle high); the byte registers are
  // qualified by the state.
  always @(posedge clk) begin
    if (rst) begin
      state_q <= S_IDLE;
      cnt_q   <= 16'd0;
      tx_q    <= 1'b1;
    end else begin
      state_q <= state_d;
      cnt_q   <= cnt_d;
      tx_q    <= tx_d;
    end
  end

  always @(posedge clk) begin
    div_q   <= div_d;
    bit_q   <= bit_d;
    shift_q <= shift_d;
  end

  assign s_axis_tready = !q_full;
  assign tx_o          = tx_q;
  assign busy_o        = (state_q != S_IDLE) || !q_empty;

endmodule

`default_nettype wire
