// SPDX-License-Identifier: Apache-2.0
// Golden template matcher: hand-checked geometry and packing, known motion, and the argmin against
// cv::matchTemplate.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/golden/harris.hpp"
#include "helios/golden/tm.hpp"
#include "helios/tb/vectors.hpp"

namespace {

using namespace helios::golden;

cv::Mat load(const std::string& name) {
    cv::Mat m = helios::tb::vectors::load(name, helios::tb::vectors::Channels::kGray);
    if (m.empty()) throw std::runtime_error("cannot read " + name);
    return m;
}

cv::Mat noise(int w, int h, uint64_t seed) {
    cv::Mat m(h, w, CV_8UC1);
    std::mt19937_64 rng(seed);
    for (auto it = m.begin<uint8_t>(); it != m.end<uint8_t>(); ++it)
        *it = static_cast<uint8_t>(rng());
    return m;
}

cv::Mat shift(const cv::Mat& m, int dx, int dy) {
    cv::Mat out;
    const cv::Mat t = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
    cv::warpAffine(m, out, t, m.size(), cv::INTER_NEAREST, cv::BORDER_REFLECT);
    return out;
}

std::vector<TmFeature> harris_features(const cv::Mat& img, uint16_t threshold) {
    const HarrisFrame h = harris(img, {img.cols, img.rows, threshold, true});
    std::vector<TmFeature> f;
    for (uint32_t w : h.features) {
        const helios::formats::Feature d = helios::formats::harris::unpack(w);
        f.push_back({static_cast<int>(d.x), static_cast<int>(d.y)});
    }
    return f;
}

TEST(TmGolden, AreaGeometryByHand) {
    // x = 100 (mod 4 = 0): sx0 = floor4(69) = 68, zero motion at u = 97 - 68 = 29.
    const TmArea a = tm_area({100, 50}, {}, {640, 480}, {640, 480});
    EXPECT_EQ(a.sx0, 68);
    EXPECT_EQ(a.sy0, 35);
    EXPECT_EQ(a.u_lo, 0);
    EXPECT_EQ(a.u_hi, 56);
    EXPECT_EQ(a.v_lo, 0);
    EXPECT_EQ(a.v_hi, 24);
    EXPECT_TRUE(a.matchable());
    // Near the top-left corner the windows are clamped, the area stays.
    const TmArea c = tm_area({3, 3}, {}, {640, 480}, {640, 480});
    EXPECT_EQ(c.sx0, -28);
    EXPECT_EQ(c.sy0, -12);
    EXPECT_EQ(c.u_lo, 28);
    EXPECT_EQ(c.v_lo, 12);
    EXPECT_TRUE(c.matchable());
    EXPECT_FALSE(tm_area({2, 10}, {}, {640, 480}, {640, 480}).template_ok);
    EXPECT_FALSE(tm_area({636, 10}, {}, {640, 480}, {640, 480}).template_ok);
    EXPECT_TRUE(tm_area({635, 475}, {}, {640, 480}, {640, 480}).template_ok);
    // Offsets move the centre; far enough out, no window is left.
    const TmArea o = tm_area({100, 50}, {-5, 7}, {640, 480}, {640, 480});
    EXPECT_EQ(o.sx0, 64);
    EXPECT_EQ(o.sy0, 42);
    EXPECT_FALSE(tm_area({100, 50}, {700, 0}, {640, 480}, {640, 480}).matchable());
}

// The beats themselves are tested in formats/tests; here the frame's marker.
TEST(TmGolden, MarkerCountsPairsAndDrops) {
    TmFrame f;
    f.pairs.resize(7);
    f.dropped = 2;
    EXPECT_EQ(tm_marker(f), (2ull << 19) | 7);
}

// Known integer motion on noise (no ambiguity): every feature finds itself moved, with SSD 0
// and non-zero neighbours.
TEST(TmGolden, KnownTranslationOnNoise) {
    const cv::Mat a = noise(160, 120, 7);
    for (const auto& [dx, dy] : {std::pair{0, 0}, {5, -3}, {-20, 9}, {24, -11}}) {
        const cv::Mat b = shift(a, dx, dy);
        std::vector<TmFeature> f;
        for (int y = 40; y < 80; y += 7)
            for (int x = 50; x < 110; x += 5) f.push_back({x, y});
        const TmFrame r = tm_match(a, b, f);
        ASSERT_EQ(r.pairs.size(), f.size());
        for (const TmPair& p : r.pairs) {
            EXPECT_EQ(p.x2, p.x + dx) << "dx " << dx;
            EXPECT_EQ(p.y2, p.y + dy) << "dy " << dy;
            EXPECT_EQ(p.ssd, 0u);
            EXPECT_EQ(p.nbr_valid, 0xF);
            for (uint32_t n : p.ssd_nbr) EXPECT_GT(n, 0u);
        }
    }
}

// Section 1's rounding of the predicted offset, half up, on exact halves: 0.25 x 2 = 0.5 -> 1 and
// -0.25 x 6 = -1.5 -> -1 (a floor would give 0 and -2).
TEST(TmGolden, PredictedOffsetRoundsHalfUp) {
    TmConfig cfg;
    cfg.pred_a = 1 << 14;  // 0.25 in Q0.16
    EXPECT_EQ(tm_offset({2, 0}, cfg).dx, 1);
    EXPECT_EQ(tm_offset({0, 2}, cfg).dy, 1);
    cfg.pred_a = -(1 << 14);
    EXPECT_EQ(tm_offset({6, 0}, cfg).dx, -1);
    EXPECT_EQ(tm_offset({0, 6}, cfg).dy, -1);
}

// Section 2's tie-break, which agreement with the RTL alone cannot pin (the same slip in both
// would pass): on flat images every window has SSD 0 and the first in raster order wins. For
// (100, 50) the area is sx0 = 68, sy0 = 35 with u, v from 0 (TmGolden.AreaGeometryByHand), so
// the match is at (68 + 0 + 3, 35 + 0 + 3).
TEST(TmGolden, EqualSsdGoesToTheFirstWindowInRasterOrder) {
    const cv::Mat flat(120, 160, CV_8UC1, cv::Scalar(90));
    for (bool fast : {false, true}) {
        SCOPED_TRACE(fast ? "fast" : "literal");
        const TmFrame r =
            fast ? tm_match(flat, flat, {{100, 50}}) : tm_match_literal(flat, flat, {{100, 50}});
        ASSERT_EQ(r.pairs.size(), 1u);
        EXPECT_EQ(r.pairs[0].x2, 71u);
        EXPECT_EQ(r.pairs[0].y2, 38u);
        EXPECT_EQ(r.pairs[0].ssd, 0u);
    }
}

TEST(TmGolden, BordersDropOrClamp) {
    const cv::Mat a = noise(61, 23, 3);
    std::vector<TmFeature> f;
    for (int y = 0; y < 23; ++y)
        for (int x = 0; x < 61; ++x)
            if (x == 0 || y == 0 || x == 60 || y == 22 || x == 3 || y == 3 || x == 56 || y == 18)
                f.push_back({x, y});
    const TmFrame r = tm_match(a, a, f);
    size_t ok = 0;
    for (const TmFeature& q : f) ok += tm_area(q, {}, a.size(), a.size()).matchable();
    EXPECT_EQ(r.pairs.size(), ok);
    EXPECT_EQ(r.dropped, f.size() - ok);
    EXPECT_GT(ok, 50u);
    for (const TmPair& p : r.pairs) {
        EXPECT_EQ(p.ssd, 0u);
        EXPECT_EQ(p.x2, p.x);
        EXPECT_EQ(p.y2, p.y);
    }
}

// Section 2 against OpenCV: TM_SQDIFF over the valid windows of every feature has its argmin
// where the golden model put the match, unless the two SSDs tie exactly.
void expect_opencv_argmin(const cv::Mat& a, const cv::Mat& b, const std::vector<TmFeature>& f,
                          const TmConfig& cfg, const char* what) {
    const TmFrame r = tm_match(a, b, f, cfg);
    size_t checked = 0, ties = 0;
    for (const TmPair& p : r.pairs) {
        const TmFeature q{static_cast<int>(p.x), static_cast<int>(p.y)};
        const TmArea ar = tm_area(q, cfg, a.size(), b.size());
        const cv::Rect roi(ar.sx0 + ar.u_lo, ar.sy0 + ar.v_lo, ar.u_hi - ar.u_lo + 8,
                           ar.v_hi - ar.v_lo + 8);
        const cv::Mat tmpl = a(cv::Rect(p.x - 3, p.y - 3, 8, 8));
        cv::Mat res;
        cv::matchTemplate(b(roi), tmpl, res, cv::TM_SQDIFF);
        double mn = 0;
        cv::Point loc;
        cv::minMaxLoc(res, &mn, nullptr, &loc, nullptr);
        const int u = ar.u_lo + loc.x, v = ar.v_lo + loc.y;
        const int gu = p.x2 - 3 - ar.sx0, gv = p.y2 - 3 - ar.sy0;
        if (u != gu || v != gv) {
            // Only an exact tie may differ (OpenCV's float sums can order equal SSDs either way).
            ASSERT_EQ(tm_ssd(a, b, q, ar, u, v), p.ssd) << what << " feature " << p.x << "," << p.y;
            ++ties;
        }
        // OpenCV sums in float via the correlation form; a few units of rounding are expected.
        EXPECT_NEAR(mn, p.ssd, 8.0) << what;
        ++checked;
    }
    EXPECT_GT(checked, 100u) << what;
    std::cout << "[ opencv ] " << what << ": " << checked << " features, argmin equal on "
              << checked - ties << ", exact ties " << ties << "\n";
}

TEST(TmGolden, ArgminMatchesOpenCvOnRealMotion) {
    const cv::Mat a = load("aero1_640x480.png");
    const std::vector<TmFeature> f = harris_features(a, 0);
    const cv::Point2f c(320, 240);
    cv::Mat rot, scl, tr;
    cv::warpAffine(a, rot, cv::getRotationMatrix2D(c, 2.0, 1.0), a.size(), cv::INTER_LINEAR,
                   cv::BORDER_REFLECT);
    cv::warpAffine(a, scl, cv::getRotationMatrix2D(c, 0.0, 1.03), a.size(), cv::INTER_LINEAR,
                   cv::BORDER_REFLECT);
    tr = shift(a, 7, -4);
    expect_opencv_argmin(a, tr, f, {}, "translation (7,-4)");
    expect_opencv_argmin(a, rot, f, {}, "rotation 2 deg");
    expect_opencv_argmin(a, scl, f, {}, "scale 1.03");
    expect_opencv_argmin(a, load("aero3_640x480.png"), f, {3, -2}, "aero1->aero3, offset (3,-2)");
}

}  // namespace

