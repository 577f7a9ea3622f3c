// SPDX-License-Identifier: Apache-2.0
// Test images for the cores' tests: the shipped photographs, and seeded patterns that reach the
// corners of the arithmetic.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/tb/vectors.hpp"

namespace helios::tb::images {

// A grayscale file from vectors/ (vectors/README.md says where each comes from).
inline cv::Mat load_vector(const std::string& name) {
    return vectors::load(name);
}

inline cv::Mat checkerboard(int w, int h, int cell, uint8_t dark = 0, uint8_t light = 255) {
    cv::Mat m(h, w, CV_8UC1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            m.at<uint8_t>(y, x) = ((x / cell + y / cell) & 1) ? light : dark;
    return m;
}

inline cv::Mat noise(int w, int h, uint64_t seed) {
    cv::Mat m(h, w, CV_8UC1);
    std::mt19937_64 rng(seed);
    for (auto it = m.begin<uint8_t>(); it != m.end<uint8_t>(); ++it)
        *it = static_cast<uint8_t>(rng());
    return m;
}

inline cv::Mat flat(int w, int h, int v) {
    return cv::Mat(h, w, CV_8UC1, cv::Scalar(v));
}

// Filled rectangles at random angles and grey levels on a grey background.
inline cv::Mat rotated_squares(int w, int h, uint64_t seed) {
    cv::Mat m(h, w, CV_8UC1, cv::Scalar(40));
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> ux(0, static_cast<float>(w)),
        uy(0, static_cast<float>(h)), us(4, 40), ua(0, 90);
    std::uniform_int_distribution<int> uv(0, 255);
    for (int i = 0; i < std::max(3, w * h / 4000); ++i) {
        cv::RotatedRect r({ux(rng), uy(rng)}, {us(rng), us(rng)}, ua(rng));
        cv::Point2f p[4];
        r.points(p);
        std::vector<cv::Point> poly(p, p + 4);
        cv::fillConvexPoly(m, poly, cv::Scalar(uv(rng)));
    }
    return m;
}

// Isolated full-scale pixels on black.
inline cv::Mat bright_pixels(int w, int h, uint64_t seed) {
    cv::Mat m(h, w, CV_8UC1, cv::Scalar(0));
    std::mt19937_64 rng(seed);
    for (int i = 0; i < std::max(2, w * h / 500); ++i)
        m.at<uint8_t>(static_cast<int>(rng() % h), static_cast<int>(rng() % w)) = 255;
    return m;
}

}  // namespace helios::tb::images
