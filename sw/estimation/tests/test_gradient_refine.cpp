// SPDX-License-Identifier: Apache-2.0
// The default chain's parts beyond the thesis: gradient refinement on the pixels, minima on the
// edge of the valid windows left out, the search prediction registers, keyframes.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "helios/golden/tm.hpp"
#include "helios/sw/estimation/gradient_refine.hpp"
#include "helios/sw/estimation/hover.hpp"
#include "helios/sw/estimation/ransac.hpp"
#include "helios/sw/estimation/search_prediction.hpp"
#include "helios_sw_test/tm_records.hpp"

namespace sw = helios::sw;

namespace {

// A smooth texture as a function, so a moved image is sampled exactly (no interpolation in the
// test's data): a few oblique sinusoids of 5 to 15 px wavelength, 8-bit range.
double texture(double x, double y) {
    return 128.0 + 40.0 * std::sin(0.61 * x + 0.23 * y) + 30.0 * std::cos(0.17 * x - 0.52 * y) +
           25.0 * std::sin(0.43 * x + 0.91 * y + 1.0) + 10.0 * std::cos(1.1 * x + 0.3 * y);
}

// Frame f shows the texture; frame f+1 shows it moved by s (a texture point p appears at s(p)).
std::vector<uint8_t> render(int w, int h, const sw::Similarity& s) {
    const sw::Similarity back = s.inverse();
    std::vector<uint8_t> img(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const sw::Point2 p = back.apply({double(x), double(y)});
            img[static_cast<std::size_t>(y * w + x)] =
                static_cast<uint8_t>(std::lround(std::clamp(texture(p.x, p.y), 0.0, 255.0)));
        }
    return img;
}

}  // namespace

// Sub-pixel shifts on a 1/8-pixel grid: the refinement finds each to a few hundredths of a
// pixel wherever it starts within half a pixel, and the error does not lean towards whole
// pixels (pixel-locking would make the mean signed error follow the fractional part).
TEST(GradientRefine, RecoversSubpixelShiftsWithoutLocking) {
    const int w = 64, h = 64;
    const std::vector<uint8_t> a = render(w, h, {});
    const sw::GrayView va{a, w, h};
    double worst = 0.0, lean = 0.0;
    for (int k = 0; k < 8; ++k) {
        const double f = k / 8.0;
        const sw::Similarity s{0.0, 1.0, 3.0 + f, -2.0 + f / 2.0};
        const std::vector<uint8_t> b = render(w, h, s);
        const sw::ImagePair im{va, {b, w, h}};
        for (int y = 20; y <= 40; y += 10)
            for (int x = 20; x <= 40; x += 10) {
                const sw::Point2 truth = s.apply({double(x), double(y)});
                // Started at the nearest whole pixel, as the template matcher reports it.
                const auto q = sw::refine_match(im, {double(x), double(y)},
                                                {std::round(truth.x), std::round(truth.y)}, {});
                ASSERT_TRUE(q.has_value());
                const double ex = q->x - truth.x, ey = q->y - truth.y;
                worst = std::max(worst, std::hypot(ex, ey));
                // Locking pulls towards the integer: the sign of the error is against the
                // fraction's distance from the nearest integer.
                lean += ex * (f < 0.5 ? -1 : 1) * (f == 0.0 || f == 0.5 ? 0 : 1);
            }
    }
    std::cout << "[ MEASURED ] worst error " << worst << " px, lean " << lean / 54.0 << " px\n";
    EXPECT_LT(worst, 0.042);  // measured 0.0335 px (the 8-bit rounding of the test data), +25%
    EXPECT_LT(std::abs(lean / 54.0), 0.0078);  // measured -0.0062 px, +25%
}

// A turn and zoom of the window are undone by the warp: the same precision at 5 degrees and 4 %.
TEST(GradientRefine, WarpedWindows) {
    const int w = 96, h = 96;
    const sw::Similarity s =
        sw::Similarity::about({48, 48}, 5.0 * std::numbers::pi / 180.0, 1.04, 0.37, -0.61);
    const std::vector<uint8_t> a = render(w, h, {}), b = render(w, h, s);
    const sw::ImagePair im{{a, w, h}, {b, w, h}};
    for (int y = 30; y <= 66; y += 12)
        for (int x = 30; x <= 66; x += 12) {
            const sw::Point2 truth = s.apply({double(x), double(y)});
            const auto q = sw::refine_match(im, {double(x), double(y)},
                                            {std::round(truth.x), std::round(truth.y)}, s);
            ASSERT_TRUE(q.has_value());
            EXPECT_LT(std::hypot(q->x - truth.x, q->y - truth.y), 0.05) << x << ", " << y;
        }
}

