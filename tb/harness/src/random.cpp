// SPDX-License-Identifier: Apache-2.0
// Seeds and the reproducible random numbers the agents draw from them.
#include "helios/tb/random.hpp"

#include "helios/tb/env.hpp"

namespace helios::tb {

uint64_t seed_from_env(uint64_t fallback) {
    return env_u64("HELIOS_SEED").value_or(fallback);
}

std::mt19937_64 make_rng(uint64_t seed, uint64_t stream) {
    std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32),
                      static_cast<uint32_t>(stream), static_cast<uint32_t>(stream >> 32)};
    return std::mt19937_64(seq);
}

}  // namespace helios::tb
