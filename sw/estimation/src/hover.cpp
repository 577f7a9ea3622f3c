// SPDX-License-Identifier: Apache-2.0
// Accumulation of per-frame similarities (hover mode).
#include "helios/sw/estimation/hover.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace helios::sw {

const HoverSample& HoverAccumulator::push(const std::optional<Similarity>& step) {
    const HoverSample& prev = last();
    HoverSample s;
    s.frame = prev.frame + 1;
    s.measured = step.has_value();
    s.step = step.value_or(Similarity::identity());
    s.cumulative = s.step.compose(prev.cumulative);
    s.rotation = prev.rotation + s.step.theta;
    s.scale = prev.scale * s.step.scale;
    s.tx = prev.tx + s.step.tx;
    s.ty = prev.ty + s.step.ty;
    s.path_rotation = prev.path_rotation + std::abs(s.step.theta);
    s.path_scale = prev.path_scale + std::abs(s.step.scale - 1.0);
    s.path_translation = prev.path_translation + std::hypot(s.step.tx, s.step.ty);
    samples_.push_back(s);
    return samples_.back();
}

RansacConfig HoverEstimator::frame_config() const {
    RansacConfig c = cfg_;
    c.seed = cfg_.seed + acc_.curves().size();
    return c;
}

const HoverSample& HoverEstimator::push(std::span<const formats::tm::Pair> pairs) {
    last_ = estimate_similarity_ransac(pairs, frame_config());
    return push_frame_to_frame();
}

const HoverSample& HoverEstimator::push_frame_to_frame() {
    // A step the keyframe did not see breaks its chain of poses: the next pair with images
    // starts a new one.
    key_.valid = false;
    key_inliers_ = 0;
    return acc_.push(last_.estimate);
}

const HoverSample& HoverEstimator::push(std::span<const formats::tm::Pair> pairs,
                                        const ImagePair& images) {
    last_ = estimate_similarity_ransac(pairs, images, frame_config());
    if (!key_cfg_.enable || images.earlier.empty() || images.later.empty())
        return push_frame_to_frame();
    return acc_.push(keyframe_step(images));
}

std::optional<Similarity> HoverEstimator::keyframe_step(const ImagePair& images) {
    key_inliers_ = 0;
    if (!last_.ok()) {
        // Without this pair's estimate the keyframe's pose in the frame is unknown.
        key_.valid = false;
        return std::nullopt;
    }
    std::optional<Similarity> step = last_.estimate;
    bool renew = true;
    if (key_.valid && key_.width == images.later.width && key_.height == images.later.height) {
        // The keyframe's features where the frame-to-frame step moves them, refined on the
        // keyframe's pixels against this frame's, then fitted: the keyframe -> now estimate.
        const Similarity predicted = last_.estimate->compose(key_.to_now);
        std::vector<PointPair> start;
        std::vector<std::size_t> all;
        start.reserve(key_.features.size());
        for (const PointPair& f : key_.features) {
            const Point2 q = predicted.apply(f.from());
            start.push_back({f.x, f.y, q.x, q.y});
            all.push_back(all.size());
        }
        const auto ref =
            refine_on_pixels(start, all, predicted, {key_.view(), images.later}, frame_config());
        const std::size_t n = key_.features.size();
        if (ref && ref->refined.size() >= std::max(key_cfg_.min_features, n / 4)) {
            Similarity now = ref->estimate;
            // The fit's angle is in (-pi, pi]; the accumulated one is not wrapped.
            now.theta =
                predicted.theta + std::remainder(now.theta - predicted.theta, 2 * std::numbers::pi);
            step = now.compose(key_.to_now.inverse());
            key_.to_now = now;
            ++key_.age;
            key_inliers_ = ref->refined.size();
            renew = static_cast<double>(key_inliers_) <
                        key_cfg_.renew_fraction * static_cast<double>(n) ||
                    std::abs(now.theta) > key_cfg_.max_rotation ||
                    std::abs(std::log(now.scale)) > key_cfg_.max_log_scale;
        }
    }
    if (renew) {
        // The pair's earlier frame becomes the keyframe, with the inliers of its features; its
        // pose in this frame is the step just measured, so the accumulated pose carries on.
        key_.valid = last_.inliers.size() >= key_cfg_.min_features;
        key_.width = images.earlier.width;
        key_.height = images.earlier.height;
        key_.pixels.assign(images.earlier.pixels.begin(), images.earlier.pixels.end());
        key_.features.clear();
        for (std::size_t i : last_.inliers) key_.features.push_back(last_.points[i]);
        key_.to_now = *step;
        key_.age = 1;
    }
    return step;
}

const HoverSample& HoverEstimator::push(std::span<const PointPair> pairs) {
    last_ = estimate_similarity_ransac(pairs, frame_config());
    return push_frame_to_frame();
}

}  // namespace helios::sw
