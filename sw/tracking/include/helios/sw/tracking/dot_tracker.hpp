// SPDX-License-Identifier: Apache-2.0
// SORT + Kalman for the two target dots, each predicting from its own or the other's velocity.
#pragma once

#include <array>
#include <cstddef>
#include <optional>

#include <Eigen/Core>

#include "helios/sw/estimation/types.hpp"
#include "helios/sw/tracking/dot_kalman.hpp"
#include "helios/sw/tracking/sort_gate.hpp"

namespace helios::sw {

struct DotTrackerConfig {
    SortConfig sort;
    double process_noise_px2 = 1.0;      // Q = q I
    double measurement_noise_px2 = 4.0;  // R = r I for a measurement SORT accepts
    // R for an outlier: the thesis makes the filter "less confident in that point" rather than
    // dropping it; 1e4 r lets a gross outlier move the estimate by about 1e-4 of its error.
    double outlier_noise_px2 = 4.0e4;
    double initial_covariance_px2 = 4.0;  // P0 = p0 I, from the first measurement
    int velocity_span = 4;                // eq 5.14: x_k - x_(k-4), over 4
    bool borrow_other_velocity = true;    // eq 5.15; false coasts on the dot's own velocity
};

enum class DotStatus { kInlier, kOutlier, kMissing };

struct DotEstimate {
    bool valid = false;  // the filter has been initialised (the dot was seen at least once)
    Point2 position;
    DotStatus status = DotStatus::kMissing;
    Point2 velocity;                 // the velocity used in this frame's prediction
    bool borrowed_velocity = false;  // eq 5.15's "otherwise": the other dot's velocity
    SortVerdict sort;                // for an inlier or outlier measurement
};

// Dot 0 and dot 1 (red and cyan in the thesis) are symmetric. Each frame, per dot:
// SORT-classify the measurement, predict with v_(k-1) of this dot if it is an inlier, else of
// the other dot (eq 5.15), then update with R (inlier), the outlier R, or not at all (missing).
class TwoDotTracker {
public:
    explicit TwoDotTracker(const DotTrackerConfig& config = {});

    std::array<DotEstimate, 2> step(const std::array<std::optional<Point2>, 2>& measurements);

    // v_(k-1) of eq 5.14 from the dot's filtered positions (they exist on every frame, measured or
    // not); with fewer than span + 1 frames of history, the span that exists, 0 with one frame.
    Point2 velocity(std::size_t dot) const;
    const DotKalman& filter(std::size_t dot) const { return filters_[dot]; }
    void reset();

private:
    static constexpr std::size_t kMaxSpan = 16;
    struct History {
        std::array<Point2, kMaxSpan + 1> ring{};
        std::size_t head = 0, count = 0;
        void push(Point2 p);
        Point2 back(std::size_t age) const;  // age 0 = newest
    };
    DotTrackerConfig cfg_;
    std::array<SortGate, 2> sort_;
    std::array<DotKalman, 2> filters_;
    std::array<History, 2> history_;
    Eigen::Matrix2d R_, R_outlier_;
};

}  // namespace helios::sw
