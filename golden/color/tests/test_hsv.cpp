// SPDX-License-Identifier: Apache-2.0
// The HSV golden model against docs/color.md's examples and against OpenCV's
// cv::cvtColor(COLOR_RGB2HSV).
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/golden/hsv.hpp"
#include "helios/golden/rgb565.hpp"
#include "helios/tb/vectors.hpp"

namespace {

using helios::golden::Hsv;

// Pixels where the golden HSV image and OpenCV's differ in any channel.
int differing_pixels(const cv::Mat& golden_hsv, const cv::Mat& rgb888) {
    cv::Mat ref;
    cv::cvtColor(rgb888, ref, cv::COLOR_RGB2HSV);
    cv::Mat diff;
    cv::absdiff(golden_hsv, ref, diff);
    cv::Mat any;
    cv::transform(diff, any, cv::Matx13f(1, 1, 1));
    return cv::countNonZero(any);
}

TEST(GoldenHsv, DivisionTables) {
    EXPECT_EQ(helios::golden::hsv_sdiv(0), 0);
    EXPECT_EQ(helios::golden::hsv_sdiv(1), 1044480);
    EXPECT_EQ(helios::golden::hsv_sdiv(3), 348160);
    EXPECT_EQ(helios::golden::hsv_sdiv(255), 4096);
    EXPECT_EQ(helios::golden::hsv_hdiv(0), 0);
    EXPECT_EQ(helios::golden::hsv_hdiv(1), 122880);
    EXPECT_EQ(helios::golden::hsv_hdiv(7), 17554);
    EXPECT_EQ(helios::golden::hsv_hdiv(255), 482);
    EXPECT_THROW(helios::golden::hsv_sdiv(256), std::out_of_range);
    // docs/color.md 1.2: no entry is an exact half, so lrint on OpenCV's doubles gives the same.
    for (int i = 1; i < 256; ++i) {
        EXPECT_EQ(helios::golden::hsv_sdiv(i), cv::saturate_cast<int>((255 << 12) / (1. * i))) << i;
        EXPECT_EQ(helios::golden::hsv_hdiv(i), cv::saturate_cast<int>((180 << 12) / (6. * i))) << i;
    }
}

TEST(GoldenHsv, DocumentedExamples) {
    EXPECT_EQ(helios::golden::rgb565_to_hsv(0x0000), (Hsv{0, 0, 0}));
    EXPECT_EQ(helios::golden::rgb565_to_hsv(0xFFFF), (Hsv{0, 0, 255}));
    EXPECT_EQ(helios::golden::rgb565_to_hsv(0xF800), (Hsv{0, 255, 255}));
    EXPECT_EQ(helios::golden::rgb565_to_hsv(0x07E0), (Hsv{60, 255, 255}));
    EXPECT_EQ(helios::golden::rgb565_to_hsv(0x001F), (Hsv{120, 255, 255}));
    EXPECT_EQ(helios::golden::rgb565_to_hsv(0x07FF), (Hsv{90, 255, 255}));
    EXPECT_EQ(helios::formats::color::pack_hsv(Hsv{1, 2, 3}), 0x030201u);
}

TEST(GoldenHsv, EveryRgb565ColorEqualsOpenCv) {
    std::vector<uint16_t> all(65536);
    for (uint32_t i = 0; i < all.size(); ++i) all[i] = static_cast<uint16_t>(i);
    const cv::Mat rgb = helios::golden::rgb565_to_rgb888(all, 256, 256);
    const cv::Mat hsv = helios::golden::rgb565_to_hsv(all, 256, 256);
    EXPECT_EQ(differing_pixels(hsv, rgb), 0) << "of 65536 RGB565 colors";
}

TEST(GoldenHsv, EveryRgb888ColorEqualsOpenCv) {
    // The arithmetic of section 1.3 alone, on all 2^24 inputs (a 4096x4096 image).
    cv::Mat rgb(4096, 4096, CV_8UC3), hsv(4096, 4096, CV_8UC3);
    for (int y = 0; y < 4096; ++y)
        for (int x = 0; x < 4096; ++x) {
            const uint32_t i = static_cast<uint32_t>(y) * 4096u + static_cast<uint32_t>(x);
            const cv::Vec3b p(static_cast<uint8_t>(i >> 16), static_cast<uint8_t>(i >> 8),
                              static_cast<uint8_t>(i));
            rgb.at<cv::Vec3b>(y, x) = p;
            const Hsv q = helios::golden::rgb888_to_hsv(p[0], p[1], p[2]);
            hsv.at<cv::Vec3b>(y, x) = cv::Vec3b(q.h, q.s, q.v);
        }
    EXPECT_EQ(differing_pixels(hsv, rgb), 0) << "of 16777216 RGB888 colors";
}

class GoldenHsvImage : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenHsvImage, EqualsOpenCvOnEveryPixel) {
    cv::Mat bgr = helios::tb::vectors::load(GetParam(), helios::tb::vectors::Channels::kColor);
    ASSERT_FALSE(bgr.empty()) << GetParam();
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    const std::vector<uint16_t> rgb565 = helios::golden::rgb888_to_rgb565(rgb);
    const cv::Mat expanded = helios::golden::rgb565_to_rgb888(rgb565, rgb.cols, rgb.rows);
    EXPECT_EQ(differing_pixels(helios::golden::rgb565_to_hsv(rgb565, rgb.cols, rgb.rows), expanded),
              0);
}

INSTANTIATE_TEST_SUITE_P(Vectors, GoldenHsvImage,
                         ::testing::Values("aero1_640x480.png", "aero3_640x480.png",
                                           "aero1_crop_61x23.png", "aero1_crop_17x9.png",
                                           "fruits_160x120.png"),
                         [](const auto& info) {
                             std::string n = info.param.substr(0, info.param.find('.'));
                             for (char& c : n)
                                 if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

}  // namespace
