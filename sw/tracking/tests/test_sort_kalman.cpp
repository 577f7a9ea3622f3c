// SPDX-License-Identifier: Apache-2.0
// SORT gating, the per-dot Kalman filter against cv::KalmanFilter, and thesis Fig. 5.6 behaviour.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>
#include <opencv2/video/tracking.hpp>

#include "helios/sw/tracking/dot_tracker.hpp"
#include "helios/sw/tracking/sort_gate.hpp"
#include "helios_sw_test/seed.hpp"

using namespace helios::sw;

namespace {

using Measurements = std::array<std::optional<Point2>, 2>;

// Both dots carried round a circle together, as when the vehicle circles over the target
// (thesis Fig. 5.6): centre (320, 240), radius 150 px, 300 frames per turn; dot 1 is 40 px to the
// right of dot 0.
Point2 circle(int k, double radius = 150, double period = 300) {
    const double a = 2 * std::numbers::pi * k / period + std::numbers::pi / 2;
    return {320 + radius * std::cos(a), 240 - radius * std::sin(a)};
}
Point2 offset(Point2 p, double dx, double dy) {
    return {p.x + dx, p.y + dy};
}

}  // namespace

TEST(Sort, PassesEverythingUntilItHasHistory) {
    SortGate g;
    for (int k = 0; k < 10; ++k) EXPECT_FALSE(g.classify_and_record({100.0 * k, 0}).outlier);
    EXPECT_EQ(g.size(), 10u);
    EXPECT_TRUE(g.classify({2000, 0}).outlier);
}

TEST(Sort, LimitIsSaturatedAtTheFloor) {
    for (auto metric : {SortMetric::kRadial, SortMetric::kPerAxis}) {
        SortConfig cfg;
        cfg.floor_px = 5.0;
        cfg.metric = metric;
        SortGate g(cfg);
        std::mt19937_64 rng(helios_sw_test::seed(20));
        std::normal_distribution<double> n(0, 0.1);
        for (int k = 0; k < 20; ++k) g.record({100 + n(rng), 50 + n(rng)});
        const auto v = g.classify({104, 50});
        EXPECT_DOUBLE_EQ(v.limit.x, 5.0);  // 3 stdev ~ 0.3 px is below the floor
        EXPECT_FALSE(v.outlier);
        EXPECT_TRUE(g.classify({106, 50}).outlier);
        EXPECT_TRUE(g.classify({100, 44}).outlier);
        // 4 px on each axis: inside per axis, 5.7 px away radially.
        EXPECT_EQ(g.classify({104, 54}).outlier, metric == SortMetric::kRadial);
        EXPECT_EQ(g.size(), 20u);  // classify alone stores nothing
    }
}

// The limit's value and a measurement exactly on it (inside: the gate is strictly greater), on
// positions whose sample stdev is exact, so no random seed has to land near the limit.
TEST(Sort, LimitIsNSigmaSampleStdevAndTheLimitItselfIsInside) {
    SortConfig cfg;
    cfg.min_history = 2;
    cfg.floor_px = 1.0;
    {
        // Radial: (0, 0), (2, 2): mean (1, 1), (vx + vy) / (n - 1) = 4, limit 3 * 2 = 6.
        SortGate g(cfg);
        g.record({0, 0});
        g.record({2, 2});
        const auto v = g.classify({7, 1});
        EXPECT_EQ(v.limit.x, 6.0);
        EXPECT_EQ(v.limit.y, 6.0);
        EXPECT_FALSE(v.outlier);
        EXPECT_FALSE(g.classify({1, -5}).outlier);
        EXPECT_TRUE(g.classify({7.000001, 1}).outlier);
    }
    {
        // Per axis: x = y = 0, 2, 4: mean 2, vx / (n - 1) = 4, limit 6 on each axis.
        cfg.metric = SortMetric::kPerAxis;
        SortGate g(cfg);
        for (double p : {0.0, 2.0, 4.0}) g.record({p, p});
        const auto v = g.classify({8, 2});
        EXPECT_EQ(v.limit.x, 6.0);
        EXPECT_EQ(v.limit.y, 6.0);
        EXPECT_FALSE(v.outlier);
        EXPECT_FALSE(g.classify({-4, 8}).outlier);
        EXPECT_TRUE(g.classify({8.000001, 2}).outlier);
        EXPECT_TRUE(g.classify({2, -4.000001}).outlier);
    }
}

