// SPDX-License-Identifier: Apache-2.0
// Speed profiles, legs to per-frame similarities, and the experiment definitions.
#include "helios/experiments/motion.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace helios::experiments {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Peak per-frame motion of the full and short runs: at 1.8 deg a frame corner 400 px from the
// centre moves 12.6 px, 10 px of it vertically at the left/right edge, inside the +-12 rows of
// the template-matching search area; a 2.5 % scale step moves the corners 10 px vertically;
// 3 px a frame is far inside +-28 columns. The legs' frame counts below follow from these
// peaks and the profile's mean-to-peak ratio of 0.75.
constexpr std::size_t kRotationLegFrames = 157;    // 212 deg at 1.8 deg/frame peak
constexpr std::size_t kScaleLegFrames = 46;        // ln(2.36) at 0.025/frame peak
constexpr std::size_t kTranslationLegFrames = 25;  // 56.25 px at 3 px/frame peak

}  // namespace

std::vector<double> speed_profile(std::size_t frames, double ramp_fraction) {
    if (frames == 0) return {};
    if (!(ramp_fraction >= 0.0 && ramp_fraction <= 0.5))
        throw std::invalid_argument("speed_profile: ramp_fraction must be in [0, 0.5]");
    std::vector<double> w(frames);
    double sum = 0.0;
    for (std::size_t k = 0; k < frames; ++k) {
        // Sampled at the middle of each frame interval so the profile is symmetric.
        const double u = (static_cast<double>(k) + 0.5) / static_cast<double>(frames);
        const double edge = std::min(u, 1.0 - u);
        double v = 1.0;
        if (ramp_fraction > 0.0 && edge < ramp_fraction) {
            const double s = std::sin(0.5 * std::numbers::pi * edge / ramp_fraction);
            v = s * s;
        }
        w[k] = v;
        sum += v;
    }
    for (double& v : w) v /= sum;
    return w;
}

Motion build_motion(sw::Point2 centre, std::span<const Leg> legs, double ramp_fraction) {
    Motion m;
    double scale = 1.0;  // accumulated scale at the start of the current leg
    for (const Leg& leg : legs) {
        const double end_scale = scale + leg.scale_change;
        if (!(end_scale > 0.0)) throw std::invalid_argument("build_motion: scale would reach <= 0");
        const double log_change = std::log(end_scale / scale);
        for (double w : speed_profile(leg.frames, ramp_fraction))
            m.steps.push_back(sw::Similarity::about(centre, w * leg.theta, std::exp(w * log_change),
                                                    w * leg.dx, w * leg.dy));
        scale = end_scale;
        m.leg_ends.push_back(m.steps.size());
    }
    return m;
}

std::string to_string(Quantity q) {
    switch (q) {
        case Quantity::kRotation:
            return "rotation (deg)";
        case Quantity::kScale:
            return "scale factor";
        case Quantity::kTranslationX:
            return "x translation (px)";
        case Quantity::kTranslationY:
            return "y translation (px)";
    }
    return "?";
}

namespace {

Experiment make(std::string name, std::vector<Quantity> q, double view_scale) {
    Experiment e;
    e.name = std::move(name);
    e.quantities = std::move(q);
    e.view_scale = view_scale;
    return e;
}

void thesis_figures(Experiment& e, double truth, double estimate, double error_pct) {
    e.thesis_truth = truth;
    e.thesis_estimate = estimate;
    e.thesis_error_pct = error_pct;
}

}  // namespace

Experiment thesis_rotation() {
    Experiment e = make("rotation", {Quantity::kRotation}, 1.0);
    thesis_figures(e, 636.0, 596.0, 6.29);
    for (int i = 0; i < 3; ++i) e.legs.push_back({kRotationLegFrames, 212.0 * kDeg, 0.0, 0.0, 0.0});
    return e;
}

Experiment thesis_scale() {
    // Frame 0 shows the source at 0.52 (1231 x 923 source pixels, about all of it), so at the
    // largest scale (2.36) a frame pixel is still 1.23 source pixels: the frames are rendered from
    // real detail throughout rather than from interpolated pixels.
    Experiment e = make("scale", {Quantity::kScale}, 0.52);
    thesis_figures(e, 4.08, 4.20, 2.69);
    e.legs = {{kScaleLegFrames, 0.0, +1.36, 0.0, 0.0},
              {kScaleLegFrames, 0.0, -1.36, 0.0, 0.0},
              {kScaleLegFrames, 0.0, +1.36, 0.0, 0.0}};
    return e;
}

Experiment thesis_translation() {
    Experiment e = make("translation", {Quantity::kTranslationX}, 1.0);
    thesis_figures(e, 225.0, 220.0, 2.0);
    for (int i = 0; i < 4; ++i)
        e.legs.push_back({kTranslationLegFrames, 0.0, 0.0, (i % 2 == 0 ? 1.0 : -1.0) * 56.25, 0.0});
    return e;
}

Experiment short_rotation() {
    // One 90-degree turn at the full run's peak speed.
    Experiment e = make("rotation (short)", {Quantity::kRotation}, 1.0);
    e.legs = {{67, 90.0 * kDeg, 0.0, 0.0, 0.0}};
    return e;
}

Experiment short_scale() {
    // Toward and away: 1 -> 1.5 -> 1.
    Experiment e = make("scale (short)", {Quantity::kScale}, 0.52);
    e.legs = {{22, 0.0, +0.5, 0.0, 0.0}, {22, 0.0, -0.5, 0.0, 0.0}};
    return e;
}

