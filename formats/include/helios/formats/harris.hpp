// SPDX-License-Identifier: Apache-2.0
// Words of harris_core's two output streams: the feature word, its end-of-frame marker, the
// strength word.
#pragma once

#include <cstdint>

#include "helios/formats/feature.hpp"
#include "helios/formats/field.hpp"

namespace helios::formats::harris {

// m_axis_feat (docs/harris.md section 2): {strength[12:0], x[9:0], y[8:0]} per feature, then
// one marker with tlast = 1: {13'd0, count[18:0]}, count = features in the frame.
inline constexpr unsigned kWordBits = 32;
using FeatY = Field<0, 9>;
using FeatX = Field<9, 10>;
using FeatStrength = Field<19, 13>;
using MarkerCount = Field<0, 19>;
// m_axis_strength: {3'b0, strength[12:0]} per pixel.
inline constexpr unsigned kStrengthWordBits = 16;
using StrengthValue = Field<0, 13>;

// Inside harris_core: the tag every pipeline item carries from harris_frame_ctrl to the output
// stage, {in_image, y[9:0], x[9:0]}, the raster position at which the item entered (y runs past
// the image during the end-of-frame flush, with in_image low). Not seen outside the core;
// defined here so the RTL has one description of it.
using TagX = Field<0, 10>;
using TagY = Field<10, 10>;
using TagInImage = Field<20, 1>;
inline constexpr unsigned kTagBits = 21;

// Throws std::out_of_range if a field does not fit or strength is 0 (a zero-strength word
// would read as a marker).
inline uint32_t pack(const Feature& f) {
    if (f.strength == 0) throw std::out_of_range("helios::formats::harris: strength 0 is a marker");
    return static_cast<uint32_t>(FeatStrength::put_checked(f.strength, "harris strength") |
                                 FeatX::put_checked(f.x, "harris x") |
                                 FeatY::put_checked(f.y, "harris y"));
}
constexpr Feature unpack(uint64_t word) {
    return Feature{static_cast<uint32_t>(FeatStrength::get(word)),
                   static_cast<uint32_t>(FeatX::get(word)),
                   static_cast<uint32_t>(FeatY::get(word))};
}
constexpr uint32_t marker(uint64_t count) {
    return static_cast<uint32_t>(MarkerCount::put(count));
}
constexpr uint32_t marker_count(uint64_t word) {
    return static_cast<uint32_t>(MarkerCount::get(word));
}

}  // namespace helios::formats::harris
