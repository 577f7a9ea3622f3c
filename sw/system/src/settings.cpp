// SPDX-License-Identifier: Apache-2.0
// What every back end refuses: settings the hardware's registers cannot hold.
#include <stdexcept>
#include <string>

#include "helios/formats/registers.hpp"
#include "helios/sw/system/device.hpp"

namespace helios::sw::system {

namespace {

// A two's-complement register field of `bits` bits holds -2^(bits-1) .. 2^(bits-1) - 1.
bool fits_signed(int v, unsigned bits) {
    const int half = 1 << (bits - 1);
    return v >= -half && v < half;
}

}  // namespace

void validate(const Settings& s) {
    namespace hr = formats::regs;
    const auto fail = [](const std::string& what) {
        throw std::invalid_argument("device: " + what);
    };
    if (s.width < kMinFrameWidth || s.width > kMaxFrameWidth || s.height < kMinFrameHeight ||
        s.height > kMaxFrameHeight)
        fail("frame size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
             " is outside " + std::to_string(kMinFrameWidth) + "x" +
             std::to_string(kMinFrameHeight) + " .. " + std::to_string(kMaxFrameWidth) + "x" +
             std::to_string(kMaxFrameHeight));
    if (!hr::HarrisThreshold::fits(s.harris_threshold))
        fail("Harris threshold " + std::to_string(s.harris_threshold) + " does not fit " +
             std::to_string(hr::HarrisThreshold::width) + " bits");
    if (!hr::PqMinDist::fits(s.pq_min_dist))
        fail("priority-queue minimum distance " + std::to_string(s.pq_min_dist) + " does not fit " +
             std::to_string(hr::PqMinDist::width) + " bits");
    if (!fits_signed(s.search_dx, hr::TmSearchDx::width) ||
        !fits_signed(s.search_dy, hr::TmSearchDy::width))
        fail("search offset (" + std::to_string(s.search_dx) + ", " + std::to_string(s.search_dy) +
             ") does not fit " + std::to_string(hr::TmSearchDx::width) + " / " +
             std::to_string(hr::TmSearchDy::width) + " signed bits");
    if (!fits_signed(s.pred_a, hr::TmPred::width) || !fits_signed(s.pred_b, hr::TmPred::width))
        fail("search prediction (" + std::to_string(s.pred_a) + ", " + std::to_string(s.pred_b) +
             ") does not fit " + std::to_string(hr::TmPred::width) + " signed bits");
    for (const HsvBox& b : s.colors)
        if (b.h_lo > 179 || b.h_hi > 179) fail("a color box's hue is outside 0..179");
}

}  // namespace helios::sw::system
