// SPDX-License-Identifier: Apache-2.0
// RANSAC similarity: outlier ratios 0-90 %, iteration counts, degenerate inputs, refinements.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <utility>
#include <vector>

#include "helios/sw/estimation/ransac.hpp"
#include "helios/sw/estimation/similarity_lsq.hpp"
#include "helios_sw_test/seed.hpp"
#include "helios_sw_test/synthetic_pairs.hpp"

using namespace helios::sw;
using helios_sw_test::error_of;
using helios_sw_test::make_pairs;
using helios_sw_test::PairScenario;

TEST(RansacIterations, MatchesHartleyZissermanTable) {
    // H&Z Table 4.3, sample size 2, p = 0.99, outlier proportions 5 .. 50 %.
    const std::pair<double, int> table[] = {{0.05, 2}, {0.10, 3},  {0.20, 5}, {0.25, 6},
                                            {0.30, 7}, {0.40, 11}, {0.50, 17}};
    for (auto [eps, n] : table) EXPECT_EQ(ransac_iterations_needed(0.99, 1 - eps), n) << eps;
    EXPECT_EQ(ransac_iterations_needed(0.99, 0.1), 459);  // 90 % outliers
    EXPECT_EQ(ransac_iterations_needed(0.99, 1.0), 1);
    EXPECT_EQ(ransac_iterations_needed(0.99, 0.0), INT_MAX);
    // Two distinct pairs drawn: m(m-1)/(n(n-1)).
    EXPECT_EQ(ransac_iterations_needed(0.99, std::size_t{10}, std::size_t{100}), 505);
    EXPECT_EQ(ransac_iterations_needed(0.99, std::size_t{100}, std::size_t{100}), 1);
    EXPECT_EQ(ransac_iterations_needed(0.99, std::size_t{1}, std::size_t{100}), INT_MAX);
    EXPECT_EQ(ransac_iterations_needed(0.99, std::size_t{50}, std::size_t{100}), 17);
}

class RansacOutliers : public ::testing::TestWithParam<double> {};

TEST_P(RansacOutliers, RecoversTheSimilarity) {
    const double ratio = GetParam();
    std::mt19937_64 rng(helios_sw_test::seed(1000 + static_cast<uint64_t>(ratio * 100)));
    PairScenario sc;
    sc.outlier_ratio = ratio;
    RansacConfig cfg;
    cfg.max_iterations = 10000;  // cap above the 757 that 90 % outliers need at 0.999
    // At the default p = 0.99 one run in a hundred may miss by design (checked statistically in
    // AdaptiveCountDeliversItsConfidence); here the recovery itself is tested, at p = 0.999.
    cfg.confidence = 0.999;
    int good = 0;
    const int trials = 20;
    for (int t = 0; t < trials; ++t) {
        const Similarity truth = helios_sw_test::random_motion(rng);
        const auto set = make_pairs(sc, truth, rng);
        cfg.seed = rng();
        const RansacResult r = estimate_similarity_ransac(set.pairs, cfg);
        ASSERT_TRUE(r.ok()) << to_string(r.status);
        const auto e = error_of(*r.estimate, truth);
        // Tolerances for 100 pairs with 0.5 px noise: a least-squares fit over >= 10 inliers.
        const bool within = e.theta_deg < 0.3 && e.scale < 0.005 && e.corner_px < 1.5;
        good += within;
        // The adaptive count is H&Z's for the winning vote ratio, unless the winner came later.
        EXPECT_EQ(r.required_iterations,
                  ransac_iterations_needed(cfg.confidence, r.votes, set.pairs.size()));
        EXPECT_EQ(r.iterations, std::max(r.required_iterations, r.best_iteration));
        // Inliers of the estimate are (nearly) the true inliers.
        int true_in = 0;
        for (std::size_t k : r.inliers) true_in += set.inlier[k];
        EXPECT_GE(true_in, static_cast<int>(r.inliers.size()) - 3);
    }
    // p = 0.999: a miss in 20 trials has a chance of 2 %, two of 0.02 % (any HELIOS_SEED).
    EXPECT_GE(good, trials - 1) << "outlier ratio " << ratio;
}

