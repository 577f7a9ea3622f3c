// SPDX-License-Identifier: Apache-2.0
// Per-frame-pair front ends: ours (golden Harris + golden TM) and the two OpenCV references.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/formats/tm.hpp"
#include "helios/golden/tm.hpp"
#include "helios/sw/estimation/image.hpp"
#include "helios/sw/estimation/types.hpp"

namespace helios::experiments {

// Ours: the Harris core (golden model) on frame f, the template-matching core (golden model)
// from f to f+1.
struct HeliosFrontEndConfig {
    // strength > threshold. 0 (the thesis's "automatic threshold": every non-zero strength) keeps
    // the most features, and more pairs is what the least-squares step averages over; raising it
    // to 1 halves the count and doubles the rotation error (docs/estimation.md section 9).
    uint16_t harris_threshold = 0;
    bool harris_nms = true;
};

struct HeliosPairs {
    std::vector<formats::tm::Pair> pairs;
    std::size_t features = 0;  // Harris features of frame f
    std::size_t dropped = 0;   // features the TM core dropped (template off the image)
};

// The Harris core's features of a frame, as the matcher takes them.
std::vector<golden::TmFeature> helios_features(const cv::Mat& frame,
                                               const HeliosFrontEndConfig& cfg = {});
// The matcher from f to f+1 with its search offsets (`search`: global and per-feature
// prediction, docs/tm.md section 1).
HeliosPairs helios_match(const cv::Mat& frame_f, const cv::Mat& frame_f1,
                         const std::vector<golden::TmFeature>& features,
                         const golden::TmConfig& search = {});
// Both, offsets 0.
HeliosPairs helios_pairs(const cv::Mat& frame_f, const cv::Mat& frame_f1,
                         const HeliosFrontEndConfig& cfg = {});

// A continuous CV_8UC1 image as the estimators' view of it (no copy: `m` must outlive it).
sw::GrayView gray_view(const cv::Mat& m);

// The references share OpenCV's Harris corners (cv::goodFeaturesToTrack with the Harris
// response, k = 0.04, 3x3 blocks), as many as our front end found in the same frame.
std::vector<cv::Point2f> opencv_harris_corners(const cv::Mat& frame, int max_corners);

struct OpenCvEstimatorConfig {
    double ransac_threshold = 2.0;  // as ours (RansacConfig::inlier_threshold)
    std::size_t max_iters = 2000;
    double confidence = 0.99;
    std::size_t refine_iters = 10;  // OpenCV's default Levenberg-Marquardt refinement
};

struct OpenCvStep {
    std::optional<sw::Similarity> estimate;
    std::size_t matches = 0;  // correspondences given to estimateAffinePartial2D
    std::size_t inliers = 0;
};

// Harris + cv::matchTemplate (TM_SQDIFF, the same 8x8 template with the feature at (3,3) and
// the same 64x32 search area as the TM core, integer minimum) + cv::estimateAffinePartial2D.
OpenCvStep opencv_tm_step(const cv::Mat& frame_f, const cv::Mat& frame_f1,
                          const std::vector<cv::Point2f>& corners,
                          const OpenCvEstimatorConfig& cfg = {});

// Harris + cv::calcOpticalFlowPyrLK (OpenCV's defaults: 21x21 window, 3 pyramid levels,
// 30 iterations / 0.01 px) + cv::estimateAffinePartial2D.
OpenCvStep opencv_lk_step(const cv::Mat& frame_f, const cv::Mat& frame_f1,
                          const std::vector<cv::Point2f>& corners,
                          const OpenCvEstimatorConfig& cfg = {});

// [a -b tx; b a ty] (CV_64F 2x3, as estimateAffinePartial2D returns) as a Similarity; nothing
// for an empty matrix (OpenCV's "no estimate").
std::optional<sw::Similarity> similarity_from_affine(const cv::Mat& m);

}  // namespace helios::experiments
