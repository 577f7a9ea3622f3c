// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: splitting the streak finder's record stream into frames (docs/color.md 3.3).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "helios/sw/color/streak.hpp"

namespace hc = helios::sw::color;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // Five bytes a word: four of data, one whose low bit is tlast.
    std::vector<hc::StreakWord> words(size / 5);
    size_t ends = 0;
    for (size_t i = 0; i < words.size(); ++i) {
        std::memcpy(&words[i].data, data + 5 * i, 4);
        words[i].last = (data[5 * i + 4] & 1) != 0;
        ends += words[i].last ? 1 : 0;
    }
    const auto frames = hc::decode_streak_words(words);
    if (frames.size() != ends) std::abort();
    size_t records = 0;
    for (const auto& f : frames) records += f.streaks.size();
    if (records + ends > words.size()) std::abort();
    return 0;
}
