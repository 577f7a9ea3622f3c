// SPDX-License-Identifier: Apache-2.0
// streak_finder RTL (8 colors) against the golden model: exact streams, framing errors, and
// overflow that is never silent.
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "color_scenes.hpp"
#include "helios/formats/framing.hpp"
#include "helios/tb/gtest_support.hpp"
#include "streak_bench.hpp"
#include "streak_check.hpp"

namespace {

using namespace helios::tb;
using namespace helios::tb::color;
namespace fr = helios::formats::framing;

class StreakStall : public ::testing::TestWithParam<StallMode> {};

// Sparse masks: runs at both row ends, one-pixel runs, overlapping colors, several sizes
// (the 640x480 maximum, an odd one, the 2x1 minimum); every word must match.
TEST_P(StreakStall, BlobFramesBitExact) {
    const StallMode mode = GetParam();
    const uint64_t seed = seed_from_env(900 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    StreakBench b(make_stall(mode, seed), seed);
    const std::vector<LabelFrame> frames{
        blob_labels(640, 480, 8, seed), blob_labels(97, 31, 8, seed + 1),
        LabelFrame{{0xff, 0x0f}, 2, 1}, blob_labels(33, 7, 8, seed + 2)};
    for (const LabelFrame& f : frames)
        ASSERT_TRUE(b.frame(f, 20 * f.labels.size())) << "source hang";
    ASSERT_TRUE(b.drain(100000)) << "hang: " << b.scoreboard().summary();
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    EXPECT_EQ(b.sim().dut().overflow_count_o, 0u);
    EXPECT_EQ(b.sim().dut().overflow_o, 0);
    EXPECT_EQ(b.sim().dut().frame_err_o, 0);
    EXPECT_GT(b.scoreboard().matched(), 100u);
}

// Dense masks with back-pressure: the FIFO overflows; what arrives must be the golden stream
// minus whole words, with every loss counted and every end of frame present.
TEST_P(StreakStall, CheckerboardOverflowIsCounted) {
    const StallMode mode = GetParam();
    const uint64_t seed = seed_from_env(950 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    StreakBench b(make_stall(mode, seed), seed);
    b.set_exact(false);
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(b.frame(checker_labels(64 + i, 16, 8), 100000));
    ASSERT_TRUE(b.drain_quiet(50, 1000000));
    const auto& d = b.sim().dut();
    EXPECT_TRUE(
        lossy_stream_ok(b.model().out(), b.sink().beats(), d.overflow_count_o, d.overflow_o != 0));
    // 8 colors ending a run every other pixel is 4 words per clock: it must overflow.
    EXPECT_GT(d.overflow_count_o, 0u);
    EXPECT_EQ(d.frame_err_o, 0);
}

INSTANTIATE_TEST_SUITE_P(Modes, StreakStall, ::testing::ValuesIn(all_stall_modes()),
                         helios::tb::gtest::StallModeName{});

TEST(StreakOverflow, EndOfFrameSurvivesAStallOfAWholeFrame) {
    // The sink takes nothing until the frame is in: 16 FIFO places, thousands of records.
    StreakBench b({}, 5, /*add_sink=*/false);
    b.set_exact(false);
    ASSERT_TRUE(b.frame(checker_labels(64, 32, 8), 10000));
    ASSERT_TRUE(b.sim().run_until([] { return false; }, 100) == false);
    b.attach_sink();
    ASSERT_TRUE(b.drain_quiet(50, 10000));
    const auto& d = b.sim().dut();
    EXPECT_TRUE(
        lossy_stream_ok(b.model().out(), b.sink().beats(), d.overflow_count_o, d.overflow_o != 0));
    ASSERT_FALSE(b.sink().beats().empty());
    EXPECT_TRUE(b.sink().beats().back().last);
    EXPECT_LE(b.sink().received(), 16u * 8u + 1u) << "more words than the FIFO could have held";
}

TEST(StreakOverflow, ClearThenExactAgain) {
    StreakBench b({}, 6);
    b.set_exact(false);
    ASSERT_TRUE(b.frame(checker_labels(40, 8, 8), 10000));
    ASSERT_TRUE(b.drain_quiet(50, 10000));
    auto& d = b.sim().dut();
    ASSERT_TRUE(
        lossy_stream_ok(b.model().out(), b.sink().beats(), d.overflow_count_o, d.overflow_o != 0));
    ASSERT_GT(d.overflow_count_o, 0u);
    d.err_clear_i = 1;
    b.sim().tick();
    d.err_clear_i = 0;
    EXPECT_EQ(d.overflow_count_o, 0u);
    EXPECT_EQ(d.overflow_o, 0);
    // A sparse frame afterwards comes out complete.
    const size_t before = b.sink().beats().size();
    const size_t golden_before = b.model().out().size();
    ASSERT_TRUE(b.frame(blob_labels(200, 50, 8, 6), 100000));
    ASSERT_TRUE(b.drain_quiet(50, 100000));
    const std::vector<Beat> got(b.sink().beats().begin() + static_cast<long>(before),
                                b.sink().beats().end());
    ASSERT_EQ(got.size(), b.model().out().size() - golden_before);
    for (size_t i = 0; i < got.size(); ++i) {
        const auto& w = b.model().out()[golden_before + i];
        EXPECT_EQ(got[i], (Beat{w.data, w.last, w.user})) << "word " << i;
    }
    EXPECT_EQ(d.overflow_count_o, 0u);
}

class StreakFraming : public ::testing::TestWithParam<StallMode> {};

// Pixels outside a frame, a misplaced tlast, a frame cut short by the next tuser (with runs
// open), and a frame with nothing in it: words and error flags as the golden model says.
TEST_P(StreakFraming, BrokenStreamsFollowTheSpec) {
    const StallMode mode = GetParam();
    const uint64_t seed = seed_from_env(990 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    StreakBench b(make_stall(mode, seed), seed);
    auto& d = b.sim().dut();
    const int w = 10, h = 4;
    d.width_i = w;
    d.height_i = h;
    for (int i = 0; i < 3; ++i) b.push_beat(0x5a, false, false, w, h);  // outside a frame
    // A frame cut after 2.5 rows, colors 0..2 open at the cut, tlast once in the wrong place.
    for (int i = 0; i < 25; ++i) {
        const int x = i % w;
        b.push_beat(static_cast<uint8_t>(x >= 3 ? 0x07 : 0x80), x == w - 1 || i == 13, i == 0, w,
                    h);
    }
    // The frame that cut it, complete (runs of three in two colors: sparse enough that no
    // stall pattern overflows), then an empty one.
    for (int i = 0; i < w * h; ++i)
        b.push_beat(static_cast<uint8_t>(((i / 3) & 1) ? 0x21 : 0x00), i % w == w - 1, i == 0, w,
                    h);
    for (int i = 0; i < w * h; ++i) b.push_beat(0, i % w == w - 1, i == 0, w, h);
    ASSERT_TRUE(b.drain(10000)) << "hang: " << b.scoreboard().summary();
    EXPECT_EQ(d.overflow_count_o, 0u);
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    EXPECT_EQ(d.frame_err_o, b.model().frame_err());
    EXPECT_EQ(b.model().frame_err(), fr::kErrSofLate | fr::kErrEolEarly | fr::kErrSofEarly);
    d.err_clear_i = 1;
    b.sim().tick();
    d.err_clear_i = 0;
    b.sim().tick();
    EXPECT_EQ(d.frame_err_o, 0);
}

INSTANTIATE_TEST_SUITE_P(Modes, StreakFraming, ::testing::ValuesIn(all_stall_modes()),
                         helios::tb::gtest::StallModeName{});

// docs/framing.md section 2: an error raised in the cycle err_clear_i is high stays set, the
// older ones go.
TEST(StreakFraming, ClearInTheCycleOfANewErrorKeepsTheNewOne) {
    StreakBench b({}, 4);
    auto& d = b.sim().dut();
    d.width_i = 10;
    d.height_i = 4;
    b.push_beat(0, false, false, 10, 4);  // outside a frame
    ASSERT_TRUE(b.drain(100));
    ASSERT_EQ(d.frame_err_o, fr::kErrSofLate);
    // The source is idle: drive one beat by hand, a tuser with tlast and an illegal width,
    // in the cycle of the clear.
    d.s_axis_tvalid = 1;
    d.s_axis_tuser = 1;
    d.s_axis_tlast = 1;
    d.s_axis_tdata = 0;
    d.width_i = 1;
    d.err_clear_i = 1;
    b.sim().tick();
    d.err_clear_i = 0;
    EXPECT_EQ(d.frame_err_o, fr::kErrEolEarly | fr::kErrSize);
}

TEST(StreakFraming, BadSizeUsesTheMaximum) {
    StreakBench b({}, 3);
    LabelFrame f = blob_labels(640, 480, 8, 3);
    auto& d = b.sim().dut();
    d.width_i = 1;  // below the minimum of 2
    d.height_i = 480;
    for (int i = 0; i < 640 * 480; ++i)
        b.push_beat(f.labels[static_cast<size_t>(i)], i % 640 == 639, i == 0, 1, 480);
    ASSERT_TRUE(b.drain(2000000)) << b.scoreboard().summary();
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    EXPECT_EQ(d.frame_err_o, fr::kErrSize);
    EXPECT_EQ(b.model().frame_err(), fr::kErrSize);
}

TEST(StreakCycles, RecordTwoCyclesAfterItsPixelAndOnePixelPerClock) {
    StreakBench b({}, 2);
    // One record, ended by the zero at pixel 1; the end of frame after pixel 15.
    LabelFrame f{std::vector<uint8_t>(16, 0), 8, 2};
    f.labels[0] = 1;
    ASSERT_TRUE(b.frame(f, 1000));
    ASSERT_TRUE(b.drain(1000));
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    ASSERT_EQ(b.sink().received(), 2u);
    const uint64_t first_in = b.source().first_cycle();
    EXPECT_EQ(b.source().last_cycle() - first_in, 15u) << "one pixel per clock";
    EXPECT_EQ(static_cast<int64_t>(b.sink().beat_cycles()[0] - first_in),
              1 + StreakBench::kLatency);
    EXPECT_EQ(static_cast<int64_t>(b.sink().beat_cycles()[1] - b.source().last_cycle()),
              StreakBench::kLatency);
}

}  // namespace
