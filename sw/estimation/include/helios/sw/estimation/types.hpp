// SPDX-License-Identifier: Apache-2.0
// Plain input/output data of the on-board software, so every algorithm can be tested without RTL.
#pragma once

#include <cmath>
#include <cstdint>

namespace helios::sw {

// A point in pixel coordinates: x = column (0 = left), y = row (0 = top), as the cores report.
struct Point2 {
    double x = 0.0;
    double y = 0.0;
    friend bool operator==(const Point2&, const Point2&) = default;
};

inline double distance(Point2 a, Point2 b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

// A correspondence: a point of the earlier frame (x, y) and where it is in the later one
// (x2, y2). The template matcher's records (helios::formats::tm::Pair) become these, at whole
// pixels or refined to sub-pixel positions (subpixel.hpp); estimation works on them.
struct PointPair {
    double x = 0.0, y = 0.0;
    double x2 = 0.0, y2 = 0.0;

    Point2 from() const { return {x, y}; }
    Point2 to() const { return {x2, y2}; }
};

inline PointPair pair_from_points(Point2 from, Point2 to) {
    return PointPair{from.x, from.y, to.x, to.y};
}

// The similarity-constrained homography p' = scale * R(theta) * p + (tx, ty).
// Direction convention for the whole library: it maps a point of the earlier frame (or the
// reference) to the later frame, i.e. PointPair (x, y) -> (x2, y2). theta is in radians and,
// because y points down, a positive theta turns the picture clockwise on screen.
struct Similarity {
    double theta = 0.0;
    double scale = 1.0;
    double tx = 0.0;
    double ty = 0.0;

    static Similarity identity() { return {}; }

    Point2 apply(Point2 p) const {
        const double c = scale * std::cos(theta);
        const double s = scale * std::sin(theta);
        return {c * p.x - s * p.y + tx, s * p.x + c * p.y + ty};
    }

    // (a.compose(b)).apply(p) == a.apply(b.apply(p)): b first, then a. theta is summed, not
    // wrapped, so a chain of per-frame steps keeps the total turned angle (e.g. 636 degrees).
    Similarity compose(const Similarity& b) const {
        const Point2 t = linear(b.tx, b.ty);
        return {theta + b.theta, scale * b.scale, t.x + tx, t.y + ty};
    }

    // Defined for scale != 0, which every estimate of this library guarantees.
    Similarity inverse() const {
        const Similarity r{-theta, 1.0 / scale, 0.0, 0.0};
        const Point2 t = r.apply({tx, ty});
        return {r.theta, r.scale, -t.x, -t.y};
    }

    // A rotation by theta and scaling about the point c, followed by a shift (dx, dy): the
    // natural way to describe a camera turning about its optical axis.
    static Similarity about(Point2 c, double theta, double scale, double dx = 0.0,
                            double dy = 0.0) {
        const Similarity lin{theta, scale, 0.0, 0.0};
        const Point2 rc = lin.apply(c);
        return {theta, scale, c.x - rc.x + dx, c.y - rc.y + dy};
    }

private:
    Point2 linear(double x, double y) const {
        const double c = scale * std::cos(theta);
        const double s = scale * std::sin(theta);
        return {c * x - s * y, s * x + c * y};
    }
};

}  // namespace helios::sw
