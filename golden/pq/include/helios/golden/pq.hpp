// SPDX-License-Identifier: Apache-2.0
// Bit-exact golden model of one frame of pq_core (docs/pq.md sections 1, 3 and 4).
//
// Written from the specification as operations on a plain list: what the queue holds after
// each candidate, not how the slots of the RTL get there (no holes, no shifting, no clock).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "helios/formats/feature.hpp"
#include "helios/formats/pq.hpp"

namespace helios::golden {

// The core's parameters (docs/pq.md section 5). Defaults: the Harris feature word.
struct PqConfig {
    int n = 20;       // queue depth, 1..64
    int s_bits = 13;  // strength bits, 1..32
    int x_bits = 10;  // x bits, 1..16
    int y_bits = 9;   // y bits, 1..16

    // The word layout of these widths (helios/formats/pq.hpp).
    formats::pq::Layout layout() const {
        return {static_cast<unsigned>(s_bits), static_cast<unsigned>(x_bits),
                static_cast<unsigned>(y_bits)};
    }
    int word_bits() const { return static_cast<int>(layout().word_bits()); }
    // Width of min_dist_i: max(X_W, Y_W) + 1, which holds every Manhattan distance.
    int dist_bits() const { return static_cast<int>(layout().dist_bits()); }
    // The marker's count field, X_W + Y_W bits.
    int count_bits() const { return static_cast<int>(layout().count().width); }
    uint64_t max_dist() const { return (uint64_t{1} << dist_bits()) - 1; }  // min_dist_i all ones
    // Throws std::invalid_argument (one line) unless the parameters are legal.
    void validate() const;
};

// A decoded word (strength, x, y); formats::pq::Layout packs and unpacks it.

using formats::manhattan;

// Section 3: the list the queue holds at the end of a frame whose candidates (strength > 0,
// stream order) are `candidates`, with minimum distance `min_dist` (d < min_dist is "within").
// Throws std::invalid_argument for a candidate with strength 0 or fields wider than cfg.
std::vector<formats::Feature> pq_hardware(const std::vector<formats::Feature>& candidates,
                                          uint64_t min_dist, const PqConfig& cfg);

// Section 4: stable sort by strength (strongest first, ties in arrival order), then greedy
// selection of features with no selected feature within min_dist, at most cfg.n.
std::vector<formats::Feature> pq_ideal(const std::vector<formats::Feature>& candidates,
                                       uint64_t min_dist, const PqConfig& cfg);

}  // namespace helios::golden
