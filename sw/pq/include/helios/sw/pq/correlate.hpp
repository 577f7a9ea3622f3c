// SPDX-License-Identifier: Apache-2.0
// The thesis's minimum-distance correlation of two consecutive frames' feature lists (docs/pq.md
// section 8).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "helios/sw/pq/list.hpp"

namespace helios::sw::pq {

struct Match {
    std::size_t prev;   // index into the earlier frame's list
    std::size_t cur;    // index into the later frame's list
    uint32_t distance;  // Manhattan, < min_dist
    friend bool operator==(const Match&, const Match&) = default;
};

// For each feature of `prev`, strongest (first) first, the nearest feature of `cur` that is not
// paired yet and lies within min_dist (d < min_dist); on equal distance the earlier (stronger)
// one. One-to-one; features without a partner stay unpaired. Matches are in `prev` order.
std::vector<Match> correlate(const std::vector<Feature>& prev, const std::vector<Feature>& cur,
                             uint32_t min_dist);

}  // namespace helios::sw::pq
