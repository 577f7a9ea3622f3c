// SPDX-License-Identifier: Apache-2.0
// A read-only view of an 8-bit gray image, as the template matcher stores it in SRAM.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace helios::sw {

// Row-major, `width` pixels per row, no padding: the layout of the images the vision hardware
// keeps for software (sw::system::Device::gray_images) and of a continuous cv::Mat.
struct GrayView {
    std::span<const uint8_t> pixels;
    int width = 0;
    int height = 0;

    bool empty() const { return width <= 0 || height <= 0; }
    // True iff the view holds width x height pixels.
    bool consistent() const {
        return !empty() &&
               pixels.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    }
    int at(int x, int y) const {
        return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(x)];
    }
};

// The template matcher's two images of one frame pair: the features' image f (earlier) and the
// search image f+1 (later).
struct ImagePair {
    GrayView earlier;
    GrayView later;
};

}  // namespace helios::sw
