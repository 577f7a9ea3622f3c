// SPDX-License-Identifier: Apache-2.0
// Golden model of rgb565_to_gray, from docs/rgb565_to_gray.md (see rgb565.hpp).
#include "helios/golden/rgb565.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "helios/formats/color.hpp"

namespace helios::golden {
namespace {

void check_size(size_t words, int width, int height, const char* what) {
    if (width <= 0 || height <= 0 || words != static_cast<size_t>(width) * height) {
        throw std::invalid_argument(
            std::string("helios::golden::") + what + ": " + std::to_string(words) +
            " words for a " + std::to_string(width) + "x" + std::to_string(height) + " image");
    }
}

// The arithmetic of rgb565_to_gray(uint16_t) below, written out in unsigned 32-bit lanes for
// the compiler to vectorise (test Rgb565.AllWordsMatchCvtColorRgb2Gray compares the two on every
// word). Compiled three times like the template matcher's kernel; the loader picks the one the
// CPU runs (32-bit lane multiplies need SSE4.1 or later).
[[gnu::target_clones("arch=x86-64-v4", "avx2", "default")]] void gray_words(const uint16_t* src,
                                                                            size_t n,
                                                                            uint8_t* dst) {
    using formats::color::Rgb565B;
    using formats::color::Rgb565G;
    using formats::color::Rgb565R;
    for (size_t i = 0; i < n; ++i) {
        const uint32_t w = src[i];
        const uint32_t r5 = (w >> Rgb565R::lsb) & Rgb565R::max();
        const uint32_t g6 = (w >> Rgb565G::lsb) & Rgb565G::max();
        const uint32_t b5 = (w >> Rgb565B::lsb) & Rgb565B::max();
        const uint32_t r = (r5 << 3) | (r5 >> 2), g = (g6 << 2) | (g6 >> 4);
        const uint32_t b = (b5 << 3) | (b5 >> 2);
        dst[i] = static_cast<uint8_t>(
            (kGrayWeightR * r + kGrayWeightG * g + kGrayWeightB * b + (1u << (kGrayShift - 1))) >>
            kGrayShift);
    }
}

}  // namespace

cv::Vec3b rgb565_to_rgb888(uint16_t rgb565) {
    const formats::color::Rgb565 p = formats::color::unpack_rgb565(rgb565);
    const unsigned r5 = p.r, g6 = p.g, b5 = p.b;
    return cv::Vec3b(static_cast<uint8_t>((r5 << 3) | (r5 >> 2)),
                     static_cast<uint8_t>((g6 << 2) | (g6 >> 4)),
                     static_cast<uint8_t>((b5 << 3) | (b5 >> 2)));
}

uint8_t rgb888_to_gray(uint8_t r, uint8_t g, uint8_t b) {
    // 23-bit sum at most: 255 * 2^15 + 2^14 < 2^23; the result is at most 255 (no saturation).
    const uint32_t sum = kGrayWeightR * uint32_t{r} + kGrayWeightG * uint32_t{g} +
                         kGrayWeightB * uint32_t{b} + (1u << (kGrayShift - 1));
    return static_cast<uint8_t>(sum >> kGrayShift);
}

uint8_t rgb565_to_gray(uint16_t rgb565) {
    const cv::Vec3b p = rgb565_to_rgb888(rgb565);
    return rgb888_to_gray(p[0], p[1], p[2]);
}

uint16_t rgb888_to_rgb565(uint8_t r, uint8_t g, uint8_t b) {
    return formats::color::pack_rgb565(
        {static_cast<uint8_t>(r >> 3), static_cast<uint8_t>(g >> 2), static_cast<uint8_t>(b >> 3)});
}

std::vector<uint16_t> rgb888_to_rgb565(const cv::Mat& rgb) {
    if (rgb.empty() || rgb.type() != CV_8UC3) {
        throw std::invalid_argument(
            "helios::golden::rgb888_to_rgb565: need a non-empty CV_8UC3 image");
    }
    std::vector<uint16_t> out;
    out.reserve(rgb.total());
    for (int y = 0; y < rgb.rows; ++y) {
        const cv::Vec3b* row = rgb.ptr<cv::Vec3b>(y);
        for (int x = 0; x < rgb.cols; ++x)
            out.push_back(rgb888_to_rgb565(row[x][0], row[x][1], row[x][2]));
    }
    return out;
}

cv::Mat rgb565_to_rgb888(const std::vector<uint16_t>& rgb565, int width, int height) {
    check_size(rgb565.size(), width, height, "rgb565_to_rgb888");
    cv::Mat out(height, width, CV_8UC3);
    for (int y = 0; y < height; ++y) {
        cv::Vec3b* row = out.ptr<cv::Vec3b>(y);
        for (int x = 0; x < width; ++x)
            row[x] = rgb565_to_rgb888(rgb565[static_cast<size_t>(y) * width + x]);
    }
    return out;
}

cv::Mat rgb565_to_gray(const std::vector<uint16_t>& rgb565, int width, int height) {
    check_size(rgb565.size(), width, height, "rgb565_to_gray");
    cv::Mat out(height, width, CV_8UC1);
    gray_words(rgb565.data(), rgb565.size(), out.ptr<uint8_t>(0));  // a fresh Mat is continuous
    return out;
}

}  // namespace helios::golden
