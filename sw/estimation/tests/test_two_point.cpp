// SPDX-License-Identifier: Apache-2.0
// The closed-form two-pair solution against known similarities, and its degenerate cases.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "helios/sw/estimation/two_point_similarity.hpp"
#include "helios_sw_test/seed.hpp"

using namespace helios::sw;

namespace {
PointPair through(const Similarity& s, Point2 p) {
    return pair_from_points(p, s.apply(p));
}
}  // namespace

TEST(TwoPoint, RecoversRandomSimilaritiesExactly) {
    std::mt19937_64 rng(helios_sw_test::seed(1));
    std::uniform_real_distribution<double> th(-std::numbers::pi, std::numbers::pi), sc(0.2, 5.0),
        t(-300, 300), xy(0, 640);
    for (int k = 0; k < 1000; ++k) {
        const Similarity truth{th(rng), sc(rng), t(rng), t(rng)};
        const Point2 a{xy(rng), xy(rng)}, b{xy(rng), xy(rng)};
        if (distance(a, b) < 1.0) continue;
        const auto sol = solve_two_point(through(truth, a), through(truth, b));
        ASSERT_TRUE(sol);
        const Similarity s = sol->forward();
        EXPECT_NEAR(std::remainder(s.theta - truth.theta, 2 * std::numbers::pi), 0, 1e-9);
        EXPECT_NEAR(s.scale, truth.scale, 1e-9 * truth.scale);
        EXPECT_NEAR(s.tx, truth.tx, 1e-7);
        EXPECT_NEAR(s.ty, truth.ty, 1e-7);
        // Eqs 4.9/4.10 describe eq 4.1's direction: the inverse's angle and scale.
        EXPECT_NEAR(std::remainder(sol->theta_thesis + truth.theta, 2 * std::numbers::pi), 0, 1e-9);
        EXPECT_NEAR(sol->s_thesis, 1.0 / truth.scale, 1e-9 / truth.scale);
        if (std::abs(sol->C) > 1e-3) {
            EXPECT_NEAR(sol->s_thesis, std::cos(sol->theta_thesis) / sol->C, 1e-9);
        }
    }
}

TEST(TwoPoint, DeterminantIsEquation48) {
    const auto p1 = pair_from_points({3, 4}, {10, 10}), p2 = pair_from_points({7, 1}, {20, 5});
    const auto sol = solve_two_point(p1, p2);
    ASSERT_TRUE(sol);
    EXPECT_DOUBLE_EQ(sol->det, 16.0 + 9.0);  // |(3,4) - (7,1)|^2
}

namespace {

// Eq 4.12 as printed, Ty = (-F x1 + E y1 + H x2 + G y2) / det, differs from the corrected
// form only in the sign of its x2 term, so its error is 2 H x2 / det = -2 F x2 / det: it does
// not vanish with Tx = 0, only where F = 0 (both earlier points on a line through the origin)
// or x2 = 0.
struct PrintedEq412 {
    double ty_printed, tx_printed, predicted_error;
};

PrintedEq412 printed_eq412(const PointPair& p1, const PointPair& p2) {
    const double xp1 = p1.x, yp1 = p1.y, xp2 = p2.x, yp2 = p2.y;
    const double x1 = p1.x2, y1 = p1.y2, x2 = p2.x2, y2 = p2.y2;
    const double det =
        xp1 * xp1 + yp1 * yp1 + xp2 * xp2 + yp2 * yp2 - 2 * yp1 * yp2 - 2 * xp1 * xp2;
    const double E = xp2 * xp2 + yp2 * yp2 - yp1 * yp2 - xp1 * xp2;
    const double F = yp2 * xp1 - yp1 * xp2;
    const double G = xp1 * xp1 + yp1 * yp1 - yp1 * yp2 - xp1 * xp2;
    const double H = yp1 * xp2 - yp2 * xp1;
    return {(-F * x1 + E * y1 + H * x2 + G * y2) / det, (E * x1 + F * y1 + G * x2 + H * y2) / det,
            -2 * F * x2 / det};
}

struct Eq412Case {
    const char* what;
    Similarity truth;
    Point2 a, b;
    double error_px;  // -2 F x2 / det worked out by hand, to 0.01 px
};

}  // namespace

