// SPDX-License-Identifier: Apache-2.0
// Where a coverage build's Sim writes its counts: one file per model, never overwritten.
#ifdef HELIOS_COVERAGE
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <string>

#include "helios/tb/sim.hpp"

namespace helios::tb {

void write_coverage(VerilatedContext& ctx) {
    static std::atomic<unsigned> serial{0};
    const char* dir = std::getenv("HELIOS_COVERAGE_DIR");
    const std::string path = std::string(dir && *dir ? dir : ".") + "/cov_" +
                             std::to_string(::getpid()) + "_" + std::to_string(serial++) + ".dat";
    ctx.coveragep()->write(path.c_str());
}

}  // namespace helios::tb
#endif
