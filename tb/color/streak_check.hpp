// SPDX-License-Identifier: Apache-2.0
// Checks a streak record stream that lost words to overflow against the golden stream: nothing lost
// silently.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "helios/golden/streak.hpp"
#include "helios/tb/axis_signals.hpp"
#include "helios/tb/format.hpp"
#include "helios/tb/gtest_support.hpp"

namespace helios::tb::color {

// Words split into frames at each end-of-frame word.
struct WordFrame {
    std::vector<uint32_t> records;
    uint32_t end = 0;
    bool has_end = false;
    bool first_user = false;
};

inline std::vector<WordFrame> split_frames(const std::vector<Beat>& beats) {
    std::vector<WordFrame> frames(1);
    bool start = true;
    for (const Beat& b : beats) {
        if (start) frames.back().first_user = b.user;
        start = false;
        if (b.last) {
            frames.back().end = static_cast<uint32_t>(b.data);
            frames.back().has_end = true;
            frames.emplace_back();
            start = true;
        } else {
            frames.back().records.push_back(static_cast<uint32_t>(b.data));
        }
    }
    if (frames.back().records.empty() && !frames.back().has_end) frames.pop_back();
    return frames;
}

// The received stream must be the golden one with whole words left out, every end-of-frame word
// present with the golden count, its drop bit set exactly when its frame lost records, tuser on
// each frame's first word, and overflow_count equal to the number of words left out. (Tests that
// call this never stall a whole frame, so no end of frame may be lost.)
inline ::testing::AssertionResult lossy_stream_ok(const std::vector<golden::StreakOut>& golden_out,
                                                  const std::vector<Beat>& got,
                                                  uint64_t overflow_count, bool overflow_o) {
    std::vector<Beat> want;
    for (const auto& g : golden_out) want.push_back(Beat{g.data, g.last, g.user});
    const std::vector<WordFrame> wf = split_frames(want), gf = split_frames(got);
    if (wf.size() != gf.size())
        return ::testing::AssertionFailure()
               << "frames: golden " << wf.size() << ", received " << gf.size();
    uint64_t lost = 0;
    for (size_t f = 0; f < wf.size(); ++f) {
        const WordFrame &w = wf[f], &g = gf[f];
        size_t j = 0;
        for (uint32_t r : g.records) {
            while (j < w.records.size() && w.records[j] != r) ++j;
            if (j == w.records.size())
                return ::testing::AssertionFailure()
                       << "frame " << f << ": record " << hex(r)
                       << " is not in the golden order (duplicated, reordered or wrong)";
            ++j;
        }
        const bool frame_lost = g.records.size() < w.records.size();
        const uint32_t want_end =
            helios::formats::color::frame_end(static_cast<uint32_t>(w.records.size()), frame_lost);
        if (!g.has_end || g.end != want_end)
            return ::testing::AssertionFailure()
                   << "frame " << f << ": end word " << hex(g.end) << ", want " << hex(want_end);
        if (!g.first_user)
            return ::testing::AssertionFailure() << "frame " << f << ": first word without tuser";
        lost += w.records.size() - g.records.size();
    }
    if (lost != overflow_count)
        return ::testing::AssertionFailure() << "overflow_count = " << overflow_count << " but "
                                             << lost << " records are missing";
    if (overflow_o != (lost > 0))
        return ::testing::AssertionFailure()
               << "overflow_o = " << overflow_o << " with " << lost << " missing";
    return ::testing::AssertionSuccess()
           << lost << " of " << want.size() << " words dropped and counted";
}

// For a streak_finder or color_path bench with `frames` frames of `pixels` pixels in all queued,
// sparse enough for the FIFO in every stall mode: runs them, then every record bit-exact,
// nothing dropped, no error flag, every frame's end-of-frame word, more than `min_words` words.
template <class B>
void expect_every_record(B& b, uint64_t pixels, size_t frames, size_t min_words) {
    ASSERT_TRUE(b.run(20 * pixels + 100000)) << "hang: " << b.summary();
    HELIOS_ASSERT_BENCH(b);
    const auto& d = b.sim().dut();
    EXPECT_EQ(d.overflow_count_o, 0u);
    EXPECT_EQ(d.overflow_o, 0);
    EXPECT_EQ(d.frame_err_o, 0);
    EXPECT_EQ(b.sink().last_cycles().size(), frames);
    EXPECT_GT(b.scoreboard().matched(), min_words);
}

}  // namespace helios::tb::color
