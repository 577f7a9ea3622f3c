// SPDX-License-Identifier: Apache-2.0
// The "how to reproduce this" line of a stall-mode test: the mode, the seed and the command.
#pragma once

#include <cstdint>
#include <string>

#include "helios/tb/seed.hpp"
#include "helios/tb/stall.hpp"

namespace helios::tb {

// "stall=Both seed=7; rerun from the build directory: HELIOS_SEED=7 ctest -R '^<test>( |$)' ..."
std::string rerun_hint(uint64_t seed, StallMode mode, const std::string& test_name);

}  // namespace helios::tb
