// SPDX-License-Identifier: Apache-2.0
// Decoding of the streak finder's record stream (docs/color.md 3.3).
#include "helios/sw/color/streak.hpp"

namespace helios::sw::color {

std::vector<StreakFrame> decode_streak_words(std::span<const StreakWord> words) {
    std::vector<StreakFrame> frames;
    StreakFrame cur;
    for (const StreakWord& w : words) {
        if (w.last) {
            cur.count = static_cast<uint32_t>(formats::color::FrameEndCount::get(w.data));
            cur.dropped = formats::color::FrameEndDropped::get(w.data) != 0;
            frames.push_back(std::move(cur));
            cur = StreakFrame{};
        } else {
            cur.streaks.push_back(formats::color::unpack_streak(w.data));
        }
    }
    return frames;
}

}  // namespace helios::sw::color