INSTANTIATE_TEST_SUITE_P(ZeroToNinety, RansacOutliers,
                         ::testing::Values(0.0, 0.1, 0.3, 0.5, 0.7, 0.8, 0.9));

TEST(Ransac, AdaptiveStopsAfterOneSampleWithoutOutliers) {
    std::mt19937_64 rng(helios_sw_test::seed(5));
    PairScenario sc;
    sc.noise_sigma = 0;
    const auto set = make_pairs(sc, helios_sw_test::random_motion(rng), rng);
    const auto r = estimate_similarity_ransac(set.pairs);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.iterations, 1);
    EXPECT_EQ(r.votes, set.pairs.size());
}

TEST(Ransac, AdaptiveCountTracksTheOutlierRatio) {
    // Noise-free, so every all-inlier sample wins with every inlier: the mean number of samples
    // over many runs is close to H&Z's count for the true ratio.
    std::mt19937_64 rng(helios_sw_test::seed(6));
    PairScenario sc;
    sc.noise_sigma = 0;
    sc.outlier_ratio = 0.5;
    double sum = 0;
    const int runs = 200;
    for (int t = 0; t < runs; ++t) {
        const auto set = make_pairs(sc, helios_sw_test::random_motion(rng), rng);
        RansacConfig cfg;
        cfg.seed = rng();
        const auto r = estimate_similarity_ransac(set.pairs, cfg);
        ASSERT_TRUE(r.ok());
        EXPECT_EQ(r.votes, 50u);
        EXPECT_EQ(r.required_iterations, 17);
        sum += r.iterations;
    }
    EXPECT_GE(sum / runs, 17.0);
    EXPECT_LT(sum / runs, 20.0);  // rarely is the first all-inlier sample later than the 17th
}

TEST(Ransac, AdaptiveCountDeliversItsConfidence) {
    // 90 % outliers at the default p = 0.99: at most about 1 % of runs may miss the motion.
    std::mt19937_64 rng(helios_sw_test::seed(12));
    PairScenario sc;
    sc.outlier_ratio = 0.9;
    int misses = 0;
    const int runs = 500;
    for (int t = 0; t < runs; ++t) {
        const Similarity truth = helios_sw_test::random_motion(rng);
        const auto set = make_pairs(sc, truth, rng);
        RansacConfig cfg;
        cfg.seed = rng();
        cfg.max_iterations = 10000;
        const auto r = estimate_similarity_ransac(set.pairs, cfg);
        misses += !r.ok() || error_of(*r.estimate, truth).corner_px > 1.5;
    }
    std::printf("[ MEASURED ] 90 %% outliers, p = 0.99: %d of %d runs missed\n", misses, runs);
    EXPECT_LE(misses, 12);  // binomial(500, 0.01): mean 5, sd 2.2
}

TEST(Ransac, FixedModeDrawsExactlyTheCount) {
    std::mt19937_64 rng(helios_sw_test::seed(8));
    PairScenario sc;
    sc.outlier_ratio = 0.3;
    const auto set = make_pairs(sc, helios_sw_test::random_motion(rng), rng);
    RansacConfig cfg;
    cfg.mode = IterationMode::kFixed;
    cfg.iterations = 123;
    const auto r = estimate_similarity_ransac(set.pairs, cfg);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.iterations, 123);
}

TEST(Ransac, SameSeedSameResult) {
    std::mt19937_64 rng(helios_sw_test::seed(9));
    PairScenario sc;
    sc.outlier_ratio = 0.6;
    const auto set = make_pairs(sc, helios_sw_test::random_motion(rng), rng);
    RansacConfig cfg;
    cfg.seed = 42;
    const auto a = estimate_similarity_ransac(set.pairs, cfg);
    const auto b = estimate_similarity_ransac(set.pairs, cfg);
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(a.best_pair, b.best_pair);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.estimate->theta, b.estimate->theta);
    EXPECT_EQ(a.estimate->tx, b.estimate->tx);
}

