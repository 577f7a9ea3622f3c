// SPDX-License-Identifier: Apache-2.0
// The streak golden model against hand-worked rows, mask reconstruction, and the framing rules.
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "helios/formats/framing.hpp"
#include "helios/golden/streak.hpp"

namespace {

namespace fr = helios::formats::framing;

using helios::golden::Streak;
using helios::golden::StreakFinderModel;
using helios::golden::StreakOut;

TEST(GoldenStreak, HandWorkedRow) {
    // Color 0: 1 1 0 1 0 0 1 1 ; color 1: 0 1 1 1 1 1 1 1
    const std::vector<uint8_t> row{1, 3, 2, 3, 2, 2, 3, 3};
    const std::vector<Streak> s = helios::golden::find_streaks(row, 8, 1, 2);
    const std::vector<Streak> want{{0, 0, 0, 1}, {0, 0, 3, 3}, {0, 0, 6, 7}, {1, 0, 1, 7}};
    EXPECT_EQ(s, want);
}

TEST(GoldenStreak, OrderIsByEndingPixelThenColor) {
    // Color 1's run ends at the zero at x=2, color 0's at the zero at x=3.
    const std::vector<uint8_t> row{3, 3, 1, 0, 0};
    const std::vector<Streak> want{{1, 0, 0, 1}, {0, 0, 0, 2}};
    EXPECT_EQ(helios::golden::find_streaks(row, 5, 1, 2), want);
}

TEST(GoldenStreak, WordLayout) {
    EXPECT_EQ(helios::formats::color::pack_streak({5, 300, 513, 1023}),
              (5u << 29) | (300u << 20) | (513u << 10) | 1023u);
    EXPECT_EQ(helios::formats::color::frame_end(12345, true), 0x80000000u | 12345u);
}

TEST(GoldenStreak, StreaksRebuildTheMask) {
    std::mt19937_64 rng(7);
    const int w = 37, h = 11, colors = 8;
    std::vector<uint8_t> labels(static_cast<size_t>(w * h));
    for (auto& l : labels) l = static_cast<uint8_t>(rng() & rng());
    std::vector<uint8_t> rebuilt(labels.size(), 0);
    for (const Streak& s : helios::golden::find_streaks(labels, w, h, colors)) {
        ASSERT_LE(s.x_start, s.x_end);
        for (int x = s.x_start; x <= s.x_end; ++x) {
            uint8_t& p = rebuilt[static_cast<size_t>(s.y * w + x)];
            ASSERT_FALSE((p >> s.color) & 1) << "overlapping streaks";
            p = static_cast<uint8_t>(p | (1u << s.color));
        }
        // Maximal: the pixels either side are not of the color.
        if (s.x_start > 0) {
            EXPECT_FALSE((labels[static_cast<size_t>(s.y * w + s.x_start - 1)] >> s.color) & 1);
        }
        if (s.x_end < w - 1) {
            EXPECT_FALSE((labels[static_cast<size_t>(s.y * w + s.x_end + 1)] >> s.color) & 1);
        }
    }
    EXPECT_EQ(rebuilt, labels);
}

std::vector<StreakOut> run_frame(StreakFinderModel& m, const std::vector<uint8_t>& labels, int w,
                                 int h) {
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            m.beat(labels[static_cast<size_t>(y * w + x)], x == w - 1, x == 0 && y == 0, w, h);
    return m.out();
}

TEST(GoldenStreak, StreamModelOfACleanFrame) {
    std::mt19937_64 rng(3);
    const int w = 20, h = 6;
    std::vector<uint8_t> labels(static_cast<size_t>(w * h));
    for (auto& l : labels) l = static_cast<uint8_t>(rng() & 3);
    StreakFinderModel m(2, 640, 480);
    const std::vector<StreakOut> out = run_frame(m, labels, w, h);
    const std::vector<Streak> s = helios::golden::find_streaks(labels, w, h, 2);
    ASSERT_EQ(out.size(), s.size() + 1);
    for (size_t i = 0; i < s.size(); ++i)
        EXPECT_EQ(out[i], (StreakOut{helios::formats::color::pack_streak(s[i]), false, i == 0}));
    EXPECT_EQ(out.back(), (StreakOut{static_cast<uint32_t>(s.size()), true, false}));
    EXPECT_EQ(m.frame_err(), 0u);
    EXPECT_FALSE(m.in_frame());
}

TEST(GoldenStreak, EmptyFrameIsOneEndWordWithUser) {
    StreakFinderModel m(2, 640, 480);
    run_frame(m, std::vector<uint8_t>(10, 0), 5, 2);
    ASSERT_EQ(m.out().size(), 1u);
    EXPECT_EQ(m.out()[0], (StreakOut{0, true, true}));
}

TEST(GoldenStreak, CutFrameClosesRunsAndEnds) {
    StreakFinderModel m(1, 640, 480);
    m.beat(0, false, true, 8, 4);   // (0,0)
    m.beat(1, false, false, 8, 4);  // (1,0) opens a run
    m.beat(1, false, false, 8, 4);  // (2,0)
    m.beat(1, false, true, 8, 4);   // tuser: cut; this is (0,0) of the next frame
    const std::vector<StreakOut> want{
        {helios::formats::color::pack_streak({0, 0, 1, 2}), false, true},
        {helios::formats::color::frame_end(1, false), true, false}};
    EXPECT_EQ(m.out(), want);
    EXPECT_EQ(m.frame_err(), fr::kErrSofEarly);
    EXPECT_TRUE(m.in_frame());
}

TEST(GoldenStreak, ErrorsOutsideFrameTlastAndSize) {
    StreakFinderModel m(1, 16, 8);
    m.beat(1, false, false, 8, 4);  // outside a frame: ignored
    EXPECT_EQ(m.frame_err(), fr::kErrSofLate);
    EXPECT_TRUE(m.out().empty());
    m.beat(1, true, true, 8, 4);  // tlast on x = 0 of a width-8 frame
    EXPECT_EQ(m.frame_err(), fr::kErrSofLate | fr::kErrEolEarly);
    StreakFinderModel big(1, 16, 8);
    big.beat(0, false, true, 17, 4);  // too wide: uses 16 x 8
    EXPECT_EQ(big.frame_err(), fr::kErrSize);
    for (int i = 1; i < 16 * 8; ++i) big.beat(0, (i % 16) == 15, false, 0, 0);
    ASSERT_EQ(big.out().size(), 1u);
    EXPECT_TRUE(big.out()[0].last);
}

}  // namespace
