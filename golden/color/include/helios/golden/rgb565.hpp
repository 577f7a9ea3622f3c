// SPDX-License-Identifier: Apache-2.0
// Bit-exact golden model of rgb565_to_gray (docs/rgb565_to_gray.md).
//
// RGB565 word: R[15:11] G[10:5] B[4:0]. Expansion to RGB888 by bit replication, then the
// fixed-point luma of OpenCV 4.6's 8-bit cv::cvtColor(COLOR_RGB2GRAY):
//   gray = (9798*R8 + 19235*G8 + 3735*B8 + 16384) >> 15.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace helios::golden {

// OpenCV 4.x modules/imgproc/src/color.hpp: RY15, GY15, BY15, gray_shift (they sum to 2^15).
inline constexpr int kGrayWeightR = 9798;
inline constexpr int kGrayWeightG = 19235;
inline constexpr int kGrayWeightB = 3735;
inline constexpr int kGrayShift = 15;

// R8 = R5<<3 | R5>>2, G8 = G6<<2 | G6>>4, B8 = B5<<3 | B5>>2. Returned as (R, G, B):
// element 0 is red (not OpenCV's usual BGR order).
cv::Vec3b rgb565_to_rgb888(uint16_t rgb565);
// The luma of an RGB888 pixel, exactly as cv::cvtColor(COLOR_RGB2GRAY) on CV_8UC3.
uint8_t rgb888_to_gray(uint8_t r, uint8_t g, uint8_t b);
// rgb888_to_gray(rgb565_to_rgb888(rgb565)).
uint8_t rgb565_to_gray(uint16_t rgb565);
// Truncation: {r[7:3], g[7:2], b[7:3]}.
uint16_t rgb888_to_rgb565(uint8_t r, uint8_t g, uint8_t b);

// Whole images. An RGB888 image is CV_8UC3 in R, G, B channel order (cv::imread gives
// B, G, R: convert with cv::cvtColor(COLOR_BGR2RGB) first). RGB565 images are raster-order
// vectors of width*height words. Invalid arguments throw std::invalid_argument.
std::vector<uint16_t> rgb888_to_rgb565(const cv::Mat& rgb);
cv::Mat rgb565_to_rgb888(const std::vector<uint16_t>& rgb565, int width, int height);
cv::Mat rgb565_to_gray(const std::vector<uint16_t>& rgb565, int width, int height);  // CV_8UC1

}  // namespace helios::golden
