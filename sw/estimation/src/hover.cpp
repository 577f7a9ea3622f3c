// SPDX-License-Identifier: Apache-2.0
// Accumulation of per-frame similarities (hover mode).
#include "helios/sw/estimation/hover.hpp"

#include <cmath>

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
    return acc_.push(last_.estimate);
}

const HoverSample& HoverEstimator::push(std::span<const formats::tm::Pair> pairs,
                                        const ImagePair& images) {
    last_ = estimate_similarity_ransac(pairs, images, frame_config());
    return acc_.push(last_.estimate);
}

const HoverSample& HoverEstimator::push(std::span<const PointPair> pairs) {
    last_ = estimate_similarity_ransac(pairs, frame_config());
    return acc_.push(last_.estimate);
}

}  // namespace helios::sw
