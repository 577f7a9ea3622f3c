// SPDX-License-Identifier: Apache-2.0
// Golden model of hsv_threshold, from docs/color.md section 2.
#include "helios/golden/hsv_threshold.hpp"

#include <stdexcept>

namespace helios::golden {

bool in_bounds(Hsv p, const HsvBounds& b) {
    if (!b.enabled) return false;
    const bool hue_ok =
        b.h_lo <= b.h_hi ? (b.h_lo <= p.h && p.h <= b.h_hi) : (p.h >= b.h_lo || p.h <= b.h_hi);
    return hue_ok && b.s_lo <= p.s && p.s <= b.s_hi && b.v_lo <= p.v && p.v <= b.v_hi;
}

uint8_t hsv_label(Hsv p, std::span<const HsvBounds> colors) {
    if (colors.size() > 8)
        throw std::invalid_argument("helios::golden::hsv_label: at most 8 colors");
    unsigned label = 0;
    for (size_t c = 0; c < colors.size(); ++c)
        if (in_bounds(p, colors[c])) label |= 1u << c;
    return static_cast<uint8_t>(label);
}

std::vector<uint8_t> hsv_labels(const cv::Mat& hsv, std::span<const HsvBounds> colors) {
    if (hsv.empty() || hsv.type() != CV_8UC3)
        throw std::invalid_argument("helios::golden::hsv_labels: need a non-empty CV_8UC3 image");
    std::vector<uint8_t> out;
    out.reserve(hsv.total());
    for (int y = 0; y < hsv.rows; ++y) {
        const auto* row = hsv.ptr<cv::Vec3b>(y);
        for (int x = 0; x < hsv.cols; ++x)
            out.push_back(hsv_label(Hsv{row[x][0], row[x][1], row[x][2]}, colors));
    }
    return out;
}

}  // namespace helios::golden
