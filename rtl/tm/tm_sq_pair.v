// SPDX-License-Identifier: Apache-2.0
// Two squares of template-minus-search pixel differences per clock, from DSP multipliers, a block-RAM table or LUT logic.
`default_nettype none
`include "helios_check.vh"

// docs/tm.md sections 2 and 5. A PE needs 64 squares per clock; where they come from is a
// resource choice (Virtex-4 FX60: 128 DSP48s, 232 block RAMs), so each PE picks one kind:
//   KIND 0  two DSP48 multipliers, d * d of the signed difference (no |d| needed)
//   KIND 1  one dual-port block RAM holding d^2 for all 512 values of the 9-bit signed
//           difference, one read per port and clock (no |d|, no logic but the RAM)
//   KIND 2  LUT logic: |d| = 16h + l, d^2 = {h^2, l^2} + 32 h l, with the 4-bit squares as
//           tables and h l as two 4x2 partial products, one register per step so that Yosys
//           keeps each addition on its own carry chain
// All three are exact. The tag travels with the squares, delayed by the kind's latency, so the
// PE's pipeline does not depend on the kind.
module tm_sq_pair #(
  parameter integer KIND  = 0, // 0: DSP48, 1: block-RAM table, 2: LUT logic
  parameter integer TAG_W = 1  // bits carried alongside the squares
) (
  input  wire             clk,
  input  wire             rst,    // clears the tag (its valid bits), not the squares
  input  wire [8:0]       d0_i,   // T - S, two's complement, -255..255
  input  wire [8:0]       d1_i,
  input  wire [TAG_W-1:0] tag_i,
  output wire [15:0]      sq0_o,  // d0^2, LAT clocks after d0_i
  output wire [15:0]      sq1_o,
  output wire [TAG_W-1:0] tag_o
);

  generate
    if (KIND < 0 || KIND > 2) begin : gen_bad_kind
      `HELIOS_PARAM_ERROR("tm_sq_pair: KIND must be 0 (DSP48), 1 (block-RAM table) or 2 (LUT logic)")
    end
  endgenerate

  // Clocks from d to d^2: one register for the DSP product and the RAM read, four steps for LUTs.
  localparam integer LAT = (KIND == 2) ? 4 : 1;

  reg [TAG_W-1:0] tag_q [0:LAT-1];
  integer         t;

  always @(posedge clk) begin
    if (rst) begin
      for (t = 0; t < LAT; t = t + 1) tag_q[t] <= {TAG_W{1'b0}};
    end else begin
      tag_q[0] <= tag_i;
      for (t = 1; t < LAT; t = t + 1) tag_q[t] <= tag_q[t-1];
    end
  end

  assign tag_o = tag_q[LAT-1];

  generate
    if (KIND == 0) begin : gen_dsp
      // 18 x 18 signed: one DSP48 each; the product is below 2^16.
      wire signed [17:0] s0 = {{9{d0_i[8]}}, d0_i};
      wire signed [17:0] s1 = {{9{d1_i[8]}}, d1_i};
      wire signed [17:0] p0 = s0 * s0;
      wire signed [17:0] p1 = s1 * s1;
      reg  [15:0]        sq0_q, sq1_q;

      always @(posedge clk) begin
        sq0_q <= p0[15:0];
        sq1_q <= p1[15:0];
      end

      assign sq0_o = sq0_q;
      assign sq1_o = sq1_q;

      wire unused_p = ^{p0[17:16], p1[17:16]};
    end else if (KIND == 1) begin : gen_rom
      // Entry k holds the square of k read as a 9-bit two's complement number: the difference
      // addresses the table directly. 512 x 16 bits, read on both ports of one RAMB16.
      reg [15:0] tab_q [0:511];
      reg [15:0] sq0_q, sq1_q;
      reg [15:0] mag;
      integer    k;

      initial begin
        for (k = 0; k < 512; k = k + 1) begin
          mag      = (k < 256) ? k[15:0] : 16'd512 - k[15:0];
          tab_q[k] = mag * mag;
        end
      end

      always @(posedge clk) begin
        sq0_q <= tab_q[d0_i];
        sq1_q <= tab_q[d1_i];
      end

      assign sq0_o = sq0_q;
      assign sq1_o = sq1_q;
    end else begin : gen_lut
      wire [8:0]  d  [0:1];
      wire [15:0] sq [0:1];

      assign d[0] = d0_i;
      assign d[1] = d1_i;

      genvar gi;
      for (gi = 0; gi < 2; gi = gi + 1) begin : gen_sq
        reg [7:0]  mag_q;
        reg [15:0] base_q, base2_q;
        reg [5:0]  pp0_q, pp1_q;
        reg [7:0]  pp_q;
        reg [15:0] sq_q;

        wire [3:0] h = mag_q[7:4];
        wire [3:0] l = mag_q[3:0];

        always @(posedge clk) begin
          // |d|: d cannot be -256.
          mag_q   <= (d[gi][7:0] ^ {8{d[gi][8]}}) + {7'd0, d[gi][8]};
          // h l = (h l0 + 2 h l1) + 4 (h l2 + 2 h l3).
          base_q  <= {sq4(h), sq4(l)};
          pp0_q   <= (l[0] ? {2'b00, h} : 6'd0) + (l[1] ? {1'b0, h, 1'b0} : 6'd0);
          pp1_q   <= (l[2] ? {2'b00, h} : 6'd0) + (l[3] ? {1'b0, h, 1'b0} : 6'd0);
          base2_q <= base_q;
          pp_q    <= {2'b00, pp0_q} + {pp1_q, 2'b00};
          sq_q    <= base2_q + {3'b000, pp_q, 5'b00000};
        end

        assign sq[gi] = sq_q;
      end

      assign sq0_o = sq[0];
      assign sq1_o = sq[1];
    end
  endgenerate

  // The square of a 4-bit number as a table: one LUT4 per output bit, never a multiplier.
  function automatic [7:0] sq4(input [3:0] x);
    case (x)
      4'd0:    sq4 = 8'd0;
      4'd1:    sq4 = 8'd1;
      4'd2:    sq4 = 8'd4;
      4'd3:    sq4 = 8'd9;
      4'd4:    sq4 = 8'd16;
      4'd5:    sq4 = 8'd25;
      4'd6:    sq4 = 8'd36;
      4'd7:    sq4 = 8'd49;
      4'd8:    sq4 = 8'd64;
      4'd9:    sq4 = 8'd81;
      4'd10:   sq4 = 8'd100;
      4'd11:   sq4 = 8'd121;
      4'd12:   sq4 = 8'd144;
      4'd13:   sq4 = 8'd169;
      4'd14:   sq4 = 8'd196;
      default: sq4 = 8'd225;
    endcase
  endfunction

endmodule

`default_nettype wire
