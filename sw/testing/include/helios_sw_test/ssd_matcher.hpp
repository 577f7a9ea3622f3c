// SPDX-License-Identifier: Apache-2.0
// A plain C++ stand-in for the template-matching core, to give sub-pixel tests real SSD surfaces.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "helios/formats/tm.hpp"
#include "helios/sw/estimation/types.hpp"

namespace helios_sw_test {

// Not the golden model (that one will follow the RTL's spec): an exhaustive SSD search with the
// thesis's 8 x 8 asymmetric template (columns x-4 .. x+3, rows y-4 .. y+3) over a rectangular
// window of offsets, reporting what the core will report: the integer minimum, its SSD, the
// four neighbours' SSDs and which of them lie inside the window.
struct MatcherConfig {
    int radius_x = 16;  // offsets -radius_x .. radius_x (thesis: a 32 x 64 window)
    int radius_y = 16;
};

inline uint32_t ssd8x8(const cv::Mat& a, int ax, int ay, const cv::Mat& b, int bx, int by) {
    uint32_t s = 0;
    for (int r = -4; r < 4; ++r) {
        const uint8_t* pa = a.ptr<uint8_t>(ay + r);
        const uint8_t* pb = b.ptr<uint8_t>(by + r);
        for (int c = -4; c < 4; ++c) {
            const int d = static_cast<int>(pa[ax + c]) - static_cast<int>(pb[bx + c]);
            s += static_cast<uint32_t>(d * d);
        }
    }
    return s;
}

// The feature at integer (x, y) of `prev`, searched for in `cur`. The caller keeps the window
// inside both images.
inline helios::formats::tm::Pair match_feature(const cv::Mat& prev, const cv::Mat& cur, int x,
                                               int y, const MatcherConfig& m = {}) {
    const int w = 2 * m.radius_x + 1, h = 2 * m.radius_y + 1;
    std::vector<uint32_t> ssd(static_cast<std::size_t>(w * h));
    uint32_t best = std::numeric_limits<uint32_t>::max();
    int bi = 0, bj = 0;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const uint32_t s = ssd8x8(prev, x, y, cur, x + i - m.radius_x, y + j - m.radius_y);
            ssd[static_cast<std::size_t>(j * w + i)] = s;
            if (s < best) {
                best = s;
                bi = i;
                bj = j;
            }
        }
    auto at = [&](int i, int j) {
        return ssd[static_cast<std::size_t>(j * w + i)];
    };
    helios::formats::tm::Pair p{static_cast<uint32_t>(x),
                                static_cast<uint32_t>(y),
                                static_cast<uint32_t>(x + bi - m.radius_x),
                                static_cast<uint32_t>(y + bj - m.radius_y),
                                best,
                                {0, 0, 0, 0},
                                0};
    if (bi > 0) {
        p.ssd_nbr[0] = at(bi - 1, bj);
        p.nbr_valid |= helios::formats::tm::kNbrLeft;
    }
    if (bi < w - 1) {
        p.ssd_nbr[1] = at(bi + 1, bj);
        p.nbr_valid |= helios::formats::tm::kNbrRight;
    }
    if (bj > 0) {
        p.ssd_nbr[2] = at(bi, bj - 1);
        p.nbr_valid |= helios::formats::tm::kNbrUp;
    }
    if (bj < h - 1) {
        p.ssd_nbr[3] = at(bi, bj + 1);
        p.nbr_valid |= helios::formats::tm::kNbrDown;
    }
    return p;
}

// Smooth random texture: blurred white noise stretched to 0..255, corners everywhere.
inline cv::Mat random_texture(std::mt19937_64& rng, int width = 640, int height = 480,
                              double blur_sigma = 2.0) {
    cv::Mat noise(height, width, CV_32F);
    std::normal_distribution<float> n(0.f, 1.f);
    for (int r = 0; r < height; ++r)
        for (int c = 0; c < width; ++c) noise.at<float>(r, c) = n(rng);
    cv::GaussianBlur(noise, noise, cv::Size(), blur_sigma);
    cv::Mat out;
    cv::normalize(noise, out, 0, 255, cv::NORM_MINMAX, CV_8U);
    return out;
}

// Correlated pairs between two frames: strongest corners of `prev` (a stand-in for the Harris
// core), each matched in `cur`. Features too close to the border for the window are skipped.
inline std::vector<helios::formats::tm::Pair> match_frames(const cv::Mat& prev, const cv::Mat& cur,
                                                           int max_features = 120,
                                                           const MatcherConfig& m = {}) {
    std::vector<cv::Point2f> corners;
    cv::goodFeaturesToTrack(prev, corners, max_features * 2, 0.01, 12);
    std::vector<helios::formats::tm::Pair> pairs;
    const int mx = m.radius_x + 6, my = m.radius_y + 6;
    for (const auto& c : corners) {
        const int x = static_cast<int>(std::lround(c.x)), y = static_cast<int>(std::lround(c.y));
        if (x < mx || y < my || x >= prev.cols - mx || y >= prev.rows - my) continue;
        pairs.push_back(match_feature(prev, cur, x, y, m));
        if (static_cast<int>(pairs.size()) >= max_features) break;
    }
    return pairs;
}

}  // namespace helios_sw_test
