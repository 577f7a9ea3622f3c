// SPDX-License-Identifier: Apache-2.0
// The "how to reproduce this" line of a stall-mode test: the mode, the seed and the command.
#include "helios/tb/rerun.hpp"

namespace helios::tb {

std::string rerun_hint(uint64_t seed, StallMode mode, const std::string& test_name) {
    return std::string("stall=") + to_string(mode) + " " + rerun_hint(seed, test_name);
}

}  // namespace helios::tb