// No answer rather than a wrong one: a flat window, a window off the image, a start more than
// max_shift from the minimum.
TEST(GradientRefine, RefusesFlatOffImageAndFarStarts) {
    const int w = 64, h = 64;
    const std::vector<uint8_t> flat(static_cast<std::size_t>(w * h), 77);
    EXPECT_FALSE(sw::refine_match({{flat, w, h}, {flat, w, h}}, {30, 30}, {30, 30}, {}));
    const std::vector<uint8_t> a = render(w, h, {});
    const sw::ImagePair im{{a, w, h}, {a, w, h}};
    EXPECT_FALSE(sw::refine_match(im, {2, 30}, {2, 30}, {}));
    EXPECT_FALSE(sw::refine_match(im, {30, 30}, {61, 30}, {}));
    const auto same = sw::refine_match(im, {30, 30}, {30.4, 29.7}, {});
    ASSERT_TRUE(same.has_value());
    EXPECT_NEAR(same->x, 30.0, 0.02);
    EXPECT_NEAR(same->y, 30.0, 0.02);
}

// The default chain on records: a minimum on the edge of its valid windows (a neighbour bit
// clear) never takes part, however many of them agree on a wrong motion; with the images the
// inliers end at the refined positions.
TEST(DefaultChain, EdgeMinimaAreLeftOutAndInliersRefined) {
    const int w = 160, h = 120;
    const sw::Similarity truth{0.0, 1.0, 2.25, -1.5};
    const std::vector<uint8_t> a = render(w, h, {}), b = render(w, h, truth);
    const sw::ImagePair im{{a, w, h}, {b, w, h}};
    std::vector<helios::formats::tm::Pair> recs;
    for (int y = 20; y < 100; y += 8)
        for (int x = 20; x < 140; x += 8) {
            recs.push_back(
                helios_sw_test::interior_record(x, y, truth.apply({double(x), double(y)})));
        }
    const std::size_t good = recs.size();
    // As many edge minima, all pulled 6 px left (a search area too short for the motion).
    for (std::size_t k = 0; k < good; ++k) {
        helios::formats::tm::Pair p = recs[k];
        p.x2 -= 6;
        p.nbr_valid = helios::formats::tm::kNbrAll & ~helios::formats::tm::kNbrLeft;
        recs.push_back(p);
    }
    sw::RansacConfig cfg;
    cfg.inlier_threshold = 1.0;
    const sw::RansacResult r = sw::estimate_similarity_ransac(recs, im, cfg);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.edge_rejected, good);
    EXPECT_EQ(r.points.size(), recs.size());
    for (std::size_t i : r.inliers) EXPECT_LT(i, good);
    EXPECT_GT(r.refined, good * 9 / 10);
    const sw::Point2 c{80, 60};
    const sw::Point2 e = r.estimate->apply(c), t = truth.apply(c);
    std::cout << "[ MEASURED ] centre error " << distance(e, t) << " px\n";
    EXPECT_LT(distance(e, t), 0.0088);  // measured 0.0071 px, +25%
    // Without the images: the parabola's positions (flat neighbours here, so the integers).
    const sw::RansacResult r2 = sw::estimate_similarity_ransac(recs, cfg);
    ASSERT_TRUE(r2.ok());
    EXPECT_EQ(r2.refined, 0u);
    EXPECT_GT(distance(r2.estimate->apply(c), t), 0.1);
    // The thesis's chain takes the edge minima in: the same records without the rule.
    cfg.reject_edge_minima = false;
    EXPECT_EQ(sw::estimate_similarity_ransac(recs, im, cfg).edge_rejected, 0u);
}

// The registers of a predicted step place each feature's search centre where the step moves it
// (the golden model's tm_offset, docs/tm.md section 1), to within the rounding of the offsets.
TEST(SearchPrediction, GoldenOffsetsFollowThePredictedMotion) {
    EXPECT_EQ(sw::search_prediction({}), sw::SearchPrediction{});
    const sw::Similarity s =
        sw::Similarity::about({319.5, 239.5}, 4.0 * std::numbers::pi / 180.0, 1.015, 3.2, -1.7);
    const sw::SearchPrediction p = sw::search_prediction(s);
    const helios::golden::TmConfig cfg{p.dx, p.dy, p.a, p.b};
    for (int y = 0; y < 480; y += 40)
        for (int x = 0; x < 640; x += 40) {
            const helios::golden::TmOffset o = helios::golden::tm_offset({x, y}, cfg);
            const sw::Point2 q = s.apply({double(x), double(y)});
            EXPECT_LE(std::abs(o.dx - (q.x - x)), 1.01) << x << ", " << y;
            EXPECT_LE(std::abs(o.dy - (q.y - y)), 1.01) << x << ", " << y;
        }
    // A wild estimate saturates instead of wrapping.
    const sw::SearchPrediction wild = sw::search_prediction({2.0, 3.0, 5000.0, -900.0});
    EXPECT_EQ(wild.dx, 1023);
    EXPECT_EQ(wild.dy, -512);
    EXPECT_GE(wild.a, -32768);
    EXPECT_LE(wild.a, 32767);
    EXPECT_EQ(sw::search_prediction({std::nan(""), 1.0, 0.0, 0.0}).b, 0);
}

