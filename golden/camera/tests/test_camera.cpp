// SPDX-License-Identifier: Apache-2.0
// The camera front end's pixel models (docs/camera.md sections 3, 5, 6) against hand-computed
// cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <random>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "camera_scenes.hpp"
#include "helios/formats/color.hpp"
#include "helios/golden/camera.hpp"
#include "helios/golden/rgb565.hpp"

namespace {

namespace hg = helios::golden;
using P = helios::formats::camera::BayerPattern;
using helios::formats::camera::kAllPatterns;

cv::Mat raw8(int w, int h, std::initializer_list<int> v) {
    cv::Mat m(h, w, CV_8UC1);
    auto it = v.begin();
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) m.at<uint8_t>(y, x) = static_cast<uint8_t>(*it++);
    return m;
}

TEST(CameraGolden, MosaicKeepsEachSitesChannel) {
    cv::Mat rgb(2, 2, CV_8UC3, cv::Scalar(10, 20, 30));  // R = 10, G = 20, B = 30 everywhere
    const cv::Mat rggb = hg::bayer_mosaic(rgb, P::kRggb);
    EXPECT_EQ(rggb.at<uint8_t>(0, 0), 10);
    EXPECT_EQ(rggb.at<uint8_t>(0, 1), 20);
    EXPECT_EQ(rggb.at<uint8_t>(1, 0), 20);
    EXPECT_EQ(rggb.at<uint8_t>(1, 1), 30);
    const cv::Mat gbrg = hg::bayer_mosaic(rgb, P::kGbrg);
    EXPECT_EQ(gbrg.at<uint8_t>(0, 0), 20);
    EXPECT_EQ(gbrg.at<uint8_t>(0, 1), 30);
    EXPECT_EQ(gbrg.at<uint8_t>(1, 0), 10);
    const cv::Mat bggr16 =
        hg::bayer_mosaic(cv::Mat(2, 2, CV_16UC3, cv::Scalar(1000, 500, 7)), P::kBggr);
    EXPECT_EQ(bggr16.type(), CV_16UC1);
    EXPECT_EQ(bggr16.at<uint16_t>(0, 0), 7);
    EXPECT_EQ(bggr16.at<uint16_t>(1, 1), 1000);
}

// Section 3.2 on the one interior pixel of a 3x3 frame, one pattern per site type:
//    1   2   4
//    8  16  33
//   64 128 254
// cross = (2 + 128 + 8 + 33 + 2) >> 2 = 43, diag = (1 + 4 + 64 + 254 + 2) >> 2 = 81,
// horiz = (8 + 33 + 1) >> 1 = 21 (20.5 rounds up), vert = (2 + 128 + 1) >> 1 = 65.
TEST(CameraGolden, InteriorMeansPerSiteAndBorderRepeat) {
    const cv::Mat raw = raw8(3, 3, {1, 2, 4, 8, 16, 33, 64, 128, 254});
    struct Case {
        P pattern;
        cv::Vec3b rgb;  // at the centre, which is blue, green/blue row, green/red row, red
    };
    for (const Case& c : {Case{P::kRggb, {81, 43, 16}}, Case{P::kGrbg, {65, 16, 21}},
                          Case{P::kGbrg, {21, 16, 65}}, Case{P::kBggr, {16, 43, 81}}}) {
        const cv::Mat rgb = hg::bayer_demosaic(raw, c.pattern);
        // Section 3.3: every pixel of a 3x3 frame repeats the centre.
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 3; ++x)
                EXPECT_EQ(rgb.at<cv::Vec3b>(y, x), c.rgb)
                    << helios::formats::camera::pattern_name(c.pattern) << " at " << x << "," << y;
    }
}

