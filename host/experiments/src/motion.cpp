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
    }
    return "?";
}

Experiment thesis_rotation() {
    Experiment e{"rotation", Quantity::kRotation, {}, 1.0, 636.0, 596.0, 6.29};
    for (int i = 0; i < 3; ++i) e.legs.push_back({kRotationLegFrames, 212.0 * kDeg, 0.0, 0.0, 0.0});
    return e;
}

Experiment thesis_scale() {
    // Frame 0 shows the source at 0.52 (1231 x 923 source pixels, about all of it), so at the
    // largest scale (2.36) a frame pixel is still 1.23 source pixels: the frames are rendered from
    // real detail throughout rather than from interpolated pixels.
    Experiment e{"scale", Quantity::kScale, {}, 0.52, 4.08, 4.20, 2.69};
    e.legs = {{kScaleLegFrames, 0.0, +1.36, 0.0, 0.0},
              {kScaleLegFrames, 0.0, -1.36, 0.0, 0.0},
              {kScaleLegFrames, 0.0, +1.36, 0.0, 0.0}};
    return e;
}

Experiment thesis_translation() {
    Experiment e{"translation", Quantity::kTranslationX, {}, 1.0, 225.0, 220.0, 2.0};
    for (int i = 0; i < 4; ++i)
        e.legs.push_back({kTranslationLegFrames, 0.0, 0.0, (i % 2 == 0 ? 1.0 : -1.0) * 56.25, 0.0});
    return e;
}

Experiment short_rotation() {
    // One 90-degree turn at the full run's peak speed.
    Experiment e{"rotation (short)", Quantity::kRotation, {}, 1.0, 0, 0, 0};
    e.legs = {{67, 90.0 * kDeg, 0.0, 0.0, 0.0}};
    return e;
}

Experiment short_scale() {
    // Toward and away: 1 -> 1.5 -> 1.
    Experiment e{"scale (short)", Quantity::kScale, {}, 0.52, 0, 0, 0};
    e.legs = {{22, 0.0, +0.5, 0.0, 0.0}, {22, 0.0, -0.5, 0.0, 0.0}};
    return e;
}

Experiment short_translation() {
    // One back-and-forth of the full run.
    Experiment e{"translation (short)", Quantity::kTranslationX, {}, 1.0, 0, 0, 0};
    e.legs = {{kTranslationLegFrames, 0.0, 0.0, +56.25, 0.0},
              {kTranslationLegFrames, 0.0, 0.0, -56.25, 0.0}};
    return e;
}

}  // namespace helios::experiments