TEST(Sort, RadialMetricDoesNotFlagATurningDot) {
    // A dot going round a circle with 0.5 px of centroid noise. Where one axis turns round, its
    // 20 values hardly spread, the per-axis limit drops to the floor, and curvature plus noise
    // crosses it now and then; the radial dispersion includes the other axis's motion.
    SortConfig per_axis;
    per_axis.metric = SortMetric::kPerAxis;
    SortGate radial, axis(per_axis);
    std::mt19937_64 rng(helios_sw_test::seed(22));
    std::normal_distribution<double> n(0, 0.5);
    int flagged_radial = 0, flagged_axis = 0;
    for (int k = 0; k < 3000; ++k) {
        const Point2 p = offset(circle(k), n(rng), n(rng));
        flagged_radial += radial.classify_and_record(p).outlier;
        flagged_axis += axis.classify_and_record(p).outlier;
    }
    std::printf(
        "[ MEASURED ] 3000 frames on a circle, 0.5 px noise: %d flagged radially, %d per axis\n",
        flagged_radial, flagged_axis);
    EXPECT_EQ(flagged_radial, 0);
    EXPECT_GT(flagged_axis, 0);
}

TEST(Sort, KeepsOnlyTheLastTwentyPositions) {
    SortGate g;
    for (int k = 0; k < 20; ++k) g.record({1000, 1000});
    for (int k = 0; k < 20; ++k) g.record({0, 0});
    const auto v = g.classify({0, 0});
    EXPECT_DOUBLE_EQ(v.mean.x, 0.0);
    EXPECT_FALSE(v.outlier);
}

TEST(Sort, AbruptJumpIsAcceptedOnItsThirdFrame) {
    // 20 positions at one place, then a persistent jump of D px. With k jumped samples stored,
    // the next one is |D - kD/20| from the mean against 3 D sqrt(k (20-k) / (20 * 19)): an
    // outlier for k < 1.91, so the frames k = 0, 1 are rejected and k = 2 accepted
    // (docs/estimation.md). Independent of D once 3 stdev is above the floor, and the same for
    // both metrics (the jump is along one axis).
    for (auto metric : {SortMetric::kRadial, SortMetric::kPerAxis})
        for (double jump : {20.0, 60.0, 200.0}) {
            SortConfig cfg;
            cfg.metric = metric;
            SortGate g(cfg);
            std::mt19937_64 rng(helios_sw_test::seed(21));
            std::normal_distribution<double> n(0, 0.05);  // well inside the 2.5 % margin at k = 2
            for (int k = 0; k < 40; ++k)
                EXPECT_FALSE(g.classify_and_record({300 + n(rng), 200 + n(rng)}).outlier);
            std::vector<bool> out;
            for (int k = 0; k < 6; ++k)
                out.push_back(g.classify_and_record({300 + jump + n(rng), 200 + n(rng)}).outlier);
            EXPECT_EQ(out, (std::vector<bool>{true, true, false, false, false, false}))
                << "jump " << jump;
        }
}

