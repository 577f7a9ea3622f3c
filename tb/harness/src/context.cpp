// SPDX-License-Identifier: Apache-2.0
// The one place the harness sets the calling thread's Verilator context (sim.hpp says why here).
#include "helios/tb/sim.hpp"

namespace helios::tb {

void make_current(VerilatedContext& ctx) {
    Verilated::threadContextp(&ctx);
}

}  // namespace helios::tb
