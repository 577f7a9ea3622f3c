// SPDX-License-Identifier: Apache-2.0
// The RGB565-to-gray golden model (docs/rgb565_to_gray.md) against OpenCV 4.6's cvtColor.
#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/golden/rgb565.hpp"
#include "helios/tb/vectors.hpp"

namespace hg = helios::golden;

TEST(Rgb565, ExpansionByBitReplication) {
    EXPECT_EQ(hg::rgb565_to_rgb888(0x0000), cv::Vec3b(0, 0, 0));
    EXPECT_EQ(hg::rgb565_to_rgb888(0xFFFF), cv::Vec3b(255, 255, 255));
    EXPECT_EQ(hg::rgb565_to_rgb888(0xF800), cv::Vec3b(255, 0, 0));  // R[15:11]
    EXPECT_EQ(hg::rgb565_to_rgb888(0x07E0), cv::Vec3b(0, 255, 0));  // G[10:5]
    EXPECT_EQ(hg::rgb565_to_rgb888(0x001F), cv::Vec3b(0, 0, 255));  // B[4:0]
    // R5 = 16, G6 = 32, B5 = 16: 10000 -> 10000100 = 132, 100000 -> 10000010 = 130.
    EXPECT_EQ(hg::rgb565_to_rgb888(0x8410), cv::Vec3b(132, 130, 132));
    // R5 = 1, G6 = 1, B5 = 1: 00001 -> 00001000 = 8, 000001 -> 00000100 = 4.
    EXPECT_EQ(hg::rgb565_to_rgb888(0x0821), cv::Vec3b(8, 4, 8));
    EXPECT_EQ(hg::rgb565_to_gray(0x0000), 0);
    EXPECT_EQ(hg::rgb565_to_gray(0xFFFF), 255);
    // Pure red: (9798 * 255 + 16384) >> 15 = 76; green: 150; blue: 29.
    EXPECT_EQ(hg::rgb565_to_gray(0xF800), 76);
    EXPECT_EQ(hg::rgb565_to_gray(0x07E0), 150);
    EXPECT_EQ(hg::rgb565_to_gray(0x001F), 29);
}

TEST(Rgb565, FieldPositionsAgreeWithOpenCV) {
    // OpenCV's BGR565 unpacking fills the low bits with zeros; its high bits must be ours.
    cv::Mat words(256, 256, CV_16UC1);
    for (int v = 0; v < 65536; ++v) words.at<uint16_t>(v >> 8, v & 255) = static_cast<uint16_t>(v);
    cv::Mat as2(256, 256, CV_8UC2, words.data);  // the little-endian bytes OpenCV expects
    cv::Mat cv_rgb;
    cv::cvtColor(as2, cv_rgb, cv::COLOR_BGR5652RGB);
    int bad = 0;
    for (int v = 0; v < 65536; ++v) {
        const cv::Vec3b ours = hg::rgb565_to_rgb888(static_cast<uint16_t>(v));
        const cv::Vec3b theirs = cv_rgb.at<cv::Vec3b>(v >> 8, v & 255);
        bad += (ours[0] & 0xF8) != theirs[0] || (ours[1] & 0xFC) != theirs[1] ||
               (ours[2] & 0xF8) != theirs[2];
    }
    EXPECT_EQ(bad, 0);
}

TEST(Rgb565, AllWordsMatchCvtColorRgb2Gray) {
    // Every RGB565 value, expanded by the golden model, converted by OpenCV: 0 differences.
    std::vector<uint16_t> all(65536);
    for (int v = 0; v < 65536; ++v) all[v] = static_cast<uint16_t>(v);
    const cv::Mat rgb = hg::rgb565_to_rgb888(all, 256, 256);
    cv::Mat cv_gray;
    cv::cvtColor(rgb, cv_gray, cv::COLOR_RGB2GRAY);
    const cv::Mat ours = hg::rgb565_to_gray(all, 256, 256);
    int differing = 0;
    for (int v = 0; v < 65536; ++v) {
        const uint8_t g = hg::rgb565_to_gray(static_cast<uint16_t>(v));
        differing += g != cv_gray.at<uint8_t>(v >> 8, v & 255);
        EXPECT_EQ(g, ours.at<uint8_t>(v >> 8, v & 255));
    }
    EXPECT_EQ(differing, 0);
    std::cout << "[ rgb565   ] 65536 words, " << differing << " differ from cvtColor(RGB2GRAY)\n";
    RecordProperty("rgb565_differing", std::to_string(differing));
}

