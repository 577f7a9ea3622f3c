// SPDX-License-Identifier: Apache-2.0
// Per-axis parabola fit on the SSD surface at a template match.
#include "helios/sw/estimation/subpixel.hpp"

#include <algorithm>

namespace helios::sw {

double parabola_vertex(double minus, double centre, double plus) {
    const double curvature = minus - 2.0 * centre + plus;
    if (!(curvature > 0.0)) return 0.0;
    // Clamp only guards against reports where centre is not the minimum: for a true minimum
    // |minus - plus| <= curvature, so the vertex is already within half a pixel.
    return std::clamp(0.5 * (minus - plus) / curvature, -0.5, 0.5);
}

SubpixelOffset subpixel_offset(const formats::tm::Pair& p) {
    using namespace formats::tm;
    SubpixelOffset o;
    const double c = p.ssd;
    if ((p.nbr_valid & kNbrLeft) && (p.nbr_valid & kNbrRight)) {
        o.dx = parabola_vertex(p.ssd_nbr[0], c, p.ssd_nbr[1]);
        o.x_refined = true;
    }
    if ((p.nbr_valid & kNbrUp) && (p.nbr_valid & kNbrDown)) {
        o.dy = parabola_vertex(p.ssd_nbr[2], c, p.ssd_nbr[3]);
        o.y_refined = true;
    }
    return o;
}

PointPair integer_points(const formats::tm::Pair& p) {
    return PointPair{static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.x2),
                     static_cast<double>(p.y2)};
}

std::vector<PointPair> integer_points(std::span<const formats::tm::Pair> pairs) {
    std::vector<PointPair> out;
    out.reserve(pairs.size());
    for (const auto& p : pairs) out.push_back(integer_points(p));
    return out;
}

PointPair refine_subpixel(const formats::tm::Pair& p) {
    const SubpixelOffset o = subpixel_offset(p);
    PointPair r = integer_points(p);
    r.x2 += o.dx;
    r.y2 += o.dy;
    return r;
}

std::vector<PointPair> refine_subpixel(std::span<const formats::tm::Pair> pairs) {
    std::vector<PointPair> out;
    out.reserve(pairs.size());
    for (const auto& p : pairs) out.push_back(refine_subpixel(p));
    return out;
}

}  // namespace helios::sw
