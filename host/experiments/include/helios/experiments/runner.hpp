// SPDX-License-Identifier: Apache-2.0
// One controlled-motion experiment through every estimator, frame pair by frame pair.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/experiments/metrics.hpp"
#include "helios/experiments/motion.hpp"
#include "helios/experiments/pipelines.hpp"
#include "helios/sw/estimation/ransac.hpp"

namespace helios::experiments {

enum class Method {
    kThesis,    // ours, integer matches, the best pair's exact solution (the thesis)
    kSubpixel,  // ours + sub-pixel from the SSD neighbours
    kLsq,       // ours + least squares over the inliers
    kBoth,      // ours + both (the library's default)
    kOpenCvTm,  // OpenCV Harris + matchTemplate + estimateAffinePartial2D
    kOpenCvLk,  // OpenCV Harris + pyramidal Lucas-Kanade + estimateAffinePartial2D
};
inline constexpr std::size_t kMethods = 6;
inline constexpr std::array<Method, kMethods> kAllMethods{Method::kThesis,   Method::kSubpixel,
                                                          Method::kLsq,      Method::kBoth,
                                                          Method::kOpenCvTm, Method::kOpenCvLk};
std::string_view method_name(Method m);

struct RunConfig {
    cv::Size frame_size{640, 480};
    HeliosFrontEndConfig front;
    // The inlier threshold of both RANSACs, ours and OpenCV's (pixels). 1 px rather than the
    // library's 2: a true match after sub-pixel refinement is within a few tenths of a pixel and
    // an integer one within 0.71 px, so 1 px keeps them all while it drops the matches from flat
    // SSD surfaces that 2 px lets into the least-squares fit (section 9 has both).
    double inlier_threshold = 1.0;
    sw::RansacConfig ransac;       // inlier_threshold, subpixel and refine_lsq are set per method
    OpenCvEstimatorConfig opencv;  // ransac_threshold is set from inlier_threshold
};

struct MethodResult {
    Method method = Method::kThesis;
    std::vector<double> curve;  // curve[k], frame 0 .. n
    Totals totals;
    double error_pct = 0.0;      // of totals.total against the truth's
    double end_error = 0.0;      // net - truth's net: the drift left at the end
    std::size_t unmeasured = 0;  // frame pairs without an estimate (identity added)
    double mean_inliers = 0.0;
    double seconds = 0.0;  // wall-clock of the estimator (front end counted separately)
};

struct ExperimentResult {
    Experiment experiment;
    std::size_t frames = 0;  // frame pairs
    std::vector<double> truth_curve;
    Totals truth;
    std::array<MethodResult, kMethods> methods;
    double mean_features = 0.0;  // our Harris features per frame
    double mean_pairs = 0.0;     // our correlated pairs per frame
    double render_seconds = 0.0, helios_front_seconds = 0.0, opencv_corner_seconds = 0.0;

    const MethodResult& at(Method m) const { return methods[static_cast<std::size_t>(m)]; }
};

// Renders the experiment's frames from `source` (CV_8UC1) and runs all methods. progress(k, n)
// is called after each frame pair if given.
ExperimentResult run_experiment(const Experiment& e, const cv::Mat& source,
                                const RunConfig& cfg = {},
                                const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace helios::experiments