TEST(TwoPoint, PrintedEq412IsWrongByMinus2FX2OverDet) {
    const Eq412Case cases[] = {
        {"Tx = 25", {0.2, 1.1, 25.0, -13.0}, {100, 50}, {30, 200}, -18.41},
        {"Tx = 0", {0.2, 1.1, 0.0, -13.0}, {100, 50}, {30, 200}, 15.35},
        // Two features 31.6 px apart near the right edge: F = -6000, det = 1000, x2 = 627.89.
        {"Tx = 0, far from the origin", {0.02, 1.01, 0.0, 3.0}, {600, 400}, {630, 410}, 7534.70},
    };
    for (const Eq412Case& c : cases) {
        SCOPED_TRACE(c.what);
        const auto p1 = through(c.truth, c.a), p2 = through(c.truth, c.b);
        const PrintedEq412 printed = printed_eq412(p1, p2);
        const double error = printed.ty_printed - c.truth.ty;
        EXPECT_NEAR(error, printed.predicted_error, 1e-9 * (1 + std::abs(error)));
        EXPECT_NEAR(error, c.error_px, 0.01);
        EXPECT_NEAR(solve_two_point(p1, p2)->Ty, c.truth.ty, 1e-9);
        // Eq 4.11 as printed is right.
        EXPECT_NEAR(printed.tx_printed, c.truth.tx, 1e-9);
    }
}

TEST(TwoPoint, PrintedEq412IsRightOnlyWhereFOrX2IsZero) {
    // F = 0: (600, 400) and (630, 420) lie on a line through the origin.
    const Similarity truth{0.02, 1.01, 0.0, 3.0};
    const PrintedEq412 f0 = printed_eq412(through(truth, {600, 400}), through(truth, {630, 420}));
    EXPECT_NEAR(f0.ty_printed, truth.ty, 1e-9);
    EXPECT_EQ(f0.predicted_error, 0.0);
    // x2 = 0: the second point lands on column 0 of the later frame.
    const Similarity shift{0.0, 1.0, -30.0, 3.0};
    const PrintedEq412 x0 = printed_eq412(through(shift, {100, 50}), through(shift, {30, 200}));
    EXPECT_NEAR(x0.ty_printed, shift.ty, 1e-9);
}

TEST(TwoPoint, CoincidentEarlierPointsGiveNoSolution) {
    // det(A) = 0: the thesis would divide by zero.
    EXPECT_FALSE(
        solve_two_point(pair_from_points({5, 5}, {1, 1}), pair_from_points({5, 5}, {9, 9})));
    // Identical pairs.
    const auto p = pair_from_points({5, 5}, {6, 6});
    EXPECT_FALSE(solve_two_point(p, p));
}

TEST(TwoPoint, CoincidentLaterPointsGiveNoSolution) {
    // Scale 0 would have no inverse.
    EXPECT_FALSE(
        solve_two_point(pair_from_points({0, 0}, {5, 5}), pair_from_points({10, 0}, {5, 5})));
}

TEST(TwoPoint, MinimumSeparationIsHonoured) {
    const auto p1 = pair_from_points({0, 0}, {0, 0}), p2 = pair_from_points({1.5, 0}, {1.5, 0});
    EXPECT_TRUE(solve_two_point(p1, p2, 1.0));
    EXPECT_FALSE(solve_two_point(p1, p2, 2.0));
}

TEST(TwoPoint, HalfTurnIsNotFoldedByArctan) {
    // arctan(D/C) alone would report 0 and scale -1 for a half turn.
    const Similarity truth{std::numbers::pi, 1.0, 0, 0};
    const auto s = similarity_from_two_pairs(through(truth, {10, 0}), through(truth, {0, 10}));
    ASSERT_TRUE(s);
    EXPECT_NEAR(std::abs(s->theta), std::numbers::pi, 1e-12);
    EXPECT_NEAR(s->scale, 1.0, 1e-12);
}
