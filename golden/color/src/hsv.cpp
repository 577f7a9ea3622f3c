// SPDX-License-Identifier: Apache-2.0
// Golden model of rgb565_to_hsv, written from docs/color.md section 1 as plain arithmetic.
#include "helios/golden/hsv.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "helios/golden/rgb565.hpp"

namespace helios::golden {
namespace {

// round(n / i) for i >= 1; docs/color.md 1.2 shows no entry is an exact half, so rounding
// half up here equals OpenCV's round-to-nearest on doubles.
constexpr int round_div(int n, int i) {
    return (2 * n + i) / (2 * i);
}

constexpr std::array<int, 256> make_table(int numerator) {
    std::array<int, 256> t{};
    for (int i = 1; i < 256; ++i) t[static_cast<size_t>(i)] = round_div(numerator, i);
    return t;
}

constexpr std::array<int, 256> kSdiv = make_table(255 << kHsvShift);
constexpr std::array<int, 256> kHdiv = make_table((kHueRange << kHsvShift) / 6);

static_assert(kSdiv[1] == 1044480 && kSdiv[255] == 4096);
static_assert(kHdiv[1] == 122880 && kHdiv[255] == 482);

int table_at(const std::array<int, 256>& t, int i, const char* what) {
    if (i < 0 || i > 255)
        throw std::out_of_range(std::string("helios::golden::") + what + ": " + std::to_string(i));
    return t[static_cast<size_t>(i)];
}

}  // namespace

int hsv_sdiv(int i) {
    return table_at(kSdiv, i, "hsv_sdiv");
}
int hsv_hdiv(int i) {
    return table_at(kHdiv, i, "hsv_hdiv");
}

Hsv rgb888_to_hsv(uint8_t r8, uint8_t g8, uint8_t b8) {
    const int r = r8, g = g8, b = b8;
    const int v = std::max({r, g, b});
    const int d = v - std::min({r, g, b});
    constexpr int half = 1 << (kHsvShift - 1);
    const int s = (d * kSdiv[static_cast<size_t>(v)] + half) >> kHsvShift;
    int n = 0;
    if (v == r)
        n = g - b;
    else if (v == g)
        n = b - r + 2 * d;
    else
        n = r - g + 4 * d;
    // C++20 defines >> on negative values as arithmetic: floor division, as the spec says.
    int h = (n * kHdiv[static_cast<size_t>(d)] + half) >> kHsvShift;
    if (h < 0) h += kHueRange;
    return Hsv{static_cast<uint8_t>(h), static_cast<uint8_t>(s), static_cast<uint8_t>(v)};
}

Hsv rgb565_to_hsv(uint16_t rgb565) {
    const cv::Vec3b p = rgb565_to_rgb888(rgb565);
    return rgb888_to_hsv(p[0], p[1], p[2]);
}

cv::Mat rgb565_to_hsv(const std::vector<uint16_t>& rgb565, int width, int height) {
    if (width <= 0 || height <= 0 ||
        rgb565.size() != static_cast<size_t>(width) * static_cast<size_t>(height))
        throw std::invalid_argument(
            "helios::golden::rgb565_to_hsv: " + std::to_string(rgb565.size()) + " words for a " +
            std::to_string(width) + "x" + std::to_string(height) + " image");
    // A camera word has 65,536 values: the model of one word (rgb565_to_hsv(uint16_t)) is
    // applied to each of them once per process, and an image is one look-up per pixel, ten
    // times faster than its branches per pixel (docs/performance.md).
    static const std::vector<cv::Vec3b> table = [] {
        std::vector<cv::Vec3b> t(65536);
        for (uint32_t w = 0; w < t.size(); ++w) {
            const Hsv p = rgb565_to_hsv(static_cast<uint16_t>(w));
            t[w] = cv::Vec3b(p.h, p.s, p.v);
        }
        return t;
    }();
    cv::Mat out(height, width, CV_8UC3);
    auto* dst = out.ptr<cv::Vec3b>(0);  // a fresh Mat is continuous
    for (size_t i = 0; i < rgb565.size(); ++i) dst[i] = table[rgb565[i]];
    return out;
}

}  // namespace helios::golden
