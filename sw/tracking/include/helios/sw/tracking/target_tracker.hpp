// SPDX-License-Identifier: Apache-2.0
// Target mode: the two-dot target's pose relative to a reference frame (thesis ch. 5, Fig. 5.1).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>

#include "helios/sw/color/components.hpp"
#include "helios/sw/estimation/types.hpp"
#include "helios/sw/tracking/dot_tracker.hpp"

namespace helios::sw {

// Any distorted -> undistorted pixel map: QuadraticRadialModel::undistort (the thesis),
// BrownConrady::undistort, or none.
using Undistorter = std::function<Point2(Point2)>;

// Which centre of a segmented dot is its measurement.
enum class DotCentre {
    kBoundingBox,  // thesis eq. 5.4: the middle of the component's bounding box
    kCentroid,     // the mass-weighted centre
};

struct TargetConfig {
    DotTrackerConfig tracker;
    Undistorter undistort;  // empty: centres are used as reported
    int64_t min_mass = 1;   // components lighter than this count as not found (noise)
    DotCentre centre = DotCentre::kBoundingBox;
};

struct TargetEstimate {
    bool valid = false;               // both filters running and a reference exists
    Similarity reference_to_current;  // maps the reference dots onto the current ones
    Point2 position;                  // midpoint of the two filtered dots (undistorted pixels)
    double heading = 0.0;  // rad, rotation since the reference (= reference_to_current.theta)
    double scale = 1.0;    // dot distance / reference dot distance
    std::array<DotEstimate, 2> dots;
};

// Per frame: undistort each found centre, SORT + Kalman (TwoDotTracker), then the exact
// two-point similarity (eqs 4.6-4.16) from the reference dots to the filtered dots.
// The reference is the first frame in which both dots are measured inliers, or the next such
// frame after reset_reference().
class TargetTracker {
public:
    explicit TargetTracker(TargetConfig config = {});

    // Each dot's component, or nothing where it was not found in this frame.
    TargetEstimate step(const std::optional<color::Component>& dot0,
                        const std::optional<color::Component>& dot1);
    void reset_reference() { reference_.reset(); }
    std::optional<std::array<Point2, 2>> reference() const { return reference_; }

private:
    TargetConfig cfg_;
    TwoDotTracker tracker_;
    std::optional<std::array<Point2, 2>> reference_;
};

}  // namespace helios::sw
