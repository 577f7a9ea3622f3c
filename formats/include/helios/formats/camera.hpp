// SPDX-License-Identifier: Apache-2.0
// Words and settings of the camera front end: the sensor word, the Bayer pattern code, the
// demosaiced RGB word and the colour-balance gain (docs/camera.md).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "helios/formats/field.hpp"

namespace helios::formats::camera {

// The MT9V022's DOUT[9:0].
inline constexpr unsigned kSensorBits = 10;

// pattern_i of camera_demosaic: where red sits in the frame's top-left 2x2 cell, bit 0 its
// column and bit 1 its row, so each site's colour follows from two parity compares.
inline constexpr unsigned kPatternBits = 2;
using PatternRedX = Field<0, 1>;
using PatternRedY = Field<1, 1>;

enum class BayerPattern : uint8_t { kRggb = 0, kGrbg = 1, kGbrg = 2, kBggr = 3 };

inline constexpr std::array<BayerPattern, 4> kAllPatterns = {
    BayerPattern::kRggb, BayerPattern::kGrbg, BayerPattern::kGbrg, BayerPattern::kBggr};

constexpr unsigned pattern_code(BayerPattern p) {
    return static_cast<unsigned>(p);
}
constexpr unsigned red_x(BayerPattern p) {
    return static_cast<unsigned>(PatternRedX::get(pattern_code(p)));
}
constexpr unsigned red_y(BayerPattern p) {
    return static_cast<unsigned>(PatternRedY::get(pattern_code(p)));
}

// The colour of the raw sample at (x, y).
enum class Site : uint8_t { kRed, kGreenRedRow, kGreenBlueRow, kBlue };
constexpr Site site(BayerPattern p, int x, int y) {
    const bool col_red = static_cast<unsigned>(x & 1) == red_x(p);
    const bool row_red = static_cast<unsigned>(y & 1) == red_y(p);
    if (col_red && row_red) return Site::kRed;
    if (!col_red && !row_red) return Site::kBlue;
    return row_red ? Site::kGreenRedRow : Site::kGreenBlueRow;
}

constexpr std::string_view pattern_name(BayerPattern p) {
    switch (p) {
        case BayerPattern::kRggb:
            return "RGGB";
        case BayerPattern::kGrbg:
            return "GRBG";
        case BayerPattern::kGbrg:
            return "GBRG";
        case BayerPattern::kBggr:
            return "BGGR";
    }
    return "?";
}
// "RGGB", "GRBG", "GBRG" or "BGGR" (upper case, as configs and the CLI spell them).
constexpr std::optional<BayerPattern> parse_pattern(std::string_view name) {
    for (BayerPattern p : kAllPatterns)
        if (pattern_name(p) == name) return p;
    return std::nullopt;
}

// camera_demosaic's m_axis_tdata and camera_balance's words: {R, G, B} with `bits` per channel
// (the core's DATA_W), channel c at [c*bits +: bits].
inline constexpr unsigned kRgbChannelB = 0;
inline constexpr unsigned kRgbChannelG = 1;
inline constexpr unsigned kRgbChannelR = 2;

struct Rgb {
    uint16_t r = 0;
    uint16_t g = 0;
    uint16_t b = 0;
    friend bool operator==(const Rgb&, const Rgb&) = default;
};
constexpr DynField rgb_channel(unsigned channel, unsigned bits) {
    return {channel * bits, bits};
}
constexpr uint64_t pack_rgb(Rgb p, unsigned bits) {
    return rgb_channel(kRgbChannelR, bits).put(p.r) | rgb_channel(kRgbChannelG, bits).put(p.g) |
           rgb_channel(kRgbChannelB, bits).put(p.b);
}
constexpr Rgb unpack_rgb(uint64_t w, unsigned bits) {
    return {static_cast<uint16_t>(rgb_channel(kRgbChannelR, bits).get(w)),
            static_cast<uint16_t>(rgb_channel(kRgbChannelG, bits).get(w)),
            static_cast<uint16_t>(rgb_channel(kRgbChannelB, bits).get(w))};
}

// gain_r_i / gain_g_i / gain_b_i of camera_balance: unsigned fixed point U4.8.
inline constexpr unsigned kGainBits = 12;
inline constexpr unsigned kGainFracBits = 8;
inline constexpr uint16_t kGainOne = 1u << kGainFracBits;
inline constexpr uint16_t kGainMax = (1u << kGainBits) - 1;

struct Gains {
    uint16_t r = kGainOne;
    uint16_t g = kGainOne;
    uint16_t b = kGainOne;
    friend bool operator==(const Gains&, const Gains&) = default;
};

}  // namespace helios::formats::camera
