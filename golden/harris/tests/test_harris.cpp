// SPDX-License-Identifier: Apache-2.0
// The Harris golden model against values computed by hand from docs/harris.md section 1,
// the widths of section 1, section 1.6 (threshold, NMS), the words of section 2 and the
// symmetries of section 1.2 (transpose, half turn, both mirrors).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/golden/harris.hpp"

namespace hg = helios::golden;

namespace {

// 7x7, 200 where x >= 3 and y >= 3, else 0: a corner at (3,3), symmetric under transpose.
cv::Mat corner7x7() {
    cv::Mat m(7, 7, CV_8UC1, cv::Scalar(0));
    m(cv::Rect(3, 3, 4, 4)).setTo(200);
    return m;
}

// 8x7, two bright pixels (3,3) and (4,3): symmetric under a 180-degree rotation, which maps
// dx[k] -> -dx[-k], dy[k] -> -dy[-k], so pxy and every intermediate (gxy included) is
// symmetric and strength(3,3) == strength(4,3) exactly. A tied, adjacent pair of maxima.
cv::Mat pair8x7() {
    cv::Mat m(7, 8, CV_8UC1, cv::Scalar(0));
    m.at<uint8_t>(3, 3) = 255;
    m.at<uint8_t>(3, 4) = 255;
    return m;
}

std::vector<hg::Feature> decode(const std::vector<uint32_t>& words) {
    std::vector<hg::Feature> out;
    for (uint32_t w : words) out.push_back(helios::formats::harris::unpack(w));
    return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Hand-computed values.
// ---------------------------------------------------------------------------------------

TEST(HarrisHand, CornerIntermediatesAtTheCorner) {
    const hg::HarrisPlanes p = hg::harris_planes(corner7x7());
    // Pixel (3,3). dx[k] = I(4,3+k) - I(2,3+k) = {0, 200, 200}; dy[k] = I(3+k,2) - I(3+k,4) =
    // {0, -200, -200}. 200^2 >> 4 = 2500 exactly.
    // pxy = (dx[-1] + dx[1]) * (dy[-1] + dy[1]) + 2 * dx[0] * dy[0]
    //     = (0 + 200) * (0 - 200) + 2 * 200 * (-200) = -40000 - 80000 = -120000,
    // gxy = -120000 / 32 = -3750 exactly (no rounding, so floor and truncation agree here).
    EXPECT_EQ(p.gxx[p.index(3, 3)], 2 * 2500);
    EXPECT_EQ(p.gyy[p.index(3, 3)], 2 * 2500);
    EXPECT_EQ(p.gxy[p.index(3, 3)], -3750);
    EXPECT_EQ(-120000 / 32, -3750);
    // gxx(x,y) = 2500 * #{k : y+k >= 3} for x in {2,3}, 0 for x >= 4:
    // y = 2 -> 2500, y = 3 -> 5000, y >= 4 -> 7500.
    EXPECT_EQ(p.gxx[p.index(2, 2)], 2500);
    EXPECT_EQ(p.gxx[p.index(2, 4)], 7500);
    EXPECT_EQ(p.gxx[p.index(4, 4)], 0);
    // Window (2..4, 2..4): columns 2 and 3 contribute 2500 + 5000 + 7500 each.
    const int64_t sxx = 2 * (2500 + 5000 + 7500);
    EXPECT_EQ(sxx, 30000);
    EXPECT_EQ(p.sxx[p.index(3, 3)], sxx);
    EXPECT_EQ(p.syy[p.index(3, 3)], sxx);  // transpose symmetry
    // gxy is non-zero only for x, y in {2,3}, where dx[k] = 200 [k >= 3-y] and
    // dy[k] = -200 [k >= 3-x]. At (2,2), (3,2) and (2,3) dx[0] * dy[0] = 0 and
    // dx[1] = 200, dy[1] = -200, dx[-1] = dy[-1] = 0: pxy = -40000, gxy = -1250 exactly;
    // at (3,3) gxy = -3750 (above).
    EXPECT_EQ(p.gxy[p.index(2, 2)], -1250);
    EXPECT_EQ(p.gxy[p.index(3, 2)], -1250);
    EXPECT_EQ(p.gxy[p.index(2, 3)], -1250);
    EXPECT_EQ(p.gxy[p.index(4, 3)], 0);
    const int64_t sxy = 3 * -1250 + -3750;
    EXPECT_EQ(sxy, -7500);
    EXPECT_EQ(p.sxy[p.index(3, 3)], sxy);
    // a = 30000 >> 5 = 937 (937.5 rounded down), c = -7500 / 32 = -234.375 rounded toward
    // zero = -234 (a floor would give -235).
    EXPECT_EQ(p.a[p.index(3, 3)], 937);
    EXPECT_EQ(p.b[p.index(3, 3)], 937);
    EXPECT_EQ(p.c[p.index(3, 3)], -234);
    EXPECT_EQ(-7500 / 32, -234);
    const int64_t det = 937 * 937 - 234 * 234;  // 877969 - 54756
    EXPECT_EQ(det, 823213);
    EXPECT_EQ(p.det[p.index(3, 3)], det);
    EXPECT_EQ(p.tr[p.index(3, 3)], 1874);
    const int64_t k_tr2 = (41 * 1874 * 1874) >> 10;  // 143986916 / 1024 = 140612.2
    EXPECT_EQ(k_tr2, 140612);
    EXPECT_EQ(p.r[p.index(3, 3)], det - k_tr2);  // 682601
    EXPECT_EQ(p.r[p.index(3, 3)], 682601);
    EXPECT_EQ(p.strength[p.index(3, 3)], 682601 >> 11);  // 333 (682601 = 333 * 2048 + 617)
    EXPECT_EQ(p.strength[p.index(3, 3)], 333);
}

TEST(HarrisHand, CornerOtherPixels) {
    const hg::HarrisPlanes p = hg::harris_planes(corner7x7());
    // (2,2): window (1..3, 1..3). Sxx = 2 * (0 + 2500 + 5000) = 15000, Syy the same,
    // Sxy = all four gxy = -7500. a = b = 468, c = trunc(-234.375) = -234,
    // det = 219024 - 54756 = 164268, tr = 936, (41*936^2) >> 10 = 35078, R = 129190,
    // strength = 63 (63 * 2048 = 129024; with a floor, c = -235 and the strength was 62).
    EXPECT_EQ(p.sxx[p.index(2, 2)], 15000u);
    EXPECT_EQ(p.sxy[p.index(2, 2)], -7500);
    EXPECT_EQ(p.c[p.index(2, 2)], -234);
    EXPECT_EQ(p.det[p.index(2, 2)], 164268);
    EXPECT_EQ(p.r[p.index(2, 2)], 164268 - 35078);
    EXPECT_EQ(p.strength[p.index(2, 2)], 63);
    // (4,4): window (3..5, 3..5). Sxx = 5000 + 7500 + 7500 = 20000 (column 3 only),
    // Sxy = gxy(3,3) = -3750, c = trunc(-117.1875) = -117, a = b = 625,
    // det = 390625 - 13689 = 376936, (41*1250^2) >> 10 = 62561, R = 314375,
    // strength = 153 (153 * 2048 = 313344).
    EXPECT_EQ(p.sxy[p.index(4, 4)], -3750);
    EXPECT_EQ(p.c[p.index(4, 4)], -117);
    EXPECT_EQ(p.det[p.index(4, 4)], 376936);
    EXPECT_EQ(p.r[p.index(4, 4)], 376936 - 62561);
    EXPECT_EQ(p.strength[p.index(4, 4)], 153);
    // (4,2): Sxx = 0 + 2500 + 5000 = 7500 (column 3, rows 1..3); Syy = rows 2 and 3 of
    // gyy at x = 3, 4, 5 = 2 * (5000 + 7500 + 7500) = 40000; Sxy = gxy(3,2) + gxy(3,3) =
    // -1250 - 3750 = -5000. a = 234, b = 1250, c = trunc(-156.25) = -156,
    // det = 292500 - 24336 = 268164, tr = 1484, (41*1484^2) >> 10 = 88176, R = 179988,
    // strength = 87 (87 * 2048 = 178176).
    EXPECT_EQ(p.a[p.index(4, 2)], 234);
    EXPECT_EQ(p.b[p.index(4, 2)], 1250);
    EXPECT_EQ(p.sxy[p.index(4, 2)], -5000);
    EXPECT_EQ(p.c[p.index(4, 2)], -156);
    EXPECT_EQ(p.det[p.index(4, 2)], 268164);
    EXPECT_EQ(p.r[p.index(4, 2)], 268164 - 88176);
    EXPECT_EQ(p.strength[p.index(4, 2)], 87);
    EXPECT_EQ(p.strength[p.index(2, 4)], 87);  // transpose symmetry is exact
    // (3,2): window (2..4, 1..3). Sxx = 15000, Syy = 2 * (2500 + 5000 + 7500) = 30000,
    // Sxy = all four gxy = -7500. a = 468, b = 937, c = -234, det = 438516 - 54756 = 383760,
    // tr = 1405, (41*1405^2) >> 10 = 79038, R = 304722, strength = 148 (148 * 2048 = 303104).
    EXPECT_EQ(p.r[p.index(3, 2)], 383760 - 79038);
    EXPECT_EQ(p.strength[p.index(3, 2)], 148);
    // (4,3): window (3..5, 2..4). Sxx = 2500 + 5000 + 7500 = 15000, Syy = 40000,
    // Sxy = -5000. a = 468, b = 1250, c = -156, det = 585000 - 24336 = 560664, tr = 1718,
    // (41*1718^2) >> 10 = 118176, R = 442488, strength = 216 (216 * 2048 = 442368; with a
    // floor, c = -157, R = 442175 and the strength was 215).
    EXPECT_EQ(p.r[p.index(4, 3)], 560664 - 118176);
    EXPECT_EQ(p.strength[p.index(4, 3)], 216);
    EXPECT_EQ(p.strength[p.index(3, 4)], 216);  // transpose

    // The whole strength raster (the 3x3 interior from an independent script; border 0).
    const std::vector<uint16_t> interior = {63, 148, 87, 148, 333, 216, 87, 216, 153};
    for (int y = 0; y < 7; ++y) {
        for (int x = 0; x < 7; ++x) {
            const bool in = x >= 2 && x <= 4 && y >= 2 && y <= 4;
            const uint16_t want = in ? interior[(y - 2) * 3 + (x - 2)] : 0;
            EXPECT_EQ(p.strength[p.index(x, y)], want) << "at (" << x << "," << y << ")";
        }
    }
}

TEST(HarrisHand, BorderIsZeroAndPlanesUndefinedOutsideTheirDomain) {
    // Random image: the 2-pixel frame has strength 0, the 1-pixel frame has no gradients.
    cv::Mat img(23, 61, CV_8UC1);
    cv::randu(img, 0, 256);
    const hg::HarrisPlanes p = hg::harris_planes(img);
    int nonzero_interior = 0;
    for (int y = 0; y < img.rows; ++y) {
        for (int x = 0; x < img.cols; ++x) {
            const size_t i = p.index(x, y);
            if (x < 2 || x > img.cols - 3 || y < 2 || y > img.rows - 3) {
                EXPECT_EQ(p.strength[i], 0) << x << "," << y;
                EXPECT_EQ(p.r[i], 0);
            } else {
                nonzero_interior += p.strength[i] != 0;
            }
            if (x < 1 || x > img.cols - 2 || y < 1 || y > img.rows - 2) {
                EXPECT_EQ(p.gxx[i], 0);
                EXPECT_EQ(p.gxy[i], 0);
            }
        }
    }
    EXPECT_GT(nonzero_interior, 0);
}

// ---------------------------------------------------------------------------------------
// Section 1.6 and section 2.
// ---------------------------------------------------------------------------------------

TEST(HarrisFeatures, NoThresholdNoNmsListsEveryNonZeroStrengthInRasterOrder) {
    const hg::HarrisFrame f = hg::harris(corner7x7(), {7, 7});
    const std::vector<hg::Feature> want = {{63, 2, 2},  {148, 3, 2}, {87, 4, 2},
                                           {148, 2, 3}, {333, 3, 3}, {216, 4, 3},
                                           {87, 2, 4},  {216, 3, 4}, {153, 4, 4}};
    EXPECT_EQ(decode(f.features), want);
    EXPECT_EQ(f.eof_marker(), 9u);
    EXPECT_EQ(f.strength.size(), 49u);
}

TEST(HarrisFeatures, ThresholdIsStrictlyGreater) {
    // Strengths of pair8x7 (x = 2..5): row 2: 71 196 196 71, row 3: 238 594 594 238,
    // row 4: 71 196 196 71. gxy is exactly odd under the left-right mirror: at (2,2)
    // dx = {0, 0, 255}, dy = {0, 0, -255}, pxy = (0 + 255) * (0 - 255) = -65025,
    // gxy = trunc(-2032.03) = -2032 (a floor would give -2033); at its mirror image (5,2)
    // pxy = +65025, gxy = 2032. The strengths are the same as with a floor: at (3,2)
    // Sxy = -2032, c = trunc(-63.5) = -63 (floor: Sxy = -2034, c = -64), a = 762, b = 635,
    // det = 483870 - 3969 = 479901, tr = 1397, (41*1397^2) >> 10 = 78140, R = 401761,
    // strength = 196 (196 * 2048 = 401408).
    const cv::Mat img = pair8x7();
    const hg::HarrisPlanes p = hg::harris_planes(img);
    EXPECT_EQ(p.gxy[p.index(2, 2)], -2032);
    EXPECT_EQ(p.gxy[p.index(5, 2)], 2032);
    EXPECT_EQ(p.sxy[p.index(3, 2)], -2032);
    EXPECT_EQ(p.sxy[p.index(4, 2)], 2032);
    EXPECT_EQ(p.c[p.index(3, 2)], -63);
    EXPECT_EQ(p.c[p.index(4, 2)], 63);
    EXPECT_EQ(p.r[p.index(3, 2)], 401761);
    EXPECT_EQ(p.r[p.index(4, 2)], 401761);
    EXPECT_EQ(hg::harris(img, {8, 7, 0, false}).eof_marker(), 12u);
    const hg::HarrisFrame f = hg::harris(img, {8, 7, 196, false});
    const std::vector<hg::Feature> want = {{238, 2, 3}, {594, 3, 3}, {594, 4, 3}, {238, 5, 3}};
    EXPECT_EQ(decode(f.features), want);  // 196 itself is not > 196
    EXPECT_EQ(f.eof_marker(), 4u);
    EXPECT_EQ(hg::harris(img, {8, 7, 593, false}).eof_marker(), 2u);
    EXPECT_EQ(hg::harris(img, {8, 7, 594, false}).eof_marker(), 0u);
    EXPECT_EQ(hg::harris(img, {8, 7, 8191, false}).eof_marker(), 0u);
}

TEST(HarrisFeatures, NmsKeepsTheFirstOfAnEqualPair) {
    const hg::HarrisFrame f = hg::harris(pair8x7(), {8, 7, 0, true});
    ASSERT_EQ(f.strength[3 * 8 + 3], f.strength[3 * 8 + 4]);  // the exact tie
    const std::vector<hg::Feature> want = {{594, 3, 3}};
    EXPECT_EQ(decode(f.features), want);
    EXPECT_EQ(f.eof_marker(), 1u);
    // Threshold and NMS together: with threshold 594 nothing is left.
    EXPECT_EQ(hg::harris(pair8x7(), {8, 7, 594, true}).eof_marker(), 0u);
    EXPECT_EQ(hg::harris(pair8x7(), {8, 7, 593, true}).eof_marker(), 1u);
    // The corner: a single maximum.
    const hg::HarrisFrame c = hg::harris(corner7x7(), {7, 7, 0, true});
    EXPECT_EQ(decode(c.features), (std::vector<hg::Feature>{{333, 3, 3}}));
}

TEST(HarrisFeatures, NmsTieBreakInEveryDirection) {
    // A 12x12 strength raster with hand-placed groups (border frame 0).
    const int W = 12, H = 12;
    auto run = [&](std::vector<std::pair<cv::Point, uint16_t>> pts) {
        std::vector<uint16_t> s(W * H, 0);
        for (auto& [p, v] : pts) s[p.y * W + p.x] = v;
        return decode(hg::select_features(s, {W, H, 0, true}));
    };
    using F = std::vector<hg::Feature>;
    // Horizontal pair: the left one (first in raster order).
    EXPECT_EQ(run({{{4, 4}, 9}, {{5, 4}, 9}}), (F{{9, 4, 4}}));
    // Vertical pair: the upper one.
    EXPECT_EQ(run({{{4, 4}, 9}, {{4, 5}, 9}}), (F{{9, 4, 4}}));
    // Diagonal pairs: the upper one, in both directions.
    EXPECT_EQ(run({{{4, 4}, 9}, {{5, 5}, 9}}), (F{{9, 4, 4}}));
    EXPECT_EQ(run({{{5, 4}, 9}, {{4, 5}, 9}}), (F{{9, 5, 4}}));
    // A 2x2 plateau and a run of three: exactly one each.
    EXPECT_EQ(run({{{4, 4}, 3}, {{5, 4}, 3}, {{4, 5}, 3}, {{5, 5}, 3}}), (F{{3, 4, 4}}));
    EXPECT_EQ(run({{{3, 7}, 5}, {{4, 7}, 5}, {{5, 7}, 5}}), (F{{5, 3, 7}}));
    // A strictly greater neighbour suppresses; non-neighbours (distance 2) do not.
    EXPECT_EQ(run({{{4, 4}, 9}, {{5, 5}, 10}}), (F{{10, 5, 5}}));
    EXPECT_EQ(run({{{4, 4}, 9}, {{6, 4}, 9}}), (F{{9, 4, 4}, {9, 6, 4}}));
    // Threshold and NMS together: the 9 is suppressed whatever the threshold, the 10 survives
    // as long as it passes the threshold.
    {
        std::vector<uint16_t> s(W * H, 0);
        s[4 * W + 4] = 9;
        s[4 * W + 5] = 10;
        EXPECT_EQ(decode(hg::select_features(s, {W, H, 8, true})), (F{{10, 5, 4}}));
        EXPECT_TRUE(hg::select_features(s, {W, H, 10, true}).empty());
    }
    // Values on the 2-pixel frame never become features, but they do suppress.
    {
        std::vector<uint16_t> s(W * H, 0);
        s[1 * W + 2] = 50;  // (2,1): frame
        s[2 * W + 2] = 40;  // (2,2): interior, up-neighbour is 50
        s[6 * W + 6] = 40;
        EXPECT_EQ(decode(hg::select_features(s, {W, H, 0, true})), (F{{40, 6, 6}}));
        EXPECT_EQ(decode(hg::select_features(s, {W, H, 0, false})), (F{{40, 2, 2}, {40, 6, 6}}));
    }
}

TEST(HarrisFeatures, NmsOnRandomImagesIsAStrictLocalMaximumRule) {
    // Property: with NMS every feature is >= all 8 neighbours, no two features are adjacent,
    // and every pixel that is strictly greater than all its 8 neighbours is a feature.
    std::mt19937 rng(11);
    for (int t = 0; t < 20; ++t) {
        const int W = 5 + static_cast<int>(rng() % 60), H = 5 + static_cast<int>(rng() % 40);
        cv::Mat img(H, W, CV_8UC1);
        cv::randu(img, 0, 256);
        cv::GaussianBlur(img, img, cv::Size(3, 3), 0.8);
        const hg::HarrisFrame f = hg::harris(img, {W, H, 0, true});
        auto S = [&](int x, int y) {
            return f.strength[y * W + x];
        };
        std::vector<uint8_t> is_feat(W * H, 0);
        for (const auto& ft : decode(f.features)) is_feat[ft.y * W + ft.x] = 1;
        for (int y = 2; y <= H - 3; ++y) {
            for (int x = 2; x <= W - 3; ++x) {
                bool strict = S(x, y) > 0, ge = true;
                for (int j = -1; j <= 1; ++j)
                    for (int i = -1; i <= 1; ++i)
                        if (i || j) {
                            strict = strict && S(x, y) > S(x + i, y + j);
                            ge = ge && S(x, y) >= S(x + i, y + j);
                            if (is_feat[y * W + x]) {
                                EXPECT_FALSE(is_feat[(y + j) * W + x + i]) << "adjacent features";
                            }
                        }
                if (is_feat[y * W + x]) {
                    EXPECT_TRUE(ge);
                }
                if (strict) {
                    EXPECT_TRUE(is_feat[y * W + x]) << x << "," << y;
                }
            }
        }
    }
}

// The word packing itself is tested in formats/tests; here the frame's marker.
TEST(HarrisWords, MarkerCountsTheFrame) {
    // The marker: strength field 0, count in [18:0].
    hg::HarrisFrame f;
    f.features.assign(518160, 1u << 19);  // the most a 1024x512 frame can have: 1020 * 508
    EXPECT_EQ(f.eof_marker(), 518160u);
    EXPECT_EQ(helios::formats::harris::unpack(f.eof_marker()).strength, 0);
    f.features.clear();
    EXPECT_EQ(f.eof_marker(), 0u);
}

TEST(HarrisInputs, Validation) {
    cv::Mat ok(5, 5, CV_8UC1, cv::Scalar(0));
    EXPECT_NO_THROW(hg::harris(ok, {5, 5}));
    EXPECT_NO_THROW(hg::harris(cv::Mat(512, 1024, CV_8UC1, cv::Scalar(9)), {1024, 512}));
    EXPECT_THROW(hg::harris(cv::Mat(5, 4, CV_8UC1), {4, 5}), std::invalid_argument);
    EXPECT_THROW(hg::harris(cv::Mat(4, 5, CV_8UC1), {5, 4}), std::invalid_argument);
    EXPECT_THROW(hg::harris(cv::Mat(5, 1025, CV_8UC1), {1025, 5}), std::invalid_argument);
    EXPECT_THROW(hg::harris(cv::Mat(513, 5, CV_8UC1), {5, 513}), std::invalid_argument);
    EXPECT_THROW(hg::harris(cv::Mat(5, 5, CV_8UC3), {5, 5}), std::invalid_argument);
    EXPECT_THROW(hg::harris(cv::Mat(5, 5, CV_16UC1), {5, 5}), std::invalid_argument);
    EXPECT_THROW(hg::harris(cv::Mat(), {5, 5}), std::invalid_argument);
    EXPECT_THROW(hg::harris(ok, {6, 5}), std::invalid_argument);        // config mismatch
    EXPECT_THROW(hg::harris(ok, {5, 5, 8192}), std::invalid_argument);  // 13-bit threshold
    EXPECT_THROW(hg::harris_planes(cv::Mat(3, 3, CV_8UC1)), std::invalid_argument);
    EXPECT_THROW(hg::select_features(std::vector<uint16_t>(24), {5, 5}), std::invalid_argument);
    try {
        hg::harris(cv::Mat(4, 5, CV_8UC1), {5, 4});
        FAIL();
    } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("5x4"), std::string::npos) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line";
    }
    // A non-continuous ROI is read correctly.
    cv::Mat big(20, 20, CV_8UC1, cv::Scalar(0));
    corner7x7().copyTo(big(cv::Rect(5, 6, 7, 7)));
    const hg::HarrisFrame roi = hg::harris(big(cv::Rect(5, 6, 7, 7)), {7, 7});
    EXPECT_EQ(roi.strength, hg::harris(corner7x7(), {7, 7}).strength);
}

