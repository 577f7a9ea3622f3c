// SPDX-License-Identifier: Apache-2.0
// Writes per-color HSV bounds into the packed setting ports of hsv_threshold and color_path.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <type_traits>

#include "helios/golden/hsv_threshold.hpp"

namespace helios::tb::color {

// Color c goes to bits [8c+7:8c] of each bound port and bit c of color_en_i; colors the
// span does not cover are disabled.
template <class Dut>
void apply_bounds(Dut& d, std::span<const golden::HsvBounds> colors) {
    if (colors.size() > 8) throw std::invalid_argument("apply_bounds: at most 8 colors");
    uint64_t en = 0, hl = 0, hh = 0, sl = 0, sh = 0, vl = 0, vh = 0;
    for (size_t c = 0; c < colors.size(); ++c) {
        const golden::HsvBounds& b = colors[c];
        const unsigned at = static_cast<unsigned>(8 * c);
        en |= uint64_t{b.enabled} << c;
        hl |= uint64_t{b.h_lo} << at;
        hh |= uint64_t{b.h_hi} << at;
        sl |= uint64_t{b.s_lo} << at;
        sh |= uint64_t{b.s_hi} << at;
        vl |= uint64_t{b.v_lo} << at;
        vh |= uint64_t{b.v_hi} << at;
    }
    // The ports are as wide as the model's COLORS; bits beyond it must stay 0 (Verilator does not
    // mask).
    d.color_en_i = static_cast<std::remove_reference_t<decltype(d.color_en_i)>>(en);
    d.h_lo_i = static_cast<std::remove_reference_t<decltype(d.h_lo_i)>>(hl);
    d.h_hi_i = static_cast<std::remove_reference_t<decltype(d.h_hi_i)>>(hh);
    d.s_lo_i = static_cast<std::remove_reference_t<decltype(d.s_lo_i)>>(sl);
    d.s_hi_i = static_cast<std::remove_reference_t<decltype(d.s_hi_i)>>(sh);
    d.v_lo_i = static_cast<std::remove_reference_t<decltype(d.v_lo_i)>>(vl);
    d.v_hi_i = static_cast<std::remove_reference_t<decltype(d.v_hi_i)>>(vh);
}

}  // namespace helios::tb::color
