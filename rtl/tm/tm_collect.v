// SPDX-License-Identifier: Apache-2.0
// Collector of the template-matcher dispatcher: PE results, round-robin, into three 64-bit beats per pair, and the frame's marker.
`default_nettype none
`include "helios_check.vh"

// docs/tm.md section 3. Jobs went to the PEs round-robin (tm_fetch), so collecting them
// round-robin puts the pairs in feature order with no reordering buffer. A result leaves its
// PE as three beats (TM_PAIR_*) into the output FIFO, which decouples the PEs from
// m_axis_tready; the fetch side pushes the frame's marker, {dropped, pairs}, once every job
// of the frame is collected.
module tm_collect #(
  parameter integer P             = 4, // processing elements, 1..8
  parameter integer OUT_FIFO_LOG2 = 4  // log2 of the output FIFO depth (64-bit beats), 2..10
) (
  input  wire                           clk,
  input  wire                           rst,

  input  wire [P-1:0]                   pe_res_valid_i,
  output wire [P-1:0]                   pe_res_ready_o,
  input  wire [P*TM_PE_RES_W-1:0]       pe_res_i,       // per PE, TM_PE_RES_*

  output wire                           coll_pop_o,     // a result was taken (its third beat)
  output wire                           out_full_o,
  input  wire                           mark_push_i,    // the frame's marker, now
  input  wire [TM_MARKER_DROPPED_W-1:0] dropped_i,      // its dropped count

  output wire [TM_BEAT_W-1:0]           m_axis_tdata,
  output wire                           m_axis_tvalid,
  input  wire                           m_axis_tready,
  output wire                           m_axis_tlast,   // end-of-frame marker
  output wire                           m_axis_tuser    // first beat of a frame's list
);

  `include "helios_formats.vh"

  generate
    if (P < 1 || P > 8) begin : gen_bad_p
      `HELIOS_PARAM_ERROR("tm_collect: P must be in 1..8")
    end
    if (OUT_FIFO_LOG2 < 2 || OUT_FIFO_LOG2 > 10) begin : gen_bad_fifo
      `HELIOS_PARAM_ERROR("tm_collect: OUT_FIFO_LOG2 must be in 2..10")
    end
  endgenerate

  localparam integer RES_W    = TM_PE_RES_W;
  localparam integer P_LAST_I = P - 1;
  localparam [2:0]   P_LAST   = P_LAST_I[2:0];

  // The result buses padded to eight, so the 3-bit pointer can index them for any P.
  wire [7:0]         res_valid8;
  wire [8*RES_W-1:0] res8;

  genvar gq;
  generate
    for (gq = 0; gq < 8; gq = gq + 1) begin : gen_pad
      if (gq < P) begin : gen_real
        assign res_valid8[gq]          = pe_res_valid_i[gq];
        assign res8[RES_W*gq +: RES_W] = pe_res_i[RES_W*gq +: RES_W];
      end else begin : gen_absent
        assign res_valid8[gq]          = 1'b0;
        assign res8[RES_W*gq +: RES_W] = {RES_W{1'b0}};
      end
    end
  endgenerate

  reg  [2:0] cptr_q, cptr_d;
  reg  [1:0] beat_q, beat_d;
  reg  [TM_MARKER_PAIRS_W-1:0] pairs_q, pairs_d;
  reg        first_q, first_d;   // the next beat starts a frame's list
  wire       out_full;
  wire       coll_push = res_valid8[cptr_q] && !out_full;
  wire       coll_pop  = coll_push && (beat_q == 2'd2);

  // The result of PE cptr (TM_PE_RES_*, its meta TM_PE_META_*, its neighbours TM_PE_NBR_*).
  wire [RES_W-1:0]          res    = res8[RES_W*cptr_q +: RES_W];
  wire [TM_PE_RES_U_W-1:0]  r_u    = res[TM_PE_RES_U_LSB +: TM_PE_RES_U_W];
  wire [TM_PE_RES_V_W-1:0]  r_v    = res[TM_PE_RES_V_LSB +: TM_PE_RES_V_W];
  wire [TM_PAIR_SSD_W-1:0]  r_ssd  = res[TM_PE_RES_SSD_LSB +: TM_PE_RES_SSD_W];
  wire [TM_PE_RES_NBR_W-1:0] r_nbr = res[TM_PE_RES_NBR_LSB +: TM_PE_RES_NBR_W];
  wire [TM_PAIR_NBRV_W-1:0] r_nbrv = res[TM_PE_RES_NBRV_LSB +: TM_PE_RES_NBRV_W];
  wire [TM_PE_META_W-1:0]   r_meta = res[TM_PE_RES_META_LSB +: TM_PE_RES_META_W];
  wire [TM_PAIR_X_W-1:0]    r_x    = r_meta[TM_PE_META_X_LSB +: TM_PE_META_X_W];
  wire [TM_PAIR_Y_W-1:0]    r_y    = r_meta[TM_PE_META_Y_LSB +: TM_PE_META_Y_W];
  wire [TM_PAIR_X2_W-1:0]   r_bx   = r_meta[TM_PE_META_BX_LSB +: TM_PE_META_BX_W];
  wire [TM_PAIR_Y2_W-1:0]   r_by   = r_meta[TM_PE_META_BY_LSB +: TM_PE_META_BY_W];
  wire [TM_PAIR_X2_W-1:0]   r_x2   = r_bx + {4'd0, r_u};
  wire [TM_PAIR_Y2_W-1:0]   r_y2   = r_by + {4'd0, r_v};

  // Beat 0 {x, y, x2, y2, ssd, nbr_valid}, beat 1 {left, right}, beat 2 {up, down}.
  reg [TM_BEAT_W-1:0] coll_beat;
  always @(*) begin
    coll_beat = {TM_BEAT_W{1'b0}};
    case (beat_q)
      2'd0: begin
        coll_beat[TM_PAIR_X_LSB +: TM_PAIR_X_W]       = r_x;
        coll_beat[TM_PAIR_Y_LSB +: TM_PAIR_Y_W]       = r_y;
        coll_beat[TM_PAIR_X2_LSB +: TM_PAIR_X2_W]     = r_x2;
        coll_beat[TM_PAIR_Y2_LSB +: TM_PAIR_Y2_W]     = r_y2;
        coll_beat[TM_PAIR_SSD_LSB +: TM_PAIR_SSD_W]   = r_ssd;
        coll_beat[TM_PAIR_NBRV_LSB +: TM_PAIR_NBRV_W] = r_nbrv;
      end
      2'd1: begin
        coll_beat[TM_PAIR_NBR_HI_LSB +: TM_PAIR_NBR_HI_W] = r_nbr[TM_PE_NBR_LEFT_LSB +: TM_PE_NBR_LEFT_W];
        coll_beat[TM_PAIR_NBR_LO_LSB +: TM_PAIR_NBR_LO_W] = r_nbr[TM_PE_NBR_RIGHT_LSB +: TM_PE_NBR_RIGHT_W];
      end
      2'd2: begin
        coll_beat[TM_PAIR_NBR_HI_LSB +: TM_PAIR_NBR_HI_W] = r_nbr[TM_PE_NBR_UP_LSB +: TM_PE_NBR_UP_W];
        coll_beat[TM_PAIR_NBR_LO_LSB +: TM_PAIR_NBR_LO_W] = r_nbr[TM_PE_NBR_DOWN_LSB +: TM_PE_NBR_DOWN_W];
      end
      default: begin
        // beat_q never reaches 3; the beat stays all zero.
      end
    endcase
  end

  // The end-of-frame marker {dropped, pairs} (TM_MARKER_*).
  reg [TM_BEAT_W-1:0] marker;
  always @(*) begin
    marker = {TM_BEAT_W{1'b0}};
    marker[TM_MARKER_DROPPED_LSB +: TM_MARKER_DROPPED_W] = dropped_i;
    marker[TM_MARKER_PAIRS_LSB +: TM_MARKER_PAIRS_W]     = pairs_q;
  end

  // Three beats from PE cptr, then the next PE; the pair count of the frame so far.
  always @(*) begin
    cptr_d  = cptr_q;
    beat_d  = beat_q;
    pairs_d = mark_push_i ? {TM_MARKER_PAIRS_W{1'b0}} : pairs_q;
    first_d = first_q;
    if (coll_push) begin
      beat_d = (beat_q == 2'd2) ? 2'd0 : beat_q + 2'd1;
      if (beat_q == 2'd2) cptr_d = (cptr_q == P_LAST) ? 3'd0 : cptr_q + 3'd1;
    end
    if (coll_pop) pairs_d = pairs_d + 1'b1;
    if (coll_push || mark_push_i) first_d = mark_push_i;
  end

  always @(posedge clk) begin
    if (rst) begin
      cptr_q  <= 3'd0;
      beat_q  <= 2'd0;
      pairs_q <= {TM_MARKER_PAIRS_W{1'b0}};
      first_q <= 1'b1;
    end else begin
      cptr_q  <= cptr_d;
      beat_q  <= beat_d;
      pairs_q <= pairs_d;
      first_q <= first_d;
    end
  end

  wire out_empty;

  sync_fifo #(
    .DATA_W    (TM_BEAT_W + 2),
    .DEPTH_LOG2(OUT_FIFO_LOG2)
  ) u_out_fifo (
    .clk      (clk),
    .rst      (rst),
    .wr_en_i  (coll_push || mark_push_i),
    .wr_data_i({first_q, mark_push_i, mark_push_i ? marker : coll_beat}),
    .rd_en_i  (m_axis_tready),
    .rd_data_o({m_axis_tuser, m_axis_tlast, m_axis_tdata}),
    .empty_o  (out_empty),
    .full_o   (out_full),
    .level_o  ()
  );

  genvar gp;
  generate
    for (gp = 0; gp < P; gp = gp + 1) begin : gen_ready
      assign pe_res_ready_o[gp] = coll_pop && (cptr_q == gp[2:0]);
    end
  endgenerate

  assign m_axis_tvalid = !out_empty;
  assign coll_pop_o    = coll_pop;
  assign out_full_o    = out_full;

endmodule

`default_nettype wire
