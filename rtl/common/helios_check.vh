// SPDX-License-Identifier: Apache-2.0
// HELIOS_PARAM_ERROR(msg): stops elaboration on an illegal parameter, under every tool the RTL supports.
//
// Used alone in a generate-if block that is true only for illegal parameters:
//   if (N < 1) begin : gen_bad_n
//     `HELIOS_PARAM_ERROR("core: N must be at least 1")
//   end
// Both Verilator and Yosys stop elaboration at a $error in a generate block (an elaboration-time system
// task of SystemVerilog); Icarus Verilog in -g2005 mode does not parse it there, so it gets an
// initial block that prints the message and ends the simulation with a non-zero exit at time 0.
`ifndef HELIOS_CHECK_VH
`define HELIOS_CHECK_VH
`ifdef __ICARUS__
`define HELIOS_PARAM_ERROR(msg) initial begin $display("error: %s", msg); $fatal(1); end
`else
`define HELIOS_PARAM_ERROR(msg) $error(msg);
`endif
`endif