namespace {

// The matcher's records of a frame pair moved by `step`: a grid of features, each matched at the
// whole pixel nearest its true position with flat neighbours (so the parabola adds nothing).
std::vector<helios::formats::tm::Pair> grid_records(int w, int h, const sw::Similarity& step) {
    std::vector<helios::formats::tm::Pair> recs;
    for (int y = 16; y < h - 16; y += 8)
        for (int x = 16; x < w - 16; x += 8) {
            const sw::Point2 q = step.apply({double(x), double(y)});
            if (q.x < 8 || q.y < 8 || q.x > w - 9 || q.y > h - 9) continue;
            recs.push_back(helios_sw_test::interior_record(x, y, q));
        }
    return recs;
}

}  // namespace

// Keyframes: every step measured against the kept frame, so the accumulated pose has the error
// of one comparison, not the sum of every frame's; renewed once the scene has turned too far;
// dropped when a frame pair has no estimate.
TEST(Keyframes, TheAccumulatedPoseDoesNotRandomWalk) {
    const int w = 160, h = 120;
    const sw::Point2 c{79.5, 59.5};
    const sw::Similarity step = sw::Similarity::about(c, 0.004, 1.002, 0.37, -0.29);
    sw::RansacConfig cfg;
    cfg.inlier_threshold = 1.0;
    sw::HoverEstimator with(cfg), without(cfg, {.enable = false});
    sw::Similarity truth = sw::Similarity::identity();
    std::vector<uint8_t> prev = render(w, h, truth);
    const int frames = 12;
    for (int k = 0; k < frames; ++k) {
        const std::vector<helios::formats::tm::Pair> recs = grid_records(w, h, step);
        truth = step.compose(truth);
        const std::vector<uint8_t> next = render(w, h, truth);
        const sw::ImagePair im{{prev, w, h}, {next, w, h}};
        ASSERT_TRUE(with.push(recs, im).measured);
        ASSERT_TRUE(without.push(recs, im).measured);
        // After the first pair every step is measured against frame 0.
        EXPECT_EQ(with.keyframe_age(), static_cast<std::size_t>(k + 1));
        if (k > 0) EXPECT_GT(with.keyframe_inliers(), recs.size() / 2);
        EXPECT_EQ(without.keyframe_age(), 0u);
        prev = next;
    }
    const auto end_error = [&](const sw::HoverEstimator& e) {
        return distance(e.accumulator().last().cumulative.apply(c), truth.apply(c));
    };
    std::cout << "[ MEASURED ] centre error after " << frames << " frames: keyframes "
              << end_error(with) << " px, frame to frame " << end_error(without) << " px\n";
    EXPECT_LT(end_error(with), 0.00025);  // measured 0.00020 px (0.090 without), +25 %
    EXPECT_LT(end_error(with), end_error(without));

    // A turn past max_rotation renews the keyframe: the pair's earlier frame becomes it.
    sw::HoverEstimator turning(cfg, {.max_rotation = 0.01});
    const sw::Similarity turn = sw::Similarity::about(c, 0.004, 1.0);
    truth = sw::Similarity::identity();
    prev = render(w, h, truth);
    std::vector<std::size_t> ages;
    for (int k = 0; k < 5; ++k) {
        const auto recs = grid_records(w, h, turn);
        truth = turn.compose(truth);
        const std::vector<uint8_t> next = render(w, h, truth);
        ASSERT_TRUE(turning.push(recs, {{prev, w, h}, {next, w, h}}).measured);
        ages.push_back(turning.keyframe_age());
        prev = next;
    }
    // 0.004 rad a frame: the keyframe is renewed once it is more than 0.01 rad behind.
    EXPECT_EQ(ages, (std::vector<std::size_t>{1, 2, 1, 2, 1}));
    // No estimate (no records): no keyframe, and the next pair starts a new one.
    EXPECT_FALSE(
        turning.push(std::vector<helios::formats::tm::Pair>{}, {{prev, w, h}, {prev, w, h}})
            .measured);
    EXPECT_EQ(turning.keyframe_age(), 0u);
}
