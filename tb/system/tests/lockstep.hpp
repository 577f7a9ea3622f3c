// SPDX-License-Identifier: Apache-2.0
// What the system tests share: the moving photograph with the two target dots, and the comparison
// of one frame's results between the golden and the RTL back end.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include <opencv2/imgproc.hpp>

#include "helios/sw/system/device.hpp"

namespace helios::tb::system {

// A colour photograph (BGR) moved by (dx, dy) whole pixels, with the thesis's red and cyan dots
// drawn on it, in R, G, B order.
inline cv::Mat scene_rgb(const cv::Mat& bgr, int dx, int dy, cv::Size size) {
    cv::Mat m(size, CV_8UC3);
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
    cv::warpAffine(bgr, m, shift, size, cv::INTER_NEAREST, cv::BORDER_REFLECT);
    cv::circle(m, {size.width / 3 + dx, size.height / 2 + dy}, 6, {0, 0, 230}, cv::FILLED);
    cv::circle(m, {2 * size.width / 3 + dx, size.height / 2}, 5, {230, 230, 0}, cv::FILLED);
    cv::Mat rgb;
    cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB);
    return rgb;
}

// Every result of one frame, the golden back end's first.
inline void expect_same(const sw::system::HardwareFrame& g, const sw::system::HardwareFrame& r,
                        uint64_t frame) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    EXPECT_EQ(r.index, g.index);
    EXPECT_EQ(r.features, g.features);
    ASSERT_EQ(r.pairs.has_value(), g.pairs.has_value());
    if (g.pairs) {
        EXPECT_EQ(r.pairs->dropped, g.pairs->dropped);
        ASSERT_EQ(r.pairs->pairs.size(), g.pairs->pairs.size());
        for (size_t i = 0; i < g.pairs->pairs.size(); ++i) {
            EXPECT_EQ(r.pairs->pairs[i], g.pairs->pairs[i]) << "pair " << i;
        }
    }
    ASSERT_EQ(r.list.has_value(), g.list.has_value());
    if (g.list) {
        EXPECT_EQ(*r.list, *g.list);
    }
    ASSERT_EQ(r.streaks.has_value(), g.streaks.has_value());
    if (g.streaks) {
        EXPECT_EQ(*r.streaks, *g.streaks);
    }
    ASSERT_EQ(r.mask.has_value(), g.mask.has_value());
    if (g.mask) {
        EXPECT_TRUE(*r.mask == *g.mask) << "the color masks differ";
    }
    EXPECT_EQ(r.status, g.status);
}

}  // namespace helios::tb::system
