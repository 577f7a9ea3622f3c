// SPDX-License-Identifier: Apache-2.0
// Hover mode: accumulate per-frame similarities into the thesis's Fig. 4.1 curves.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "helios/sw/estimation/ransac.hpp"
#include "helios/sw/estimation/types.hpp"

namespace helios::sw {

// One frame of the curves. "Net" values follow the composed motion and can return to zero;
// "path" values add the magnitude of every step, which is what a back-and-forth test
// accumulates (the thesis's "total distance of 225 pixels" for two back-and-forth moves).
// Which of the two the thesis plotted is not stated; both are kept (docs/estimation.md).
struct HoverSample {
    std::size_t frame = 0;          // 1 for the first step (frame 0 -> 1)
    bool measured = false;          // false: no estimate this frame, the step is the identity
    Similarity step;                // frame k-1 -> k
    Similarity cumulative;          // frame 0 -> k
    double rotation = 0.0;          // net, rad, unwrapped (sum of step thetas)
    double scale = 1.0;             // net (product of step scales)
    double tx = 0.0, ty = 0.0;      // net, sum of step translations (pixels)
    double path_rotation = 0.0;     // sum |theta|, rad
    double path_scale = 0.0;        // sum |scale - 1|
    double path_translation = 0.0;  // sum |(tx, ty)|, pixels
};

class HoverAccumulator {
public:
    // A frame with no estimate (std::nullopt) adds an identity step and is flagged unmeasured:
    // holding still is the only guess that cannot make the drift estimate run away.
    const HoverSample& push(const std::optional<Similarity>& step);
    const std::vector<HoverSample>& curves() const { return samples_; }
    // The state before any frame: identity, so curves().back() is safe only when non-empty.
    const HoverSample& last() const { return samples_.empty() ? start_ : samples_.back(); }
    void reset() { samples_.clear(); }

private:
    HoverSample start_;
    std::vector<HoverSample> samples_;
};

// Keyframes (beyond the thesis, docs/estimation.md 2.6): with the matcher's images, each frame's
// step is measured against a kept earlier frame (the keyframe) rather than only against the
// previous frame, so that the per-frame errors do not add up while the keyframe lasts.
struct KeyframeConfig {
    bool enable = true;
    // The keyframe is renewed (the pair's earlier frame becomes the next keyframe) once fewer
    // than this fraction of its features still refine as inliers, or the scene has turned or
    // zoomed by more than these since it (the 9x9 windows compared turned and scaled by more
    // look less alike: bilinear samples of a zoomed image are blurred differently).
    double renew_fraction = 0.5;
    double max_rotation = 0.6;   // rad (34 degrees)
    double max_log_scale = 0.3;  // |ln scale| (35 %)
    // Fewer refined inliers than this (or than a quarter of the keyframe's features) and the
    // keyframe is dropped for the frame-to-frame estimate.
    std::size_t min_features = 8;
};

// RANSAC per frame, then the accumulator.
class HoverEstimator {
public:
    explicit HoverEstimator(RansacConfig config = {}, KeyframeConfig keyframe = {})
        : cfg_(config), key_cfg_(keyframe) {}

    // The seed advances per frame (config.seed + frame index) so frames sample independently
    // while the whole run stays reproducible.
    const HoverSample& push(std::span<const formats::tm::Pair> pairs);
    // With the matcher's two images: the gradient refinement too (RansacConfig::gradient), and
    // the step measured against the keyframe (KeyframeConfig; the estimator keeps a copy of it).
    const HoverSample& push(std::span<const formats::tm::Pair> pairs, const ImagePair& images);
    const HoverSample& push(std::span<const PointPair> pairs);
    const RansacResult& last_ransac() const { return last_; }
    const HoverAccumulator& accumulator() const { return acc_; }
    // Frames since the keyframe was taken (0: no keyframe) and the refined inliers of the last
    // step measured against it (0: the step was the frame-to-frame estimate).
    std::size_t keyframe_age() const { return key_.valid ? key_.age : 0; }
    std::size_t keyframe_inliers() const { return key_inliers_; }

private:
    RansacConfig frame_config() const;
    const HoverSample& push_frame_to_frame();
    // The step of this frame pair from the keyframe, or the frame-to-frame estimate; keeps the
    // keyframe up to date.
    std::optional<Similarity> keyframe_step(const ImagePair& images);

    struct Keyframe {
        bool valid = false;
        std::vector<uint8_t> pixels;
        int width = 0, height = 0;
        std::vector<PointPair> features;  // (x, y): the keyframe's inlier features
        Similarity to_now;                // keyframe -> the last frame
        std::size_t age = 0;
        GrayView view() const { return {pixels, width, height}; }
    };

    RansacConfig cfg_;
    KeyframeConfig key_cfg_;
    RansacResult last_;
    HoverAccumulator acc_;
    Keyframe key_;
    std::size_t key_inliers_ = 0;
};

}  // namespace helios::sw
