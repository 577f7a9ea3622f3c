// SPDX-License-Identifier: Apache-2.0
// Stall patterns: how often a source idles and a sink applies backpressure.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace helios::tb {

// `idle` is used by sources, `backpressure` by sinks: one config can be handed to both.
// A stall starts with the given probability on any cycle that is not already stalled and lasts
// a uniformly drawn 1..max_burst cycles, so the stalled fraction exceeds the probability when
// max_burst > 1.
struct StallConfig {
    double idle = 0;
    double backpressure = 0;
    uint64_t seed = 1;
    unsigned max_burst = 1;
};

enum class StallMode { None, SourceIdle, SinkBackpressure, Both, Random };

// Random draws the probabilities and the burst length from `seed` too, so a sweep over seeds
// covers very different traffic shapes.
StallConfig make_stall(StallMode mode, uint64_t seed);
const char* to_string(StallMode mode);
std::vector<StallMode> all_stall_modes();

// The per-cycle stall decision shared by the agents.
class StallGen {
public:
    // Throws std::invalid_argument unless 0 <= probability <= 1 and max_burst >= 1.
    StallGen(double probability, unsigned max_burst, uint64_t seed, uint64_t stream);

    // Call exactly once per cycle; true means "stall this cycle". Inline up to the draw: with
    // stalls off it is one compare on every cycle of every agent.
    bool stall() {
        if (remaining_ > 0) {
            --remaining_;
            return true;
        }
        // No draw when stalls are off, so StallMode::None costs nothing per cycle.
        return probability_ > 0.0 && draw();
    }

    // Raw bits from the same stream, e.g. to poison a bus that carries no valid data.
    uint64_t bits() { return rng_(); }

private:
    bool draw();

    std::mt19937_64 rng_;
    double probability_;
    unsigned max_burst_;
    unsigned remaining_ = 0;
};

}  // namespace helios::tb
