// SPDX-License-Identifier: Apache-2.0
// Words of the color cores: the RGB565 pixel, the HSV pixel, and the streak finder's records and
// end-of-frame word.
#pragma once

#include <cstdint>

#include "helios/formats/field.hpp"

namespace helios::formats::color {

// The camera's pixel (s_axis of rgb565_to_gray, rgb565_to_hsv, color_path):
// {R[4:0], G[5:0], B[4:0]}.
inline constexpr unsigned kRgb565Bits = 16;
using Rgb565B = Field<0, 5>;
using Rgb565G = Field<5, 6>;
using Rgb565R = Field<11, 5>;

struct Rgb565 {
    uint8_t r = 0;  // 0..31
    uint8_t g = 0;  // 0..63
    uint8_t b = 0;  // 0..31
    friend bool operator==(const Rgb565&, const Rgb565&) = default;
};
constexpr uint16_t pack_rgb565(Rgb565 p) {
    return static_cast<uint16_t>(Rgb565R::put(p.r) | Rgb565G::put(p.g) | Rgb565B::put(p.b));
}
constexpr Rgb565 unpack_rgb565(uint64_t w) {
    return {static_cast<uint8_t>(Rgb565R::get(w)), static_cast<uint8_t>(Rgb565G::get(w)),
            static_cast<uint8_t>(Rgb565B::get(w))};
}

// rgb565_to_hsv's output: {V[7:0], S[7:0], H[7:0]}, H in 0..179 (OpenCV's byte order).
inline constexpr unsigned kHsvBits = 24;
using HsvH = Field<0, 8>;
using HsvS = Field<8, 8>;
using HsvV = Field<16, 8>;

struct Hsv {
    uint8_t h = 0;  // 0..179
    uint8_t s = 0;  // 0..255
    uint8_t v = 0;  // 0..255
    friend bool operator==(const Hsv&, const Hsv&) = default;
};
constexpr uint32_t pack_hsv(Hsv p) {
    return static_cast<uint32_t>(HsvH::put(p.h) | HsvS::put(p.s) | HsvV::put(p.v));
}
constexpr Hsv unpack_hsv(uint64_t w) {
    return {static_cast<uint8_t>(HsvH::get(w)), static_cast<uint8_t>(HsvS::get(w)),
            static_cast<uint8_t>(HsvV::get(w))};
}

// A run of one color in one row, x_start..x_end inclusive: what the streak finder reports
// and what software's connected components are built from.
struct Streak {
    int color = 0;
    int y = 0;
    int x_start = 0;
    int x_end = 0;  // >= x_start
    friend bool operator==(const Streak&, const Streak&) = default;
};

// streak_finder's m_axis (docs/color.md section 3.3). A record (tlast = 0):
// {color[2:0], y[8:0], x_start[9:0], x_end[9:0]}; the frame's end (tlast = 1):
// {dropped, 7'b0, count[23:0]}.
inline constexpr unsigned kStreakWordBits = 32;
using StreakXEnd = Field<0, 10>;
using StreakXStart = Field<10, 10>;
using StreakY = Field<20, 9>;
using StreakColor = Field<29, 3>;
using FrameEndCount = Field<0, 24>;
using FrameEndDropped = Field<31, 1>;

constexpr uint32_t pack_streak(const Streak& s) {
    return static_cast<uint32_t>(StreakColor::put(static_cast<uint64_t>(s.color)) |
                                 StreakY::put(static_cast<uint64_t>(s.y)) |
                                 StreakXStart::put(static_cast<uint64_t>(s.x_start)) |
                                 StreakXEnd::put(static_cast<uint64_t>(s.x_end)));
}
constexpr Streak unpack_streak(uint64_t w) {
    return {static_cast<int>(StreakColor::get(w)), static_cast<int>(StreakY::get(w)),
            static_cast<int>(StreakXStart::get(w)), static_cast<int>(StreakXEnd::get(w))};
}
constexpr uint32_t frame_end(uint64_t count, bool dropped) {
    return static_cast<uint32_t>(FrameEndCount::put(count) | FrameEndDropped::put(dropped ? 1 : 0));
}

}  // namespace helios::formats::color
