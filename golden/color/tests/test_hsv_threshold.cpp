// SPDX-License-Identifier: Apache-2.0
// The threshold golden model against cv::inRange on the same bounds (wrapping hue as two ranges
// ORed).
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/golden/hsv.hpp"
#include "helios/golden/hsv_threshold.hpp"
#include "helios/golden/rgb565.hpp"
#include "helios/tb/vectors.hpp"

namespace {

using helios::golden::HsvBounds;

cv::Mat in_range(const cv::Mat& hsv, const HsvBounds& b) {
    cv::Mat m;
    if (!b.enabled) return cv::Mat::zeros(hsv.size(), CV_8UC1);
    if (b.h_lo <= b.h_hi) {
        cv::inRange(hsv, cv::Scalar(b.h_lo, b.s_lo, b.v_lo), cv::Scalar(b.h_hi, b.s_hi, b.v_hi), m);
    } else {
        cv::Mat a, c;
        cv::inRange(hsv, cv::Scalar(b.h_lo, b.s_lo, b.v_lo), cv::Scalar(255, b.s_hi, b.v_hi), a);
        cv::inRange(hsv, cv::Scalar(0, b.s_lo, b.v_lo), cv::Scalar(b.h_hi, b.s_hi, b.v_hi), c);
        cv::bitwise_or(a, c, m);
    }
    return m;
}

// Settings of every kind: the thesis's red (wrapping) and cyan, narrow, empty, full, disabled.
std::vector<HsvBounds> test_bounds() {
    return {
        {170, 10, 100, 255, 60, 255, true},  // red, wraps through 0
        {80, 100, 80, 255, 60, 255, true},   // cyan
        {0, 179, 0, 255, 0, 255, true},      // everything
        {30, 30, 0, 255, 0, 255, true},      // one hue
        {20, 40, 200, 100, 0, 255, true},    // empty (s_lo > s_hi)
        {0, 179, 0, 255, 0, 255, false},     // disabled
        {179, 0, 1, 254, 1, 254, true},      // wraps, just 179 and 0
        {100, 140, 50, 150, 20, 200, true},
    };
}

void expect_matches_in_range(const cv::Mat& hsv) {
    const std::vector<HsvBounds> bounds = test_bounds();
    const std::vector<uint8_t> labels = helios::golden::hsv_labels(hsv, bounds);
    for (size_t c = 0; c < bounds.size(); ++c) {
        const cv::Mat ref = in_range(hsv, bounds[c]);
        int diff = 0;
        for (int y = 0; y < hsv.rows; ++y)
            for (int x = 0; x < hsv.cols; ++x) {
                const bool g = (labels[static_cast<size_t>(y) * static_cast<size_t>(hsv.cols) +
                                       static_cast<size_t>(x)] >>
                                c) &
                               1;
                diff += g != (ref.at<uint8_t>(y, x) != 0);
            }
        EXPECT_EQ(diff, 0) << "color " << c;
    }
}

TEST(GoldenThreshold, EveryHsvTripleEqualsInRange) {
    // All 180 * 256 * 256 HSV values, not only those the converter produces.
    cv::Mat hsv(180 * 256, 256, CV_8UC3);
    for (int h = 0; h < 180; ++h)
        for (int s = 0; s < 256; ++s)
            for (int v = 0; v < 256; ++v) hsv.at<cv::Vec3b>(h * 256 + s, v) = cv::Vec3b(h, s, v);
    expect_matches_in_range(hsv);
}

TEST(GoldenThreshold, PhotographEqualsInRange) {
    cv::Mat bgr =
        helios::tb::vectors::load("fruits_160x120.png", helios::tb::vectors::Channels::kColor);
    ASSERT_FALSE(bgr.empty());
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    expect_matches_in_range(
        helios::golden::rgb565_to_hsv(helios::golden::rgb888_to_rgb565(rgb), rgb.cols, rgb.rows));
}

TEST(GoldenThreshold, WrapIsOneSetting) {
    const HsvBounds red{170, 10, 0, 255, 0, 255, true};
    EXPECT_TRUE(helios::golden::in_bounds({175, 9, 9}, red));
    EXPECT_TRUE(helios::golden::in_bounds({0, 9, 9}, red));
    EXPECT_TRUE(helios::golden::in_bounds({10, 9, 9}, red));
    EXPECT_FALSE(helios::golden::in_bounds({11, 9, 9}, red));
    EXPECT_FALSE(helios::golden::in_bounds({169, 9, 9}, red));
}

}  // namespace
