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

// What one experiment measures: the accumulated curves of Fig. 4.1 it plots.
enum class Quantity {
    kRotation,      // accumulated angle, degrees (unwrapped)
    kScale,         // accumulated scale factor (product of the steps)
    kTranslationX,  // accumulated x shift of the image centre, pixels
    kTranslationY,  // accumulated y shift of the image centre, pixels
};
std::string to_string(Quantity q);

struct Experiment {
    std::string name;
    // The curves scored (at least one); the first is the one the thesis reported, if any.
    std::vector<Quantity> quantities;
    std::vector<Leg> legs;
    double view_scale = 1.0;  // source pixels -> frame-0 pixels
    // The thesis's figures for this test (section 4.4.1): truth, estimate, error in percent.
    double thesis_truth = 0.0;
    double thesis_estimate = 0.0;
    double thesis_error_pct = 0.0;
    // Speed profile of every leg (speed_profile); 0 = constant speed.
    double ramp_fraction = 0.25;
    // Sensor noise: Gaussian, this standard deviation in gray levels, added to every rendered
    // frame (seeded per frame, so every method sees the same noisy frames). 0 = none.
    double noise_sigma = 0.0;
    // The photograph (a file of HELIOS_OPENCV_SAMPLE_DATA) and the frame size.
    std::string source = "aloeL.jpg";
    int frame_width = 640;
    int frame_height = 480;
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

// Beyond the thesis (docs/estimation.md section 9.6), on aloeL at 640 x 480 unless a photograph
// and frame size are given:
// a constant sub-pixel translation, 2.5 px right and 0.75 px down a frame, back and forth;
Experiment subpixel_translation(bool shortened = false);
// a rotation whose 4-degree peak step moves the frame corners 22 px vertically, past the
// search area's 12 rows, back and forth;
Experiment fast_rotation(bool shortened = false);
// a zoom of 1.5 % a frame in and out, constant speed;
Experiment zoom(bool shortened = false);
// a wander of rotation, scale and translation together, with sensor noise (sigma 2).
Experiment wander(bool shortened = false);

// The four above on another photograph at 320 x 240 (the speeds scaled so that the rotation
// still leaves the search area), named "<kind> / <photo>".
std::vector<Experiment> photo_experiments(const std::string& photo, bool shortened = false);
// Photographs of opencv-doc's samples the other tests do not use (docs/estimation.md 9.6).
std::vector<std::string> extra_photographs();

}  // namespace helios::experiments