Experiment short_translation() {
    // One back-and-forth of the full run.
    Experiment e = make("translation (short)", {Quantity::kTranslationX}, 1.0);
    e.legs = {{kTranslationLegFrames, 0.0, 0.0, +56.25, 0.0},
              {kTranslationLegFrames, 0.0, 0.0, -56.25, 0.0}};
    return e;
}

namespace {

std::string suffix(bool shortened) {
    return shortened ? " (short)" : "";
}

// A constant step of (2.5, 0.75) px: every frame the same fractional parts, so a sub-pixel
// estimator's bias towards whole pixels adds up instead of averaging out over frames.
Experiment subpixel_translation_at(double per_frame_x, double per_frame_y, std::size_t frames,
                                   int legs) {
    Experiment e =
        make("sub-pixel translation", {Quantity::kTranslationX, Quantity::kTranslationY}, 1.0);
    e.ramp_fraction = 0.0;
    const double fx = static_cast<double>(frames);
    for (int i = 0; i < legs; ++i) {
        const double sign = i % 2 == 0 ? 1.0 : -1.0;
        e.legs.push_back({frames, 0.0, 0.0, sign * per_frame_x * fx, sign * per_frame_y * fx});
    }
    return e;
}

// Legs of `deg` degrees back and forth whose peak step is `peak_deg` (the profile's mean is
// 0.75 of its peak).
Experiment fast_rotation_at(double deg, double peak_deg, int legs) {
    Experiment e = make("fast rotation", {Quantity::kRotation}, 1.0);
    const auto frames = static_cast<std::size_t>(std::lround(deg / (0.75 * peak_deg)));
    for (int i = 0; i < legs; ++i)
        e.legs.push_back({frames, (i % 2 == 0 ? 1.0 : -1.0) * deg * kDeg, 0.0, 0.0, 0.0});
    return e;
}

// In and out at a constant 1.5 % a frame: 1 -> 1.015^frames -> 1.
Experiment zoom_at(std::size_t frames, double view_scale) {
    Experiment e = make("zoom", {Quantity::kScale}, view_scale);
    e.ramp_fraction = 0.0;
    const double top = std::pow(1.015, static_cast<double>(frames));
    e.legs = {{frames, 0.0, top - 1.0, 0.0, 0.0}, {frames, 0.0, 1.0 - top, 0.0, 0.0}};
    return e;
}

}  // namespace

Experiment subpixel_translation(bool shortened) {
    // 24 frames a leg: 60 x 18 px, four legs (two back-and-forths) or two.
    Experiment e = subpixel_translation_at(2.5, 0.75, 24, shortened ? 2 : 4);
    e.name += suffix(shortened);
    return e;
}

Experiment fast_rotation(bool shortened) {
    // 4 degrees peak: a corner of the 640 x 480 frame, 400 px from the centre, moves 22 px
    // vertically at the left and right edges, where the search area reaches 12 rows.
    Experiment e = shortened ? fast_rotation_at(60.0, 4.0, 1) : fast_rotation_at(120.0, 4.0, 2);
    e.name += suffix(shortened);
    return e;
}

Experiment zoom(bool shortened) {
    // 32 frames a leg: 1 -> 1.61 -> 1 (at 0.52 the largest view is still 0.84 source pixels per
    // frame pixel), or 16: 1 -> 1.27 -> 1.
    Experiment e = zoom_at(shortened ? 16 : 32, 0.52);
    e.name += suffix(shortened);
    return e;
}

Experiment wander(bool shortened) {
    Experiment e = make(
        "wander",
        {Quantity::kRotation, Quantity::kScale, Quantity::kTranslationX, Quantity::kTranslationY},
        0.9);
    e.noise_sigma = 2.0;
    // Rotation, scale and translation at once, every leg a different mix and direction; at 0.9
    // the smallest scale (0.95) still keeps the turned frame inside aloeL.
    e.legs = {{30, +20.0 * kDeg, +0.20, +30.0, -15.0},
              {30, -35.0 * kDeg, -0.25, -45.0, +20.0},
              {30, +25.0 * kDeg, +0.30, +20.0, +15.0},
              {30, -10.0 * kDeg, -0.25, -5.0, -20.0}};
    if (shortened) {
        e.legs.resize(2);
        for (Leg& l : e.legs) l.frames = 20;
    }
    e.name += suffix(shortened);
    return e;
}

std::vector<Experiment> photo_experiments(const std::string& photo, bool shortened) {
    // 320 x 240: the corners are 200 px from the centre, so the rotation's peak is 6 degrees
    // (16.7 px vertically at the left and right edges); translation and zoom as on aloeL.
    std::vector<Experiment> out{
        subpixel_translation_at(2.5, 0.75, shortened ? 12 : 24, 2),
        shortened ? fast_rotation_at(45.0, 6.0, 1) : fast_rotation_at(90.0, 6.0, 2),
        zoom_at(shortened ? 12 : 20, 0.7), wander(shortened)};
    Experiment& w = out.back();
    w.view_scale = 1.0;
    // Half the aloeL wander's translation: the frame is half as large.
    for (Leg& l : w.legs) {
        l.dx *= 0.5;
        l.dy *= 0.5;
    }
    for (Experiment& e : out) {
        e.name = e.name.substr(0, e.name.find(" (short)")) + " / " + photo + suffix(shortened);
        e.source = photo;
        e.frame_width = 320;
        e.frame_height = 240;
    }
    return out;
}

std::vector<std::string> extra_photographs() {
    return {"building.jpg", "graf1.png", "leuvenA.jpg"};
}

}  // namespace helios::experiments