// Exact coordinates, so a threshold or a tie is reached without rounding: eight pairs of the
// identity spread over 200 px (the two-point solution of any two of them is exactly the identity).
std::vector<PointPair> exact_identity_pairs() {
    std::vector<PointPair> pairs;
    for (const auto& [x, y] : std::vector<std::pair<double, double>>{
             {0, 0}, {100, 0}, {200, 0}, {0, 100}, {100, 100}, {200, 100}, {0, 200}, {200, 200}})
        pairs.push_back({x, y, x, y});
    return pairs;
}

// Then three displaced by exactly the 2 px threshold.
std::vector<PointPair> identity_and_three_at_the_threshold() {
    std::vector<PointPair> pairs = exact_identity_pairs();
    pairs.push_back({100, 200, 102, 200});
    pairs.push_back({300, 50, 300, 48});
    pairs.push_back({50, 300, 48, 300});
    return pairs;
}

TEST(Ransac, PairAtExactlyTheThresholdVotesAndIsAnInlier) {
    RansacConfig cfg;
    cfg.mode = IterationMode::kFixed;
    cfg.iterations = 300;
    cfg.refine_lsq = false;  // the inliers of the winning hypothesis itself
    const auto r = estimate_similarity_ransac(identity_and_three_at_the_threshold(), cfg);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.two_point.theta, 0.0);
    EXPECT_EQ(r.two_point.scale, 1.0);
    EXPECT_EQ(r.votes, 11u) << "|S(p) - p'| <= inlier_threshold votes (docs/estimation.md)";
    EXPECT_EQ(r.inliers.size(), 11u);
}

// Every pair votes for every hypothesis (a 100 px threshold), so all votes are equal and the
// smaller sum of squared distances must decide: the hypothesis of two exact pairs (sum 2, from the
// two 1 px pairs), not one through a displaced pair.
TEST(Ransac, EqualVotesGoToTheSmallerSquaredDistanceSum) {
    std::vector<PointPair> pairs = exact_identity_pairs();
    pairs.push_back({300, 300, 301, 300});
    pairs.push_back({150, 50, 150, 51});
    RansacConfig cfg;
    cfg.inlier_threshold = 100.0;
    cfg.mode = IterationMode::kFixed;
    cfg.iterations = 300;
    cfg.refine_lsq = false;
    const auto r = estimate_similarity_ransac(pairs, cfg);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.votes, 10u);
    EXPECT_LT(r.best_pair[1], 8u) << "the winning sample holds a displaced pair";
    EXPECT_EQ(r.two_point.theta, 0.0);
    EXPECT_EQ(r.two_point.scale, 1.0);
    EXPECT_EQ(r.two_point.tx, 0.0);
    EXPECT_EQ(r.two_point.ty, 0.0);
}

TEST(RansacDegenerate, NoPairsOrOnePair) {
    std::vector<PointPair> none;
    const auto r0 = estimate_similarity_ransac(none);
    EXPECT_EQ(r0.status, RansacStatus::kTooFewPairs);
    EXPECT_FALSE(r0.estimate);
    const std::vector<PointPair> one{pair_from_points({1, 2}, {3, 4})};
    const auto r1 = estimate_similarity_ransac(one);
    EXPECT_EQ(r1.status, RansacStatus::kTooFewPairs);
    EXPECT_FALSE(r1.estimate);
}

TEST(RansacDegenerate, AllPairsIdentical) {
    const std::vector<PointPair> same(50, pair_from_points({100, 100}, {104, 98}));
    for (auto mode : {IterationMode::kAdaptive, IterationMode::kFixed}) {
        RansacConfig cfg;
        cfg.mode = mode;
        const auto r = estimate_similarity_ransac(same, cfg);
        EXPECT_EQ(r.status, RansacStatus::kDegenerate);
        EXPECT_FALSE(r.estimate);
        EXPECT_EQ(r.degenerate_samples, r.iterations);
    }
}

