// SPDX-License-Identifier: Apache-2.0
// SSD processing element: one 8x8 template against every 8x8 window of a 64x32 search area, keeping the minimum and its neighbours.
`default_nettype none

// docs/tm.md section 2. The search area sits in eight row banks (row r in bank r mod 8), so
// one clock reads a whole 8-pixel column of any band of rows; the column is shifted into an
// 8x8 window register and one complete window SSD (64 squares, an adder tree) leaves the
// pipeline per clock. Bands are scanned top to bottom, columns left to right: 25 x 64 clocks,
// the first 7 columns of a band only filling the window. Every window's SSD is also written
// to a small RAM, so the four neighbours of the minimum (for sub-pixel fitting) are four reads
// once the scan is over, instead of a second pass.
module tm_pe (
  input  wire                        clk,
  input  wire                        rst,

  // Job set-up, accepted only while idle_o.
  input  wire                        cfg_valid_i,
  input  wire [1:0]                  cfg_off_i,       // template's first pixel is this byte of its first word
  input  wire [5:0]                  cfg_u_lo_i,      // valid windows u_lo..u_hi (0..56), v_lo..v_hi (0..24)
  input  wire [5:0]                  cfg_u_hi_i,
  input  wire [4:0]                  cfg_v_lo_i,
  input  wire [4:0]                  cfg_v_hi_i,
  input  wire [TM_PE_META_W-1:0]     cfg_meta_i,      // the dispatcher's tag, returned with the result

  // Words of the job's template (rows 0..7, words 0..2) and search area (rows 0..31, words 0..15).
  input  wire                        ld_valid_i,
  input  wire                        ld_tmpl_i,
  input  wire [4:0]                  ld_row_i,
  input  wire [3:0]                  ld_word_i,
  input  wire [31:0]                 ld_data_i,
  input  wire                        start_i,         // all words are in: scan

  output wire                        idle_o,
  output wire                        res_valid_o,
  input  wire                        res_ready_i,
  output wire [TM_PE_RES_U_W-1:0]    res_u_o,
  output wire [TM_PE_RES_V_W-1:0]    res_v_o,
  output wire [TM_PE_RES_SSD_W-1:0]  res_ssd_o,
  output wire [TM_PE_RES_NBR_W-1:0]  res_nbr_o,       // {left, right, up, down} (TM_PE_NBR_*), 0 where not valid
  output wire [TM_PE_RES_NBRV_W-1:0] res_nbr_valid_o, // bit 0 left, 1 right, 2 up, 3 down
  output wire [TM_PE_META_W-1:0]     res_meta_o
);

  `include "helios_formats.vh"

  localparam integer META_W = TM_PE_META_W; // opaque here: carried from the job to its result

  localparam [2:0] S_IDLE  = 3'd0; // free for a job
  localparam [2:0] S_LOAD  = 3'd1; // configured, words arriving
  localparam [2:0] S_SCAN  = 3'd2; // reading columns
  localparam [2:0] S_DRAIN = 3'd3; // last windows in the SSD pipeline
  localparam [2:0] S_NBR   = 3'd4; // reading the minimum's neighbours
  localparam [2:0] S_DONE  = 3'd5; // result waiting to be taken

  reg [2:0]        state_q, state_d;
  reg [5:0]        col_q, col_d;
  reg [4:0]        band_q, band_d;
  reg [2:0]        nbr_q, nbr_d;
  reg [1:0]        off_q;
  reg [5:0]        u_lo_q, u_hi_q;
  reg [4:0]        v_lo_q, v_hi_q;
  reg [META_W-1:0] meta_q;
  reg [95:0]       tmpl_q [0:7];

  // SSD pipeline valid bits: p0 bank data, p1 window, p2 squares, p3 row sums, p4 SSD.
  reg        p0_q, p1_q, p2_q, p3_q, p4_q;
  reg [5:0]  p0_c_q;
  reg [4:0]  p0_v_q;
  reg [5:0]  p1_u_q, p2_u_q, p3_u_q, p4_u_q;
  reg [4:0]  p1_v_q, p2_v_q, p3_v_q, p4_v_q;
  reg        p1_in_q, p2_in_q, p3_in_q, p4_in_q;

  reg [63:0]      win_q [0:7];     // window row i; byte j is window column j
  reg [64*16-1:0] sq_q;
  reg [8*19-1:0]  row_sum_q;
  reg [21:0]      ssd_q;

  reg        have_best_q, have_best_d;
  reg [21:0] best_q, best_d;
  reg [5:0]  best_u_q, best_u_d;
  reg [4:0]  best_v_q, best_v_d;
  reg [87:0] nbr_ssd_q;

  wire scanning = (state_q == S_SCAN);
  wire last_col = (col_q == 6'd63) && (band_q == 5'd24);

  always @(*) begin
    state_d = state_q;
    col_d   = col_q;
    band_d  = band_q;
    nbr_d   = nbr_q;
    case (state_q)
      S_IDLE: if (cfg_valid_i) state_d = S_LOAD;
      S_LOAD: if (start_i) begin
        state_d = S_SCAN;
        col_d   = 6'd0;
        band_d  = 5'd0;
      end
      S_SCAN: begin
        col_d = col_q + 6'd1;
        if (col_q == 6'd63) band_d = band_q + 5'd1;
        if (last_col) state_d = S_DRAIN;
      end
      S_DRAIN: if (!p0_q && !p1_q && !p2_q && !p3_q && !p4_q) begin
        state_d = S_NBR;
        nbr_d   = 3'd0;
      end
      S_NBR: begin
        nbr_d = nbr_q + 3'd1;
        if (nbr_q == 3'd4) state_d = S_DONE;
      end
      S_DONE: if (res_ready_i) state_d = S_IDLE;
      default: state_d = S_IDLE;
    endcase
  end

  always @(posedge clk) begin
    if (rst) begin
      state_q <= S_IDLE;
      col_q   <= 6'd0;
      band_q  <= 5'd0;
      nbr_q   <= 3'd0;
      p0_q    <= 1'b0;
      p1_q    <= 1'b0;
      p2_q    <= 1'b0;
      p3_q    <= 1'b0;
      p4_q    <= 1'b0;
      have_best_q <= 1'b0;
    end else begin
      state_q <= state_d;
      col_q   <= col_d;
      band_q  <= band_d;
      nbr_q   <= nbr_d;
      p0_q    <= scanning;
      p1_q    <= p0_q && (p0_c_q >= 6'd7);
      p2_q    <= p1_q;
      p3_q    <= p2_q;
      p4_q    <= p3_q;
      have_best_q <= have_best_d;
    end
  end

  // Job registers, written while the PE is idle, held through the job.
  always @(posedge clk) begin
    if (state_q == S_IDLE && cfg_valid_i) begin
      off_q  <= cfg_off_i;
      u_lo_q <= cfg_u_lo_i;
      u_hi_q <= cfg_u_hi_i;
      v_lo_q <= cfg_v_lo_i;
      v_hi_q <= cfg_v_hi_i;
      meta_q <= cfg_meta_i;
    end
    if (ld_valid_i && ld_tmpl_i) begin
      case (ld_word_i[1:0])
        2'd0:    tmpl_q[ld_row_i[2:0]][31:0]  <= ld_data_i;
        2'd1:    tmpl_q[ld_row_i[2:0]][63:32] <= ld_data_i;
        default: tmpl_q[ld_row_i[2:0]][95:64] <= ld_data_i;
      endcase
    end
  end

  // Search-area row banks. Bank b holds rows b, b+8, b+16, b+24; in band v it serves the row
  // r = v + ((b - v) mod 8), which is window row (b - v) mod 8.
  wire [255:0] bank_data;

  genvar gb;
  generate
    for (gb = 0; gb < 8; gb = gb + 1) begin : gen_bank
      wire [2:0] rel      = gb[2:0] - band_q[2:0];
      wire [4:0] row      = band_q + {2'b00, rel};
      wire       unused_row = ^row[2:0];
      wire       we       = ld_valid_i && !ld_tmpl_i && (ld_row_i[2:0] == gb[2:0]);

      sdp_ram #(
        .DATA_W(32),
        .DEPTH (64),
        .ADDR_W(6)
      ) u_bank (
        .clk      (clk),
        .wr_en_i  (we),
        .wr_addr_i({ld_row_i[4:3], ld_word_i}),
        .wr_data_i(ld_data_i),
        .rd_en_i  (scanning),
        .rd_addr_i({row[4:3], col_q[5:2]}),
        .rd_data_o(bank_data[32*gb +: 32])
      );
    end
  endgenerate

  // The column just read: window row i comes from bank (v + i) mod 8, byte c mod 4.
  reg [63:0] column;
  reg [63:0] tmpl_bytes [0:7];
  integer    i, j;
  reg [2:0]  bsel;
  reg [8:0]  diff;
  reg [7:0]  mag;
  reg [64*16-1:0] sq_d;
  reg [8*19-1:0]  row_sum_d;
  reg [21:0]      ssd_d;

  always @(*) begin
    column = 64'd0;
    for (i = 0; i < 8; i = i + 1) begin
      bsel = p0_v_q[2:0] + i[2:0];
      column[8*i +: 8] = bank_data[32*bsel + 8*p0_c_q[1:0] +: 8];
    end
  end

  // Template bytes (row i, column j) start at byte off of the row's 12 loaded bytes.
  always @(*) begin
    for (i = 0; i < 8; i = i + 1) tmpl_bytes[i] = tmpl_q[i][8*off_q +: 64];
  end

  always @(*) begin
    sq_d      = {64*16{1'b0}};
    row_sum_d = {8*19{1'b0}};
    ssd_d     = 22'd0;
    for (i = 0; i < 8; i = i + 1) begin
      for (j = 0; j < 8; j = j + 1) begin
        diff = {1'b0, tmpl_bytes[i][8*j +: 8]} - {1'b0, win_q[i][8*j +: 8]};
        mag  = diff[8] ? 8'd0 - diff[7:0] : diff[7:0];
        sq_d[16*(8*i+j) +: 16] = mag * mag;
        row_sum_d[19*i +: 19] = row_sum_d[19*i +: 19] + {3'b000, sq_q[16*(8*i+j) +: 16]};
      end
      ssd_d = ssd_d + {3'b000, row_sum_q[19*i +: 19]};
    end
  end

  // Datapath registers carry no reset: the valid bits above qualify them.
  always @(posedge clk) begin
    p0_c_q <= col_q;
    p0_v_q <= band_q;
    if (p0_q) begin
      for (i = 0; i < 8; i = i + 1) win_q[i] <= {column[8*i +: 8], win_q[i][63:8]};
    end
    p1_u_q  <= p0_c_q - 6'd7;
    p1_v_q  <= p0_v_q;
    p1_in_q <= (p0_c_q - 6'd7 >= u_lo_q) && (p0_c_q - 6'd7 <= u_hi_q) &&
               (p0_v_q >= v_lo_q) && (p0_v_q <= v_hi_q);
    sq_q      <= sq_d;
    p2_u_q    <= p1_u_q;
    p2_v_q    <= p1_v_q;
    p2_in_q   <= p1_in_q;
    row_sum_q <= row_sum_d;
    p3_u_q    <= p2_u_q;
    p3_v_q    <= p2_v_q;
    p3_in_q   <= p2_in_q;
    ssd_q     <= ssd_d;
    p4_u_q    <= p3_u_q;
    p4_v_q    <= p3_v_q;
    p4_in_q   <= p3_in_q;
  end

  // Running minimum: strictly smaller wins, so ties keep the first window in (v, u) order.
  always @(*) begin
    have_best_d = have_best_q;
    best_d      = best_q;
    best_u_d    = best_u_q;
    best_v_d    = best_v_q;
    if (state_q == S_LOAD) have_best_d = 1'b0;
    if (p4_q && p4_in_q && (!have_best_q || ssd_q < best_q)) begin
      have_best_d = 1'b1;
      best_d      = ssd_q;
      best_u_d    = p4_u_q;
      best_v_d    = p4_v_q;
    end
  end

  always @(posedge clk) begin
    best_q   <= best_d;
    best_u_q <= best_u_d;
    best_v_q <= best_v_d;
  end

  // Neighbours of the minimum: read n = 0..3 (left, right, up, down) while nbr_q = n, the
  // word arrives one clock later.
  wire [3:0] nbr_ok = {best_v_q < v_hi_q, best_v_q > v_lo_q, best_u_q < u_hi_q, best_u_q > u_lo_q};
  reg  [5:0] nbr_u;
  reg  [4:0] nbr_v;

  always @(*) begin
    nbr_u = best_u_q;
    nbr_v = best_v_q;
    case (nbr_q[1:0])
      2'd0:    nbr_u = best_u_q - 6'd1;
      2'd1:    nbr_u = best_u_q + 6'd1;
      2'd2:    nbr_v = best_v_q - 5'd1;
      default: nbr_v = best_v_q + 5'd1;
    endcase
  end

  wire [21:0] ssd_rd;

  sdp_ram #(
    .DATA_W(22),
    .DEPTH (2048),
    .ADDR_W(11)
  ) u_ssd_ram (
    .clk      (clk),
    .wr_en_i  (p4_q),
    .wr_addr_i({p4_v_q, p4_u_q}),
    .wr_data_i(ssd_q),
    .rd_en_i  (state_q == S_NBR),
    .rd_addr_i({nbr_v, nbr_u}),
    .rd_data_o(ssd_rd)
  );

  wire [2:0] nbr_prev = nbr_q - 3'd1;
  wire       unused_nbr_prev = nbr_prev[2];

  always @(posedge clk) begin
    if (state_q == S_NBR && nbr_q != 3'd0) begin
      case (nbr_prev[1:0])
        2'd0:    nbr_ssd_q[TM_PE_NBR_LEFT_LSB +: TM_PE_NBR_LEFT_W]   <= nbr_ok[0] ? ssd_rd : 22'd0;
        2'd1:    nbr_ssd_q[TM_PE_NBR_RIGHT_LSB +: TM_PE_NBR_RIGHT_W] <= nbr_ok[1] ? ssd_rd : 22'd0;
        2'd2:    nbr_ssd_q[TM_PE_NBR_UP_LSB +: TM_PE_NBR_UP_W]       <= nbr_ok[2] ? ssd_rd : 22'd0;
        default: nbr_ssd_q[TM_PE_NBR_DOWN_LSB +: TM_PE_NBR_DOWN_W]   <= nbr_ok[3] ? ssd_rd : 22'd0;
      endcase
    end
  end

  assign idle_o          = (state_q == S_IDLE);
  assign res_valid_o     = (state_q == S_DONE);
  assign res_u_o         = best_u_q;
  assign res_v_o         = best_v_q;
  assign res_ssd_o       = best_q;
  assign res_nbr_o       = nbr_ssd_q;
  assign res_nbr_valid_o = nbr_ok;
  assign res_meta_o      = meta_q;

endmodule

`default_nettype wire
