// SPDX-License-Identifier: Apache-2.0
// Closed-form similarity from exactly two correlated pairs (thesis eqs 4.2-4.16).
#pragma once

#include <optional>

#include "helios/sw/estimation/types.hpp"

namespace helios::sw {

// The thesis's intermediate quantities, kept so a run can be checked against its equations.
// Thesis notation: primed = earlier frame = PointPair (x, y); unprimed = later frame =
// (x2, y2). The linear system 4.2 maps primed -> unprimed: x = C x' - D y' + Tx, y = D x' + C y' +
// Ty.
struct TwoPointSolution {
    double det;   // eq 4.8: |p1' - p2'|^2
    double C, D;  // eqs 4.6, 4.7
    double Tx,
        Ty;  // eqs 4.11, 4.12 (4.12 with the sign of its x2 term corrected, docs/estimation.md)
    // Eqs 4.9 and 4.10 as the thesis defines them: the rotation and scale of eq 4.1, which maps
    // the later frame back to the earlier one. theta uses atan2 so it is right in all four
    // quadrants; s = 1/hypot(C, D) equals cos(theta)/C wherever C != 0 and is finite where C = 0.
    double theta_thesis;
    double s_thesis;

    // The same motion in this library's direction (earlier -> later): theta = atan2(D, C),
    // scale = hypot(C, D), translation (Tx, Ty).
    Similarity forward() const;
};

// Both pairs' earlier points, and both later points, must be at least min_separation pixels
// apart. Closer points (det(A) = 0 for coincident ones) give no solution instead of a division
// by zero or a near-singular, noise-dominated one.
std::optional<TwoPointSolution> solve_two_point(const PointPair& p1, const PointPair& p2,
                                                double min_separation = 1e-9);

inline std::optional<Similarity> similarity_from_two_pairs(const PointPair& p1, const PointPair& p2,
                                                           double min_separation = 1e-9) {
    const auto s = solve_two_point(p1, p2, min_separation);
    if (!s) return std::nullopt;
    return s->forward();
}

}  // namespace helios::sw