TEST(Kalman, MatchesCvKalmanFilterWithoutOutliers) {
    DotTrackerConfig cfg;
    cfg.process_noise_px2 = 0.7;
    cfg.measurement_noise_px2 = 3.0;
    cfg.initial_covariance_px2 = 9.0;
    TwoDotTracker tracker(cfg);

    // The reference: cv::KalmanFilter with F = I, B = I (control = velocity), H = I, and the
    // velocity rule of eq 5.14 recomputed here from its own posterior states.
    std::array<cv::KalmanFilter, 2> kf{cv::KalmanFilter(2, 2, 2, CV_64F),
                                       cv::KalmanFilter(2, 2, 2, CV_64F)};
    for (auto& f : kf) {
        cv::setIdentity(f.transitionMatrix);
        cv::setIdentity(f.controlMatrix);
        cv::setIdentity(f.measurementMatrix);
        cv::setIdentity(f.processNoiseCov, cv::Scalar::all(cfg.process_noise_px2));
        cv::setIdentity(f.measurementNoiseCov, cv::Scalar::all(cfg.measurement_noise_px2));
    }
    std::array<std::vector<Point2>, 2> post;
    auto cv_velocity = [&](int d) -> Point2 {
        const auto& h = post[d];
        if (h.size() < 2) return {};
        const std::size_t span = std::min<std::size_t>(4, h.size() - 1);
        const Point2 a = h.back(), b = h[h.size() - 1 - span];
        return {(a.x - b.x) / span, (a.y - b.y) / span};
    };

    std::mt19937_64 rng(helios_sw_test::seed(30));
    std::normal_distribution<double> n(0, 0.5);
    double worst = 0, worst_p = 0;
    for (int k = 0; k < 400; ++k) {
        const Point2 t0 = circle(k), t1 = offset(circle(k), 40, 0);
        const Measurements z{offset(t0, n(rng), n(rng)), offset(t1, n(rng), n(rng))};
        const auto est = tracker.step(z);
        const std::array<Point2, 2> v{cv_velocity(0), cv_velocity(1)};
        for (int d = 0; d < 2; ++d) {
            ASSERT_NE(est[d].status, DotStatus::kOutlier)
                << "frame " << k << " dot " << d << ": the comparison needs no outliers; z "
                << z[d]->x << "," << z[d]->y << " mean " << est[d].sort.mean.x << ","
                << est[d].sort.mean.y << " limit " << est[d].sort.limit.x << ","
                << est[d].sort.limit.y;
            if (k == 0) {
                kf[d].statePost = (cv::Mat_<double>(2, 1) << z[d]->x, z[d]->y);
                cv::setIdentity(kf[d].errorCovPost, cv::Scalar::all(cfg.initial_covariance_px2));
            } else {
                kf[d].predict((cv::Mat_<double>(2, 1) << v[d].x, v[d].y));
                kf[d].correct((cv::Mat_<double>(2, 1) << z[d]->x, z[d]->y));
            }
            const Point2 ref{kf[d].statePost.at<double>(0), kf[d].statePost.at<double>(1)};
            post[d].push_back(ref);
            worst = std::max(
                {worst, std::abs(est[d].position.x - ref.x), std::abs(est[d].position.y - ref.y)});
            const auto& P = tracker.filter(d).covariance();
            for (int i = 0; i < 2; ++i)
                for (int j = 0; j < 2; ++j)
                    worst_p =
                        std::max(worst_p, std::abs(P(i, j) - kf[d].errorCovPost.at<double>(i, j)));
        }
    }
    std::printf(
        "[ MEASURED ] Kalman vs cv::KalmanFilter over 400 frames: max |dx| %.3g px, "
        "max |dP| %.3g px^2\n",
        worst, worst_p);
    EXPECT_LT(worst, 1e-9);
    EXPECT_LT(worst_p, 1e-9);
}

TEST(Kalman, MatchesCvKalmanFilterWithFullCovariances) {
    // The tracker's covariances are isotropic, which keeps P diagonal (thesis eqs 5.13). Here
    // the filter itself is checked with correlated, anisotropic Q, R and P0.
    Eigen::Matrix2d Q, R, P0;
    Q << 0.8, 0.3, 0.3, 0.5;
    R << 3.0, -1.1, -1.1, 2.0;
    P0 << 9.0, 2.0, 2.0, 4.0;
    DotKalman f(Q, P0);
    cv::KalmanFilter kf(2, 2, 2, CV_64F);
    cv::setIdentity(kf.transitionMatrix);
    cv::setIdentity(kf.controlMatrix);
    cv::setIdentity(kf.measurementMatrix);
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
            kf.processNoiseCov.at<double>(i, j) = Q(i, j);
            kf.measurementNoiseCov.at<double>(i, j) = R(i, j);
            kf.errorCovPost.at<double>(i, j) = P0(i, j);
        }
    f.init({10, 20});
    kf.statePost = (cv::Mat_<double>(2, 1) << 10, 20);
    std::mt19937_64 rng(helios_sw_test::seed(31));
    std::normal_distribution<double> n(0, 2);
    double worst = 0, worst_p = 0;
    for (int k = 0; k < 500; ++k) {
        const Point2 v{n(rng), n(rng)}, z{10 + k + n(rng), 20 - k + n(rng)};
        f.predict(v);
        f.update(z, R);
        kf.predict((cv::Mat_<double>(2, 1) << v.x, v.y));
        kf.correct((cv::Mat_<double>(2, 1) << z.x, z.y));
        worst = std::max({worst, std::abs(f.state().x - kf.statePost.at<double>(0)),
                          std::abs(f.state().y - kf.statePost.at<double>(1))});
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j)
                worst_p = std::max(
                    worst_p, std::abs(f.covariance()(i, j) - kf.errorCovPost.at<double>(i, j)));
    }
    std::printf(
        "[ MEASURED ] full-covariance Kalman vs cv::KalmanFilter over 500 steps: max |dx| "
        "%.3g px, max |dP| %.3g px^2\n",
        worst, worst_p);
    EXPECT_LT(worst, 1e-9);
    EXPECT_LT(worst_p, 1e-9);
}

