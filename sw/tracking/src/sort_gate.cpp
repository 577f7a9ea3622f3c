// SPDX-License-Identifier: Apache-2.0
// Range-method gate over a fixed ring of past positions.
#include "helios/sw/tracking/sort_gate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace helios::sw {

SortGate::SortGate(const SortConfig& config) : cfg_(config) {
    if (cfg_.history < 2) throw std::invalid_argument("SortConfig::history must be at least 2");
    ring_.resize(cfg_.history);
}

SortVerdict SortGate::classify(Point2 z) const {
    SortVerdict v;
    if (count_ < std::max<std::size_t>(2, cfg_.min_history)) return v;
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < count_; ++i) {
        mx += ring_[i].x;
        my += ring_[i].y;
    }
    mx /= count_;
    my /= count_;
    double vx = 0, vy = 0;
    for (std::size_t i = 0; i < count_; ++i) {
        vx += (ring_[i].x - mx) * (ring_[i].x - mx);
        vy += (ring_[i].y - my) * (ring_[i].y - my);
    }
    // Sample (n - 1) stdev: with the population one, a jump to a fixed new place sits exactly on
    // the limit at its third sample (docs/estimation.md, SORT), and rounding would decide.
    const double dof = static_cast<double>(count_ - 1);
    v.mean = {mx, my};
    if (cfg_.metric == SortMetric::kRadial) {
        const double lim = std::max(cfg_.n_sigma * std::sqrt((vx + vy) / dof), cfg_.floor_px);
        v.limit = {lim, lim};
        v.outlier = std::hypot(z.x - mx, z.y - my) > lim;
    } else {
        v.limit = {std::max(cfg_.n_sigma * std::sqrt(vx / dof), cfg_.floor_px),
                   std::max(cfg_.n_sigma * std::sqrt(vy / dof), cfg_.floor_px)};
        v.outlier = std::abs(z.x - mx) > v.limit.x || std::abs(z.y - my) > v.limit.y;
    }
    return v;
}

void SortGate::record(Point2 z) {
    ring_[head_] = z;
    head_ = (head_ + 1) % ring_.size();
    count_ = std::min(count_ + 1, ring_.size());
}

}  // namespace helios::sw
