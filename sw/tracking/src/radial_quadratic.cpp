// SPDX-License-Identifier: Apache-2.0
// Eqs 5.5-5.10 as written, and the polynomial fit that produces their coefficients.
#include "helios/sw/tracking/radial_quadratic.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

namespace helios::sw {

Point2 QuadraticRadialModel::undistort(Point2 d) const {
    // Eq 5.5: origin to the centre, y up.
    const double x = d.x - cx;
    const double y = cy - d.y;
    const double r2 = x * x + y * y;
    if (r2 == 0.0) return d;
    const double r = std::sqrt(r2);
    const double rp = alpha1 * r2 + alpha2 * r + alpha3;  // eq 5.6
    // Eqs 5.7-5.9: theta = arctan(y/x) with the sign flip for x < 0 is the direction of (x, y),
    // i.e. (cos, sin) = (x, y) / r; written that way it needs no special case at x = 0.
    const double xp = rp * x / r;
    const double yp = rp * y / r;
    return {cx + xp, cy - yp};  // eq 5.10
}

std::optional<QuadraticFit> fit_quadratic_radial(std::span<const Point2> distorted,
                                                 std::span<const Point2> undistorted, double cx,
                                                 double cy) {
    if (distorted.size() != undistorted.size())
        throw std::invalid_argument(
            "fit_quadratic_radial: distorted and undistorted differ in size");
    // A point exactly at the centre has no direction and the model keeps it fixed whatever
    // alpha3 is, so it says nothing about the polynomial: leave it out.
    std::vector<std::size_t> use;
    for (std::size_t i = 0; i < distorted.size(); ++i)
        if (distorted[i].x != cx || distorted[i].y != cy) use.push_back(i);
    const std::size_t n = use.size();
    if (n < 3) return std::nullopt;

    Eigen::MatrixXd A(n, 3);
    Eigen::VectorXd b(n);
    double rmax = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = use[k];
        const double r = std::hypot(distorted[i].x - cx, distorted[i].y - cy);
        A(k, 0) = r * r;
        A(k, 1) = r;
        A(k, 2) = 1.0;
        b(k) = std::hypot(undistorted[i].x - cx, undistorted[i].y - cy);
        rmax = std::max(rmax, r);
    }
    if (!(rmax > 0.0)) return std::nullopt;
    // Scale columns to O(1) so the rank test below means the same at any image size.
    const Eigen::Vector3d col_scale(1.0 / (rmax * rmax), 1.0 / rmax, 1.0);
    const Eigen::MatrixXd As = A * col_scale.asDiagonal();
    const auto qr = As.colPivHouseholderQr();
    if (qr.rank() < 3) return std::nullopt;
    const Eigen::Vector3d a = col_scale.cwiseProduct(qr.solve(b));

    QuadraticFit fit;
    fit.model = {a(0), a(1), a(2), cx, cy};
    fit.points = n;
    double sr = 0.0, sp = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = use[k];
        const double er = A.row(k).dot(a) - b(k);
        sr += er * er;
        const double ep = distance(fit.model.undistort(distorted[i]), undistorted[i]);
        sp += ep * ep;
        fit.max_px = std::max(fit.max_px, ep);
    }
    fit.rms_radial_px = std::sqrt(sr / n);
    fit.rms_px = std::sqrt(sp / n);
    return fit;
}

}  // namespace helios::sw