TEST(Kalman, JosephUpdateKeepsCovarianceSymmetricAndPositive) {
    DotKalman f(Eigen::Matrix2d::Identity(), 4 * Eigen::Matrix2d::Identity());
    f.init({0, 0});
    Eigen::Matrix2d R;
    R << 4e8, 1e2, 1e2, 1e-3;  // positive definite, but nearly singular and badly scaled
    for (int k = 0; k < 1000; ++k) {
        f.predict({0.1, -0.2});
        f.update({k * 1.0, -k * 2.0}, k % 3 ? R : 4 * Eigen::Matrix2d::Identity());
        const auto& P = f.covariance();
        ASSERT_EQ(P(0, 1), P(1, 0));
        ASSERT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(P).eigenvalues().minCoeff(), 0.0);
    }
}

TEST(Kalman, OutlierRaisesRInsteadOfBeingFedIn) {
    TwoDotTracker t;
    for (int k = 0; k < 30; ++k) t.step({Point2{100, 100}, Point2{140, 100}});
    const auto e = t.step({Point2{180, 100}, Point2{140, 100}});
    EXPECT_EQ(e[0].status, DotStatus::kOutlier);
    EXPECT_TRUE(e[0].borrowed_velocity);
    // Fed in with R = r, the estimate would move about half way (~40 px); with the outlier R
    // it moves by ~1e-4 of the error.
    EXPECT_LT(std::abs(e[0].position.x - 100), 0.05);
}

TEST(DotTracker, DotLeavingForThirtyFramesIsPredictedFromTheOtherDot) {
    // Thesis Fig. 5.6: dot 0 leaves the image for 30 frames and comes back elsewhere; its
    // estimate follows the other dot's velocity meanwhile.
    const int gap_begin = 120, gap_end = 150, frames = 260;
    auto run = [&](bool borrow, double* gap_err, double* max_step_after) {
        DotTrackerConfig cfg;
        cfg.borrow_other_velocity = borrow;
        TwoDotTracker t(cfg);
        std::mt19937_64 rng(helios_sw_test::seed(40));
        std::normal_distribution<double> n(0, 0.5);
        *gap_err = 0;
        *max_step_after = 0;
        Point2 prev{};
        for (int k = 0; k < frames; ++k) {
            const Point2 t0 = circle(k), t1 = offset(circle(k), 40, 0);
            Measurements z{offset(t0, n(rng), n(rng)), offset(t1, n(rng), n(rng))};
            const bool gone = k >= gap_begin && k < gap_end;
            if (gone) z[0].reset();
            const auto e = t.step(z);
            EXPECT_TRUE(e[0].valid);
            if (gone) {
                EXPECT_EQ(e[0].status, DotStatus::kMissing);
                EXPECT_EQ(e[0].borrowed_velocity, borrow);
                *gap_err = std::max(*gap_err, distance(e[0].position, t0));
            }
            if (k >= gap_end && k < gap_end + 20)
                *max_step_after = std::max(*max_step_after, distance(e[0].position, prev));
            prev = e[0].position;
        }
    };
    double err_borrow, step_borrow, err_own, step_own;
    run(true, &err_borrow, &step_borrow);
    run(false, &err_own, &step_own);
    std::printf(
        "[ MEASURED ] 30-frame loss on a circle (r 150 px, %.2f px/frame): max error "
        "%.2f px borrowing the other dot's velocity, %.2f px on its own; largest step after "
        "re-entry %.2f px\n",
        2 * std::numbers::pi * 150 / 300, err_borrow, err_own, step_borrow);
    // Measured 5.86 px with the default seed, at most 6.58 px over HELIOS_SEED = 1..1000: the
    // bound is 22% above that.
    EXPECT_LT(err_borrow, 8.0);
    // Re-entry without a jump: no frame-to-frame step beyond the dot's own speed (3.1 px) plus
    // the remaining error. Measured 6.82 px (default seed), at most 8.57 px over HELIOS_SEED =
    // 1..1000: the bound is 17% above that.
    EXPECT_LT(step_borrow, 10.0);
}

