// SPDX-License-Identifier: Apache-2.0
// Eqs 5.14 and 5.15 around two SORT gates and two Kalman filters.
#include "helios/sw/tracking/dot_tracker.hpp"

#include <algorithm>
#include <stdexcept>

namespace helios::sw {

void TwoDotTracker::History::push(Point2 p) {
    ring[head] = p;
    head = (head + 1) % ring.size();
    count = std::min(count + 1, ring.size());
}

Point2 TwoDotTracker::History::back(std::size_t age) const {
    return ring[(head + ring.size() - 1 - age) % ring.size()];
}

TwoDotTracker::TwoDotTracker(const DotTrackerConfig& config)
    : cfg_(config),
      sort_{SortGate(config.sort), SortGate(config.sort)},
      filters_{DotKalman(config.process_noise_px2 * Eigen::Matrix2d::Identity(),
                         config.initial_covariance_px2 * Eigen::Matrix2d::Identity()),
               DotKalman(config.process_noise_px2 * Eigen::Matrix2d::Identity(),
                         config.initial_covariance_px2 * Eigen::Matrix2d::Identity())},
      R_(config.measurement_noise_px2 * Eigen::Matrix2d::Identity()),
      R_outlier_(config.outlier_noise_px2 * Eigen::Matrix2d::Identity()) {
    if (cfg_.velocity_span < 1 || static_cast<std::size_t>(cfg_.velocity_span) > kMaxSpan)
        throw std::invalid_argument("DotTrackerConfig::velocity_span must be in 1..16");
}

void TwoDotTracker::reset() {
    *this = TwoDotTracker(cfg_);
}

Point2 TwoDotTracker::velocity(std::size_t dot) const {
    const History& h = history_[dot];
    if (h.count < 2) return {};
    const std::size_t span = std::min<std::size_t>(cfg_.velocity_span, h.count - 1);
    const Point2 now = h.back(0), then = h.back(span);
    return {(now.x - then.x) / span, (now.y - then.y) / span};
}

std::array<DotEstimate, 2> TwoDotTracker::step(const std::array<std::optional<Point2>, 2>& z) {
    std::array<DotEstimate, 2> out;
    // Both velocities are v_(k-1): take them before either filter moves.
    const std::array<Point2, 2> v{velocity(0), velocity(1)};

    for (std::size_t d = 0; d < 2; ++d) {
        DotEstimate& e = out[d];
        if (z[d]) {
            e.sort = sort_[d].classify_and_record(*z[d]);
            e.status = e.sort.outlier ? DotStatus::kOutlier : DotStatus::kInlier;
        }
    }

    for (std::size_t d = 0; d < 2; ++d) {
        DotEstimate& e = out[d];
        DotKalman& f = filters_[d];
        const std::size_t other = 1 - d;
        if (!f.initialized()) {
            // A filter starts from its first measurement; SORT has no history then, so it is an
            // inlier by construction.
            if (e.status == DotStatus::kInlier) {
                f.init(*z[d]);
                history_[d].push(f.state());
            }
        } else {
            e.borrowed_velocity = cfg_.borrow_other_velocity && e.status != DotStatus::kInlier &&
                                  filters_[other].initialized();
            e.velocity = e.borrowed_velocity ? v[other] : v[d];
            f.predict(e.velocity);
            if (e.status == DotStatus::kInlier)
                f.update(*z[d], R_);
            else if (e.status == DotStatus::kOutlier)
                f.update(*z[d], R_outlier_);
            history_[d].push(f.state());
        }
        e.valid = f.initialized();
        e.position = f.state();
    }
    return out;
}

}  // namespace helios::sw
