// SPDX-License-Identifier: Apache-2.0
// Thesis eqs 4.6-4.16, term by term, so each line can be checked against the text.
#include "helios/sw/estimation/two_point_similarity.hpp"

#include <cmath>

namespace helios::sw {

Similarity TwoPointSolution::forward() const {
    return {std::atan2(D, C), std::hypot(C, D), Tx, Ty};
}

std::optional<TwoPointSolution> solve_two_point(const PointPair& p1, const PointPair& p2,
                                                double min_separation) {
    // Thesis names: (x'_i, y'_i) earlier frame, (x_i, y_i) later frame.
    const double xp1 = p1.x, yp1 = p1.y, xp2 = p2.x, yp2 = p2.y;
    const double x1 = p1.x2, y1 = p1.y2, x2 = p2.x2, y2 = p2.y2;

    const double min_sq = min_separation * min_separation;
    // Eq 4.8. Written as in the thesis; it is the squared distance of the earlier points.
    const double det =
        xp1 * xp1 + yp1 * yp1 + xp2 * xp2 + yp2 * yp2 - 2 * yp1 * yp2 - 2 * xp1 * xp2;
    if (!(det > min_sq)) return std::nullopt;  // also rejects NaN
    // Coincident later points would give scale 0, a similarity with no inverse.
    const double later_sq = (x1 - x2) * (x1 - x2) + (y1 - y2) * (y1 - y2);
    if (!(later_sq > min_sq)) return std::nullopt;

    TwoPointSolution s{};
    s.det = det;
    s.C = (x1 * (xp1 - xp2) + y1 * (yp1 - yp2) + x2 * (xp2 - xp1) + y2 * (yp2 - yp1)) / det;  // 4.6
    s.D = (x1 * (yp2 - yp1) + y1 * (xp1 - xp2) + x2 * (yp1 - yp2) + y2 * (xp2 - xp1)) / det;  // 4.7

    const double E = xp2 * xp2 + yp2 * yp2 - yp1 * yp2 - xp1 * xp2;  // 4.13
    const double F = yp2 * xp1 - yp1 * xp2;                          // 4.14
    const double G = xp1 * xp1 + yp1 * yp1 - yp1 * yp2 - xp1 * xp2;  // 4.15
    const double H = yp1 * xp2 - yp2 * xp1;                          // 4.16
    s.Tx = (E * x1 + F * y1 + G * x2 + H * y2) / det;                // 4.11
    // 4.12 prints "+H x2"; solving 4.2 gives "-H x2" (= +F x2). The printed form is off by
    // -2 F x2 / det, whatever Tx is: wrong unless F = 0 or x2 = 0 (tests
    // TwoPoint.PrintedEq412IsWrongByMinus2FX2OverDet, ...IsRightOnlyWhereFOrX2IsZero).
    s.Ty = (-F * x1 + E * y1 - H * x2 + G * y2) / det;

    s.theta_thesis = std::atan2(-s.D, s.C);   // 4.9, all quadrants
    s.s_thesis = 1.0 / std::hypot(s.C, s.D);  // 4.10, = cos(theta)/C
    return s;
}

}  // namespace helios::sw
