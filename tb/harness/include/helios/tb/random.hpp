// SPDX-License-Identifier: Apache-2.0
// Reproducible random numbers for the agents, drawn from a seed (seed.hpp reads it).
#pragma once

#include <cstdint>
#include <random>

#include "helios/tb/seed.hpp"

namespace helios::tb {

// A generator for one named stream of one seed, so that e.g. a source and a sink built from the
// same StallConfig do not stall in lock-step. std::seed_seq and mt19937_64 are fully specified by
// the standard, so a seed means the same run on every toolchain.
std::mt19937_64 make_rng(uint64_t seed, uint64_t stream);

// [0, 1). Hand-rolled because std::uniform_real_distribution differs between standard libraries.
inline double uniform01(std::mt19937_64& rng) {
    return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// [lo, hi], same reason; the modulo bias is irrelevant for the small ranges used here.
inline uint64_t uniform_int(std::mt19937_64& rng, uint64_t lo, uint64_t hi) {
    return lo + rng() % (hi - lo + 1);
}

}  // namespace helios::tb
