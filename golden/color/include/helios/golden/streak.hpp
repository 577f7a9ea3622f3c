// SPDX-License-Identifier: Apache-2.0
// Bit-exact golden model of streak_finder (docs/color.md section 3): label runs to record words.
#pragma once

#include <cstdint>
#include <vector>

#include "helios/formats/color.hpp"

namespace helios::golden {

using formats::color::Streak;

// The streaks of one clean frame of labels (raster order, bit c = color c), in output order:
// by the pixel that ends the run (a run ending at a zero pixel ends at that pixel, one ending
// at the row end at the last pixel), then by color.
std::vector<Streak> find_streaks(const std::vector<uint8_t>& labels, int width, int height,
                                 int colors);

// One output word with its sideband.
struct StreakOut {
    uint32_t data = 0;
    bool last = false;  // end-of-frame word
    bool user = false;  // first word of a frame
    bool operator==(const StreakOut&) const = default;
};

// The whole stream behaviour of section 3 (framing, errors, records, end of frame) for a
// consumer that never lets the FIFO overflow. Feed every accepted input beat in order.
class StreakFinderModel {
public:
    // max_width/max_height: the core's WIDTH/HEIGHT parameters.
    StreakFinderModel(int colors, int max_width, int max_height);

    // width/height: the width_i/height_i inputs at this beat (used on a frame's first pixel).
    void beat(uint8_t label, bool last, bool user, int width, int height);

    const std::vector<StreakOut>& out() const { return out_; }
    // Sticky helios::formats::framing::kErr* flags (docs/framing.md).
    unsigned frame_err() const { return err_; }
    bool in_frame() const { return in_frame_; }

private:
    void start_frame(int width, int height);
    void pixel(uint8_t label, bool last);
    void emit_record(int color, int x_end);
    void end_frame();

    int colors_, max_w_, max_h_;
    bool in_frame_ = false;
    int w_ = 0, h_ = 0, x_ = 0, y_ = 0;
    std::vector<bool> open_;
    std::vector<int> x_start_;
    uint32_t count_ = 0;
    bool first_word_ = true;
    unsigned err_ = 0;
    std::vector<StreakOut> out_;
};

}  // namespace helios::golden
