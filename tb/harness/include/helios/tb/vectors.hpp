// SPDX-License-Identifier: Apache-2.0
// The shipped PNG test vectors read through libpng: tests need no OpenCV imgcodecs (whose
// dependencies cost every test process about 0.2 s of start-up).
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace helios::tb::vectors {

enum class Channels { kGray, kColor };

// vectors/<name> as cv::imread would return it: kGray for an 8-bit grayscale file (CV_8UC1),
// kColor for an 8-bit RGB or grayscale file (CV_8UC3 in OpenCV's BGR order, gray replicated).
// A colour file read as kGray is converted by cv::cvtColor(COLOR_BGR2GRAY). Throws
// std::runtime_error naming the file if it cannot be read or has an alpha channel.
cv::Mat load(const std::string& name, Channels channels = Channels::kGray);

// The same for any PNG file by path.
cv::Mat load_png(const std::string& path, Channels channels = Channels::kGray);

}  // namespace helios::tb::vectors
