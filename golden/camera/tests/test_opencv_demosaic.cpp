// SPDX-License-Identifier: Apache-2.0
// The demosaicing model (docs/camera.md section 3) against OpenCV 4.6's bilinear cv::cvtColor
// (COLOR_Bayer..2RGB) on photographs mosaiced into each pattern, random data, flat frames and odd
// sizes, at 8 and 16 bits: the differing pixels are counted, inside and on the border.
#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/golden/camera.hpp"

namespace {

namespace hg = helios::golden;
using P = helios::formats::camera::BayerPattern;
using helios::formats::camera::kAllPatterns;
using helios::formats::camera::pattern_name;

// Section 3.1: OpenCV's code for the pattern, with R, G, B output order.
int opencv_code(P p) {
    switch (p) {
        case P::kRggb:
            return cv::COLOR_BayerRGGB2RGB;
        case P::kGrbg:
            return cv::COLOR_BayerGRBG2RGB;
        case P::kGbrg:
            return cv::COLOR_BayerGBRG2RGB;
        case P::kBggr:
            return cv::COLOR_BayerBGGR2RGB;
    }
    return -1;
}

struct Diff {
    long interior = 0;
    long border = 0;
    long pixels = 0;
};

Diff compare(const cv::Mat& raw, P p) {
    const cv::Mat ours = hg::bayer_demosaic(raw, p);
    cv::Mat theirs;
    cv::cvtColor(raw, theirs, opencv_code(p));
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

cv::Mat load_rgb(const std::string& path) {
    cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
    if (bgr.empty()) throw std::runtime_error("cannot read " + path);
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return rgb;
}

cv::Mat noise(int w, int h, int depth, unsigned bits, uint64_t seed) {
    cv::Mat m(h, w, CV_MAKETYPE(depth, 1));
    std::mt19937_64 rng(seed);
    const uint64_t mask = (uint64_t{1} << bits) - 1;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (depth == CV_8U)
                m.at<uint8_t>(y, x) = static_cast<uint8_t>(rng() & mask);
            else
                m.at<uint16_t>(y, x) = static_cast<uint16_t>(rng() & mask);
        }
    return m;
}

// The figure docs/camera.md section 8 quotes: every pixel of every frame below agrees.
TEST(CameraOpenCV, PhotographsInEveryPatternAgreeEverywhere) {
    const std::string vec = HELIOS_VECTORS_DIR, samples = HELIOS_OPENCV_SAMPLE_DATA;
    std::vector<std::pair<std::string, cv::Mat>> raws;
    for (P p : kAllPatterns) {
        const std::string n(pattern_name(p));
        raws.emplace_back("fruits_160x120 " + n,
                          hg::bayer_mosaic(load_rgb(vec + "/fruits_160x120.png"), p));
        raws.emplace_back("aero1.jpg " + n, hg::bayer_mosaic(load_rgb(samples + "/aero1.jpg"), p));
        cv::Mat rgb16;
        load_rgb(samples + "/aero1.jpg").convertTo(rgb16, CV_16UC3, 1023.0 / 255.0);
        raws.emplace_back("aero1.jpg 10-bit " + n, hg::bayer_mosaic(rgb16, p));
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
    const std::string vec = HELIOS_VECTORS_DIR;
    for (const char* f : {"aero1_640x480.png", "aero3_640x480.png", "aero1_crop_61x23.png",
                          "aero1_crop_17x9.png"}) {
        const cv::Mat raw = cv::imread(vec + "/" + f, cv::IMREAD_GRAYSCALE);
        ASSERT_FALSE(raw.empty()) << f;
        for (P p : kAllPatterns) {
            const Diff d = compare(raw, p);
            EXPECT_EQ(d.interior + d.border, 0) << f << " as " << pattern_name(p);
        }
    }
}

TEST(CameraOpenCV, RandomFlatAndOddSizesAgreeEverywhere) {
    const std::vector<std::pair<int, int>> sizes = {
        {3, 3}, {4, 3}, {3, 4}, {5, 7}, {17, 9}, {61, 23}, {33, 7}, {640, 5}, {6, 480}, {752, 480}};
    long pixels = 0, differing = 0;
    uint64_t seed = 1;
    for (auto [w, h] : sizes)
        for (P p : kAllPatterns) {
            std::vector<cv::Mat> raws = {
                noise(w, h, CV_8U, 8, seed++),           noise(w, h, CV_16U, 10, seed++),
                noise(w, h, CV_16U, 16, seed++),         cv::Mat::zeros(h, w, CV_8UC1),
                cv::Mat(h, w, CV_8UC1, cv::Scalar(255)), cv::Mat(h, w, CV_16UC1, cv::Scalar(1023))};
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
}

}  // namespace