// ---------------------------------------------------------------------------------------
// Widths (section 1: "the widths below are the proven maxima").
// ---------------------------------------------------------------------------------------

namespace {

struct Extremes {
    int64_t gxx = 0, gyy = 0, gxy_min = 0, gxy_max = 0, sxx = 0, syy = 0, sxy_min = 0, sxy_max = 0;
    int64_t a = 0, c_min = 0, c_max = 0, det_min = 0, det_max = 0, tr = 0, r_min = 0, r_max = 0;
    int64_t strength = 0;
    void add(const hg::HarrisPlanes& p) {
        for (size_t i = 0; i < p.gxx.size(); ++i) {
            gxx = std::max<int64_t>(gxx, p.gxx[i]);
            gyy = std::max<int64_t>(gyy, p.gyy[i]);
            gxy_min = std::min<int64_t>(gxy_min, p.gxy[i]);
            gxy_max = std::max<int64_t>(gxy_max, p.gxy[i]);
            sxx = std::max<int64_t>(sxx, p.sxx[i]);
            syy = std::max<int64_t>(syy, p.syy[i]);
            sxy_min = std::min<int64_t>(sxy_min, p.sxy[i]);
            sxy_max = std::max<int64_t>(sxy_max, p.sxy[i]);
            a = std::max<int64_t>({a, p.a[i], p.b[i]});
            c_min = std::min<int64_t>(c_min, p.c[i]);
            c_max = std::max<int64_t>(c_max, p.c[i]);
            det_min = std::min<int64_t>(det_min, p.det[i]);
            det_max = std::max<int64_t>(det_max, p.det[i]);
            tr = std::max<int64_t>(tr, p.tr[i]);
            r_min = std::min<int64_t>(r_min, p.r[i]);
            r_max = std::max<int64_t>(r_max, p.r[i]);
            strength = std::max<int64_t>(strength, p.strength[i]);
        }
    }
};

// 0/255 patterns that drive the differences to +-255.
cv::Mat pattern(int W, int H, int kind) {
    cv::Mat m(H, W, CV_8UC1);
    for (int y = 0; y < H; ++y) {
        for (int x = 0; x < W; ++x) {
            const bool px = (x / 2) % 2, py = (y / 2) % 2;  // period 4: |I(x+1)-I(x-1)| = 255
            bool v = false;
            switch (kind) {
                case 0:
                    v = px;
                    break;  // vertical stripes: gxx = 12192
                case 1:
                    v = py;
                    break;  // horizontal stripes: gyy = 12192
                case 2:
                    v = px != py;
                    break;  // 2x2 checkerboard: |dx| = |dy| = 255
                case 3:
                    v = (x + y) % 2;
                    break;  // 1x1 checkerboard: all differences 0
                case 4:
                    v = ((x + y) / 2) % 2;
                    break;  // diagonal stripes
                case 5:
                    v = ((x - y + 4 * H) / 2) % 2;
                    break;  // the other diagonal
                case 6:
                    v = (x >= W / 2) != (y >= H / 2);
                    break;  // one X corner
                default:
                    break;
            }
            m.at<uint8_t>(y, x) = v ? 255 : 0;
        }
    }
    return m;
}

}  // namespace

