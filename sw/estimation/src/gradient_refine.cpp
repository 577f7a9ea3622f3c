// SPDX-License-Identifier: Apache-2.0
// Inverse-compositional Lucas-Kanade of one window, translation only under a known warp.
#include "helios/sw/estimation/gradient_refine.hpp"

#include <cmath>
#include <vector>

namespace helios::sw {

namespace {

// Bilinear sample; the caller has checked that (x, y) and (x + 1, y + 1) are inside.
double bilinear(const GrayView& g, double x, double y) {
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    const double top = g.at(x0, y0) + fx * (g.at(x0 + 1, y0) - g.at(x0, y0));
    const double bot = g.at(x0, y0 + 1) + fx * (g.at(x0 + 1, y0 + 1) - g.at(x0, y0 + 1));
    return top + fy * (bot - top);
}

}  // namespace

std::optional<Point2> refine_match(const ImagePair& im, Point2 p, Point2 q0, const Similarity& warp,
                                   const GradientRefineConfig& cfg) {
    const GrayView& t = im.earlier;
    const GrayView& s = im.later;
    const int r = cfg.radius;
    if (r < 1 || t.empty() || s.empty()) return std::nullopt;
    const int px = static_cast<int>(std::lround(p.x)), py = static_cast<int>(std::lround(p.y));
    // The template and the ring of pixels its central differences need.
    if (px - r - 1 < 0 || py - r - 1 < 0 || px + r + 1 >= t.width || py + r + 1 >= t.height)
        return std::nullopt;

    const int side = 2 * r + 1;
    const std::size_t n = static_cast<std::size_t>(side) * static_cast<std::size_t>(side);
    std::vector<double> tv(n), gx(n), gy(n);
    double hxx = 0, hxy = 0, hyy = 0;
    std::size_t k = 0;
    for (int i = -r; i <= r; ++i)
        for (int j = -r; j <= r; ++j, ++k) {
            const int x = px + j, y = py + i;
            tv[k] = t.at(x, y);
            gx[k] = 0.5 * (t.at(x + 1, y) - t.at(x - 1, y));
            gy[k] = 0.5 * (t.at(x, y + 1) - t.at(x, y - 1));
            hxx += gx[k] * gx[k];
            hxy += gx[k] * gy[k];
            hyy += gy[k] * gy[k];
        }
    const double det = hxx * hyy - hxy * hxy;
    // A window without two independent gradient directions fixes the match along one axis at
    // most (an edge) or not at all (flat): no sub-pixel position.
    if (!(det > 1e-6 * (hxx + hyy) * (hxx + hyy)) || !(hxx + hyy > 0)) return std::nullopt;

    const double la = warp.scale * std::cos(warp.theta), lb = warp.scale * std::sin(warp.theta);
    // Window offset w lands at q + L w, L = [la -lb; lb la]; its corners bound the samples.
    const double reach = std::abs(la) * r + std::abs(lb) * r;
    Point2 q = q0;
    for (int it = 0; it < cfg.max_iterations; ++it) {
        if (q.x - reach < 1 || q.y - reach < 1 || q.x + reach + 2 >= s.width ||
            q.y + reach + 2 >= s.height)
            return std::nullopt;
        double bx = 0, by = 0;
        k = 0;
        for (int i = -r; i <= r; ++i)
            for (int j = -r; j <= r; ++j, ++k) {
                const double e = bilinear(s, q.x + la * j - lb * i, q.y + lb * j + la * i) - tv[k];
                bx += gx[k] * e;
                by += gy[k] * e;
            }
        const double dx = (hyy * bx - hxy * by) / det, dy = (hxx * by - hxy * bx) / det;
        // q <- q - L delta: the template moved by delta is the warp moved back by it.
        const double mx = la * dx - lb * dy, my = lb * dx + la * dy;
        q.x -= mx;
        q.y -= my;
        if (std::hypot(q.x - q0.x, q.y - q0.y) > cfg.max_shift) return std::nullopt;
        if (std::hypot(mx, my) < cfg.tolerance) break;
    }
    return q;
}

}  // namespace helios::sw
