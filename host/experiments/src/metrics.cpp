// SPDX-License-Identifier: Apache-2.0
// Curve values and totals.
#include "helios/experiments/metrics.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace helios::experiments {

double curve_value(Quantity q, const sw::Similarity& c, sw::Point2 centre) {
    switch (q) {
        case Quantity::kRotation:
            return c.theta * 180.0 / std::numbers::pi;
        case Quantity::kScale:
            return c.scale;
        case Quantity::kTranslationX:
            return c.apply(centre).x - centre.x;
        case Quantity::kTranslationY:
            return c.apply(centre).y - centre.y;
    }
    return 0.0;
}

Totals totals(std::span<const double> curve, std::span<const std::size_t> leg_ends) {
    Totals t;
    if (curve.empty()) return t;
    std::size_t start = 0;
    for (std::size_t end : leg_ends) {
        if (end < start || end >= curve.size()) throw std::out_of_range("totals: bad leg end");
        t.total += std::abs(curve[end] - curve[start]);
        start = end;
    }
    t.net = curve.back() - curve.front();
    for (std::size_t k = 1; k < curve.size(); ++k) t.path += std::abs(curve[k] - curve[k - 1]);
    return t;
}

double error_percent(double estimate, double truth) {
    if (!(truth > 0.0)) throw std::invalid_argument("error_percent: truth must be > 0");
    return 100.0 * std::abs(estimate - truth) / truth;
}

}  // namespace helios::experiments
