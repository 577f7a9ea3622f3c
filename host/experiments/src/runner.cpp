// SPDX-License-Identifier: Apache-2.0
// The experiment loop: render, estimate with every method, accumulate, score.
#include "helios/experiments/runner.hpp"

#include <chrono>
#include <optional>
#include <utility>

#include "helios/experiments/scene.hpp"
#include "helios/sw/estimation/hover.hpp"

namespace helios::experiments {

std::string_view method_name(Method m) {
    switch (m) {
        case Method::kThesis:
            return "ours, integer, best pair (thesis)";
        case Method::kSubpixel:
            return "ours + sub-pixel";
        case Method::kLsq:
            return "ours + least squares";
        case Method::kBoth:
            return "ours + sub-pixel + LS (default)";
        case Method::kOpenCvTm:
            return "OpenCV Harris + matchTemplate";
        case Method::kOpenCvLk:
            return "OpenCV Harris + pyramidal LK";
    }
    return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

sw::RansacConfig ransac_for(Method m, sw::RansacConfig base, double threshold) {
    base.inlier_threshold = threshold;
    base.subpixel = (m == Method::kSubpixel || m == Method::kBoth);
    base.refine_lsq = (m == Method::kLsq || m == Method::kBoth);
    return base;
}

}  // namespace

ExperimentResult run_experiment(const Experiment& e, const cv::Mat& source, const RunConfig& cfg,
                                const std::function<void(std::size_t, std::size_t)>& progress) {
    const Scene scene(source, cfg.frame_size, e.view_scale);
    const sw::Point2 centre = scene.frame_centre();
    const Motion motion = build_motion(centre, e.legs);
    const std::size_t n = motion.steps.size();

    ExperimentResult r;
    r.experiment = e;
    r.frames = n;

    // Ours: one HoverEstimator per refinement mode, all fed the same correlated pairs.
    std::array<std::optional<sw::HoverEstimator>, 4> ours;
    for (std::size_t i = 0; i < 4; ++i)
        ours[i].emplace(ransac_for(kAllMethods[i], cfg.ransac, cfg.inlier_threshold));
    OpenCvEstimatorConfig cv_cfg = cfg.opencv;
    cv_cfg.ransac_threshold = cfg.inlier_threshold;
    sw::HoverAccumulator cv_tm, cv_lk;
    std::array<double, kMethods> inlier_sum{};

    sw::Similarity truth = sw::Similarity::identity();
    r.truth_curve.push_back(curve_value(e.quantity, truth, centre));
    for (auto& m : r.methods) m.curve.push_back(r.truth_curve.front());
    for (std::size_t i = 0; i < kMethods; ++i) r.methods[i].method = kAllMethods[i];

    auto t0 = Clock::now();
    cv::Mat prev = scene.render(truth);
    r.render_seconds += seconds_since(t0);
    double features = 0.0, pairs = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        truth = motion.steps[k].compose(truth);
        t0 = Clock::now();
        cv::Mat next = scene.render(truth);
        r.render_seconds += seconds_since(t0);
        r.truth_curve.push_back(curve_value(e.quantity, truth, centre));

        t0 = Clock::now();
        const HeliosPairs hp = helios_pairs(prev, next, cfg.front);
        r.helios_front_seconds += seconds_since(t0);
        features += static_cast<double>(hp.features);
        pairs += static_cast<double>(hp.pairs.size());
        for (std::size_t i = 0; i < 4; ++i) {
            MethodResult& mr = r.methods[i];
            t0 = Clock::now();
            const sw::HoverSample& s = ours[i]->push(hp.pairs);
            mr.seconds += seconds_since(t0);
            if (!s.measured) ++mr.unmeasured;
            inlier_sum[i] += static_cast<double>(ours[i]->last_ransac().inliers.size());
            mr.curve.push_back(curve_value(e.quantity, s.cumulative, centre));
        }

        // The references get as many corners as our Harris core produced in this frame.
        t0 = Clock::now();
        const std::vector<cv::Point2f> corners =
            opencv_harris_corners(prev, static_cast<int>(hp.features));
        r.opencv_corner_seconds += seconds_since(t0);
        const std::pair<Method, sw::HoverAccumulator*> refs[] = {{Method::kOpenCvTm, &cv_tm},
                                                                 {Method::kOpenCvLk, &cv_lk}};
        for (const auto& [m, acc] : refs) {
            MethodResult& mr = r.methods[static_cast<std::size_t>(m)];
            t0 = Clock::now();
            const OpenCvStep st = m == Method::kOpenCvTm
                                      ? opencv_tm_step(prev, next, corners, cv_cfg)
                                      : opencv_lk_step(prev, next, corners, cv_cfg);
            mr.seconds += seconds_since(t0);
            const sw::HoverSample& s = acc->push(st.estimate);
            if (!s.measured) ++mr.unmeasured;
            inlier_sum[static_cast<std::size_t>(m)] += static_cast<double>(st.inliers);
            mr.curve.push_back(curve_value(e.quantity, s.cumulative, centre));
        }
        prev = std::move(next);
        if (progress) progress(k + 1, n);
    }

    const double dn = n > 0 ? static_cast<double>(n) : 1.0;
    r.mean_features = features / dn;
    r.mean_pairs = pairs / dn;
    r.truth = totals(r.truth_curve, motion.leg_ends);
    for (std::size_t i = 0; i < kMethods; ++i) {
        MethodResult& mr = r.methods[i];
        mr.totals = totals(mr.curve, motion.leg_ends);
        mr.error_pct = error_percent(mr.totals.total, r.truth.total);
        mr.end_error = mr.totals.net - r.truth.net;
        mr.mean_inliers = inlier_sum[i] / dn;
    }
    return r;
}

}  // namespace helios::experiments
