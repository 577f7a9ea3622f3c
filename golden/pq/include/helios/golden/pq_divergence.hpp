// SPDX-License-Identifier: Apache-2.0
// How a hardware list differs from the ideal reference's list of the same frame (docs/pq.md 9.1).
#pragma once

#include <cstddef>
#include <vector>

#include "helios/golden/pq.hpp"

namespace helios::golden {

struct PqDivergence {
    size_t hw_size = 0;
    size_t ideal_size = 0;
    size_t common = 0;      // features (same x, y, strength) in both lists
    size_t only_hw = 0;     // in the hardware list but not the ideal one
    size_t only_ideal = 0;  // in the ideal list but not the hardware one
    // First position at which the two lists differ (as sequences); -1 if they are identical.
    long first_difference = -1;
    bool identical() const { return first_difference < 0; }
};

PqDivergence pq_compare(const std::vector<formats::Feature>& hw,
                        const std::vector<formats::Feature>& ideal);

}  // namespace helios::golden