TEST(RansacDegenerate, CoincidentPoints) {
    // Every earlier point in one place (det(A) = 0 for every sample), later points spread out.
    std::vector<PointPair> pairs;
    for (int k = 0; k < 20; ++k) pairs.push_back(pair_from_points({50, 50}, {10.0 * k, 3.0 * k}));
    EXPECT_EQ(estimate_similarity_ransac(pairs).status, RansacStatus::kDegenerate);
    // Two pairs with the same earlier point.
    const std::vector<PointPair> two{pair_from_points({5, 5}, {1, 1}),
                                     pair_from_points({5, 5}, {9, 9})};
    EXPECT_EQ(estimate_similarity_ransac(two).status, RansacStatus::kDegenerate);
}

TEST(RansacDegenerate, TwoPairsGiveTheExactSolution) {
    const Similarity truth{0.1, 1.05, 3, -4};
    const std::vector<PointPair> two{pair_from_points({10, 10}, truth.apply({10, 10})),
                                     pair_from_points({200, 90}, truth.apply({200, 90}))};
    const auto r = estimate_similarity_ransac(two);
    ASSERT_TRUE(r.ok());
    EXPECT_NEAR(r.estimate->theta, truth.theta, 1e-12);
    EXPECT_NEAR(r.estimate->scale, truth.scale, 1e-12);
    EXPECT_EQ(r.iterations, 1);
}

TEST(RansacDegenerate, NoConsensusAmongUnrelatedPairs) {
    std::mt19937_64 rng(helios_sw_test::seed(10));
    std::uniform_real_distribution<double> u(0, 10000);
    std::vector<PointPair> pairs;
    for (int k = 0; k < 30; ++k)
        pairs.push_back(pair_from_points({u(rng), u(rng)}, {u(rng), u(rng)}));
    const auto r = estimate_similarity_ransac(pairs);
    EXPECT_EQ(r.status, RansacStatus::kNoConsensus);
    EXPECT_FALSE(r.estimate);
    EXPECT_EQ(r.votes, 2u);  // each hypothesis has only its own two pairs
}

TEST(RansacRefinement, LeastSquaresImprovesNoisyInliers) {
    std::mt19937_64 rng(helios_sw_test::seed(11));
    PairScenario sc;
    sc.noise_sigma = 1.0;
    sc.outlier_ratio = 0.3;
    double err_two = 0, err_lsq = 0;
    const int trials = 50;
    for (int t = 0; t < trials; ++t) {
        const Similarity truth = helios_sw_test::random_motion(rng);
        const auto set = make_pairs(sc, truth, rng);
        RansacConfig cfg;
        cfg.seed = rng();
        cfg.refine_lsq = false;
        const auto a = estimate_similarity_ransac(set.pairs, cfg);
        cfg.refine_lsq = true;
        const auto b = estimate_similarity_ransac(set.pairs, cfg);
        ASSERT_TRUE(a.ok() && b.ok());
        err_two += error_of(*a.estimate, truth).corner_px;
        err_lsq += error_of(*b.estimate, truth).corner_px;
    }
    std::cout << "[ MEASURED ] mean corner error: two-point " << err_two / trials
              << " px, least squares " << err_lsq / trials << " px\n";
    // Measured 0.354 (default seed), at most 0.401 over HELIOS_SEED = 1..100: bound +25%.
    EXPECT_LT(err_lsq, 0.5 * err_two);
}

TEST(SimilarityLsq, ExactOnNoiseFreeDataAndNeedsTwoDistinctPoints) {
    const Similarity truth{-0.7, 0.8, 40, 12};
    std::vector<PointPair> pairs;
    for (int k = 0; k < 10; ++k) {
        const Point2 p{13.0 * k, 100.0 - 7.0 * k * k};
        pairs.push_back(pair_from_points(p, truth.apply(p)));
    }
    const auto s = fit_similarity_lsq(pairs);
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->theta, truth.theta, 1e-12);
    EXPECT_NEAR(s->scale, truth.scale, 1e-12);
    EXPECT_NEAR(s->tx, truth.tx, 1e-9);
    EXPECT_NEAR(s->ty, truth.ty, 1e-9);
    EXPECT_FALSE(fit_similarity_lsq(std::span(pairs).first(1)));
    const std::vector<PointPair> same(5, pair_from_points({1, 1}, {2, 2}));
    EXPECT_FALSE(fit_similarity_lsq(same));
}