TEST(CameraGolden, BorderIsTheNearestInteriorPixel) {
    std::mt19937_64 rng(7);
    for (auto [w, h] : {std::pair{3, 5}, {4, 4}, {7, 3}, {17, 9}}) {
        const cv::Mat raw = helios::camera_scenes::noise(w, h, 10, rng());
        for (P p : kAllPatterns) {
            const cv::Mat rgb = hg::bayer_demosaic(raw, p);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    EXPECT_EQ(rgb.at<cv::Vec3w>(y, x),
                              rgb.at<cv::Vec3w>(std::clamp(y, 1, h - 2), std::clamp(x, 1, w - 2)));
        }
    }
    EXPECT_THROW(hg::bayer_demosaic(cv::Mat(2, 5, CV_8UC1), P::kRggb), std::invalid_argument);
    EXPECT_THROW(hg::bayer_demosaic(cv::Mat(5, 5, CV_8UC3), P::kRggb), std::invalid_argument);
}

TEST(CameraGolden, FlatColourComesBackExactly) {
    for (P p : kAllPatterns) {
        const cv::Mat rgb(9, 12, CV_16UC3, cv::Scalar(1023, 0, 517));
        const cv::Mat back = hg::bayer_demosaic(hg::bayer_mosaic(rgb, p), p);
        EXPECT_EQ(cv::norm(back, rgb, cv::NORM_INF), 0.0);
    }
}

TEST(CameraGolden, BalanceRoundsHalfUpAndSaturates) {
    EXPECT_EQ(hg::balance_channel(100, 384, 10), 150);     // 1.5 x 100
    EXPECT_EQ(hg::balance_channel(3, 128, 10), 2);         // 1.5 rounds up
    EXPECT_EQ(hg::balance_channel(1, 128, 10), 1);         // 0.5 rounds up
    EXPECT_EQ(hg::balance_channel(1, 127, 10), 0);         // 0.496 rounds down
    EXPECT_EQ(hg::balance_channel(1023, 4095, 10), 1023);  // saturates
    EXPECT_EQ(hg::balance_channel(512, 512, 10), 1023);    // 1024 saturates
    EXPECT_EQ(hg::balance_channel(511, 512, 10), 1022);
    EXPECT_EQ(hg::balance_channel(255, 300, 8), 255);
    EXPECT_EQ(hg::balance_channel(77, 0, 10), 0);
    for (int v = 0; v < 1024; ++v)
        EXPECT_EQ(hg::balance_channel(static_cast<uint16_t>(v), 256, 10), v);  // 1.0 is identity
    EXPECT_THROW(hg::balance_channel(1, 4096, 10), std::invalid_argument);
}

TEST(CameraGolden, PackTruncatesLikeTheHostConversion) {
    // Section 6: on 8-bit data the packer is golden::rgb888_to_rgb565, for every colour.
    int differing = 0;
    for (int r = 0; r < 256; ++r)
        for (int g = 0; g < 256; ++g)
            for (int b = 0; b < 256; ++b)
                differing += hg::to_rgb565({static_cast<uint16_t>(r), static_cast<uint16_t>(g),
                                            static_cast<uint16_t>(b)},
                                           8) != hg::rgb888_to_rgb565(static_cast<uint8_t>(r),
                                                                      static_cast<uint8_t>(g),
                                                                      static_cast<uint8_t>(b));
    EXPECT_EQ(differing, 0);
    EXPECT_EQ(hg::to_rgb565({1023, 1023, 1023}, 10), 0xFFFF);
    EXPECT_EQ(hg::to_rgb565({1023, 0, 0}, 10), 0xF800);
    EXPECT_EQ(hg::to_rgb565({0, 1023, 0}, 10), 0x07E0);
    EXPECT_EQ(hg::to_rgb565({0, 0, 1023}, 10), 0x001F);
    EXPECT_EQ(hg::to_rgb565({31, 15, 32}, 10), 0x0001);  // 31 >> 5 = 0, 15 >> 4 = 0, 32 >> 5 = 1
}

TEST(CameraGolden, WidenedSampleKeepsItsTopBits) {
    EXPECT_EQ(hg::widen_sample(0, 10), 0);
    EXPECT_EQ(hg::widen_sample(255, 10), 1023);
    EXPECT_EQ(hg::widen_sample(0x80, 10), 0x202);
    EXPECT_EQ(hg::widen_sample(0xAB, 8), 0xAB);
    EXPECT_EQ(hg::widen_sample(0xAB, 16), 0xABAB);
    for (int v = 0; v < 256; ++v) EXPECT_EQ(hg::widen_sample(static_cast<uint8_t>(v), 10) >> 2, v);
}

