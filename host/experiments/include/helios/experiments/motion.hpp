// SPDX-License-Identifier: Apache-2.0
// Controlled motions built from legs with a smooth speed profile, and the thesis's three tests.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "helios/sw/estimation/types.hpp"

namespace helios::experiments {

// One leg of a controlled motion: what it adds to the scene's pose, spread over `frames` steps.
// Scale is given as a change of the accumulated scale factor (e.g. +1.36 from 1.00 to 2.36)
// because that is how the thesis counts its "total accumulated change in scale factor".
struct Leg {
    std::size_t frames = 0;
    double theta = 0.0;         // rad, positive = clockwise on screen (y down)
    double scale_change = 0.0;  // accumulated scale at the end minus at the start
    double dx = 0.0;            // pixels, the image centre's shift in x
    double dy = 0.0;
};

// Per-frame weights of a leg (they sum to 1): a trapezoid whose ramps are raised cosines, the
// way a hand or a turntable starts and stops. Equal steps would be unrealistic and, for
// translation, pathological: a constant 2.25 px step is rounded to 2 px by every integer
// matcher in every frame, an 11 % bias no real sequence has.
std::vector<double> speed_profile(std::size_t frames, double ramp_fraction = 0.25);

struct Motion {
    std::vector<sw::Similarity> steps;  // frame k-1 -> k, k = 1 .. steps.size()
    std::vector<std::size_t> leg_ends;  // frame index where each leg ends (last = steps.size())
};

// The legs in order. Every step turns and scales about `centre` (the camera's optical axis at
// the frame centre), then shifts; scale is interpolated in log space so that the per-frame
// ratio follows the speed profile.
Motion build_motion(sw::Point2 centre, std::span<const Leg> legs, double ramp_fraction = 0.25);

// What one experiment measures: the accumulated curve of Fig. 4.1 it plots.
enum class Quantity {
    kRotation,      // accumulated angle, degrees (unwrapped)
    kScale,         // accumulated scale factor (product of the steps)
    kTranslationX,  // accumulated x shift of the image centre, pixels
};
std::string to_string(Quantity q);

struct Experiment {
    std::string name;
    Quantity quantity = Quantity::kRotation;
    std::vector<Leg> legs;
    double view_scale = 1.0;  // source pixels -> frame-0 pixels
    // The thesis's figures for this test (section 4.4.1): truth, estimate, error in percent.
    double thesis_truth = 0.0;
    double thesis_estimate = 0.0;
    double thesis_error_pct = 0.0;
};

// The full experiments: rotation 636 deg in three same-sense turns, scale 1 -> 2.36 -> 1 ->
// 2.36 (changes totalling 4.08), x translation +-56.25 px twice (225 px). docs/estimation.md
// section 9 gives the frame counts and why.
Experiment thesis_rotation();
Experiment thesis_scale();
Experiment thesis_translation();

// Shortened versions with the same per-frame speeds, for ctest.
Experiment short_rotation();
Experiment short_scale();
Experiment short_translation();

}  // namespace helios::experiments
