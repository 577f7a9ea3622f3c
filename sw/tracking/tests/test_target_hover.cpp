// SPDX-License-Identifier: Apache-2.0
// Target mode, hover accumulation and setpoints.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "helios/sw/estimation/hover.hpp"
#include "helios/sw/link/setpoints.hpp"
#include "helios/sw/tracking/radial_quadratic.hpp"
#include "helios/sw/tracking/target_tracker.hpp"
#include "helios_sw_test/seed.hpp"
#include "helios_sw_test/synthetic_pairs.hpp"

using namespace helios::sw;

namespace {
constexpr double kPi = std::numbers::pi;
// A segmented dot centred on p (bounding box and centroid agree, as for a disc).
std::optional<color::Component> dot(Point2 p, int64_t mass = 50) {
    color::Component c;
    c.box_x = c.centroid_x = p.x;
    c.box_y = c.centroid_y = p.y;
    c.mass = mass;
    return c;
}
}  // namespace

TEST(Target, StaticTargetIsTheReference) {
    TargetTracker t;
    TargetEstimate e;
    for (int k = 0; k < 10; ++k) e = t.step(dot({300, 200}), dot({340, 230}));
    ASSERT_TRUE(e.valid);
    EXPECT_NEAR(e.heading, 0, 1e-12);
    EXPECT_NEAR(e.scale, 1, 1e-12);
    EXPECT_NEAR(e.position.x, 320, 1e-9);
    EXPECT_NEAR(e.position.y, 215, 1e-9);
}

TEST(Target, NotValidUntilBothDotsAreSeen) {
    TargetTracker t;
    EXPECT_FALSE(t.step(dot({300, 200}), std::nullopt).valid);
    EXPECT_FALSE(t.step(dot({300, 200}), dot({1, 1}, 0)).valid);  // mass 0: the thesis's "zero"
    EXPECT_FALSE(t.reference());
    EXPECT_TRUE(t.step(dot({300, 200}), dot({340, 200})).valid);
    EXPECT_TRUE(t.reference());
}

// min_mass is the lightest component that counts as found: one of exactly min_mass is a dot, one
// a pixel lighter is noise.
TEST(Target, ComponentOfExactlyTheMinimumMassIsADot) {
    TargetConfig cfg;
    cfg.min_mass = 20;
    TargetTracker light(cfg), exact(cfg);
    EXPECT_FALSE(light.step(dot({300, 200}), dot({340, 200}, 19)).valid);
    EXPECT_TRUE(exact.step(dot({300, 200}), dot({340, 200}, 20)).valid);
}

TEST(Target, FollowsASlowTurnAndApproach) {
    // The target turns 90 degrees and grows 1.5x over 300 frames about its own midpoint.
    TargetTracker t;
    const Point2 mid{320, 240};
    const Point2 r0{300, 240}, c0{340, 240};
    TargetEstimate e;
    Similarity truth;
    const int frames = 300;
    for (int k = 0; k <= frames + 30; ++k) {
        const double f = std::min(k, frames) / double(frames);
        truth = Similarity::about(mid, f * kPi / 2, std::pow(1.5, f), 30 * f, -20 * f);
        e = t.step(dot(truth.apply(r0)), dot(truth.apply(c0)));
    }
    ASSERT_TRUE(e.valid);
    // Noise-free and deterministic: what is left is the filters' lag 30 frames after the
    // motion stops. Bounds = the residuals measured (in the comments) plus 25%.
    EXPECT_NEAR(e.heading, kPi / 2, 3.1e-5);                  // -2.48e-5 rad
    EXPECT_NEAR(e.scale, 1.5, 1.2e-5);                        // -9.3e-6
    EXPECT_NEAR(e.position.x, 350, 5.9e-4);                   // -4.7e-4 px
    EXPECT_NEAR(e.position.y, 220, 3.9e-4);                   // +3.1e-4 px
    EXPECT_NEAR(e.reference_to_current.tx, truth.tx, 0.018);  // -0.0146 px
}

TEST(Target, UndistortsCentresBeforeFiltering) {
    TargetConfig cfg;
    const auto lens = QuadraticRadialModel::centred(640, 480, 5e-4, 1.0, 0.0);
    cfg.undistort = [lens](Point2 p) {
        return lens.undistort(p);
    };
    TargetTracker t(cfg);
    TargetEstimate e;
    for (int k = 0; k < 5; ++k) e = t.step(dot({420, 240}), dot({520, 240}));
    // r = 100 -> 105, r = 200 -> 220.
    EXPECT_NEAR(e.dots[0].position.x, 425, 1e-9);
    EXPECT_NEAR(e.dots[1].position.x, 540, 1e-9);
}

TEST(Target, ResetReferenceTakesTheNextGoodFrame) {
    TargetTracker t;
    for (int k = 0; k < 5; ++k) t.step(dot({300, 200}), dot({340, 200}));
    t.reset_reference();
    const auto e = t.step(dot({300, 200}), dot({340, 200}));
    ASSERT_TRUE(e.valid);
    ASSERT_TRUE(t.reference());
    EXPECT_NEAR((*t.reference())[1].x, 340, 1e-9);
}

