// SPDX-License-Identifier: Apache-2.0
// Seeded, platform-independent random integers for RANSAC sampling.
#pragma once

#include <cstdint>
#include <random>

namespace helios::sw {

// std::mt19937_64's output sequence is fixed by the standard, but the std::*_distribution
// algorithms are not (libstdc++ and libc++ differ), so bounded integers are drawn here by
// rejection from the raw 64-bit output: the same seed gives the same samples everywhere.
class SeededRng {
public:
    explicit SeededRng(uint64_t seed) : engine_(seed) {}

    // Uniform in [0, n); n must be > 0.
    uint64_t below(uint64_t n) {
        // Largest multiple of n that fits: values at or above it would bias the modulo.
        const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
        uint64_t v;
        do {
            v = engine_();
        } while (v >= limit);
        return v % n;
    }

    std::mt19937_64& engine() { return engine_; }

private:
    std::mt19937_64 engine_;
};

}  // namespace helios::sw
