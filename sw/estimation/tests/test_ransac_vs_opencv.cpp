// SPDX-License-Identifier: Apache-2.0
// Accuracy against cv::estimateAffinePartial2D on the same pairs, and the full matched pipeline.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "helios/experiments/synthetic_sequence.hpp"
#include "helios/sw/estimation/ransac.hpp"
#include "helios/sw/estimation/subpixel.hpp"
#include "helios_sw_test/seed.hpp"
#include "helios_sw_test/ssd_matcher.hpp"
#include "helios_sw_test/synthetic_pairs.hpp"

using namespace helios::sw;
using helios::experiments::SyntheticSequence;
using helios_sw_test::error_of;

TEST(RansacVsOpenCV, ComparableAccuracyFromZeroToNinetyPercentOutliers) {
    std::mt19937_64 rng(helios_sw_test::seed(2024));
    const double ratios[] = {0.0, 0.3, 0.6, 0.9};
    for (double ratio : ratios) {
        helios_sw_test::PairScenario sc;
        sc.outlier_ratio = ratio;
        sc.quantise = true;  // as the core reports them
        std::vector<double> ours, cv;
        int ours_missed = 0, cv_missed = 0;
        const int trials = 25;
        for (int t = 0; t < trials; ++t) {
            const Similarity truth = helios_sw_test::random_motion(rng);
            const auto set = helios_sw_test::make_pairs(sc, truth, rng);
            RansacConfig cfg;
            cfg.seed = rng();
            // Default cap: 2000 samples, the same as OpenCV's.
            const auto r = estimate_similarity_ransac(set.pairs, cfg);
            const auto o = helios_sw_test::opencv_similarity(set.pairs, cfg.inlier_threshold);
            // A miss (no estimate, or a wrong consensus) is counted, not averaged in: one in a
            // hundred is what p = 0.99 allows both of them.
            const double e_ours = r.ok() ? error_of(*r.estimate, truth).corner_px : 1e9;
            const double e_cv = o ? error_of(*o, truth).corner_px : 1e9;
            if (e_ours > 5)
                ++ours_missed;
            else
                ours.push_back(e_ours);
            if (e_cv > 5)
                ++cv_missed;
            else
                cv.push_back(e_cv);
        }
        auto median = [](std::vector<double> v) {
            std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
            return v[v.size() / 2];
        };
        const double m_ours = median(ours), m_cv = median(cv);
        std::printf(
            "[ MEASURED ] outliers %2.0f %%: median corner RMS helios %.3f px, OpenCV %.3f px; "
            "misses %d / %d\n",
            ratio * 100, m_ours, m_cv, ours_missed, cv_missed);
        // "Comparable": median within 25 % (or 0.05 px) of OpenCV's RANSAC + Levenberg-Marquardt.
        EXPECT_LT(m_ours, 1.25 * m_cv + 0.05) << "outlier ratio " << ratio;
        EXPECT_LE(ours_missed, cv_missed + 1) << "outlier ratio " << ratio;
    }
}

TEST(RansacPipeline, SubpixelImprovesEstimatesFromRealMatches) {
    // Texture moved by a known similarity, matched by the reference SSD matcher (8x8 template),
    // then RANSAC with and without the sub-pixel step.
    std::mt19937_64 rng(helios_sw_test::seed(77));
    const cv::Mat base = helios_sw_test::random_texture(rng, 320, 240);
    double err_int = 0, err_sub = 0, err_cv = 0;
    const int trials = 6;
    for (int t = 0; t < trials; ++t) {
        std::uniform_real_distribution<double> th(-0.03, 0.03), sc(0.98, 1.02), d(-6, 6);
        const Similarity truth = Similarity::about({160, 120}, th(rng), sc(rng), d(rng), d(rng));
        const SyntheticSequence seq(base, {truth});
        const auto pairs = helios_sw_test::match_frames(seq.frame(0), seq.frame(1), 80);
        RansacConfig cfg;
        cfg.seed = rng();
        cfg.subpixel = false;
        const auto a = estimate_similarity_ransac(pairs, cfg);
        cfg.subpixel = true;
        const auto b = estimate_similarity_ransac(pairs, cfg);
        const auto o =
            helios_sw_test::opencv_similarity(integer_points(pairs), cfg.inlier_threshold);
        ASSERT_TRUE(a.ok() && b.ok() && o);
        err_int += error_of(*a.estimate, truth, 320, 240).corner_px;
        err_sub += error_of(*b.estimate, truth, 320, 240).corner_px;
        err_cv += error_of(*o, truth, 320, 240).corner_px;
    }
    std::printf(
        "[ MEASURED ] matched texture: corner RMS integer %.3f px, sub-pixel %.3f px, "
        "OpenCV (integer) %.3f px\n",
        err_int / trials, err_sub / trials, err_cv / trials);
    // Measured 0.18 (default seed), at most 0.672 over HELIOS_SEED = 1..100 (six frame pairs
    // only): bound +4%.
    EXPECT_LT(err_sub, 0.7 * err_int);
}
