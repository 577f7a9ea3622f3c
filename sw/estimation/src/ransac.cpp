// SPDX-License-Identifier: Apache-2.0
// Thesis-style RANSAC voting over two-point similarities, with optional refinements.
#include "helios/sw/estimation/ransac.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include "helios/sw/estimation/random.hpp"
#include "helios/sw/estimation/similarity_lsq.hpp"
#include "helios/sw/estimation/subpixel.hpp"
#include "helios/sw/estimation/two_point_similarity.hpp"

namespace helios::sw {

std::string_view to_string(RansacStatus s) {
    switch (s) {
        case RansacStatus::kOk:
            return "ok";
        case RansacStatus::kTooFewPairs:
            return "too few pairs";
        case RansacStatus::kDegenerate:
            return "degenerate (no two distinct points)";
        case RansacStatus::kNoConsensus:
            return "no consensus";
    }
    return "?";
}

namespace {

int iterations_for(double confidence, double p_good) {
    if (p_good >= 1.0) return 1;
    if (!(p_good > 0.0)) return INT_MAX;
    // log1p keeps precision when the chance is tiny (90 % outliers: about 0.01).
    const double n = std::log(1.0 - confidence) / std::log1p(-p_good);
    if (!(n < static_cast<double>(INT_MAX))) return INT_MAX;
    // The epsilon stops an exact integer quotient from being rounded up by its last bit.
    return std::max(1, static_cast<int>(std::ceil(n - 1e-9)));
}

}  // namespace

int ransac_iterations_needed(double confidence, double inlier_ratio, int sample_size) {
    if (inlier_ratio >= 1.0) return 1;
    if (!(inlier_ratio > 0.0)) return INT_MAX;
    return iterations_for(confidence, std::pow(inlier_ratio, sample_size));
}

int ransac_iterations_needed(double confidence, std::size_t inliers, std::size_t pairs) {
    if (pairs < 2 || inliers < 2) return INT_MAX;
    const double m = static_cast<double>(std::min(inliers, pairs)), n = static_cast<double>(pairs);
    return iterations_for(confidence, (m * (m - 1)) / (n * (n - 1)));
}

namespace {

struct Score {
    std::size_t votes = 0;
    double sq_sum = 0.0;  // of inlier squared distances: breaks ties between equal vote counts
};

Score score(const Similarity& s, std::span<const PointPair> pairs, double thr_sq) {
    // Expand the similarity once instead of calling apply(): this loop is the whole run time.
    const double c = s.scale * std::cos(s.theta), sn = s.scale * std::sin(s.theta);
    Score r;
    for (const auto& p : pairs) {
        const double ex = c * p.x - sn * p.y + s.tx - p.x2;
        const double ey = sn * p.x + c * p.y + s.ty - p.y2;
        const double d = ex * ex + ey * ey;
        if (d <= thr_sq) {
            ++r.votes;
            r.sq_sum += d;
        }
    }
    return r;
}

std::vector<std::size_t> inliers_of(const Similarity& s, std::span<const PointPair> pairs,
                                    double thr_sq) {
    std::vector<std::size_t> in;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const Point2 q = s.apply(pairs[k].from());
        const double ex = q.x - pairs[k].x2, ey = q.y - pairs[k].y2;
        if (ex * ex + ey * ey <= thr_sq) in.push_back(k);
    }
    return in;
}

}  // namespace

std::optional<PixelRefinement> refine_on_pixels(std::span<const PointPair> start,
                                                std::span<const std::size_t> inliers,
                                                const Similarity& estimate, const ImagePair& images,
                                                const RansacConfig& cfg) {
    const double thr_sq = cfg.inlier_threshold * cfg.inlier_threshold;
    PixelRefinement out{estimate, {}, std::vector<PointPair>(start.begin(), start.end())};
    std::vector<std::size_t> in(inliers.begin(), inliers.end());
    for (int round = 0; round < cfg.gradient.rounds; ++round) {
        std::vector<std::size_t> ok;
        for (std::size_t i : in) {
            const auto q =
                refine_match(images, start[i].from(), start[i].to(), out.estimate, cfg.gradient);
            if (!q) continue;
            out.points[i].x2 = q->x;
            out.points[i].y2 = q->y;
            ok.push_back(i);
        }
        if (ok.size() < 3) break;
        const auto fit = fit_similarity_lsq(out.points, ok);
        if (!fit) break;
        out.estimate = *fit;
        out.refined = std::move(ok);
        in = inliers_of(out.estimate, out.points, thr_sq);
    }
    if (out.refined.empty()) return std::nullopt;
    return out;
}

RansacResult estimate_similarity_ransac(std::span<const formats::tm::Pair> records,
                                        const RansacConfig& cfg) {
    return estimate_similarity_ransac(records, ImagePair{}, cfg);
}

