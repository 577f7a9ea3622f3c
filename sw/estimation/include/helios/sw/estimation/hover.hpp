// SPDX-License-Identifier: Apache-2.0
// Hover mode: accumulate per-frame similarities into the thesis's Fig. 4.1 curves.
#pragma once

#include <cstddef>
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

// RANSAC per frame, then the accumulator.
class HoverEstimator {
public:
    explicit HoverEstimator(RansacConfig config = {}) : cfg_(config) {}

    // The seed advances per frame (config.seed + frame index) so frames sample independently
    // while the whole run stays reproducible.
    const HoverSample& push(std::span<const formats::tm::Pair> pairs);
    // With the matcher's two images: the gradient refinement too (RansacConfig::gradient).
    const HoverSample& push(std::span<const formats::tm::Pair> pairs, const ImagePair& images);
    const HoverSample& push(std::span<const PointPair> pairs);
    const RansacResult& last_ransac() const { return last_; }
    const HoverAccumulator& accumulator() const { return acc_; }

private:
    RansacConfig frame_config() const;

    RansacConfig cfg_;
    RansacResult last_;
    HoverAccumulator acc_;
};

}  // namespace helios::sw
