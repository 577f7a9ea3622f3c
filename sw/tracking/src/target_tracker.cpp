// SPDX-License-Identifier: Apache-2.0
// Undistortion -> SORT/Kalman -> two-point similarity against the reference dots.
#include "helios/sw/tracking/target_tracker.hpp"

#include <utility>

#include "helios/sw/estimation/two_point_similarity.hpp"

namespace helios::sw {

TargetTracker::TargetTracker(TargetConfig config)
    : cfg_(std::move(config)), tracker_(cfg_.tracker) {}

TargetEstimate TargetTracker::step(const std::optional<color::Component>& dot0,
                                   const std::optional<color::Component>& dot1) {
    std::array<std::optional<Point2>, 2> z;
    const std::array<const std::optional<color::Component>*, 2> c{&dot0, &dot1};
    for (std::size_t d = 0; d < 2; ++d) {
        const std::optional<color::Component>& comp = *c[d];
        if (!comp || comp->mass < cfg_.min_mass || comp->mass <= 0) continue;
        const Point2 centre = cfg_.centre == DotCentre::kBoundingBox
                                  ? Point2{comp->box_x, comp->box_y}
                                  : Point2{comp->centroid_x, comp->centroid_y};
        z[d] = cfg_.undistort ? cfg_.undistort(centre) : centre;
    }

    TargetEstimate est;
    est.dots = tracker_.step(z);
    if (!est.dots[0].valid || !est.dots[1].valid) return est;

    const std::array<Point2, 2> now{est.dots[0].position, est.dots[1].position};
    if (!reference_) {
        if (est.dots[0].status != DotStatus::kInlier || est.dots[1].status != DotStatus::kInlier)
            return est;
        reference_ = now;
    }
    const auto sim = similarity_from_two_pairs(pair_from_points((*reference_)[0], now[0]),
                                               pair_from_points((*reference_)[1], now[1]));
    if (!sim) return est;  // the dots coincide: no heading, no scale
    est.valid = true;
    est.reference_to_current = *sim;
    est.position = {(now[0].x + now[1].x) / 2.0, (now[0].y + now[1].y) / 2.0};
    est.heading = sim->theta;
    est.scale = sim->scale;
    return est;
}

}  // namespace helios::sw
