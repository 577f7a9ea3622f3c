// SPDX-License-Identifier: Apache-2.0
// Stall patterns: how often a source idles and a sink applies backpressure.
#include "helios/tb/stall.hpp"

#include <stdexcept>
#include <string>

#include "helios/tb/random.hpp"

namespace helios::tb {

StallConfig make_stall(StallMode mode, uint64_t seed) {
    // 25% in bursts of up to 3 stalls a frame noticeably without making it slow to simulate.
    constexpr double p = 0.25;
    constexpr unsigned burst = 3;
    switch (mode) {
        case StallMode::None:
            return {0, 0, seed, 1};
        case StallMode::SourceIdle:
            return {p, 0, seed, burst};
        case StallMode::SinkBackpressure:
            return {0, p, seed, burst};
        case StallMode::Both:
            return {p, p, seed, burst};
        case StallMode::Random: {
            std::mt19937_64 rng = make_rng(seed, 0x52414e444f4d);  // "RANDOM"
            StallConfig c;
            c.seed = seed;
            c.idle = 0.6 * uniform01(rng);
            c.backpressure = 0.6 * uniform01(rng);
            c.max_burst = static_cast<unsigned>(uniform_int(rng, 1, 8));
            return c;
        }
    }
    throw std::invalid_argument("make_stall: unknown StallMode");
}

const char* to_string(StallMode mode) {
    switch (mode) {
        case StallMode::None:
            return "None";
        case StallMode::SourceIdle:
            return "SourceIdle";
        case StallMode::SinkBackpressure:
            return "SinkBackpressure";
        case StallMode::Both:
            return "Both";
        case StallMode::Random:
            return "Random";
    }
    return "?";
}

std::vector<StallMode> all_stall_modes() {
    return {StallMode::None, StallMode::SourceIdle, StallMode::SinkBackpressure, StallMode::Both,
            StallMode::Random};
}

StallGen::StallGen(double probability, unsigned max_burst, uint64_t seed, uint64_t stream)
    : rng_(make_rng(seed, stream)), probability_(probability), max_burst_(max_burst) {
    if (!(probability >= 0.0 && probability <= 1.0))
        throw std::invalid_argument("StallGen: probability " + std::to_string(probability) +
                                    " is outside [0, 1]");
    if (max_burst == 0) throw std::invalid_argument("StallGen: max_burst must be at least 1");
}

bool StallGen::draw() {
    if (uniform01(rng_) >= probability_) return false;
    remaining_ = static_cast<unsigned>(uniform_int(rng_, 1, max_burst_)) - 1;
    return true;
}

}  // namespace helios::tb
