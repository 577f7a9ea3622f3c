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
#include "helios/sw/estimation/hover.hpp"
#include "helios/sw/estimation/ransac.hpp"

namespace helios::experiments {

enum class Method {
    kThesis,     // ours, integer matches, the best pair's exact solution (the thesis)
    kSubpixel,   // ours + parabola sub-pixel from the SSD neighbours
    kLsq,        // ours + least squares over the inliers
    kBoth,       // ours + parabola + least squares (the library's default before section 2.3)
    kGradient,   // ours + edge minima left out + gradient refinement on the pixels + LS
    kPredicted,  // kGradient + predicted search areas
    kDefault,    // kPredicted + keyframes (the library's and the firmware's default)
    kOpenCvTm,   // OpenCV Harris + matchTemplate + estimateAffinePartial2D
    kOpenCvLk,   // OpenCV Harris + pyramidal Lucas-Kanade + estimateAffinePartial2D
};
inline constexpr std::size_t kMethods = 9;
inline constexpr std::array<Method, kMethods> kAllMethods{
    Method::kThesis,    Method::kSubpixel, Method::kLsq,      Method::kBoth,    Method::kGradient,
    Method::kPredicted, Method::kDefault,  Method::kOpenCvTm, Method::kOpenCvLk};
std::string_view method_name(Method m);

struct RunConfig {
    HeliosFrontEndConfig front;
    // The inlier threshold of both RANSACs, ours and OpenCV's (pixels). 1 px rather than the
    // library's 2: a true match after sub-pixel refinement is within a few tenths of a pixel and
    // an integer one within 0.71 px, so 1 px keeps them all while it drops the matches from flat
    // SSD surfaces that 2 px lets into the least-squares fit (section 9 has both).
    double inlier_threshold = 1.0;
    sw::RansacConfig ransac;       // inlier_threshold and the refinements are set per method
    sw::KeyframeConfig keyframe;   // enable is set per method (the default only)
    OpenCvEstimatorConfig opencv;  // ransac_threshold is set from inlier_threshold
    uint64_t noise_seed = 0x4e4f495345ull;  // "NOISE": frame k's noise is seeded noise_seed + k
};

// One accumulated curve of one method.
struct QuantityResult {
    Quantity quantity = Quantity::kRotation;
    std::vector<double> curve;  // curve[k], frame 0 .. n
    Totals totals;
    double error_pct = 0.0;  // of totals.total against the truth's
    double end_error = 0.0;  // net - truth's net: the drift left at the end
};

// Root mean square over the frame pairs of each step's error against the true step: a chain can
// score well accumulated while its per-frame errors cancel.
struct StepErrors {
    double rotation_deg = 0.0;    // theta
    double scale_pct = 0.0;       // estimated scale / true scale - 1, percent
    double translation_px = 0.0;  // |S_est(c) - S_true(c)| at the frame centre c
};

struct MethodResult {
    Method method = Method::kThesis;
    std::vector<QuantityResult> quantities;  // in the experiment's order
    StepErrors rms;
    std::size_t unmeasured = 0;  // frame pairs without an estimate (identity added)
    double mean_inliers = 0.0;
    double seconds = 0.0;  // wall-clock of the estimator (front end counted separately)

    const QuantityResult& q(std::size_t i = 0) const { return quantities.at(i); }
};

struct ExperimentResult {
    Experiment experiment;
    std::size_t frames = 0;                         // frame pairs
    std::vector<std::vector<double>> truth_curves;  // per quantity
    std::vector<Totals> truth;                      // per quantity
    std::array<MethodResult, kMethods> methods;
    double mean_features = 0.0;  // our Harris features per frame
    double mean_pairs = 0.0;     // our correlated pairs per frame (without prediction)
    double render_seconds = 0.0, helios_front_seconds = 0.0, opencv_corner_seconds = 0.0;

    const MethodResult& at(Method m) const { return methods[static_cast<std::size_t>(m)]; }
};

// Renders the experiment's frames from `source` (CV_8UC1) and runs all methods. progress(k, n)
// is called after each frame pair if given.
ExperimentResult run_experiment(const Experiment& e, const cv::Mat& source,
                                const RunConfig& cfg = {},
                                const std::function<void(std::size_t, std::size_t)>& progress = {});

// The estimator settings of one of our methods (the library's RansacConfig with the refinements
// of `m` switched on or off).
sw::RansacConfig ransac_for(Method m, sw::RansacConfig base, double threshold);

}  // namespace helios::experiments
