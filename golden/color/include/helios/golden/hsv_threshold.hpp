// SPDX-License-Identifier: Apache-2.0
// Bit-exact golden model of hsv_threshold (docs/color.md section 2): per-color inclusive HSV
// boxes.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/golden/hsv.hpp"

namespace helios::golden {

// One color's setting. h_lo > h_hi is a hue range that wraps through 0 (red).
struct HsvBounds {
    uint8_t h_lo = 0, h_hi = 179;
    uint8_t s_lo = 0, s_hi = 255;
    uint8_t v_lo = 0, v_hi = 255;
    bool enabled = true;
};

bool in_bounds(Hsv p, const HsvBounds& b);
// Bit c is set iff the pixel is in color c's box (at most 8 colors).
uint8_t hsv_label(Hsv p, std::span<const HsvBounds> colors);
// Labels of a CV_8UC3 H, S, V image, raster order.
std::vector<uint8_t> hsv_labels(const cv::Mat& hsv, std::span<const HsvBounds> colors);

}  // namespace helios::golden
