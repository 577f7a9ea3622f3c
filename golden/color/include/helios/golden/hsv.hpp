// SPDX-License-Identifier: Apache-2.0
// Bit-exact golden model of rgb565_to_hsv (docs/color.md section 1): OpenCV's 8-bit RGB2HSV.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/formats/color.hpp"

namespace helios::golden {

// OpenCV 4.6 color_hsv.simd.hpp, RGB2HSV_b: hsv_shift and the 8-bit hue range.
inline constexpr int kHsvShift = 12;
inline constexpr int kHueRange = 180;

using formats::color::Hsv;

// The two 256-entry division tables: round((255 << 12) / i) and round((180 << 12) / (6 i)),
// entry 0 is 0. Throws std::out_of_range outside 0..255.
int hsv_sdiv(int i);
int hsv_hdiv(int i);

Hsv rgb888_to_hsv(uint8_t r, uint8_t g, uint8_t b);
// rgb888_to_hsv of the bit-replicated expansion (helios::golden::rgb565_to_rgb888).
Hsv rgb565_to_hsv(uint16_t rgb565);

// A raster RGB565 frame to a CV_8UC3 image in H, S, V channel order (what cv::cvtColor gives).
cv::Mat rgb565_to_hsv(const std::vector<uint16_t>& rgb565, int width, int height);

}  // namespace helios::golden