RansacResult estimate_similarity_ransac(std::span<const formats::tm::Pair> records,
                                        const ImagePair& images, const RansacConfig& cfg) {
    std::vector<std::size_t> keep;  // record index of each point
    std::vector<PointPair> points;
    keep.reserve(records.size());
    points.reserve(records.size());
    std::size_t edge = 0;
    for (std::size_t k = 0; k < records.size(); ++k) {
        if (cfg.reject_edge_minima && records[k].nbr_valid != formats::tm::kNbrAll) {
            ++edge;
            continue;
        }
        keep.push_back(k);
        points.push_back(cfg.subpixel ? refine_subpixel(records[k]) : integer_points(records[k]));
    }
    RansacResult res = estimate_similarity_ransac(std::span<const PointPair>(points), cfg);
    if (res.ok() && cfg.gradient.enable && !images.earlier.empty() && !images.later.empty()) {
        // Points are replaced only where a refinement succeeded; the others keep their starting
        // position and stay out of the fit. Nothing refined: the SSD positions' estimate stands.
        if (auto ref = refine_on_pixels(points, res.inliers, *res.estimate, images, cfg)) {
            res.estimate = ref->estimate;
            res.inliers = std::move(ref->refined);
            res.refined = res.inliers.size();
            res.points = std::move(ref->points);
        }
    }
    // Back to record indices; the left-out records keep their reported positions.
    std::vector<PointPair> all = integer_points(records);
    for (std::size_t i = 0; i < keep.size(); ++i) all[keep[i]] = res.points[i];
    res.points = std::move(all);
    for (std::size_t& i : res.inliers) i = keep[i];
    if (res.iterations > 0) res.best_pair = {keep[res.best_pair[0]], keep[res.best_pair[1]]};
    res.edge_rejected = edge;
    return res;
}

RansacResult estimate_similarity_ransac(std::span<const PointPair> pairs, const RansacConfig& cfg) {
    RansacResult res;
    res.points.assign(pairs.begin(), pairs.end());
    const std::size_t n = pairs.size();
    if (n < 2) {
        res.status = RansacStatus::kTooFewPairs;
        return res;
    }

    const double thr_sq = cfg.inlier_threshold * cfg.inlier_threshold;
    const int cap =
        std::max(1, cfg.mode == IterationMode::kFixed ? cfg.iterations : cfg.max_iterations);
    SeededRng rng(cfg.seed);

    bool have = false;
    Score best;
    int needed = cap;
    while (res.iterations < (cfg.mode == IterationMode::kAdaptive ? std::min(cap, needed) : cap)) {
        ++res.iterations;
        const auto i = static_cast<std::size_t>(rng.below(n));
        auto j = static_cast<std::size_t>(rng.below(n - 1));
        if (j >= i) ++j;
        const auto sol = solve_two_point(pairs[i], pairs[j], cfg.min_pair_separation);
        if (!sol) {
            ++res.degenerate_samples;
            continue;
        }
        const Similarity h = sol->forward();
        const Score sc = score(h, pairs, thr_sq);
        if (!have || sc.votes > best.votes || (sc.votes == best.votes && sc.sq_sum < best.sq_sum)) {
            have = true;
            best = sc;
            res.two_point = h;
            res.best_pair = {std::min(i, j), std::max(i, j)};
            res.best_iteration = res.iterations;
            needed = ransac_iterations_needed(cfg.confidence, sc.votes, n);
        }
    }
    res.required_iterations = needed;

    if (!have) {
        res.status = RansacStatus::kDegenerate;
        return res;
    }
    res.votes = best.votes;
    const std::size_t min_votes =
        std::min<std::size_t>(n, static_cast<std::size_t>(std::max(2, cfg.min_inliers)));
    if (best.votes < min_votes) {
        res.status = RansacStatus::kNoConsensus;
        return res;
    }

    Similarity est = res.two_point;
    std::vector<std::size_t> in = inliers_of(est, pairs, thr_sq);
    if (cfg.refine_lsq) {
        // Refit, re-select, repeat until the inlier set settles: a refit on noisy inliers moves
        // pairs near the threshold in or out, and each set deserves its own fit.
        for (int round = 0; round < cfg.refine_rounds && in.size() >= 3; ++round) {
            const auto fit = fit_similarity_lsq(pairs, in);
            if (!fit) break;
            auto next = inliers_of(*fit, pairs, thr_sq);
            if (next.size() < 2) break;  // a fit that loses its own support is not an improvement
            est = *fit;
            const bool settled = next == in;
            in = std::move(next);
            if (settled) break;
        }
    }
    res.estimate = est;
    res.inliers = std::move(in);
    res.status = RansacStatus::kOk;
    return res;
}

}  // namespace helios::sw