TEST(HarrisWidths, FlatImagesGiveZero) {
    for (int v : {0, 1, 128, 255}) {
        const cv::Mat img(480, 640, CV_8UC1, cv::Scalar(v));
        const hg::HarrisFrame f = hg::harris(img, {640, 480});
        EXPECT_TRUE(
            std::all_of(f.strength.begin(), f.strength.end(), [](uint16_t s) { return s == 0; }));
        EXPECT_TRUE(f.features.empty());
        EXPECT_EQ(f.eof_marker(), 0u);
    }
    // 1x1 checkerboard: I(x+1) == I(x-1), so every difference is 0.
    const hg::HarrisPlanes p = hg::harris_planes(pattern(64, 32, 3));
    EXPECT_EQ(*std::max_element(p.gxx.begin(), p.gxx.end()), 0);
    EXPECT_EQ(*std::max_element(p.strength.begin(), p.strength.end()), 0);
}

TEST(HarrisWidths, ExtremePatternsStayInTheStatedRanges) {
    // harris_planes itself throws std::logic_error if any value leaves its stated range; this
    // test also shows which bounds are reached.
    Extremes e;
    for (int kind = 0; kind <= 6; ++kind) {
        for (auto [W, H] : {std::pair{64, 32}, std::pair{5, 5}, std::pair{17, 9}}) {
            ASSERT_NO_THROW(e.add(hg::harris_planes(pattern(W, H, kind)))) << kind;
            cv::Mat inv = 255 - pattern(W, H, kind);
            ASSERT_NO_THROW(e.add(hg::harris_planes(inv))) << kind;
        }
    }
    std::mt19937 rng(3);
    for (int t = 0; t < 200; ++t) {  // random 0/255 and random 8-bit images
        cv::Mat img(9, 11, CV_8UC1);
        if (t % 2) {
            cv::randu(img, 0, 2);
            img *= 255;
        } else {
            cv::randu(img, 0, 256);
        }
        ASSERT_NO_THROW(e.add(hg::harris_planes(img)));
    }
    // Bounds of docs/harris.md section 1.
    EXPECT_LE(e.gxx, 12192);
    EXPECT_LE(e.gyy, 12192);
    EXPECT_GE(e.gxy_min, -12192);  // rounded toward zero: symmetric ranges
    EXPECT_LE(e.gxy_max, 12192);
    EXPECT_LE(e.sxx, 109728);
    EXPECT_LE(e.syy, 109728);
    EXPECT_GE(e.sxy_min, -109728);
    EXPECT_LE(e.sxy_max, 109728);
    EXPECT_LE(e.a, 3429);
    EXPECT_GE(e.c_min, -3429);
    EXPECT_LE(e.c_max, 3429);
    EXPECT_LT(std::max(-e.det_min, e.det_max), int64_t{1} << 24);
    EXPECT_LE(e.tr, 6858);
    EXPECT_GE(e.r_min, -13700000);
    EXPECT_LE(e.r_max, 11760000);
    EXPECT_LE(e.strength, 4821);
    // The diagonal bounds are reached exactly by the stripes.
    EXPECT_EQ(e.gxx, 12192);
    EXPECT_EQ(e.gyy, 12192);
    EXPECT_EQ(e.sxx, 109728);
    EXPECT_EQ(e.a, 3429);
    EXPECT_EQ(e.tr, 6858);
    std::cout << "[ extremes ] gxy [" << e.gxy_min << ", " << e.gxy_max << "]  Sxy [" << e.sxy_min
              << ", " << e.sxy_max << "]  c [" << e.c_min << ", " << e.c_max << "]  det ["
              << e.det_min << ", " << e.det_max << "]  R [" << e.r_min << ", " << e.r_max
              << "]  max strength " << e.strength << "\n";
    ::testing::Test::RecordProperty("extreme_max_strength", std::to_string(e.strength));
    ::testing::Test::RecordProperty("extreme_r_min", std::to_string(e.r_min));
    ::testing::Test::RecordProperty("extreme_r_max", std::to_string(e.r_max));
}

