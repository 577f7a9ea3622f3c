// SPDX-License-Identifier: Apache-2.0
// Bit-exact golden models of the camera front end's pixel arithmetic (docs/camera.md sections 3,
// 5 and 6): Bayer mosaicing for test inputs, bilinear demosaicing, colour balance, RGB565 packing.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/formats/camera.hpp"

namespace helios::golden {

using formats::camera::BayerPattern;
using formats::camera::Gains;
using formats::camera::Rgb;

// Images with three channels are in R, G, B order (element 0 is red), as in rgb565.hpp. `bits` is
// the cores' DATA_W, 8..16: 8-bit data lives in CV_8U images, wider data in CV_16U ones, every
// value below 2^bits. Invalid arguments throw std::invalid_argument.

// What a sensor behind the colour filter `p` records of an RGB image: each site keeps its own
// channel (section 3.1). CV_8UC3 or CV_16UC3 in, CV_8UC1 or CV_16UC1 out.
cv::Mat bayer_mosaic(const cv::Mat& rgb, BayerPattern p);

// An 8-bit raw frame as `bits`-bit sensor words by bit replication (v << (bits-8) with the top
// bits repeated below), so 0 stays 0 and 255 becomes full scale, and the top 8 bits are v: the
// 10-bit sensor word of an 8-bit test image (and DOUT[9:2] of it gives the image back).
uint16_t widen_sample(uint8_t v, int bits);
cv::Mat widen_raw(const cv::Mat& raw8, int bits);  // CV_8UC1 in; CV_16UC1 out (CV_8UC1 for 8)

// Section 3: bilinear demosaicing of a raw frame (CV_8UC1 or CV_16UC1, at least 3x3) with
// OpenCV's border rule; the result has the input's depth and three channels.
cv::Mat bayer_demosaic(const cv::Mat& raw, BayerPattern p);

// Section 5: min((v * gain + 128) >> 8, 2^bits - 1) per channel.
uint16_t balance_channel(uint16_t v, uint16_t gain, int bits);
cv::Mat color_balance(const cv::Mat& rgb, const Gains& gains, int bits);

// Section 6: the top 5, 6, 5 bits, in formats::color's RGB565 layout.
uint16_t to_rgb565(const Rgb& p, int bits);
std::vector<uint16_t> rgb_to_rgb565(const cv::Mat& rgb, int bits);  // raster order

// The whole chain (demosaic, balance, pack) of a frame the sensor interface delivered whole:
// camera_front's RGB565 frame for the raw frame `raw` (values of `bits` bits).
std::vector<uint16_t> camera_front(const cv::Mat& raw, BayerPattern p, const Gains& gains,
                                   int bits);

// The cv::cvtColor code whose bilinear demosaicing this model reproduces for pattern p, with R, G,
// B output order (docs/camera.md section 3.1; OpenCV names a pattern by other cells).
int opencv_bayer_code(BayerPattern p);

// The {R, G, B} words of camera_demosaic / camera_balance (formats::camera::pack_rgb) in raster
// order, and one pixel of a three-channel image.
std::vector<uint64_t> rgb_words(const cv::Mat& rgb, int bits);
Rgb rgb_at(const cv::Mat& rgb, int x, int y);

}  // namespace helios::golden
