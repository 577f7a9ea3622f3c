// SPDX-License-Identifier: Apache-2.0
// A similarity as the template matcher's prediction registers.
#include "helios/sw/estimation/search_prediction.hpp"

#include <algorithm>
#include <cmath>

#include "helios/formats/tm.hpp"

namespace helios::sw {

namespace {

int round_clamped(double v, int lo, int hi) {
    if (!std::isfinite(v)) return 0;
    return static_cast<int>(
        std::clamp(std::round(v), static_cast<double>(lo), static_cast<double>(hi)));
}

}  // namespace

SearchPrediction search_prediction(const Similarity& step) {
    using namespace formats::tm;
    constexpr double kOne = double(1u << kPredFracBits);
    SearchPrediction p;
    p.a = round_clamped((step.scale * std::cos(step.theta) - 1.0) * kOne, kPredMin, kPredMax);
    p.b = round_clamped(step.scale * std::sin(step.theta) * kOne, kPredMin, kPredMax);
    p.dx = round_clamped(step.tx, kSearchDxMin, kSearchDxMax);
    p.dy = round_clamped(step.ty, kSearchDyMin, kSearchDyMax);
    return p;
}

}  // namespace helios::sw
