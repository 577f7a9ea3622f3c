// SPDX-License-Identifier: Apache-2.0
// Sub-pixel position of a template match from the SSDs around its minimum (beyond the thesis).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "helios/formats/tm.hpp"
#include "helios/sw/estimation/types.hpp"

namespace helios::sw {

// Vertex of the parabola through (-1, minus), (0, centre), (+1, plus), as an offset from 0.
// centre is the discrete minimum, so the vertex lies in [-0.5, 0.5]; a flat or non-convex
// triple (which a true minimum cannot give, but a corrupted report could) yields 0.
double parabola_vertex(double minus, double centre, double plus);

struct SubpixelOffset {
    double dx = 0.0;
    double dy = 0.0;
    bool x_refined = false;  // false: a horizontal neighbour lay outside the search area
    bool y_refined = false;  // false: a vertical neighbour lay outside the search area
};

// One parabola per axis (left/right for x, up/down for y). An axis whose neighbour is missing
// (nbr_valid bit clear) keeps its integer position and says so.
SubpixelOffset subpixel_offset(const formats::tm::Pair& p);

// The record's positions as reported, whole pixels.
PointPair integer_points(const formats::tm::Pair& p);
std::vector<PointPair> integer_points(std::span<const formats::tm::Pair> pairs);

// The record with (x2, y2) moved by its sub-pixel offset.
PointPair refine_subpixel(const formats::tm::Pair& p);
std::vector<PointPair> refine_subpixel(std::span<const formats::tm::Pair> pairs);

}  // namespace helios::sw
