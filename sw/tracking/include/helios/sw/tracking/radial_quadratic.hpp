// SPDX-License-Identifier: Apache-2.0
// The thesis's inverse radial-distortion mapping (section 5.4, eqs 5.5-5.10) and its fit.
#pragma once

#include <cstddef>
#include <optional>
#include <span>

#include "helios/sw/estimation/types.hpp"

namespace helios::sw {

// r' = alpha1 r^2 + alpha2 r + alpha3 (eq 5.6) about the centre (cx, cy). The thesis uses the
// image centre (W/2, H/2, eq 5.5); centred() builds that. The default is the identity map.
struct QuadraticRadialModel {
    double alpha1 = 0.0;
    double alpha2 = 1.0;
    double alpha3 = 0.0;
    double cx = 0.0;
    double cy = 0.0;

    static QuadraticRadialModel centred(double width, double height, double a1 = 0.0,
                                        double a2 = 1.0, double a3 = 0.0) {
        return {a1, a2, a3, width / 2.0, height / 2.0};
    }

    // Distorted pixel -> undistorted pixel. The exact centre maps to itself: eq 5.7 leaves the
    // angle undefined there, and any direction would move it by alpha3.
    Point2 undistort(Point2 distorted) const;
};

struct QuadraticFit {
    QuadraticRadialModel model;
    std::size_t points = 0;      // used: a point exactly at the centre is left out
    double rms_radial_px = 0.0;  // of r' - model(r): what the polynomial itself misses
    double rms_px = 0.0;         // of |undistort(d) - u|: includes what no radial model can do
    double max_px = 0.0;         //   (tangential distortion, a principal point off the centre)
};

// Least squares (Eigen, in place of MATLAB's polyfit) of the three alphas from pairs of
// distorted and undistorted pixels, about (cx, cy). No fit for fewer than three pairs or
// when the radii do not determine a quadratic (fewer than three distinct radii). Residuals are
// over the points used.
std::optional<QuadraticFit> fit_quadratic_radial(std::span<const Point2> distorted,
                                                 std::span<const Point2> undistorted, double cx,
                                                 double cy);

}  // namespace helios::sw
