// SPDX-License-Identifier: Apache-2.0
// The experiment loop: render, estimate with every method, accumulate, score.
#include "helios/experiments/runner.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include <opencv2/core.hpp>

#include "helios/experiments/scene.hpp"
#include "helios/sw/estimation/hover.hpp"
#include "helios/sw/estimation/search_prediction.hpp"

namespace helios::experiments {

std::string_view method_name(Method m) {
    switch (m) {
        case Method::kThesis:
            return "ours, integer, best pair (thesis)";
        case Method::kSubpixel:
            return "ours + parabola";
        case Method::kLsq:
            return "ours + least squares";
        case Method::kBoth:
            return "ours + parabola + LS (previous default)";
        case Method::kGradient:
            return "ours + edge rejection + gradient + LS";
        case Method::kPredicted:
            return "ours + ... + predicted search";
        case Method::kDefault:
            return "ours + ... + keyframes (default)";
        case Method::kOpenCvTm:
            return "OpenCV Harris + matchTemplate";
        case Method::kOpenCvLk:
            return "OpenCV Harris + pyramidal LK";
    }
    return "?";
}

sw::RansacConfig ransac_for(Method m, sw::RansacConfig base, double threshold) {
    base.inlier_threshold = threshold;
    const bool modern = m == Method::kGradient || m == Method::kPredicted || m == Method::kDefault;
    base.subpixel = m == Method::kSubpixel || m == Method::kBoth || modern;
    base.refine_lsq = m == Method::kLsq || m == Method::kBoth || modern;
    base.reject_edge_minima = modern;
    base.gradient.enable = modern;
    return base;
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

constexpr std::size_t kOurs = 7;  // kThesis .. kDefault
// The methods that search where their own last estimate predicts.
bool predicts(std::size_t i) {
    return kAllMethods[i] == Method::kPredicted || kAllMethods[i] == Method::kDefault;
}

// Sensor noise on a rendered frame: Gaussian, rounded and saturated to 8 bits.
void add_noise(cv::Mat& frame, double sigma, uint64_t seed) {
    if (!(sigma > 0.0)) return;
    cv::Mat f;
    frame.convertTo(f, CV_32F);
    cv::Mat n(frame.size(), CV_32F);
    cv::RNG rng(seed);
    rng.fill(n, cv::RNG::NORMAL, 0.0, sigma);
    f += n;
    f.convertTo(frame, CV_8U);
}

struct ErrorSums {
    double rot = 0, scale = 0, trans = 0;
    void add(const sw::Similarity& est, const sw::Similarity& truth, sw::Point2 c) {
        const double dr = (est.theta - truth.theta) * 180.0 / std::numbers::pi;
        const double ds = 100.0 * (est.scale / truth.scale - 1.0);
        rot += dr * dr;
        scale += ds * ds;
        trans += std::pow(distance(est.apply(c), truth.apply(c)), 2);
    }
    StepErrors rms(double n) const {
        return {std::sqrt(rot / n), std::sqrt(scale / n), std::sqrt(trans / n)};
    }
};

}  // namespace

ExperimentResult run_experiment(const Experiment& e, const cv::Mat& source, const RunConfig& cfg,
                                const std::function<void(std::size_t, std::size_t)>& progress) {
    const Scene scene(source, {e.frame_width, e.frame_height}, e.view_scale);
    const sw::Point2 centre = scene.frame_centre();
    const Motion motion = build_motion(centre, e.legs, e.ramp_fraction);
    const std::size_t n = motion.steps.size();
    const std::size_t nq = e.quantities.size();

    ExperimentResult r;
    r.experiment = e;
    r.frames = n;

    // Ours: one HoverEstimator per method, keyframes only in the default. All but the predicted
    // ones share the matcher's pairs at offset 0; each predicted one runs the matcher again with
    // its own last estimate.
    std::array<std::optional<sw::HoverEstimator>, kOurs> ours;
    for (std::size_t i = 0; i < kOurs; ++i) {
        sw::KeyframeConfig key = cfg.keyframe;
        key.enable = kAllMethods[i] == Method::kDefault;
        ours[i].emplace(ransac_for(kAllMethods[i], cfg.ransac, cfg.inlier_threshold), key);
    }
    OpenCvEstimatorConfig cv_cfg = cfg.opencv;
    cv_cfg.ransac_threshold = cfg.inlier_threshold;
    sw::HoverAccumulator cv_tm, cv_lk;
    std::array<double, kMethods> inlier_sum{};
    std::array<ErrorSums, kMethods> errs{};

    const auto values = [&](const sw::Similarity& c) {
        std::vector<double> v;
        for (Quantity q : e.quantities) v.push_back(curve_value(q, c, centre));
        return v;
    };
    r.truth_curves.assign(nq, {});
    for (std::size_t i = 0; i < kMethods; ++i) {
        r.methods[i].method = kAllMethods[i];
        r.methods[i].quantities.resize(nq);
        for (std::size_t j = 0; j < nq; ++j) r.methods[i].quantities[j].quantity = e.quantities[j];
    }
    // Appends the curves' values of pose c to method m's curves, or to the truth's (nullptr).
    const auto push_values = [&](MethodResult* m, const sw::Similarity& c) {
        const std::vector<double> v = values(c);
        for (std::size_t j = 0; j < nq; ++j) {
            if (m)
                m->quantities[j].curve.push_back(v[j]);
            else
                r.truth_curves[j].push_back(v[j]);
        }
    };
    sw::Similarity truth = sw::Similarity::identity();
    push_values(nullptr, truth);
    for (auto& m : r.methods) push_values(&m, truth);

    auto t0 = Clock::now();
    cv::Mat prev = scene.render(truth);
    add_noise(prev, e.noise_sigma, cfg.noise_seed);
    r.render_seconds += seconds_since(t0);
    double features = 0.0, pairs = 0.0;
    // The predicting methods' last steps.
    std::array<sw::Similarity, kOurs> predicted{};
    for (std::size_t k = 0; k < n; ++k) {
        truth = motion.steps[k].compose(truth);
        t0 = Clock::now();
        cv::Mat next = scene.render(truth);
        add_noise(next, e.noise_sigma, cfg.noise_seed + k + 1);
        r.render_seconds += seconds_since(t0);
        push_values(nullptr, truth);

        t0 = Clock::now();
        const std::vector<golden::TmFeature> feats = helios_features(prev, cfg.front);
        const HeliosPairs hp = helios_match(prev, next, feats);
        std::array<std::optional<HeliosPairs>, kOurs> hp_pred;
        for (std::size_t i = 0; i < kOurs; ++i) {
            if (!predicts(i)) continue;
            const sw::SearchPrediction sp = sw::search_prediction(predicted[i]);
            hp_pred[i] =
                helios_match(prev, next, feats, golden::TmConfig{sp.dx, sp.dy, sp.a, sp.b});
        }
        r.helios_front_seconds += seconds_since(t0);
        features += static_cast<double>(hp.features);
        pairs += static_cast<double>(hp.pairs.size());
        const sw::ImagePair images{gray_view(prev), gray_view(next)};
        for (std::size_t i = 0; i < kOurs; ++i) {
            MethodResult& mr = r.methods[i];
            const HeliosPairs& src = hp_pred[i] ? *hp_pred[i] : hp;
            t0 = Clock::now();
            const sw::HoverSample& s =
                ours[i]->push(std::span<const formats::tm::Pair>(src.pairs), images);
            mr.seconds += seconds_since(t0);
            if (!s.measured) ++mr.unmeasured;
            if (predicts(i)) predicted[i] = s.step;
            inlier_sum[i] += static_cast<double>(ours[i]->last_ransac().inliers.size());
            errs[i].add(s.step, motion.steps[k], centre);
            push_values(&mr, s.cumulative);
        }

        // The references get as many corners as our Harris core produced in this frame.
        t0 = Clock::now();
        const std::vector<cv::Point2f> corners =
            opencv_harris_corners(prev, static_cast<int>(hp.features));
        r.opencv_corner_seconds += seconds_since(t0);
        const std::pair<Method, sw::HoverAccumulator*> refs[] = {{Method::kOpenCvTm, &cv_tm},
                                                                 {Method::kOpenCvLk, &cv_lk}};
        for (const auto& [m, acc] : refs) {
            const auto mi = static_cast<std::size_t>(m);
            MethodResult& mr = r.methods[mi];
            t0 = Clock::now();
            const OpenCvStep st = m == Method::kOpenCvTm
                                      ? opencv_tm_step(prev, next, corners, cv_cfg)
                                      : opencv_lk_step(prev, next, corners, cv_cfg);
            mr.seconds += seconds_since(t0);
            const sw::HoverSample& s = acc->push(st.estimate);
            if (!s.measured) ++mr.unmeasured;
            inlier_sum[mi] += static_cast<double>(st.inliers);
            errs[mi].add(s.step, motion.steps[k], centre);
            push_values(&mr, s.cumulative);
        }
        prev = std::move(next);
        if (progress) progress(k + 1, n);
    }

    const double dn = n > 0 ? static_cast<double>(n) : 1.0;
    r.mean_features = features / dn;
    r.mean_pairs = pairs / dn;
    for (std::size_t j = 0; j < nq; ++j)
        r.truth.push_back(totals(r.truth_curves[j], motion.leg_ends));
    for (std::size_t i = 0; i < kMethods; ++i) {
        MethodResult& mr = r.methods[i];
        for (std::size_t j = 0; j < nq; ++j) {
            QuantityResult& q = mr.quantities[j];
            q.totals = totals(q.curve, motion.leg_ends);
            q.error_pct = error_percent(q.totals.total, r.truth[j].total);
            q.end_error = q.totals.net - r.truth[j].net;
        }
        mr.rms = errs[i].rms(dn);
        mr.mean_inliers = inlier_sum[i] / dn;
    }
    return r;
}

}  // namespace helios::experiments
