// SPDX-License-Identifier: Apache-2.0
// Frames of a larger photograph seen through a moving 640x480 view, with no border in view.
#pragma once

#include <opencv2/core.hpp>

#include "helios/sw/estimation/types.hpp"

namespace helios::experiments {

// Frame 0 shows the source's centre at `view_scale` (source pixels -> frame pixels); frame k
// shows it moved by `motion` (frame 0 -> frame k, in frame pixels, what the estimators should
// accumulate). Unlike helios::sw::SyntheticSequence, whose frames are the base image's size and
// fill the uncovered corners with a constant, every frame pixel here comes from the photograph:
// render() refuses a pose that would bring the source's border into view, since a fixed black
// corner is a cluster of corners that do not move with the scene.
class Scene {
public:
    // The source is copied, so frames do not change when the caller reuses its image.
    Scene(const cv::Mat& source_gray, cv::Size frame_size, double view_scale);

    // True iff the whole frame (with a 2-pixel interpolation margin) lies inside the source.
    bool covers(const sw::Similarity& motion) const;
    // Throws std::domain_error unless covers(motion). Bilinear; when a frame pixel spans more
    // than one source pixel the source is low-passed first (Gaussian, sigma = 0.5 sqrt(d^2 - 1)
    // for a reduction d), as a camera's pixel integrates, so zooming out does not alias.
    cv::Mat render(const sw::Similarity& motion) const;

    cv::Size frame_size() const { return frame_size_; }
    sw::Point2 frame_centre() const;
    // source -> frame pixels for a motion.
    sw::Similarity source_to_frame(const sw::Similarity& motion) const;

private:
    cv::Mat source_;
    cv::Size frame_size_;
    sw::Similarity view_;  // source -> frame 0
};

}  // namespace helios::experiments
