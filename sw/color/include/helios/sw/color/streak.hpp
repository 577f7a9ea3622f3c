// SPDX-License-Identifier: Apache-2.0
// A streak (a run of one color in one row) and the record words the streak finder sends
// (docs/color.md 3.3).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "helios/formats/color.hpp"

namespace helios::sw::color {

using formats::color::Streak;

// One frame as read from the record stream.
struct StreakFrame {
    std::vector<Streak> streaks;
    uint32_t count = 0;    // records the hardware found in the frame (from the end-of-frame word)
    bool dropped = false;  // the hardware lost some of them (overflow)
    // Every record of the frame arrived: count == streaks.size() and nothing dropped.
    bool complete() const { return !dropped && count == streaks.size(); }
    friend bool operator==(const StreakFrame&, const StreakFrame&) = default;
};

// A word and whether it was the end of a frame (tlast).
struct StreakWord {
    uint32_t data = 0;
    bool last = false;
};

// Splits a record stream into frames; records after the last end-of-frame word are ignored.
std::vector<StreakFrame> decode_streak_words(std::span<const StreakWord> words);

}  // namespace helios::sw::color
