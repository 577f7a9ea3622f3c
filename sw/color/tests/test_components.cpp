// SPDX-License-Identifier: Apache-2.0
// Connected components from streaks against cv::connectedComponentsWithStats on real and
// adversarial masks.
#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/golden/hsv.hpp"
#include "helios/golden/hsv_threshold.hpp"
#include "helios/golden/rgb565.hpp"
#include "helios/golden/streak.hpp"
#include "helios/sw/color/components.hpp"
#include "helios/tb/vectors.hpp"

namespace {

using namespace helios::sw::color;
using Stat = std::tuple<int, int, int, int, int64_t>;  // left, top, width, height, area

// The streaks of a 0/1 mask, made by the golden streak finder (color 0).
std::vector<Streak> streaks_of(const cv::Mat& mask) {
    std::vector<uint8_t> labels(mask.begin<uint8_t>(), mask.end<uint8_t>());
    for (auto& l : labels) l = l ? 1 : 0;
    std::vector<Streak> out;
    for (const auto& g : helios::golden::find_streaks(labels, mask.cols, mask.rows, 1))
        out.push_back(Streak{g.color, g.y, g.x_start, g.x_end});
    return out;
}

std::vector<Stat> opencv_stats(const cv::Mat& mask, int connectivity) {
    cv::Mat labels, stats, centroids;
    const int n =
        cv::connectedComponentsWithStats(mask, labels, stats, centroids, connectivity, CV_32S);
    std::vector<Stat> out;
    for (int i = 1; i < n; ++i)  // 0 is the background
        out.emplace_back(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                         stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT),
                         stats.at<int>(i, cv::CC_STAT_AREA));
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<Stat> our_stats(const std::vector<Component>& comps) {
    std::vector<Stat> out;
    for (const Component& c : comps)
        out.emplace_back(c.x_min, c.y_min, c.x_max - c.x_min + 1, c.y_max - c.y_min + 1, c.mass);
    std::sort(out.begin(), out.end());
    return out;
}

// Compares sorted statistics (label numbers differ) for both connectivities; returns the
// component counts {4, 8} for the caller's own expectations.
std::pair<size_t, size_t> expect_like_opencv(const cv::Mat& mask) {
    const std::vector<Streak> s = streaks_of(mask);
    const auto c4 = connected_components(s, {Connectivity::Four, 1});
    const auto c8 = connected_components(s, {Connectivity::Eight, 1});
    EXPECT_EQ(our_stats(c4), opencv_stats(mask, 4)) << "4-connectivity";
    EXPECT_EQ(our_stats(c8), opencv_stats(mask, 8)) << "8-connectivity";
    return {c4.size(), c8.size()};
}

cv::Mat blank(int w, int h) {
    return cv::Mat::zeros(h, w, CV_8UC1);
}

TEST(Components, UShapesAreOneComponent) {
    cv::Mat m = blank(40, 30);
    // A U opening upwards and one opening downwards: the arms meet only in the last row scanned
    // (or the first), which an append-only list would get wrong.
    cv::rectangle(m, {2, 2}, {4, 20}, 255, cv::FILLED);
    cv::rectangle(m, {12, 2}, {14, 20}, 255, cv::FILLED);
    cv::rectangle(m, {2, 20}, {14, 22}, 255, cv::FILLED);
    cv::rectangle(m, {20, 5}, {36, 7}, 255, cv::FILLED);
    cv::rectangle(m, {20, 5}, {21, 28}, 255, cv::FILLED);
    cv::rectangle(m, {35, 5}, {36, 28}, 255, cv::FILLED);
    cv::rectangle(m, {28, 5}, {29, 28}, 255, cv::FILLED);  // a W: three arms
    EXPECT_EQ(expect_like_opencv(m), (std::pair<size_t, size_t>{2, 2}));
}

TEST(Components, Spiral) {
    cv::Mat m = blank(64, 64);
    // A square spiral: each arm turns right; the whole thing is one component.
    int x0 = 1, y0 = 1, x1 = 62, y1 = 62;
    while (x1 - x0 > 4 && y1 - y0 > 4) {
        cv::line(m, {x0, y0}, {x1, y0}, 255);
        cv::line(m, {x1, y0}, {x1, y1}, 255);
        cv::line(m, {x1, y1}, {x0, y1}, 255);
        cv::line(m, {x0, y1}, {x0, y0 + 2}, 255);
        cv::line(m, {x0, y0 + 2}, {x0 + 2, y0 + 2}, 255);
        x0 += 2;
        y0 += 2;
        x1 -= 2;
        y1 -= 2;
    }
    EXPECT_EQ(expect_like_opencv(m).second, 1u);
}

TEST(Components, Checkerboard) {
    cv::Mat m = blank(33, 17);
    for (int y = 0; y < m.rows; ++y)
        for (int x = 0; x < m.cols; ++x) m.at<uint8_t>(y, x) = ((x + y) & 1) ? 255 : 0;
    // 4-connected every pixel is alone; 8-connected the diagonals join them all.
    EXPECT_EQ(expect_like_opencv(m),
              (std::pair<size_t, size_t>{static_cast<size_t>(cv::countNonZero(m)), 1}));
}

TEST(Components, OnePixelComponentsAndFullMask) {
    cv::Mat dots = blank(20, 20);
    for (int y = 0; y < 20; y += 3)
        for (int x = 0; x < 20; x += 3) dots.at<uint8_t>(y, x) = 255;
    EXPECT_EQ(expect_like_opencv(dots), (std::pair<size_t, size_t>{49, 49}));
    cv::Mat full(23, 61, CV_8UC1, cv::Scalar(255));
    EXPECT_EQ(expect_like_opencv(full), (std::pair<size_t, size_t>{1, 1}));
    EXPECT_EQ(expect_like_opencv(blank(5, 5)), (std::pair<size_t, size_t>{0, 0}));
}

TEST(Components, RandomMasks) {
    std::mt19937_64 rng(11);
    for (int i = 0; i < 20; ++i) {
        cv::Mat m = blank(50 + i, 30 + i);
        const unsigned density = 1 + static_cast<unsigned>(i % 4);  // 1/16 .. 4/16 .. then noise
        for (auto it = m.begin<uint8_t>(); it != m.end<uint8_t>(); ++it)
            *it = (rng() % 8) < density ? 255 : 0;
        expect_like_opencv(m);
    }
}

TEST(Components, RealImageMasks) {
    for (const char* name : {"aero1_640x480.png", "aero3_640x480.png", "fruits_160x120.png"}) {
        cv::Mat bgr = helios::tb::vectors::load(name, helios::tb::vectors::Channels::kColor);
        ASSERT_FALSE(bgr.empty()) << name;
        cv::Mat rgb;
        cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
        const cv::Mat hsv = helios::golden::rgb565_to_hsv(helios::golden::rgb888_to_rgb565(rgb),
                                                          rgb.cols, rgb.rows);
        const std::vector<helios::golden::HsvBounds> boxes{{170, 10, 60, 255, 40, 255, true},
                                                           {20, 40, 40, 255, 40, 255, true},
                                                           {0, 179, 0, 60, 100, 200, true}};
        const std::vector<uint8_t> labels = helios::golden::hsv_labels(hsv, boxes);
        for (int c = 0; c < 3; ++c) {
            cv::Mat m = blank(rgb.cols, rgb.rows);
            for (size_t p = 0; p < labels.size(); ++p) m.data[p] = ((labels[p] >> c) & 1) ? 255 : 0;
            SCOPED_TRACE(std::string(name) + " color " + std::to_string(c));
            expect_like_opencv(m);
        }
    }
}

TEST(Components, CentresMassThresholdAndColors) {
    // A 3x3 square and an L of mass 4 in color 1, one pixel of color 0.
    const std::vector<Streak> s{{1, 0, 0, 2}, {1, 1, 0, 2}, {1, 2, 0, 2},
                                {1, 5, 0, 0}, {1, 6, 0, 2}, {0, 9, 9, 9}};
    const auto all = connected_components(s);
    ASSERT_EQ(all.size(), 3u);
    EXPECT_EQ(all[0].color, 0);
    EXPECT_EQ(all[1].mass, 9);
    EXPECT_DOUBLE_EQ(all[1].box_x, 1.0);
    EXPECT_DOUBLE_EQ(all[1].centroid_y, 1.0);
    // The L: box centre (1, 5.5), centroid ((0 + 0+1+2) / 4, (5 + 6*3) / 4).
    EXPECT_DOUBLE_EQ(all[2].box_x, 1.0);
    EXPECT_DOUBLE_EQ(all[2].box_y, 5.5);
    EXPECT_DOUBLE_EQ(all[2].centroid_x, 0.75);
    EXPECT_DOUBLE_EQ(all[2].centroid_y, 5.75);
    const auto big = connected_components(s, {Connectivity::Eight, 5});
    ASSERT_EQ(big.size(), 1u);
    EXPECT_EQ(big[0].mass, 9);
}

TEST(Components, DecodeWords) {
    const std::vector<StreakWord> w{{helios::formats::color::pack_streak({3, 17, 5, 9}), false},
                                    {helios::formats::color::frame_end(2, true), true},
                                    {helios::formats::color::frame_end(0, false), true}};
    const auto f = decode_streak_words(w);
    ASSERT_EQ(f.size(), 2u);
    ASSERT_EQ(f[0].streaks.size(), 1u);
    EXPECT_EQ(f[0].streaks[0], (Streak{3, 17, 5, 9}));
    EXPECT_EQ(f[0].count, 2u);
    EXPECT_TRUE(f[0].dropped);
    EXPECT_FALSE(f[0].complete());
    EXPECT_TRUE(f[1].complete());
}

}  // namespace