TEST(DotTracker, AbruptJumpIsRejectedThenFollowed) {
    TwoDotTracker t;
    std::mt19937_64 rng(helios_sw_test::seed(41));
    std::normal_distribution<double> n(0, 0.1);
    const int jump_at = 40;
    std::vector<DotStatus> status;
    Point2 last{};
    for (int k = 0; k < 80; ++k) {
        // The target is moved: both dots jump 60 px right and stay there.
        const double dx = k >= jump_at ? 60.0 : 0.0;
        const auto e = t.step(
            {Point2{200 + dx + n(rng), 200 + n(rng)}, Point2{240 + dx + n(rng), 200 + n(rng)}});
        if (k >= jump_at && k < jump_at + 4) status.push_back(e[0].status);
        if (k == jump_at + 1) {
            EXPECT_LT(e[0].position.x, 201.0);  // still rejected: barely moved
        }
        last = e[0].position;
    }
    EXPECT_EQ(status, (std::vector<DotStatus>{DotStatus::kOutlier, DotStatus::kOutlier,
                                              DotStatus::kInlier, DotStatus::kInlier}));
    EXPECT_NEAR(last.x, 260.0, 1.0);
}

TEST(DotTracker, RandomSingleFrameGlitchesAreRejected) {
    TwoDotTracker t;
    const uint64_t s = helios_sw_test::seed(42);
    std::mt19937_64 rng(s);
    std::normal_distribution<double> n(0, 0.5);
    std::uniform_real_distribution<double> mag(30, 120), ang(0, 2 * std::numbers::pi);
    std::uniform_int_distribution<int> gap(21, 40);  // one glitch at a time in the 20-frame window
    int next = 30, glitches = 0, false_rejects = 0;
    double worst = 0;
    for (int k = 0; k < 1500; ++k) {
        const Point2 t0 = circle(k, 80, 600), t1 = offset(t0, 40, 0);
        Point2 z0 = offset(t0, n(rng), n(rng));
        const bool glitch = k == next;
        if (glitch) {
            const double m = mag(rng), a = ang(rng);
            z0 = offset(t0, m * std::cos(a), m * std::sin(a));
            next += gap(rng);
            ++glitches;
        }
        const auto e = t.step({z0, offset(t1, n(rng), n(rng))});
        if (glitch) {
            EXPECT_EQ(e[0].status, DotStatus::kOutlier) << "frame " << k;
        } else if (k > 5 && e[0].status == DotStatus::kOutlier) {
            ++false_rejects;
            std::printf(
                "good measurement rejected at frame %d (next glitch %d): |z - mean| %.2f, limit "
                "%.2f\n",
                k, next, distance(z0, e[0].sort.mean), e[0].sort.limit.x);
        }
        if (k > 5) worst = std::max(worst, distance(e[0].position, t0));
    }
    std::printf(
        "[ MEASURED ] %d glitches of 30-120 px: max estimate error %.2f px, %d good "
        "measurements rejected\n",
        glitches, worst, false_rejects);
    EXPECT_GT(glitches, 30);
    EXPECT_EQ(false_rejects, 0);
    // Measured 1.14 px (default seed), at most 1.63 px over HELIOS_SEED = 1..1000; bound +23%.
    EXPECT_LT(worst, 2.0);
}