TEST(Rgb565, AllRgb888TriplesMatchCvtColorRgb2Gray) {
    // The weights themselves, over all 2^24 RGB888 values: 9798/19235/3735 >> 15 is exactly
    // OpenCV 4.6; the 14-bit set 4899/9617/1868 (R2Y, G2Y, B2Y: OpenCV's YUV weights) is not.
    cv::Mat rgb(4096, 4096, CV_8UC3);
    for (int i = 0; i < (1 << 24); ++i) {
        rgb.at<cv::Vec3b>(i >> 12, i & 4095) = cv::Vec3b(i >> 16, (i >> 8) & 255, i & 255);
    }
    cv::Mat cv_gray;
    cv::cvtColor(rgb, cv_gray, cv::COLOR_RGB2GRAY);
    long differing = 0, differing14 = 0;
    for (int i = 0; i < (1 << 24); ++i) {
        const int r = i >> 16, g = (i >> 8) & 255, b = i & 255;
        const uint8_t want = cv_gray.at<uint8_t>(i >> 12, i & 4095);
        differing += hg::rgb888_to_gray(r, g, b) != want;
        differing14 += ((4899 * r + 9617 * g + 1868 * b + 8192) >> 14) != want;
    }
    EXPECT_EQ(differing, 0);
    EXPECT_GT(differing14, 0);
    std::cout << "[ rgb888   ] 2^24 triples: golden weights differ on " << differing
              << ", 14-bit weights would differ on " << differing14 << "\n";
    RecordProperty("rgb888_differing", std::to_string(differing));
    RecordProperty("rgb888_differing_14bit_weights", std::to_string(differing14));
}

TEST(Rgb565, TruncationAndRoundTrip) {
    EXPECT_EQ(hg::rgb888_to_rgb565(255, 255, 255), 0xFFFF);
    EXPECT_EQ(hg::rgb888_to_rgb565(7, 3, 7), 0x0000);
    EXPECT_EQ(hg::rgb888_to_rgb565(8, 4, 8), 0x0821);
    EXPECT_EQ(hg::rgb888_to_rgb565(0x80, 0x80, 0x80), 0x8410);
    for (int v = 0; v < 65536; ++v) {
        const cv::Vec3b p = hg::rgb565_to_rgb888(static_cast<uint16_t>(v));
        ASSERT_EQ(hg::rgb888_to_rgb565(p[0], p[1], p[2]), v);
    }
    // The whole-image truncation is OpenCV's RGB -> BGR565 packing.
    cv::Mat rgb(64, 64, CV_8UC3);
    cv::randu(rgb, 0, 256);
    cv::Mat cv565;
    cv::cvtColor(rgb, cv565, cv::COLOR_RGB2BGR565);
    const std::vector<uint16_t> ours = hg::rgb888_to_rgb565(rgb);
    ASSERT_EQ(ours.size(), 64u * 64u);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            EXPECT_EQ(ours[y * 64 + x], cv565.at<uint16_t>(y, x) & 0xFFFF) << x << "," << y;
}

TEST(Rgb565, ColorVector) {
    const cv::Mat bgr =
        helios::tb::vectors::load("fruits_160x120.png", helios::tb::vectors::Channels::kColor);
    ASSERT_FALSE(bgr.empty()) << "vectors/fruits_160x120.png";
    ASSERT_EQ(bgr.size(), cv::Size(160, 120));
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    const std::vector<uint16_t> words = hg::rgb888_to_rgb565(rgb);
    const cv::Mat gray = hg::rgb565_to_gray(words, 160, 120);
    cv::Mat cv_gray;
    cv::cvtColor(hg::rgb565_to_rgb888(words, 160, 120), cv_gray, cv::COLOR_RGB2GRAY);
    EXPECT_EQ(cv::countNonZero(gray != cv_gray), 0);
    // 565 quantisation moves the gray value of the original RGB888 image by at most 5 levels:
    // a channel changes by at most 7 (R, B) or 3 (G) levels, 0.299*7 + 0.587*3 + 0.114*7 = 4.65,
    // plus the rounding of the two gray values.
    cv::Mat direct;
    cv::cvtColor(rgb, direct, cv::COLOR_RGB2GRAY);
    double maxdiff = 0;
    cv::minMaxLoc(cv::abs(cv::Mat_<int>(gray) - cv::Mat_<int>(direct)), nullptr, &maxdiff);
    EXPECT_LE(maxdiff, 5);
}

TEST(Rgb565, Validation) {
    EXPECT_THROW(hg::rgb565_to_gray(std::vector<uint16_t>(5), 2, 3), std::invalid_argument);
    EXPECT_THROW(hg::rgb565_to_rgb888(std::vector<uint16_t>(6), 0, 6), std::invalid_argument);
    EXPECT_THROW(hg::rgb888_to_rgb565(cv::Mat(2, 2, CV_8UC1)), std::invalid_argument);
    EXPECT_THROW(hg::rgb888_to_rgb565(cv::Mat()), std::invalid_argument);
}
