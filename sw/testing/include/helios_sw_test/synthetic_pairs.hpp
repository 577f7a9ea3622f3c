// SPDX-License-Identifier: Apache-2.0
// Synthetic correlated pairs with a known similarity, noise and outliers, plus error metrics.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "helios/sw/estimation/types.hpp"

namespace helios_sw_test {

using helios::sw::Point2;
using helios::sw::PointPair;
using helios::sw::Similarity;

struct PairScenario {
    std::size_t n = 100;
    double outlier_ratio = 0.0;
    double noise_sigma = 0.5;  // px, on (x2, y2) of inliers
    bool quantise = false;     // round all four coordinates, as the core reports integers
    double width = 640, height = 480;
    // Outliers are wrong matches inside the search window around the true match
    // (thesis 3.4.2: a 32 x 64 window), not arbitrary points.
    double outlier_half_w = 16, outlier_half_h = 32;
    double outlier_min_error = 3.0;  // px: an "outlier" that lands on the truth is an inlier
};

struct PairSet {
    std::vector<PointPair> pairs;
    std::vector<bool> inlier;
    Similarity truth;
};

// A moderate frame-to-frame motion about the image centre, random per call.
inline Similarity random_motion(std::mt19937_64& rng, double width = 640, double height = 480) {
    std::uniform_real_distribution<double> th(-0.15, 0.15), sc(0.9, 1.1), t(-20, 20);
    return Similarity::about({width / 2, height / 2}, th(rng), sc(rng), t(rng), t(rng));
}

inline PairSet make_pairs(const PairScenario& sc, const Similarity& truth, std::mt19937_64& rng) {
    PairSet set;
    set.truth = truth;
    std::uniform_real_distribution<double> ux(20, sc.width - 20), uy(20, sc.height - 20);
    std::uniform_real_distribution<double> ox(-sc.outlier_half_w, sc.outlier_half_w),
        oy(-sc.outlier_half_h, sc.outlier_half_h);
    std::normal_distribution<double> noise(0.0, sc.noise_sigma);
    const auto n_out = static_cast<std::size_t>(std::lround(sc.outlier_ratio * sc.n));
    for (std::size_t k = 0; k < sc.n; ++k) {
        const bool is_out = k < n_out;
        Point2 p{ux(rng), uy(rng)};
        if (sc.quantise) p = {std::round(p.x), std::round(p.y)};
        Point2 q = truth.apply(p);
        if (is_out) {
            double dx, dy;
            do {
                dx = ox(rng);
                dy = oy(rng);
            } while (std::hypot(dx, dy) < sc.outlier_min_error);
            q = {q.x + dx, q.y + dy};
        } else if (sc.noise_sigma > 0) {
            q = {q.x + noise(rng), q.y + noise(rng)};
        }
        if (sc.quantise) q = {std::round(q.x), std::round(q.y)};
        set.pairs.push_back(helios::sw::pair_from_points(p, q));
        set.inlier.push_back(!is_out);
    }
    // Shuffle so outliers are not a prefix (a sampler bug that favours low indices would hide).
    std::vector<std::size_t> order(sc.n);
    for (std::size_t k = 0; k < sc.n; ++k) order[k] = k;
    std::shuffle(order.begin(), order.end(), rng);
    PairSet shuffled;
    shuffled.truth = truth;
    for (std::size_t k : order) {
        shuffled.pairs.push_back(set.pairs[k]);
        shuffled.inlier.push_back(set.inlier[k]);
    }
    return shuffled;
}

// How far an estimate is from the truth, in the terms a controller cares about.
struct SimilarityError {
    double theta_deg = 0;  // |d theta|
    double scale = 0;      // |d scale| (relative)
    double corner_px = 0;  // RMS over the image's four corners and centre of |S(p) - T(p)|
};

inline SimilarityError error_of(const Similarity& est, const Similarity& truth, double width = 640,
                                double height = 480) {
    SimilarityError e;
    double d = est.theta - truth.theta;
    d = std::remainder(d, 2 * std::numbers::pi);
    e.theta_deg = std::abs(d) * 180 / std::numbers::pi;
    e.scale = std::abs(est.scale / truth.scale - 1.0);
    const Point2 pts[] = {
        {0, 0}, {width, 0}, {0, height}, {width, height}, {width / 2, height / 2}};
    double s = 0;
    for (const auto& p : pts) {
        const double dd = helios::sw::distance(est.apply(p), truth.apply(p));
        s += dd * dd;
    }
    e.corner_px = std::sqrt(s / 5);
    return e;
}

// cv::estimateAffinePartial2D (RANSAC + Levenberg-Marquardt refinement) on the same pairs.
inline std::optional<Similarity> opencv_similarity(const std::vector<PointPair>& pairs,
                                                   double threshold = 2.0) {
    std::vector<cv::Point2f> from, to;
    from.reserve(pairs.size());
    to.reserve(pairs.size());
    for (const auto& p : pairs) {
        from.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
        to.emplace_back(static_cast<float>(p.x2), static_cast<float>(p.y2));
    }
    const cv::Mat M =
        cv::estimateAffinePartial2D(from, to, cv::noArray(), cv::RANSAC, threshold, 2000, 0.99, 10);
    if (M.empty()) return std::nullopt;
    const double a = M.at<double>(0, 0), b = M.at<double>(1, 0);
    return Similarity{std::atan2(b, a), std::hypot(a, b), M.at<double>(0, 2), M.at<double>(1, 2)};
}

}  // namespace helios_sw_test