TEST(Hover, AccumulatesPastAFullTurn) {
    // The thesis's rotation test: 636 degrees in total.
    HoverAccumulator acc;
    const Point2 c{320, 240};
    const double step = 636.0 / 120 * kPi / 180;
    for (int k = 0; k < 120; ++k) acc.push(Similarity::about(c, step, 1.0));
    EXPECT_NEAR(acc.last().rotation * 180 / kPi, 636.0, 1e-9);
    EXPECT_NEAR(acc.last().path_rotation * 180 / kPi, 636.0, 1e-9);
    EXPECT_NEAR(acc.last().cumulative.theta * 180 / kPi, 636.0, 1e-9);
    // The cumulative map still keeps the centre fixed.
    EXPECT_NEAR(distance(acc.last().cumulative.apply(c), c), 0, 1e-9);
    EXPECT_EQ(acc.curves().size(), 120u);
}

TEST(Hover, BackAndForthHasZeroNetAndFullPath) {
    // The thesis's translation test: back and forth twice, 225 px in total.
    HoverAccumulator acc;
    const double leg = 225.0 / 4;
    for (int l = 0; l < 4; ++l)
        for (int k = 0; k < 25; ++k) acc.push(Similarity{0, 1, (l % 2 ? -leg : leg) / 25, 0});
    EXPECT_NEAR(acc.last().tx, 0, 1e-9);
    EXPECT_NEAR(acc.last().path_translation, 225, 1e-9);
    // Scale: toward, away, toward (thesis: a total change of 4.08).
    HoverAccumulator s;
    for (double f : {1.5, 1.0 / 1.5, 1.5}) s.push(Similarity{0, f, 0, 0});
    EXPECT_NEAR(s.last().scale, 1.5, 1e-12);
    EXPECT_NEAR(s.last().path_scale, 0.5 + 1.0 / 3 + 0.5, 1e-12);
}

TEST(Hover, MissingFramesAreIdentityAndFlagged) {
    HoverAccumulator acc;
    acc.push(Similarity{0.1, 1, 0, 0});
    acc.push(std::nullopt);
    EXPECT_FALSE(acc.last().measured);
    EXPECT_NEAR(acc.last().rotation, 0.1, 1e-12);
}

TEST(Hover, EstimatorTracksASequenceOfNoisyPairs) {
    std::mt19937_64 rng(helios_sw_test::seed(50));
    HoverEstimator h;
    helios_sw_test::PairScenario sc;
    sc.outlier_ratio = 0.3;
    sc.quantise = true;
    Similarity truth_cum;
    for (int k = 0; k < 60; ++k) {
        const Similarity step = Similarity::about({320, 240}, 0.05, 1.005, 1.0, -0.5);
        truth_cum = step.compose(truth_cum);
        const auto set = helios_sw_test::make_pairs(sc, step, rng);
        EXPECT_TRUE(h.push(set.pairs).measured);
    }
    const auto& last = h.accumulator().last();
    std::printf(
        "[ MEASURED ] 60 frames, 30 %% outliers, integer pairs: accumulated rotation %.3f "
        "deg (truth %.3f), scale %.4f (truth %.4f)\n",
        last.rotation * 180 / kPi, truth_cum.theta * 180 / kPi, last.scale, truth_cum.scale);
    // Per-frame errors add up as a random walk: about 0.12 deg and 0.25 % of scale (1 sigma)
    // after 60 frames; the bounds are some 5 sigma, because HELIOS_SEED may be any seed.
    // Measured over HELIOS_SEED = 1..100: RMS 0.137 deg and 0.233 %, worst 0.283 deg and 0.645 %.
    EXPECT_NEAR(last.rotation, truth_cum.theta, 0.01);
    EXPECT_NEAR(last.scale / truth_cum.scale, 1.0, 0.0125);
}

TEST(Setpoints, SignsAndUnitsFollowTheDocumentedConventions) {
    const Point2 c{320, 240};
    SetpointGains g;
    g.roll_per_px = 0.001;
    g.pitch_per_px = 0.002;
    // The scene point under the camera now appears 50 px right and 20 px below the centre.
    const auto sp = compute_setpoint(Similarity{0, 1, 50, 20}, c, c, g);
    ASSERT_TRUE(sp.valid);
    EXPECT_NEAR(sp.roll, 0.05, 1e-12);   // roll right
    EXPECT_NEAR(sp.pitch, 0.04, 1e-12);  // nose up: back
    EXPECT_NEAR(sp.yaw, 0, 1e-12);
    EXPECT_NEAR(sp.altitude_estimate_m, g.reference_altitude_m, 1e-12);
    // Picture turned clockwise by 0.1 rad, target twice as large (half the altitude).
    const auto sp2 = compute_setpoint(Similarity::about(c, 0.1, 2.0), c, c, g);
    EXPECT_NEAR(sp2.yaw, 0.1, 1e-12);
    EXPECT_NEAR(sp2.altitude_estimate_m, g.reference_altitude_m / 2, 1e-12);
    EXPECT_NEAR(sp2.altitude_m, g.hold_altitude_m, 1e-12);  // gain 1: command the hold altitude
    EXPECT_NEAR(sp2.roll, 0, 1e-9);
}

TEST(Setpoints, SaturatesAndHandlesNoEstimate) {
    const Point2 c{320, 240};
    SetpointGains g;
    const auto sp = compute_setpoint(Similarity{3.0, 1, 1e4, -1e4}, c, c, g);
    EXPECT_DOUBLE_EQ(sp.roll, g.max_tilt);
    EXPECT_DOUBLE_EQ(sp.pitch, -g.max_tilt);
    EXPECT_DOUBLE_EQ(sp.yaw, g.max_yaw_step);
    const auto none = compute_setpoint(std::nullopt, c, c, g);
    EXPECT_FALSE(none.valid);
    EXPECT_EQ(none.roll, 0.0);
    EXPECT_EQ(none.pitch, 0.0);
    EXPECT_EQ(none.altitude_m, g.hold_altitude_m);
}
