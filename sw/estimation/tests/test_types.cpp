// SPDX-License-Identifier: Apache-2.0
// Similarity algebra: apply, compose, inverse, about.
#include <gtest/gtest.h>

#include <numbers>

#include "helios/sw/estimation/types.hpp"

using namespace helios::sw;

namespace {
void expect_near(Point2 a, Point2 b, double tol = 1e-9) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
}
}  // namespace

TEST(Similarity, ApplyMatchesEquation41Form) {
    const Similarity s{std::numbers::pi / 2, 2.0, 10.0, -5.0};
    // R(90 deg) (1, 0) = (0, 1); times 2; plus t.
    expect_near(s.apply({1, 0}), {10, -3});
    expect_near(Similarity::identity().apply({3, 4}), {3, 4});
}

TEST(Similarity, ComposeAppliesRightOperandFirst) {
    const Similarity a{0.3, 1.2, 4, -2}, b{-1.1, 0.7, -30, 12};
    const Point2 p{17, -23};
    expect_near(a.compose(b).apply(p), a.apply(b.apply(p)));
    // Angles add without wrapping, so accumulated turns survive.
    const Similarity turn{3.0, 1.0, 0, 0};
    EXPECT_DOUBLE_EQ(turn.compose(turn).compose(turn).theta, 9.0);
}

TEST(Similarity, InverseUndoes) {
    const Similarity s{0.8, 1.7, 100, -40};
    const Point2 p{12, 345};
    expect_near(s.inverse().apply(s.apply(p)), p);
    expect_near(s.apply(s.inverse().apply(p)), p);
    const Similarity id = s.compose(s.inverse());
    EXPECT_NEAR(id.theta, 0, 1e-12);
    EXPECT_NEAR(id.scale, 1, 1e-12);
    EXPECT_NEAR(id.tx, 0, 1e-9);
    EXPECT_NEAR(id.ty, 0, 1e-9);
}

TEST(Similarity, AboutKeepsTheCentreFixed) {
    const Point2 c{320, 240};
    const Similarity s = Similarity::about(c, 0.4, 1.3);
    expect_near(s.apply(c), c);
    const Similarity m = Similarity::about(c, 0.4, 1.3, 5, -7);
    expect_near(m.apply(c), {325, 233});
}

TEST(PointPair, FromAndToAreTheTwoPoints) {
    const PointPair p = pair_from_points({1.5, 2}, {3, 4.25});
    EXPECT_EQ(p.from(), (Point2{1.5, 2}));
    EXPECT_EQ(p.to(), (Point2{3, 4.25}));
}
