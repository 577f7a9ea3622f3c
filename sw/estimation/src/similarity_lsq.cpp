// SPDX-License-Identifier: Apache-2.0
// Least-squares similarity with Eigen, on centred coordinates.
#include "helios/sw/estimation/similarity_lsq.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace helios::sw {
namespace {

template <typename IndexAt>
std::optional<Similarity> fit(std::span<const PointPair> pairs, std::size_t m, IndexAt at) {
    if (m < 2) return std::nullopt;
    // Centring makes the 2m x 2 system independent of where in the image the points are, so the
    // QR works on numbers of the size of the point spread, not of the pixel indices.
    double px = 0, py = 0, qx = 0, qy = 0;
    for (std::size_t k = 0; k < m; ++k) {
        const auto& p = pairs[at(k)];
        px += p.x;
        py += p.y;
        qx += p.x2;
        qy += p.y2;
    }
    px /= m;
    py /= m;
    qx /= m;
    qy /= m;

    Eigen::MatrixXd A(2 * m, 2);
    Eigen::VectorXd b(2 * m);
    double spread = 0;
    for (std::size_t k = 0; k < m; ++k) {
        const auto& p = pairs[at(k)];
        const double ux = p.x - px, uy = p.y - py;
        A(2 * k, 0) = ux;
        A(2 * k, 1) = -uy;
        A(2 * k + 1, 0) = uy;
        A(2 * k + 1, 1) = ux;
        b(2 * k) = p.x2 - qx;
        b(2 * k + 1) = p.y2 - qy;
        spread += ux * ux + uy * uy;
    }
    if (!(spread > 1e-12 * m)) return std::nullopt;
    const Eigen::Vector2d ab = A.colPivHouseholderQr().solve(b);
    const double a = ab(0), c = ab(1);
    if (!(std::hypot(a, c) > 0.0) || !std::isfinite(a) || !std::isfinite(c)) return std::nullopt;
    // t = q_mean - M p_mean
    return Similarity{std::atan2(c, a), std::hypot(a, c), qx - (a * px - c * py),
                      qy - (c * px + a * py)};
}

}  // namespace

std::optional<Similarity> fit_similarity_lsq(std::span<const PointPair> pairs) {
    return fit(pairs, pairs.size(), [](std::size_t k) { return k; });
}

std::optional<Similarity> fit_similarity_lsq(std::span<const PointPair> pairs,
                                             std::span<const std::size_t> indices) {
    return fit(pairs, indices.size(), [&](std::size_t k) { return indices[k]; });
}

}  // namespace helios::sw