namespace {

void expect_same_frame(const TmFrame& fast, const TmFrame& literal, const std::string& what) {
    ASSERT_EQ(fast.dropped, literal.dropped) << what;
    ASSERT_EQ(fast.pairs.size(), literal.pairs.size()) << what;
    for (size_t i = 0; i < fast.pairs.size(); ++i)
        ASSERT_EQ(fast.pairs[i], literal.pairs[i])
            << what << ": pair " << i << " (feature " << literal.pairs[i].x << ","
            << literal.pairs[i].y << ")";
}

}  // namespace

// tm_match (every window of an area in one vectorised pass) against tm_match_literal (one
// tm_ssd per window, sections 1 and 2 as written): every field of every record.
TEST(TmFast, EqualsTheLiteralSearch) {
    // A real pair: aero1 and a rotated, shifted copy, every Harris feature.
    const cv::Mat a = load("aero1_640x480.png");
    cv::Mat M = cv::getRotationMatrix2D({320, 240}, 1.5, 1.02);
    M.at<double>(0, 2) += 4;
    cv::Mat b;
    cv::warpAffine(a, b, M, a.size());
    expect_same_frame(tm_match(a, b, harris_features(a, 0)),
                      tm_match_literal(a, b, harris_features(a, 0)), "aero1 warped");
    // Random sizes (two images of one pair may differ), offsets, features on every border band
    // and flat images where only the tie-break decides.
    std::mt19937_64 rng(23);
    for (int t = 0; t < 40; ++t) {
        const int w1 = 8 + static_cast<int>(rng() % 150), h1 = 8 + static_cast<int>(rng() % 90);
        const int w2 = t % 3 ? w1 : 8 + static_cast<int>(rng() % 150);
        const int h2 = t % 3 ? h1 : 8 + static_cast<int>(rng() % 90);
        cv::Mat t1 = noise(w1, h1, rng()), t2 = noise(w2, h2, rng());
        if (t % 5 == 0) {
            t1.setTo(77);
            t2.setTo(77);
        } else if (t % 2) {
            cv::GaussianBlur(t1, t1, cv::Size(5, 5), 1.5);
            cv::GaussianBlur(t2, t2, cv::Size(5, 5), 1.5);
        }
        std::vector<TmFeature> f;
        for (int k = 0; k < 60; ++k)
            f.push_back({static_cast<int>(rng() % w1), static_cast<int>(rng() % h1)});
        const TmConfig cfg{static_cast<int>(rng() % 21) - 10, static_cast<int>(rng() % 11) - 5};
        expect_same_frame(tm_match(t1, t2, f, cfg), tm_match_literal(t1, t2, f, cfg),
                          "case " + std::to_string(t));
    }
}
