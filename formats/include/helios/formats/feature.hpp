// SPDX-License-Identifier: Apache-2.0
// The feature record {strength, x, y} that the Harris core sends and the priority queue keeps.
#pragma once

#include <cstdint>

namespace helios::formats {

// One feature: its Harris strength and pixel position (x = column, y = row, from the top-left).
// The Harris word (harris.hpp) and the priority queue's list word (pq.hpp) carry it.
struct Feature {
    uint32_t strength = 0;
    uint32_t x = 0;
    uint32_t y = 0;
    friend bool operator==(const Feature&, const Feature&) = default;
};

// |a.x - b.x| + |a.y - b.y|: the metric of the priority queue's minimum distance (docs/pq.md)
// and of the software's list correlation.
constexpr uint64_t manhattan(const Feature& a, const Feature& b) {
    const uint64_t dx = a.x > b.x ? a.x - b.x : b.x - a.x;
    const uint64_t dy = a.y > b.y ? a.y - b.y : b.y - a.y;
    return dx + dy;
}

}  // namespace helios::formats
