// SPDX-License-Identifier: Apache-2.0
// RANSAC similarity-constrained homography over correlated feature pairs (thesis ch. 4).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "helios/formats/tm.hpp"
#include "helios/sw/estimation/gradient_refine.hpp"
#include "helios/sw/estimation/image.hpp"
#include "helios/sw/estimation/types.hpp"

namespace helios::sw {

enum class RansacStatus {
    kOk,
    kTooFewPairs,  // fewer than two pairs
    kDegenerate,   // no sample had two distinct points (e.g. all pairs identical)
    kNoConsensus,  // the best hypothesis had fewer than min_inliers votes
};
std::string_view to_string(RansacStatus s);

enum class IterationMode {
    kFixed,     // exactly `iterations` samples
    kAdaptive,  // Hartley & Zisserman: stop once `confidence` of an outlier-free sample is reached
};

struct RansacConfig {
    // A pair votes for a hypothesis S when |S(x, y) - (x2, y2)| <= inlier_threshold (pixels).
    double inlier_threshold = 2.0;
    IterationMode mode = IterationMode::kAdaptive;
    int iterations = 500;       // kFixed: the samples drawn
    int max_iterations = 2000;  // kAdaptive: the most samples drawn (OpenCV's default cap too)
    double confidence = 0.99;
    // Samples whose two points are closer than this (in either frame) are skipped: two points
    // a pixel apart fix the angle to within tens of degrees, so they only waste a vote.
    double min_pair_separation = 2.0;
    // Votes needed for an estimate, capped at the number of pairs (two pairs give an exact,
    // unverified estimate, which is what target mode relies on).
    int min_inliers = 3;
    // Records only: a match whose minimum lies on the edge of its valid windows (a neighbour's
    // nbr_valid bit clear) is not used: the true minimum may lie beyond the search area, and the
    // edge window is merely the closest the core could look (docs/estimation.md 2.2).
    bool reject_edge_minima = true;
    // Parabola refinement of (x2, y2) from the SSD neighbours first (records only: point pairs
    // are used as given). With images and gradient.enable, the inliers' final positions come
    // from the gradient refinement, started at the parabola's.
    bool subpixel = true;
    // Records with images only: each inlier refined on the pixels, then the least-squares fit
    // over the refined inliers (docs/estimation.md 2.3).
    GradientRefineConfig gradient;
    bool refine_lsq = true;             // least-squares fit over the inliers after the vote
    int refine_rounds = 3;              // refit / re-select inliers at most this many times
    uint64_t seed = 0x48454c494f53ull;  // "HELIOS"
};

struct RansacResult {
    RansacStatus status = RansacStatus::kTooFewPairs;
    std::optional<Similarity> estimate;  // set iff status == kOk
    Similarity two_point;                // the winning pair's exact solution (the thesis's answer)
    std::array<std::size_t, 2> best_pair{0, 0};
    std::size_t votes = 0;             // inliers of the winning pair's hypothesis
    std::vector<std::size_t> inliers;  // inliers of `estimate` (after refinement)
    int iterations = 0;                // samples drawn
    int degenerate_samples = 0;        // of which skipped as degenerate
    int required_iterations = 0;       // the count the winning vote count asks for (H&Z)
    int best_iteration = 0;            // the sample (1-based) that won
    std::size_t edge_rejected = 0;     // records left out: minimum on the edge of the valid windows
    std::size_t refined = 0;           // inliers whose position the gradient refinement set
    // The correspondence of every input pair as the estimate used it (records: parabola or
    // integer position, replaced by the gradient refinement's where it ran).
    std::vector<PointPair> points;

    bool ok() const { return status == RansacStatus::kOk; }
};

// Hartley & Zisserman eq. 4.18: N = log(1 - p) / log(1 - w^s), rounded up, at least 1.
// w <= 0 gives INT32_MAX (never certain), w >= 1 gives 1.
int ransac_iterations_needed(double confidence, double inlier_ratio, int sample_size = 2);

// The same for the sampler used here, which draws two *distinct* pairs: the chance that both
// are among `inliers` of `pairs` is m(m-1) / (n(n-1)), a little below w^2 (10 inliers in 100:
// 0.0091, not 0.01, so 505 samples instead of 459). This is what kAdaptive uses.
int ransac_iterations_needed(double confidence, std::size_t inliers, std::size_t pairs);

// The template matcher's records: edge minima left out (config.reject_edge_minima), refined to
// sub-pixel positions if config.subpixel, then the point-pair version, then (given the two
// images and config.gradient.enable) the gradient refinement of the inliers and a refit.
// RansacResult::inliers index into `pairs` either way.
RansacResult estimate_similarity_ransac(std::span<const formats::tm::Pair> pairs,
                                        const RansacConfig& config = {});
RansacResult estimate_similarity_ransac(std::span<const formats::tm::Pair> pairs,
                                        const ImagePair& images, const RansacConfig& config = {});
RansacResult estimate_similarity_ransac(std::span<const PointPair> pairs,
                                        const RansacConfig& config = {});

// The pixel refinement (docs/estimation.md 2.3) on its own: rounds of refining every current
// inlier of `start` with refine_match (warped by the current estimate's rotation and scale,
// started at its `to()`), a least-squares fit over the refined ones, and re-selecting the
// inliers under the fit (config.inlier_threshold), config.gradient.rounds times. `points` is
// `start` with the refined positions; `refined` indexes the pairs of the last fit. Nothing when
// no round had three refined pairs to fit.
struct PixelRefinement {
    Similarity estimate;
    std::vector<std::size_t> refined;
    std::vector<PointPair> points;
};
std::optional<PixelRefinement> refine_on_pixels(std::span<const PointPair> start,
                                                std::span<const std::size_t> inliers,
                                                const Similarity& estimate, const ImagePair& images,
                                                const RansacConfig& config);

}  // namespace helios::sw
