// SPDX-License-Identifier: Apache-2.0
// Reproducible random numbers for the agents, drawn from a seed (seed.hpp reads it).
#include "helios/tb/random.hpp"

namespace helios::tb {

std::mt19937_64 make_rng(uint64_t seed, uint64_t stream) {
    std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32),
                      static_cast<uint32_t>(stream), static_cast<uint32_t>(stream >> 32)};
    return std::mt19937_64(seq);
}

}  // namespace helios::tb
