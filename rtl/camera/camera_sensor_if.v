// SPDX-License-Identifier: Apache-2.0
// MT9V022 parallel bus (pixel-clock enable, FRAME_VALID, LINE_VALID, DOUT[9:0]) to an AXI4-Stream that carries only whole frames.
`default_nettype none
`include "helios_check.vh"

// docs/camera.md section 2 is the specification. The bus is registered on every clock and
// acted on in the cycles where the registered pix_ce_i is high (one sample per pixel clock).
// A sensor cannot wait, so delivered pixels go through a FIFO; a pixel that finds it full is
// lost and cuts its frame. Each line's last pixel is kept until LINE_VALID falls and the
// frame's last pixel until FRAME_VALID falls, so a frame reaches m_axis complete only if the
// sensor sent exactly the expected size; at the first fault the frame is cut (nothing more of
// it is delivered) and the downstream framers see it as a frame cut short.
module camera_sensor_if #(
  parameter integer WIDTH           = 752, // largest line, 1..1024 (the MT9V022 array is 752 wide)
  parameter integer HEIGHT          = 480, // largest frame height, 1..1021
  parameter integer DATA_W          = 10,  // output bits: 10, or 8 for DOUT[9:2]
  parameter integer FIFO_DEPTH_LOG2 = 5    // log2 of the output FIFO's entries, 2..10
) (
  input  wire              clk,
  input  wire              rst,

  input  wire              pix_ce_i,      // one cycle per sensor pixel clock: sample the bus
  input  wire              fv_i,          // FRAME_VALID
  input  wire              lv_i,          // LINE_VALID
  input  wire [9:0]        data_i,        // DOUT[9:0]

  input  wire [10:0]       width_i,       // expected line length, 1..WIDTH, sampled when FRAME_VALID rises
  input  wire [9:0]        height_i,      // expected lines per frame, 1..HEIGHT
  input  wire              err_clear_i,   // clears frame_err_o, overflow_o, bad_frames_o, bad_lines_o

  output wire [DATA_W-1:0] m_axis_tdata,
  output wire              m_axis_tvalid,
  input  wire              m_axis_tready,
  output wire              m_axis_tlast,  // last pixel of a line
  output wire              m_axis_tuser,  // first pixel of a frame

  output wire [10:0]       frame_w_o,     // W, H in use since the last frame start
  output wire [9:0]        frame_h_o,
  // Sticky stream-error flags in the layout of formats::framing (FRAME_ERR_W bits).
  output wire [4:0]        frame_err_o,
  output wire              overflow_o,    // sticky: a pixel found the FIFO full
  output wire [15:0]       frames_o,      // frames delivered whole (wraps)
  output wire [15:0]       bad_frames_o,  // frames not delivered whole (saturating)
  output wire [15:0]       bad_lines_o,   // lines with a fault of their own (saturating)
  output wire [10:0]       size_w_o,      // the last frame that ended: its first line's pixels
  output wire [9:0]        size_h_o       // and its lines
);

  `include "helios_formats.vh"

  generate
    if (WIDTH < 1 || WIDTH > 1024) begin : gen_bad_width
      `HELIOS_PARAM_ERROR("camera_sensor_if: WIDTH must be in 1..1024 (the camera chain's limit)")
    end
    if (HEIGHT < 1 || HEIGHT > 1021) begin : gen_bad_height
      `HELIOS_PARAM_ERROR("camera_sensor_if: HEIGHT must be in 1..1021 (the camera chain's limit)")
    end
    if (DATA_W != 8 && DATA_W != 10) begin : gen_bad_data
      `HELIOS_PARAM_ERROR("camera_sensor_if: DATA_W must be 8 or 10")
    end
    if (FIFO_DEPTH_LOG2 < 2 || FIFO_DEPTH_LOG2 > 10) begin : gen_bad_fifo
      `HELIOS_PARAM_ERROR("camera_sensor_if: FIFO_DEPTH_LOG2 must be in 2..10")
    end
    if (FRAME_ERR_W != 5) begin : gen_bad_err_w
      `HELIOS_PARAM_ERROR("camera_sensor_if: frame_err_o is declared for FRAME_ERR_W = 5")
    end
  endgenerate

  localparam [1:0]  S_SYNC  = 2'd0; // after reset: waiting for FRAME_VALID low
  localparam [1:0]  S_IDLE  = 2'd1; // no frame open
  localparam [1:0]  S_FRAME = 2'd2; // in a frame that is still good: delivering
  localparam [1:0]  S_CUT   = 2'd3; // in a frame that is cut: measuring only

  localparam [10:0] WIDTH_MAX   = WIDTH[10:0];
  localparam [9:0]  HEIGHT_MAX  = HEIGHT[9:0];
  localparam [11:0] X_SAT       = 12'd4095; // far above any W: a long line is flagged once
  localparam [10:0] LINES_SAT   = 11'd2047; // above any H: an extra line is always seen
  localparam [10:0] SIZE_W_SAT  = 11'd2047;
  localparam [9:0]  SIZE_H_SAT  = 10'd1023;
  localparam [15:0] COUNT_SAT   = 16'hffff;

  // Input registers: the pins go into flops first (IOB registers), the logic sees those.
  reg              ce_q;
  reg              fv_q;
  reg              lv_q;
  reg [9:0]        d_q;

  always @(posedge clk) begin
    if (rst) ce_q <= 1'b0;
    else     ce_q <= pix_ce_i;
  end

  always @(posedge clk) begin
    fv_q <= fv_i;
    lv_q <= lv_i;
    d_q  <= data_i;
  end

  wire [DATA_W-1:0] d_pix = d_q[9 -: DATA_W];
  // The 8-bit build drops DOUT[1:0].
  wire unused_d = ^d_q;

  // Sample-level state (docs/camera.md section 2.1).
  reg [1:0]        state_q, state_d;
  reg              fv_prev_q, fv_prev_d;
  reg              lv_prev_q, lv_prev_d;
  reg [10:0]       w_q, w_d;            // this frame's W
  reg [9:0]        h_q, h_d;            // this frame's H
  reg [11:0]       x_q, x_d;            // pixels of the current line so far
  reg [10:0]       lines_q, lines_d;    // line starts in this frame
  reg [10:0]       first_w_q, first_w_d;
  reg              line_bad_q, line_bad_d;
  reg              hold_q, hold_d;      // the kept last pixel of a line
  reg [DATA_W-1:0] hold_data_q, hold_data_d;
  reg              hold_user_q, hold_user_d;
  reg [4:0]        err_q, err_d;
  reg              ovf_q, ovf_d;
  reg [15:0]       frames_q, frames_d;
  reg [15:0]       bad_frames_q, bad_frames_d;
  reg [15:0]       bad_lines_q, bad_lines_d;
  reg [10:0]       size_w_q, size_w_d;
  reg [9:0]        size_h_q, size_h_d;

  // What this sample does.
  reg [4:0]        err_set;
  reg              bad_frame_inc;
  reg              bad_line_inc;
  reg              frame_end_ok;  // the frame ends whole here, if its last pixel goes in
  reg              frame_done;
  reg              push;
  reg [DATA_W-1:0] push_data;
  reg              push_last;
  reg              push_user;
  reg              frame_start;
  reg              line_start;
  reg [11:0]       x_cur;
  reg [10:0]       lines_cur;

  reg              lost;                // a pushed pixel that finds the FIFO full
  wire             fifo_ready;

  wire       size_ok = (width_i >= 11'd1) && (width_i <= WIDTH_MAX) &&
                       (height_i >= 10'd1) && (height_i <= HEIGHT_MAX);
  wire [9:0] lines_sat_h = (lines_q > {1'b0, SIZE_H_SAT}) ? SIZE_H_SAT : lines_q[9:0];

  // One sample, in the order of section 2.1: line end, frame end, frame start, pixel. The
  // running state (state_d, hold_d, ...) carries each event's effect to the next.
  always @(*) begin
    state_d       = state_q;
    fv_prev_d     = fv_prev_q;
    lv_prev_d     = lv_prev_q;
    w_d           = w_q;
    h_d           = h_q;
    x_d           = x_q;
    lines_d       = lines_q;
    first_w_d     = first_w_q;
    line_bad_d    = line_bad_q;
    hold_d        = hold_q;
    hold_data_d   = hold_data_q;
    hold_user_d   = hold_user_q;
    size_w_d      = size_w_q;
    size_h_d      = size_h_q;
    err_set       = 5'b00000;
    bad_frame_inc = 1'b0;
    bad_line_inc  = 1'b0;
    frame_end_ok  = 1'b0;
    frame_done    = 1'b0;
    push          = 1'b0;
    push_data     = hold_data_q;
    push_last     = 1'b0;
    push_user     = 1'b0;
    frame_start   = 1'b0;
    line_start    = 1'b0;
    lost          = 1'b0;
    x_cur         = x_q;
    lines_cur     = lines_q;

    if (ce_q) begin
      fv_prev_d = fv_q;
      lv_prev_d = lv_q;
      if (state_q == S_SYNC) begin
        // After reset: never join a frame in the middle.
        if (!fv_q) state_d = S_IDLE;
      end else begin
        frame_start = fv_q && !fv_prev_q;

        // Line end: a short line is a fault; a line of W confirms its kept last pixel
        // (except the frame's last line, whose pixel waits for the frame end).
        if ((state_q == S_FRAME || state_q == S_CUT) && !lv_q && lv_prev_q) begin
          if ((lines_q <= {1'b0, h_q}) && !line_bad_q) begin
            if (x_q < {1'b0, w_q}) begin
              err_set[FRAME_ERR_EOL_EARLY_LSB] = 1'b1;
              bad_line_inc = 1'b1;
              if (state_d == S_FRAME) begin
                state_d       = S_CUT;
                bad_frame_inc = 1'b1;
                hold_d        = 1'b0;
              end
            end else if ((state_d == S_FRAME) && (lines_q < {1'b0, h_q}) && hold_q) begin
              push      = 1'b1;
              push_data = hold_data_q;
              push_last = 1'b1;
              push_user = hold_user_q;
              hold_d    = 1'b0;
            end
          end
          x_d = 12'd0;
        end

        // Frame end: the frame is good only with all H lines complete and its last pixel kept.
        if ((state_q == S_FRAME || state_q == S_CUT) && !fv_q && fv_prev_q) begin
          size_w_d = first_w_q;
          size_h_d = lines_sat_h;
          if (state_d == S_FRAME) begin
            if ((lines_q == {1'b0, h_q}) && hold_d && !lv_q) begin
              push         = 1'b1;
              push_data    = hold_data_q;
              push_last    = 1'b1;
              push_user    = hold_user_q;
              frame_end_ok = 1'b1;
            end else begin
              err_set[FRAME_ERR_SOF_EARLY_LSB] = 1'b1;
              bad_frame_inc = 1'b1;
            end
          end
          hold_d  = 1'b0;
          state_d = S_IDLE;
        end

        // Frame start: sample the expected size.
        if (frame_start) begin
          w_d       = size_ok ? width_i : WIDTH_MAX;
          h_d       = size_ok ? height_i : HEIGHT_MAX;
          if (!size_ok) err_set[FRAME_ERR_SIZE_LSB] = 1'b1;
          state_d   = S_FRAME;
          x_d       = 12'd0;
          lines_d   = 11'd0;
          first_w_d = 11'd0;
          hold_d    = 1'b0;
        end

        // Pixel. A line already running when FRAME_VALID rises starts at the frame start.
        if (lv_q) begin
          line_start = !lv_prev_q || frame_start;
          if (state_d == S_IDLE) begin
            err_set[FRAME_ERR_SOF_LATE_LSB] = 1'b1;
            if (line_start) bad_line_inc = 1'b1;
          end else begin
            if (line_start) begin
              lines_cur  = (lines_d == LINES_SAT) ? LINES_SAT : lines_d + 11'd1;
              x_cur      = 12'd0;
              line_bad_d = 1'b0;
            end else begin
              lines_cur  = lines_d;
              x_cur      = x_d;
            end
            lines_d = lines_cur;
            if (lines_cur > {1'b0, h_d}) begin
              // A line beyond the frame's height.
              if (line_start) begin
                err_set[FRAME_ERR_SOF_LATE_LSB] = 1'b1;
                bad_line_inc = 1'b1;
                line_bad_d   = 1'b1;
                if (state_d == S_FRAME) begin
                  state_d       = S_CUT;
                  bad_frame_inc = 1'b1;
                  hold_d        = 1'b0;
                end
              end
            end else if (x_cur == {1'b0, w_d}) begin
              // Pixel W + 1 of a line.
              err_set[FRAME_ERR_EOL_LATE_LSB] = 1'b1;
              bad_line_inc = 1'b1;
              line_bad_d   = 1'b1;
              if (state_d == S_FRAME) begin
                state_d       = S_CUT;
                bad_frame_inc = 1'b1;
                hold_d        = 1'b0;
              end
            end else if ((x_cur < {1'b0, w_d}) && (state_d == S_FRAME)) begin
              if (x_cur == {1'b0, w_d - 11'd1}) begin
                hold_d      = 1'b1;
                hold_data_d = d_pix;
                hold_user_d = (lines_cur == 11'd1) && (x_cur == 12'd0);
              end else begin
                push      = 1'b1;
                push_data = d_pix;
                push_user = (lines_cur == 11'd1) && (x_cur == 12'd0);
              end
            end
            if (lines_cur == 11'd1) begin
              first_w_d = (x_cur >= {1'b0, SIZE_W_SAT}) ? SIZE_W_SAT : x_cur[10:0] + 11'd1;
            end
            x_d = (x_cur == X_SAT) ? X_SAT : x_cur + 12'd1;
          end
        end

        // A pixel lost to a full FIFO cuts its frame (or spoils the one it would have ended).
        // No branch below assigns its own condition: Verilator 5.006 evaluates a line-coverage
        // point's condition after the branch's statements, so such a branch never counts
        // (docs/performance.md, coverage).
        lost = push && !fifo_ready;
        frame_done = frame_end_ok && !lost;
        if (lost) begin
          if (frame_end_ok) begin
            bad_frame_inc = 1'b1;
          end else if (state_d == S_FRAME) begin
            state_d       = S_CUT;
            bad_frame_inc = 1'b1;
            hold_d        = 1'b0;
          end
        end
      end
    end

    err_d = (err_clear_i ? 5'b00000 : err_q) | err_set;
    ovf_d = (err_clear_i ? 1'b0 : ovf_q) | lost;
    frames_d = frames_q + {15'd0, frame_done};
    bad_frames_d = err_clear_i ? 16'd0 : bad_frames_q;
    if (bad_frame_inc && (bad_frames_d != COUNT_SAT)) bad_frames_d = bad_frames_d + 16'd1;
    bad_lines_d = err_clear_i ? 16'd0 : bad_lines_q;
    if (bad_line_inc && (bad_lines_d != COUNT_SAT)) bad_lines_d = bad_lines_d + 16'd1;
  end

  // Control state and counters are reset; the kept pixel's data is qualified by hold_q.
  always @(posedge clk) begin
    if (rst) begin
      state_q      <= S_SYNC;
      fv_prev_q    <= 1'b1;
      lv_prev_q    <= 1'b1;
      w_q          <= WIDTH_MAX;
      h_q          <= HEIGHT_MAX;
      x_q          <= 12'd0;
      lines_q      <= 11'd0;
      first_w_q    <= 11'd0;
      line_bad_q   <= 1'b0;
      hold_q       <= 1'b0;
      hold_user_q  <= 1'b0;
      err_q        <= 5'b00000;
      ovf_q        <= 1'b0;
      frames_q     <= 16'd0;
      bad_frames_q <= 16'd0;
      bad_lines_q  <= 16'd0;
      size_w_q     <= 11'd0;
      size_h_q     <= 10'd0;
    end else begin
      state_q      <= state_d;
      fv_prev_q    <= fv_prev_d;
      lv_prev_q    <= lv_prev_d;
      w_q          <= w_d;
      h_q          <= h_d;
      x_q          <= x_d;
      lines_q      <= lines_d;
      first_w_q    <= first_w_d;
      line_bad_q   <= line_bad_d;
      hold_q       <= hold_d;
      hold_user_q  <= hold_user_d;
      err_q        <= err_d;
      ovf_q        <= ovf_d;
      frames_q     <= frames_d;
      bad_frames_q <= bad_frames_d;
      bad_lines_q  <= bad_lines_d;
      size_w_q     <= size_w_d;
      size_h_q     <= size_h_d;
    end
  end

  always @(posedge clk) begin
    hold_data_q <= hold_data_d;
  end

  // The delivered pixels wait here for the consumer.
  axis_fifo #(
    .DATA_W    (DATA_W),
    .DEPTH_LOG2(FIFO_DEPTH_LOG2)
  ) u_fifo (
    .clk          (clk),
    .rst          (rst),
    .s_axis_tdata (push_data),
    .s_axis_tvalid(push),
    .s_axis_tready(fifo_ready),
    .s_axis_tlast (push_last),
    .s_axis_tuser (push_user),
    .m_axis_tdata (m_axis_tdata),
    .m_axis_tvalid(m_axis_tvalid),
    .m_axis_tready(m_axis_tready),
    .m_axis_tlast (m_axis_tlast),
    .m_axis_tuser (m_axis_tuser)
  );

  assign frame_w_o    = w_q;
  assign frame_h_o    = h_q;
  assign frame_err_o  = err_q;
  assign overflow_o   = ovf_q;
  assign frames_o     = frames_q;
  assign bad_frames_o = bad_frames_q;
  assign bad_lines_o  = bad_lines_q;
  assign size_w_o     = size_w_q;
  assign size_h_o     = size_h_q;

`ifdef FORMAL
  // Proven by `make formal` (docs/robustness.md) with a free sensor bus, sizes and consumer: the
  // output beat is held, unchanged, until taken (the FIFO's own properties hold inside); the
  // error and overflow flags stay set until cleared, and a clear keeps the errors of its own
  // cycle; the bad-frame and bad-line counts never fall but on a clear, and one that stands at
  // 65,535 stays there.
  `include "helios_formal.vh"
  `HELIOS_FORMAL_RESET
  `HELIOS_FORMAL_AXIS_HELD(m_axis_tvalid, m_axis_tready, {m_axis_tuser, m_axis_tlast, m_axis_tdata})
  `HELIOS_FORMAL_STICKY(frame_err_o, err_clear_i)
  `HELIOS_FORMAL_CLEAR_KEEPS(frame_err_o, err_clear_i, err_set)
  `HELIOS_FORMAL_STICKY(overflow_o, err_clear_i)
  `HELIOS_FORMAL_CLEAR_KEEPS(overflow_o, err_clear_i, lost)
  always @(posedge clk) begin
    if (f_past_valid && !$past(rst) && !rst && !$past(err_clear_i)) begin
      assert (bad_frames_q >= $past(bad_frames_q));
      assert (bad_lines_q >= $past(bad_lines_q));
      if ($past(bad_frames_q) == COUNT_SAT) assert (bad_frames_q == COUNT_SAT);
      if ($past(bad_lines_q) == COUNT_SAT) assert (bad_lines_q == COUNT_SAT);
    end
  end
`endif

endmodule

`default_nettype wire
