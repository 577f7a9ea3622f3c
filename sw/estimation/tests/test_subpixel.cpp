// SPDX-License-Identifier: Apache-2.0
// Sub-pixel parabola: exact on quadratic SSD surfaces, flags missing neighbours, helps on images.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "helios/sw/estimation/subpixel.hpp"
#include "helios_sw_test/seed.hpp"
#include "helios_sw_test/ssd_matcher.hpp"

using namespace helios::sw;
using helios::formats::tm::Pair;
using namespace helios::formats::tm;  // kNbr*

namespace {

// SSD(u, v) = a (u - u0)^2 + b (v - v0)^2 + c sampled at the minimum and its neighbours. With
// u0, v0 multiples of 1/8 and a, b multiples of 64, every sample is an exact integer.
Pair quadratic_surface(uint32_t x2, uint32_t y2, double u0, double v0, uint32_t a, uint32_t b,
                       uint32_t c, uint8_t valid = kNbrAll) {
    auto f = [&](double u, double v) {
        return static_cast<uint32_t>(a * (u - u0) * (u - u0) + b * (v - v0) * (v - v0) + c);
    };
    return Pair{100, 100, x2, y2, f(0, 0), {f(-1, 0), f(1, 0), f(0, -1), f(0, 1)}, valid};
}

}  // namespace

TEST(Subpixel, ParabolaVertexIsExactOnQuadratics) {
    for (int m = -4; m <= 4; ++m) {
        const double u0 = m / 8.0;
        for (uint32_t a : {64u, 640u, 64u * 1000u}) {
            const double L = a * (-1 - u0) * (-1 - u0), C = a * u0 * u0,
                         R = a * (1 - u0) * (1 - u0);
            EXPECT_DOUBLE_EQ(parabola_vertex(L + 7, C + 7, R + 7), u0) << "u0=" << u0 << " a=" << a;
        }
    }
}

TEST(Subpixel, RecoversBothAxesOfAQuadraticSurface) {
    for (int mu = -4; mu <= 4; ++mu)
        for (int mv = -4; mv <= 4; ++mv) {
            const double u0 = mu / 8.0, v0 = mv / 8.0;
            const auto p = quadratic_surface(50, 60, u0, v0, 128, 320, 1000);
            const SubpixelOffset o = subpixel_offset(p);
            EXPECT_TRUE(o.x_refined);
            EXPECT_TRUE(o.y_refined);
            EXPECT_DOUBLE_EQ(o.dx, u0);
            EXPECT_DOUBLE_EQ(o.dy, v0);
            const auto r = refine_subpixel(p);
            EXPECT_DOUBLE_EQ(r.x2, 50 + u0);
            EXPECT_DOUBLE_EQ(r.y2, 60 + v0);
            EXPECT_DOUBLE_EQ(r.x, 100);  // the earlier frame's feature is not touched
        }
}

TEST(Subpixel, MissingNeighbourLeavesThatAxisAndFlagsIt) {
    const double u0 = 0.25, v0 = -0.375;
    for (uint8_t missing : {kNbrLeft, kNbrRight, kNbrUp, kNbrDown}) {
        const auto p =
            quadratic_surface(10, 20, u0, v0, 64, 64, 5, static_cast<uint8_t>(kNbrAll & ~missing));
        const SubpixelOffset o = subpixel_offset(p);
        const bool horizontal = missing == kNbrLeft || missing == kNbrRight;
        EXPECT_EQ(o.x_refined, !horizontal);
        EXPECT_EQ(o.y_refined, horizontal);
        EXPECT_DOUBLE_EQ(o.dx, horizontal ? 0.0 : u0);
        EXPECT_DOUBLE_EQ(o.dy, horizontal ? v0 : 0.0);
    }
    const auto none = quadratic_surface(10, 20, u0, v0, 64, 64, 5, 0);
    const auto r = refine_subpixel(none);
    EXPECT_DOUBLE_EQ(r.x2, 10);
    EXPECT_DOUBLE_EQ(r.y2, 20);
}

TEST(Subpixel, FlatOrCorruptTriplesDoNotMoveThePoint) {
    EXPECT_DOUBLE_EQ(parabola_vertex(5, 5, 5), 0.0);     // flat
    EXPECT_DOUBLE_EQ(parabola_vertex(1, 5, 1), 0.0);     // a maximum, not a minimum
    EXPECT_DOUBLE_EQ(parabola_vertex(0, 5, 100), -0.5);  // centre not the minimum: clamped
}

TEST(Subpixel, ReducesMatchErrorOnATexturedImage) {
    // A real SSD surface from an 8x8 template on a smooth random texture, moved by a known
    // sub-pixel shift: the refined matches must be much closer to the truth than the integers.
    std::mt19937_64 rng(helios_sw_test::seed(7));
    const cv::Mat prev = helios_sw_test::random_texture(rng, 320, 240);
    std::uniform_real_distribution<double> frac(-0.5, 0.5);
    double err_int = 0, err_sub = 0;
    int n = 0;
    for (int trial = 0; trial < 4; ++trial) {
        const double dx = 3 + frac(rng), dy = -2 + frac(rng);
        cv::Mat cur;
        cv::warpAffine(prev, cur, cv::Matx23d(1, 0, dx, 0, 1, dy), prev.size(), cv::INTER_CUBIC,
                       cv::BORDER_REFLECT);
        for (const auto& p : helios_sw_test::match_frames(prev, cur, 60)) {
            const auto r = refine_subpixel(p);
            err_int += std::hypot(p.x2 - (p.x + dx), p.y2 - (p.y + dy));
            err_sub += std::hypot(r.x2 - (r.x + dx), r.y2 - (r.y + dy));
            ++n;
        }
    }
    ASSERT_GT(n, 100);
    err_int /= n;
    err_sub /= n;
    std::cout << "[ MEASURED ] mean match error: integer " << err_int << " px, sub-pixel "
              << err_sub << " px over " << n << " matches\n";
    // Measured 0.30 (default seed), at most 0.436 over HELIOS_SEED = 1..100: bound +15%.
    EXPECT_LT(err_sub, 0.5 * err_int);
}
