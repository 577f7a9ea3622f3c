// SPDX-License-Identifier: Apache-2.0
// Template-matcher records with a known match, as test input for the estimators.
#pragma once

#include <cmath>
#include <cstdint>

#include "helios/formats/tm.hpp"
#include "helios/sw/estimation/types.hpp"

namespace helios_sw_test {

// The record of feature (x, y) matched at the whole pixel nearest q, its minimum inside the
// search area (every neighbour a valid window) with equal neighbour SSDs, so the parabola adds
// nothing to the integer match.
inline helios::formats::tm::Pair interior_record(int x, int y, helios::sw::Point2 q) {
    helios::formats::tm::Pair p;
    p.x = static_cast<uint32_t>(x);
    p.y = static_cast<uint32_t>(y);
    p.x2 = static_cast<uint32_t>(std::lround(q.x));
    p.y2 = static_cast<uint32_t>(std::lround(q.y));
    p.nbr_valid = helios::formats::tm::kNbrAll;
    p.ssd_nbr = {100, 100, 100, 100};
    return p;
}

}  // namespace helios_sw_test
