// SPDX-License-Identifier: Apache-2.0
// The one reader of HELIOS_SEED and the rerun command, for every randomized test in the tree.
#pragma once

#include <cstdint>
#include <string>

namespace helios::tb {

// HELIOS_SEED if set (decimal or 0x-hex), else `fallback`. Anything else in HELIOS_SEED (a
// sign, trailing characters, an overflow) throws std::invalid_argument naming the variable: a
// typo in a rerun command must not silently run the default seed instead.
uint64_t seed_from_env(uint64_t fallback);

// "seed=7; rerun from the build directory: HELIOS_SEED=7 ctest -R '^<test>( |$)' ..."
std::string rerun_hint(uint64_t seed, const std::string& test_name);

}  // namespace helios::tb
