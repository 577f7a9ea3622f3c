// SPDX-License-Identifier: Apache-2.0
// The one reader of HELIOS_SEED and the rerun command, for every randomized test in the tree.
#include "helios/tb/seed.hpp"

#include "helios/tb/env.hpp"

namespace helios::tb {

uint64_t seed_from_env(uint64_t fallback) {
    return env_u64("HELIOS_SEED").value_or(fallback);
}

std::string rerun_hint(uint64_t seed, const std::string& test_name) {
    const std::string s = std::to_string(seed);
    // "( |$)" so the pattern also matches ctest names that carry a "# GetParam() = ..." suffix.
    return "seed=" + s + "; rerun from the build directory: HELIOS_SEED=" + s + " ctest -R '^" +
           test_name + "( |$)' --output-on-failure";
}

}  // namespace helios::tb
