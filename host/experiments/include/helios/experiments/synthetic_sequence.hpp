// SPDX-License-Identifier: Apache-2.0
// A frame sequence made by moving one image by known similarities, with its ground truth.
#pragma once

#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/sw/estimation/types.hpp"

namespace helios::experiments {

using sw::Point2;
using sw::Similarity;

// Frame 0 is the base image; frame k is the base warped by cumulative(k) = step(k) o ... o
// step(1), so a base pixel at p appears at cumulative(k).apply(p) in frame k. Each frame is
// rendered from the base directly, never from the previous frame: resampling a resampled image
// would blur the sequence a little more every frame, which a real camera does not do.
// Frames are rendered on demand, so long sequences cost no memory.
class SyntheticSequence {
public:
    SyntheticSequence(cv::Mat base, std::vector<Similarity> steps,
                      int interpolation = cv::INTER_LINEAR, cv::Scalar border = cv::Scalar::all(0));

    std::size_t size() const { return steps_.size() + 1; }  // frames, including frame 0
    // k in 1 .. size()-1: the motion from frame k-1 to frame k (what RANSAC should find).
    const Similarity& step(std::size_t k) const { return steps_.at(k - 1); }
    const Similarity& cumulative(std::size_t k) const { return cumulative_.at(k); }
    cv::Mat frame(std::size_t k) const;
    const cv::Mat& base() const { return base_; }

private:
    cv::Mat base_;
    std::vector<Similarity> steps_;
    std::vector<Similarity> cumulative_;
    int interpolation_;
    cv::Scalar border_;
};

// n equal steps about `centre` that add up to the given totals: rotation (rad), scale
// (multiplicative), translation (pixels). The thesis's controlled tests are chains of these
// (e.g. a rotation test is several revolutions, a translation test back-and-forth legs).
std::vector<Similarity> uniform_steps(Point2 centre, std::size_t n, double total_theta,
                                      double total_scale = 1.0, double total_dx = 0.0,
                                      double total_dy = 0.0);

}  // namespace helios::experiments
