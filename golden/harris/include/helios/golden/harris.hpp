// SPDX-License-Identifier: Apache-2.0
// Bit-exact golden model of harris_core (docs/harris.md sections 1 and 2).
//
// Written from the specification only: it models what the core computes for one frame, not how
// the pipeline computes it (no clock-by-clock behaviour, no stream errors of section 4).
// harris_planes() is section 1 literally, every intermediate as a full-frame plane checked
// against its stated range; harris() computes the same strengths in one pass over the rows,
// fast enough to follow a camera (docs/performance.md), and a test holds the two equal.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/formats/harris.hpp"

namespace helios::golden {

// Legal geometry (docs/harris.md section 2: x is 10 bits, y is 9 bits in a feature word).
inline constexpr int kHarrisMinWidth = 5;
inline constexpr int kHarrisMaxWidth = 1024;
inline constexpr int kHarrisMinHeight = 5;
inline constexpr int kHarrisMaxHeight = 512;
inline constexpr uint16_t kHarrisMaxStrength = 0x1FFF;   // 13-bit field
inline constexpr uint16_t kHarrisMaxThreshold = 0x1FFF;  // threshold_i is 13 bits

// The core's parameters (WIDTH, HEIGHT) and run-time settings (threshold_i, nms_en_i).
struct HarrisConfig {
    int width;
    int height;
    uint16_t threshold = 0;  // a feature needs strength > threshold (0..8191)
    bool nms = false;        // 3x3 non-maximum suppression (section 1.6)
};

// A decoded feature word (helios/formats/harris.hpp packs and unpacks it).
using formats::Feature;

// What the core outputs for one frame.
struct HarrisFrame {
    int width = 0;
    int height = 0;
    std::vector<uint16_t> strength;  // W*H raster, spec 1.4-1.5 (= m_axis_strength_tdata)
    std::vector<uint32_t> features;  // feature words in raster order, spec section 2
    // The end-of-frame marker word: {13'd0, count[18:0]}, count = features.size().
    uint32_t eof_marker() const;
};

// Every intermediate of section 1, W*H rasters, 0 where a value is not defined by the spec
// (gradients outside 1..W-2 x 1..H-2, window sums and responses outside 2..W-3 x 2..H-3).
struct HarrisPlanes {
    int width = 0;
    int height = 0;
    std::vector<uint16_t> gxx, gyy;  // 1.2: [0, 12192]
    std::vector<int16_t> gxy;        // 1.2: pxy / 32 rounded toward 0, [-12192, 12192]
    std::vector<uint32_t> sxx, syy;  // 1.3: [0, 109728]
    std::vector<int32_t> sxy;        // 1.3: [-109728, 109728]
    std::vector<uint16_t> a, b;      // 1.4: Sxx >> 5, Syy >> 5
    std::vector<int16_t> c;          // 1.4: Sxy / 32 rounded toward 0, [-3429, 3429]
    std::vector<int32_t> det;        // 1.4: a*b - c*c
    std::vector<uint16_t> tr;        // 1.4: a + b
    std::vector<int32_t> r;          // 1.4: det - ((41*tr*tr) >> 10)
    std::vector<uint16_t> strength;  // 1.4/1.5: (R > 0) ? R >> 11 : 0 (<= 4821),
                                     //   0 on the 2-pixel frame
    size_t index(int x, int y) const { return static_cast<size_t>(y) * width + x; }
};

// Throws std::invalid_argument (one-line message) unless gray8 is CV_8UC1 and
// 5..1024 x 5..512.
void validate_harris_input(const cv::Mat& gray8);

// Sections 1.1 to 1.5 for one frame.
HarrisPlanes harris_planes(const cv::Mat& gray8);

// The whole core for one frame: strengths and feature words, the strengths equal to
// harris_planes(gray8).strength on every pixel. Throws std::invalid_argument if
// the image is invalid, if its size is not cfg.width x cfg.height, or threshold > 8191.
HarrisFrame harris(const cv::Mat& gray8, const HarrisConfig& cfg);

// Section 1.6 on its own: the feature words (raster order) of a W*H strength raster.
// Pixels on the 2-pixel frame are never features (whatever their strength value).
std::vector<uint32_t> select_features(const std::vector<uint16_t>& strength,
                                      const HarrisConfig& cfg);

}  // namespace helios::golden
