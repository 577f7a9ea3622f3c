// SPDX-License-Identifier: Apache-2.0
// The "how to reproduce this" line printed with every randomized failure.
#include "helios/tb/rerun.hpp"

namespace helios::tb {

std::string rerun_hint(uint64_t seed, const std::string& test_name) {
    const std::string s = std::to_string(seed);
    // "( |$)" so the pattern also matches ctest names that carry a "# GetParam() = ..." suffix.
    return "seed=" + s + "; rerun from the build directory: HELIOS_SEED=" + s + " ctest -R '^" +
           test_name + "( |$)' --output-on-failure";
}

std::string rerun_hint(uint64_t seed, StallMode mode, const std::string& test_name) {
    return std::string("stall=") + to_string(mode) + " " + rerun_hint(seed, test_name);
}

}  // namespace helios::tb