TEST(CameraGolden, FrontIsDemosaicBalancePack) {
    const cv::Mat raw = helios::camera_scenes::noise(11, 7, 10, 3);
    const hg::Gains gains{300, 256, 450};
    const std::vector<uint16_t> front = hg::camera_front(raw, P::kGrbg, gains, 10);
    const cv::Mat rgb = hg::bayer_demosaic(raw, P::kGrbg);
    ASSERT_EQ(front.size(), 77u);
    for (int y = 0; y < 7; ++y)
        for (int x = 0; x < 11; ++x) {
            const hg::Rgb p = hg::rgb_at(rgb, x, y);
            const hg::Rgb balanced{hg::balance_channel(p.r, 300, 10),
                                   hg::balance_channel(p.g, 256, 10),
                                   hg::balance_channel(p.b, 450, 10)};
            EXPECT_EQ(front[static_cast<size_t>(y * 11 + x)], hg::to_rgb565(balanced, 10));
        }
}

}  // namespace

namespace {

// docs/camera.md section 8.4: how far the raw chain's RGB565 frame is from the RGB565 frame of the
// RGB image itself (the system's RGB runs), in the gray the Harris core sees. Deterministic,
// so asserted at the measured figures.
struct GrayError {
    long pixels = 0;
    long equal_words = 0;
    double mean_abs = 0;
    int max_abs = 0;
};

GrayError chain_error(const cv::Mat& rgb, P p) {
    const std::vector<uint16_t> raw_run = hg::camera_front(hg::bayer_mosaic(rgb, p), p, {}, 8);
    const std::vector<uint16_t> rgb_run = hg::rgb888_to_rgb565(rgb);
    GrayError e;
    long sum = 0;
    for (size_t i = 0; i < raw_run.size(); ++i) {
        const int d = std::abs(static_cast<int>(hg::rgb565_to_gray(raw_run[i])) -
                               static_cast<int>(hg::rgb565_to_gray(rgb_run[i])));
        sum += d;
        e.max_abs = std::max(e.max_abs, d);
        e.equal_words += raw_run[i] == rgb_run[i];
    }
    e.pixels = static_cast<long>(raw_run.size());
    e.mean_abs = static_cast<double>(sum) / static_cast<double>(e.pixels);
    return e;
}

TEST(CameraGolden, RawChainAgainstTheRgbImage) {
    struct Measured {
        long equal_words;
        double mean_abs;  // to 1e-4
        int max_abs;
    };
    // Per pattern RGGB, GRBG, GBRG, BGGR.
    const std::vector<std::pair<cv::Mat, std::vector<Measured>>> cases = {
        {helios::camera_scenes::fruits(),
         {{5211, 3.2205, 79}, {5149, 3.2354, 108}, {5199, 3.2407, 99}, {5168, 3.2348, 91}}},
        {helios::camera_scenes::aero1_rgb(),
         {{101855, 2.7121, 61}, {101724, 2.7098, 58}, {101443, 2.7144, 59}, {101735, 2.7117, 59}}}};
    for (const auto& [rgb, measured] : cases)
        for (size_t k = 0; k < kAllPatterns.size(); ++k) {
            const P p = kAllPatterns[k];
            const GrayError e = chain_error(rgb, p);
            std::cout << "[ chain ] " << rgb.cols << "x" << rgb.rows << " "
                      << helios::formats::camera::pattern_name(p) << ": " << e.equal_words << " of "
                      << e.pixels << " words equal, gray |error| mean " << e.mean_abs << " max "
                      << e.max_abs << "\n";
            EXPECT_EQ(e.equal_words, measured[k].equal_words);
            EXPECT_NEAR(e.mean_abs, measured[k].mean_abs, 1e-4);
            EXPECT_EQ(e.max_abs, measured[k].max_abs);
        }
}

}  // namespace
