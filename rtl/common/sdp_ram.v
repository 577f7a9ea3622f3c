// SPDX-License-Identifier: Apache-2.0
// Simple dual-port RAM with a registered read port, written so that synthesis infers block RAM.
`default_nettype none
`include "helios_check.vh"

module sdp_ram #(
  parameter integer DATA_W = 16,  // bits per word
  parameter integer DEPTH  = 640, // number of words
  parameter integer ADDR_W = 10   // address bits, at least $clog2(DEPTH)
) (
  input  wire              clk,
  input  wire              wr_en_i,
  input  wire [ADDR_W-1:0] wr_addr_i,
  input  wire [DATA_W-1:0] wr_data_i,
  input  wire              rd_en_i,   // the read register holds its value while this is low
  input  wire [ADDR_W-1:0] rd_addr_i,
  output wire [DATA_W-1:0] rd_data_o  // word at rd_addr_i of the last cycle rd_en_i was high
);

  generate
    if (DEPTH < 2 || (1 << ADDR_W) < DEPTH) begin : gen_bad_geometry
      `HELIOS_PARAM_ERROR("sdp_ram: DEPTH must be at least 2 and fit in ADDR_W address bits")
    end
  endgenerate

  // No reset on storage or the read register: block RAM has none, and nothing downstream
  // trusts a word before it has been written.
  reg [DATA_W-1:0] mem_q [0:DEPTH-1];
  reg [DATA_W-1:0] rd_data_q;

  always @(posedge clk) begin
    if (wr_en_i) mem_q[wr_addr_i] <= wr_data_i;
    if (rd_en_i) rd_data_q <= mem_q[rd_addr_i];
  end

  assign rd_data_o = rd_data_q;

endmodule

`default_nettype wire
