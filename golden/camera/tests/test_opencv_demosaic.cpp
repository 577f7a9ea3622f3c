// SPDX-License-Identifier: Apache-2.0
// The demosaicing model (docs/camera.md section 3) against OpenCV 4.6's bilinear cv::cvtColor
// (COLOR_Bayer..2RGB) on photographs mosaiced into each pattern, random data, flat frames and odd
// sizes, at 8 and 16 bits: the differing pixels are counted, inside and on the border.
#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "camera_scenes.hpp"
#include "helios/golden/camera.hpp"

namespace {

namespace hg = helios::golden;
using namespace helios::camera_scenes;
using P = helios::formats::camera::BayerPattern;
using helios::formats::camera::kAllPatterns;
using helios::formats::camera::pattern_name;

struct Diff {
    long interior = 0;
    long border = 0;
    long pixels = 0;
};

Diff compare(const cv::Mat& raw, P p) {
    const cv::Mat ours = hg::bayer_demosaic(raw, p);
    const cv::Mat theirs = opencv_demosaic(raw, p);
    Diff d;
    for (int y = 0; y < raw.rows; ++y)
        for (int x = 0; x < raw.cols; ++x) {
            const bool same = raw.depth() == CV_8U
                                  ? ours.at<cv::Vec3b>(y, x) == theirs.at<cv::Vec3b>(y, x)
                                  : ours.at<cv::Vec3w>(y, x) == theirs.at<cv::Vec3w>(y, x);
            const bool border = x == 0 || y == 0 || x == raw.cols - 1 || y == raw.rows - 1;
            if (!same) ++(border ? d.border : d.interior);
            ++d.pixels;
        }
    return d;
}

// The figure docs/camera.md section 8 quotes: every pixel of every frame below agrees.
TEST(CameraOpenCV, PhotographsInEveryPatternAgreeEverywhere) {
    std::vector<std::pair<std::string, cv::Mat>> raws;
    for (P p : kAllPatterns) {
        const std::string n(pattern_name(p));
        raws.emplace_back("fruits_160x120 " + n, mosaic(fruits(), p));
        raws.emplace_back("aero1.jpg " + n, mosaic(aero1_rgb(), p));
        raws.emplace_back("aero1.jpg 10-bit " + n, raw10(mosaic(aero1_rgb(), p)));
    }
    long interior = 0, border = 0, pixels = 0;
    for (const auto& [name, raw] : raws)
        for (P p : kAllPatterns) {  // each raw frame read as every pattern, right or wrong
            const Diff d = compare(raw, p);
            interior += d.interior;
            border += d.border;
            pixels += d.pixels;
            EXPECT_EQ(d.interior + d.border, 0) << name << " as " << pattern_name(p);
        }
    std::cout << "[ opencv ] photographs: " << pixels << " pixels, " << interior
              << " differ inside, " << border << " on the border\n";
    EXPECT_EQ(pixels, 4L * 4 * (160 * 120 + 2 * 640 * 480));
}

TEST(CameraOpenCV, GrayPhotographsAsRawFramesAgreeEverywhere) {
    long pixels = 0, differing = 0;
    for (const char* f : {"aero1_640x480.png", "aero3_640x480.png", "aero1_crop_61x23.png",
                          "aero1_crop_17x9.png"}) {
        const cv::Mat raw = load_gray(f);
        for (P p : kAllPatterns) {
            const Diff d = compare(raw, p);
            EXPECT_EQ(d.interior + d.border, 0) << f << " as " << pattern_name(p);
            differing += d.interior + d.border;
            pixels += d.pixels;
        }
    }
    std::cout << "[ opencv ] gray photographs as raw frames: " << pixels << " pixels, " << differing
              << " differ\n";
    EXPECT_EQ(pixels, 4L * (2 * 640 * 480 + 61 * 23 + 17 * 9));
}

TEST(CameraOpenCV, RandomFlatAndOddSizesAgreeEverywhere) {
    const std::vector<std::pair<int, int>> sizes = {
        {3, 3}, {4, 3}, {3, 4}, {5, 7}, {17, 9}, {61, 23}, {33, 7}, {640, 5}, {6, 480}, {752, 480}};
    long pixels = 0, differing = 0;
    uint64_t seed = 1;
    for (auto [w, h] : sizes)
        for (P p : kAllPatterns) {
            const std::vector<cv::Mat> raws = {noise(w, h, 8, seed++),
                                               noise(w, h, 10, seed++),
                                               noise(w, h, 16, seed++),
                                               cv::Mat::zeros(h, w, CV_8UC1),
                                               cv::Mat(h, w, CV_8UC1, cv::Scalar(255)),
                                               cv::Mat(h, w, CV_16UC1, cv::Scalar(1023))};
            for (const cv::Mat& raw : raws) {
                const Diff d = compare(raw, p);
                EXPECT_EQ(d.interior + d.border, 0)
                    << w << "x" << h << " " << pattern_name(p) << " depth " << raw.depth();
                differing += d.interior + d.border;
                pixels += d.pixels;
            }
        }
    std::cout << "[ opencv ] random, flat, odd sizes: " << pixels << " pixels, " << differing
              << " differ\n";
    EXPECT_EQ(pixels, 8853480L);
}

}  // namespace
