// SPDX-License-Identifier: Apache-2.0
// Test inputs of the camera cores and their golden models: the photographs as raw Bayer frames in
// any pattern and at 8 or 10 bits, seeded noise, and OpenCV's demosaicing of a raw frame.
#pragma once

#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/golden/camera.hpp"

namespace helios::camera_scenes {

inline cv::Mat load_rgb(const std::string& path) {
    const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
    if (bgr.empty()) throw std::runtime_error("cannot read " + path);
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return rgb;
}

// vectors/fruits_160x120.png, R, G, B.
inline cv::Mat fruits() {
    return load_rgb(std::string(HELIOS_VECTORS_DIR) + "/fruits_160x120.png");
}

// OpenCV's colour aero1.jpg (640x480, the gray vectors' source), R, G, B; resized (INTER_AREA)
// when another size is asked for, e.g. the sensor's 752x480.
inline cv::Mat aero1_rgb(int w = 640, int h = 480) {
    cv::Mat rgb = load_rgb(std::string(HELIOS_OPENCV_SAMPLE_DATA) + "/aero1.jpg");
    if (rgb.cols != w || rgb.rows != h) cv::resize(rgb, rgb, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    return rgb;
}

// A grayscale file of vectors/.
inline cv::Mat load_gray(const std::string& name) {
    const std::string path = std::string(HELIOS_VECTORS_DIR) + "/" + name;
    const cv::Mat m = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (m.empty()) throw std::runtime_error("cannot read " + path);
    return m;
}

inline cv::Mat mosaic(const cv::Mat& rgb, golden::BayerPattern p) {
    return golden::bayer_mosaic(rgb, p);
}

// An 8-bit raw frame as the 10-bit sensor words it stands for (CV_16UC1).
inline cv::Mat raw10(const cv::Mat& raw8) {
    return golden::widen_raw(raw8, 10);
}

// Seeded uniform noise of `bits` bits: CV_8UC1 for 8, CV_16UC1 above.
inline cv::Mat noise(int w, int h, int bits, uint64_t seed) {
    cv::Mat m(h, w, bits == 8 ? CV_8UC1 : CV_16UC1);
    std::mt19937_64 rng(seed);
    const uint64_t mask = (uint64_t{1} << bits) - 1;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (bits == 8)
                m.at<uint8_t>(y, x) = static_cast<uint8_t>(rng() & mask);
            else
                m.at<uint16_t>(y, x) = static_cast<uint16_t>(rng() & mask);
        }
    return m;
}

inline uint64_t raw_value(const cv::Mat& raw, int x, int y) {
    return raw.depth() == CV_8U ? raw.at<uint8_t>(y, x) : raw.at<uint16_t>(y, x);
}

// cv::cvtColor's bilinear demosaicing of a raw frame, R, G, B (docs/camera.md section 3.1).
inline cv::Mat opencv_demosaic(const cv::Mat& raw, golden::BayerPattern p) {
    cv::Mat rgb;
    cv::cvtColor(raw, rgb, golden::opencv_bayer_code(p));
    return rgb;
}

}  // namespace helios::camera_scenes
