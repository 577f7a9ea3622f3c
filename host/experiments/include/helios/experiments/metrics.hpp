// SPDX-License-Identifier: Apache-2.0
// The accumulated curves of Fig. 4.1 and the totals the thesis reports from them.
#pragma once

#include <cstddef>
#include <span>

#include "helios/experiments/motion.hpp"
#include "helios/sw/estimation/types.hpp"

namespace helios::experiments {

// The plotted value of an accumulated pose (frame 0 -> k): angle in degrees (unwrapped), the
// scale factor, or the x shift of the image centre (the centre, not the origin, so that a small
// rotation error does not show up as translation).
double curve_value(Quantity q, const sw::Similarity& cumulative, sw::Point2 centre);

struct Totals {
    double total = 0.0;  // sum over the legs of |curve(leg end) - curve(leg start)|: the figure
    double net = 0.0;    // curve(last) - curve(0)
    double path = 0.0;   // sum over frames of |curve(k) - curve(k-1)|
};

// curve[0] is frame 0; leg_ends index into it (last = curve.size() - 1).
Totals totals(std::span<const double> curve, std::span<const std::size_t> leg_ends);

// |estimate - truth| / truth in percent (truth > 0).
double error_percent(double estimate, double truth);

}  // namespace helios::experiments