TEST(HarrisWidths, StrengthUpperBoundFromTheFormula) {
    // With a, b <= 3429 the response a*b - c^2 - k*(a+b)^2 grows in a and b (k < 1/4), so
    // R <= 3429^2 - ((41 * 6858^2) >> 10) = 9874918 and strength <= 4821, the bound of
    // section 1.4. 0/255 stripes in both directions come close.
    const int64_t r_bound = int64_t{3429} * 3429 - ((int64_t{41} * 6858 * 6858) >> 10);
    EXPECT_EQ(r_bound, 9874918);
    EXPECT_EQ(r_bound >> 11, 4821);
    const hg::HarrisPlanes p = hg::harris_planes(pattern(64, 32, 2));
    const int64_t smax = *std::max_element(p.strength.begin(), p.strength.end());
    EXPECT_LE(smax, 4821);
    std::cout << "[ extremes ] 2x2-checkerboard strength " << smax << " (bound 4821)\n";
}

// ---------------------------------------------------------------------------------------
// Symmetries of section 1.2's pairing (the mean of row k with column k and with column -k).
// ---------------------------------------------------------------------------------------

namespace {

cv::Mat strength_mat(const cv::Mat& m) {
    hg::HarrisPlanes p = hg::harris_planes(m);
    return cv::Mat(m.rows, m.cols, CV_16UC1, p.strength.data()).clone();
}

// The four symmetries of the square that section 1.2 claims; each is its own inverse.
enum class Sym { kMirrorLR, kMirrorUD, kTranspose, kHalfTurn };
const char* sym_name(Sym s) {
    switch (s) {
        case Sym::kMirrorLR:
            return "left-right mirror";
        case Sym::kMirrorUD:
            return "up-down mirror";
        case Sym::kTranspose:
            return "transpose";
        case Sym::kHalfTurn:
            return "180-degree rotation";
    }
    return "";
}
cv::Mat apply(Sym s, const cv::Mat& m) {
    cv::Mat out;
    switch (s) {
        case Sym::kMirrorLR:
            cv::flip(m, out, 1);
            break;
        case Sym::kMirrorUD:
            cv::flip(m, out, 0);
            break;
        case Sym::kTranspose:
            cv::transpose(m, out);
            break;
        case Sym::kHalfTurn:
            cv::rotate(m, out, cv::ROTATE_180);
            break;
    }
    return out;
}

struct SymDiff {
    int changed = 0;   // pixels whose strength differs
    int max_diff = 0;  // largest |difference|
};
// strength(T(img)) mapped back by T, against strength(img). The 2-pixel frame maps onto
// itself under all four, so the whole raster is compared.
SymDiff sym_diff(const cv::Mat& img, Sym s) {
    const cv::Mat ref = strength_mat(img);
    const cv::Mat back = apply(s, strength_mat(apply(s, img)));
    cv::Mat d;
    cv::absdiff(ref, back, d);
    double mx = 0;
    cv::minMaxLoc(d, nullptr, &mx);
    return {cv::countNonZero(d), static_cast<int>(mx)};
}

// The test images: a real 480x480 crop of aero1 (its centre), uniform 8-bit noise (480x480
// and an odd-sized 61x23) and blurred noise.
std::vector<std::pair<std::string, cv::Mat>> symmetry_images() {
    std::vector<std::pair<std::string, cv::Mat>> v;
    const cv::Mat aero1 =
        cv::imread(std::string(HELIOS_VECTORS_DIR) + "/aero1_640x480.png", cv::IMREAD_UNCHANGED);
    if (!aero1.empty())
        v.emplace_back("aero1 crop 480x480", aero1(cv::Rect(80, 0, 480, 480)).clone());
    cv::RNG rng(20240611);
    cv::Mat noise(480, 480, CV_8UC1), odd(23, 61, CV_8UC1), blurred;
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    rng.fill(odd, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(noise, blurred, cv::Size(5, 5), 1.0);
    v.emplace_back("noise 480x480", noise);
    v.emplace_back("noise 61x23", odd);
    v.emplace_back("blurred noise 480x480", blurred);
    return v;
}

void report(const char* test, const std::string& name, Sym s, const SymDiff& d, int nz) {
    std::cout << "[ symmetry ] " << name << " (" << nz << " non-zero): " << sym_name(s)
              << " changes " << d.changed << " strengths, by up to " << d.max_diff << "\n";
    ::testing::Test::RecordProperty(
        std::string(test) + " " + name + " " + sym_name(s),
        std::to_string(d.changed) + " changed, max " + std::to_string(d.max_diff));
}

}  // namespace

// Transpose: dx[k] -> -dy[k], dy[k] -> -dx[k]; half turn: dx[k] -> -dx[-k],
// dy[k] -> -dy[-k]. Both leave pxy itself unchanged, so every intermediate maps exactly.
TEST(HarrisSymmetry, ExactUnderTransposeAndHalfTurn) {
    const auto images = symmetry_images();
    ASSERT_EQ(images.size(), 4u) << "aero1_640x480.png not found";
    for (const auto& [name, img] : images) {
        const cv::Mat st = strength_mat(img);
        const int nz = cv::countNonZero(st);
        double smax = 0;
        cv::minMaxLoc(st, nullptr, &smax);
        std::cout << "[ symmetry ] " << name << ": " << nz << " non-zero strengths, max " << smax
                  << "\n";
        ASSERT_GT(nz, 0) << name;
        for (Sym s : {Sym::kTranspose, Sym::kHalfTurn}) {
            const SymDiff d = sym_diff(img, s);
            report("exact", name, s, d, nz);
            EXPECT_EQ(d.changed, 0) << name << ", " << sym_name(s);
        }
    }
}

// Section 1.2 claims invariance under both mirrors. A left-right mirror maps dx[k] -> -dx[k],
// dy[k] -> dy[-k] (up-down: dx[k] -> dx[-k], dy[k] -> -dy[k]), so pxy -> -pxy exactly, and
// gxy = pxy / 32 and c = Sxy / 32 round toward zero, which commutes with negation
// (trunc(-v) = -trunc(v)): every intermediate maps exactly, so does the strength raster.
TEST(HarrisSymmetry, ExactUnderMirrors) {
    const auto images = symmetry_images();
    ASSERT_EQ(images.size(), 4u) << "aero1_640x480.png not found";
    for (const auto& [name, img] : images) {
        const int nz = cv::countNonZero(strength_mat(img));
        for (Sym s : {Sym::kMirrorLR, Sym::kMirrorUD}) {
            const SymDiff d = sym_diff(img, s);
            report("exact", name, s, d, nz);
            EXPECT_EQ(d.changed, 0) << name << ", " << sym_name(s) << ": " << d.changed
                                    << " strengths differ, by up to " << d.max_diff;
        }
    }
}

namespace {

// pxy of section 1.2 at (x, y), straight from the pixels (1 <= x <= W-2, 1 <= y <= H-2).
int64_t pxy_at(const cv::Mat& img, int x, int y) {
    auto I = [&](int i, int j) -> int64_t {
        return img.at<uint8_t>(j, i);
    };
    auto dx = [&](int k) {
        return I(x + 1, y + k) - I(x - 1, y + k);
    };
    auto dy = [&](int k) {
        return I(x + k, y - 1) - I(x + k, y + 1);
    };
    return (dx(-1) + dx(1)) * (dy(-1) + dy(1)) + 2 * dx(0) * dy(0);
}

int64_t floor_div32(int64_t v) {
    return v >> 5;
}  // arithmetic shift: floor

// For contrast only: the strength raster of the superseded rule (gxy = pxy >> 5 and
// c = Sxy >> 5, both rounding down), computed from the model's unsigned planes (gxx, gyy,
// a, b do not depend on the rounding) and pxy recomputed from the pixels.
cv::Mat strength_with_floor(const cv::Mat& img) {
    const hg::HarrisPlanes p = hg::harris_planes(img);
    const int W = img.cols, H = img.rows;
    std::vector<int64_t> gxy(static_cast<size_t>(W) * H, 0);
    for (int y = 1; y <= H - 2; ++y)
        for (int x = 1; x <= W - 2; ++x) gxy[p.index(x, y)] = floor_div32(pxy_at(img, x, y));
    cv::Mat out(H, W, CV_16UC1, cv::Scalar(0));
    for (int y = 2; y <= H - 3; ++y) {
        for (int x = 2; x <= W - 3; ++x) {
            int64_t sxy = 0;
            for (int j = -1; j <= 1; ++j)
                for (int i = -1; i <= 1; ++i) sxy += gxy[p.index(x + i, y + j)];
            const int64_t a = p.a[p.index(x, y)], b = p.b[p.index(x, y)], c = floor_div32(sxy);
            const int64_t tr = a + b, r = a * b - c * c - ((41 * tr * tr) >> 10);
            out.at<uint16_t>(y, x) = static_cast<uint16_t>(r > 0 ? r >> 11 : 0);
        }
    }
    return out;
}

int mirror_changes_with_floor(const cv::Mat& img, Sym s) {
    cv::Mat d;
    cv::absdiff(strength_with_floor(img), apply(s, strength_with_floor(apply(s, img))), d);
    return cv::countNonZero(d);
}

}  // namespace

// The mirrors on images where rounding toward zero and a floor differ: every intermediate of
// the mirrored image is the original's, with gxy, Sxy and c negated and everything else
// equal, at every pixel. Each image is checked to exercise the difference: pixels with a
// negative pxy or Sxy not divisible by 32 (where floor(v / 32) != trunc(v / 32)), and the
// superseded floor rule (strength_with_floor) does change strengths under the same mirror.
TEST(HarrisSymmetry, MirrorsExactWhereFloorAndTruncationDiffer) {
    // By hand, the 7x7 corner: at (2,2) Sxy = -7500, c = trunc(-234.375) = -234 and the
    // strength is 63 (HarrisHand.CornerOtherPixels). Its left-right mirror image has
    // Sxy = +7500 at the mirrored pixel (4,2), c = 234, strength 63. With a floor the
    // original's c was -235 and its strength 62, the mirror's still 63: not invariant.
    {
        const cv::Mat img = corner7x7();
        const hg::HarrisPlanes p = hg::harris_planes(img);
        const hg::HarrisPlanes m = hg::harris_planes(apply(Sym::kMirrorLR, img));
        EXPECT_EQ(p.sxy[p.index(2, 2)], -7500);
        EXPECT_EQ(m.sxy[m.index(4, 2)], 7500);
        EXPECT_EQ(p.c[p.index(2, 2)], -234);
        EXPECT_EQ(m.c[m.index(4, 2)], 234);
        EXPECT_EQ(p.strength[p.index(2, 2)], 63);
        EXPECT_EQ(m.strength[m.index(4, 2)], 63);
        EXPECT_EQ(strength_with_floor(img).at<uint16_t>(2, 2), 62);
        EXPECT_EQ(strength_with_floor(apply(Sym::kMirrorLR, img)).at<uint16_t>(2, 4), 63);
        for (Sym s : {Sym::kMirrorLR, Sym::kMirrorUD}) {
            EXPECT_EQ(sym_diff(img, s).changed, 0) << "corner7x7, " << sym_name(s);
            EXPECT_GT(mirror_changes_with_floor(img, s), 0) << "corner7x7, " << sym_name(s);
        }
    }
    for (const auto& [name, img] : symmetry_images()) {
        const hg::HarrisPlanes p = hg::harris_planes(img);
        const int W = p.width, H = p.height;
        int pxy_rounded = 0, sxy_rounded = 0;  // where floor and truncation give different values
        for (int y = 1; y <= H - 2; ++y) {
            for (int x = 1; x <= W - 2; ++x) {
                const int64_t v = pxy_at(img, x, y);
                pxy_rounded += v < 0 && v % 32 != 0;
                ASSERT_EQ(p.gxy[p.index(x, y)], v / 32) << name << " gxy at " << x << "," << y;
                if (x >= 2 && x <= W - 3 && y >= 2 && y <= H - 3) {
                    const int32_t sxy = p.sxy[p.index(x, y)];
                    sxy_rounded += sxy < 0 && sxy % 32 != 0;
                }
            }
        }
        EXPECT_GT(pxy_rounded, 0) << name;
        EXPECT_GT(sxy_rounded, 0) << name;
        for (Sym s : {Sym::kMirrorLR, Sym::kMirrorUD}) {
            const hg::HarrisPlanes m = hg::harris_planes(apply(s, img));
            int bad = 0;
            for (int y = 0; y < H; ++y) {
                for (int x = 0; x < W; ++x) {
                    const int mx = s == Sym::kMirrorLR ? W - 1 - x : x;
                    const int my = s == Sym::kMirrorUD ? H - 1 - y : y;
                    const size_t i = p.index(x, y), j = m.index(mx, my);
                    bad += p.gxx[i] != m.gxx[j] || p.gyy[i] != m.gyy[j] || p.gxy[i] != -m.gxy[j] ||
                           p.sxx[i] != m.sxx[j] || p.syy[i] != m.syy[j] || p.sxy[i] != -m.sxy[j] ||
                           p.a[i] != m.a[j] || p.b[i] != m.b[j] || p.c[i] != -m.c[j] ||
                           p.det[i] != m.det[j] || p.tr[i] != m.tr[j] || p.r[i] != m.r[j] ||
                           p.strength[i] != m.strength[j];
                }
            }
            EXPECT_EQ(bad, 0) << name << ", " << sym_name(s);
            EXPECT_EQ(sym_diff(img, s).changed, 0) << name << ", " << sym_name(s);
            const int floor_changes = mirror_changes_with_floor(img, s);
            EXPECT_GT(floor_changes, 0) << name << ", " << sym_name(s) << ": floor would differ";
            std::cout << "[ symmetry ] " << name << ", " << sym_name(s) << ": exact; floor and "
                      << "truncation differ at " << pxy_rounded << " gxy and " << sxy_rounded
                      << " c values; the floor rule would change " << floor_changes
                      << " strengths\n";
            ::testing::Test::RecordProperty(name + " " + sym_name(s) + " floor-rule changes",
                                            std::to_string(floor_changes));
        }
    }
    // No rounding at all in gxy and c (pixel values multiples of 32, so 32 | dx, dy,
    // 1024 | pxy, 32 | gxy, Sxy): exact under all four, as with either rounding.
    for (const auto& [name, img] : symmetry_images()) {
        cv::Mat coarse = img & cv::Scalar(0xE0);  // multiples of 32
        const int nz = cv::countNonZero(strength_mat(coarse));
        ASSERT_GT(nz, 0) << name;
        for (Sym s : {Sym::kMirrorLR, Sym::kMirrorUD, Sym::kTranspose, Sym::kHalfTurn}) {
            const SymDiff d = sym_diff(coarse, s);
            report("multiples of 32", name + " & 0xE0", s, d, nz);
            EXPECT_EQ(d.changed, 0) << name << " & 0xE0, " << sym_name(s);
        }
    }
}

// ---------------------------------------------------------------------------------------
// The one-pass harris() against the literal, range-checked planes of section 1.
// ---------------------------------------------------------------------------------------

namespace {

void expect_fast_equals_planes(const cv::Mat& img, const std::string& what) {
    const hg::HarrisPlanes p = hg::harris_planes(img);
    const hg::HarrisFrame f = hg::harris(img, {img.cols, img.rows, 0, false});
    ASSERT_EQ(f.strength.size(), p.strength.size()) << what;
    size_t differ = 0, first = 0;
    for (size_t i = 0; i < p.strength.size(); ++i)
        if (f.strength[i] != p.strength[i] && differ++ == 0) first = i;
    EXPECT_EQ(differ, 0u) << what << ": first at x " << first % img.cols << ", y "
                          << first / img.cols << ": " << f.strength[first] << " vs planes "
                          << p.strength[first];
}

}  // namespace

TEST(HarrisFast, EqualsThePlanesOnEveryPixel) {
    for (const char* name : {"aero1_640x480.png", "aero3_640x480.png", "aero1_crop_61x23.png",
                             "aero1_crop_17x9.png"}) {
        const cv::Mat img =
            cv::imread(std::string(HELIOS_VECTORS_DIR) + "/" + name, cv::IMREAD_GRAYSCALE);
        ASSERT_FALSE(img.empty()) << name;
        expect_fast_equals_planes(img, name);
    }
    // The extreme patterns reach the bounds of every intermediate (HarrisWidths above).
    for (int kind = 0; kind <= 6; ++kind)
        for (auto [W, H] : {std::pair{64, 32}, std::pair{5, 5}, std::pair{17, 9}}) {
            expect_fast_equals_planes(pattern(W, H, kind), "pattern " + std::to_string(kind));
            expect_fast_equals_planes(255 - pattern(W, H, kind),
                                      "inverted pattern " + std::to_string(kind));
        }
    // Noise at the largest geometry and odd sizes, raw and blurred.
    std::mt19937 rng(17);
    for (int t = 0; t < 12; ++t) {
        const int W = t == 0 ? hg::kHarrisMaxWidth : 5 + static_cast<int>(rng() % 200);
        const int H = t == 0 ? hg::kHarrisMaxHeight : 5 + static_cast<int>(rng() % 120);
        cv::Mat img(H, W, CV_8UC1);
        cv::randu(img, 0, 256);
        if (t % 2) cv::GaussianBlur(img, img, cv::Size(3, 3), 0.8);
        expect_fast_equals_planes(img, "noise " + std::to_string(W) + "x" + std::to_string(H));
    }
}
