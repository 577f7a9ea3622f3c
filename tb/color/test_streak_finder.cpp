// SPDX-License-Identifier: Apache-2.0
// streak_finder RTL (8 colors) against the golden model: exact streams, sizes changing per frame,
// framing errors, and overflow that is never silent.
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
using namespace helios::color_scenes;

HELIOS_STALL_SWEEP(StreakStall);

void push_frames(StreakBench& b, const std::vector<LabelFrame>& frames) {
    for (const LabelFrame& f : frames) b.push_frame(f);
}

// Sparse masks: runs at both row ends, one-pixel runs, overlapping colors, several sizes
// (the 640x480 maximum, an odd one, the 2x1 minimum); every word must match.
TEST_P(StreakStall, BlobFramesBitExact) {
    const uint64_t seed = this->seed(900);
    StreakBench b(stall(seed), seed);
    push_frames(b, {blob_labels(640, 480, 8, seed), blob_labels(97, 31, 8, seed + 1),
                    LabelFrame{{0xff, 0x0f}, 2, 1}, blob_labels(33, 7, 8, seed + 2)});
    expect_every_record(b, b.source().pushed(), 4, 100);
}

// Frames back to back whose sizes change every frame, from the 2x1 minimum to the 640-wide and
// 480-high maxima: each size is on width_i/height_i from the moment the previous frame's first
// pixel has been taken, so a core that sampled them anywhere but at its frame's first pixel
// would cut rows in the wrong place and fail the golden stream.
TEST_P(StreakStall, SizesChangeOnBackToBackFrames) {
    const uint64_t seed = this->seed(960);
    StreakBench b(stall(seed), seed);
    push_frames(b, {blob_labels(97, 31, 8, seed), blob_labels(33, 7, 8, seed + 1),
                    LabelFrame{{0xff, 0x0f}, 2, 1}, blob_labels(640, 3, 8, seed + 2),
                    blob_labels(12, 480, 8, seed + 3), blob_labels(31, 97, 8, seed + 4),
                    blob_labels(2, 1, 8, seed + 5), blob_labels(97, 31, 8, seed + 6),
                    blob_labels(96, 32, 8, seed + 7)});
    expect_every_record(b, b.source().pushed(), 9, 200);
}

// Dense masks with back-pressure: the FIFO overflows; what arrives must be the golden stream
// minus whole words, with every loss counted and every end of frame present.
TEST_P(StreakStall, CheckerboardOverflowIsCounted) {
    const uint64_t seed = this->seed(950);
    StreakBench b(stall(seed), seed);
    b.set_exact(false);
    for (int i = 0; i < 3; ++i) b.push_frame(checker_labels(64 + i, 16, 8));
    ASSERT_TRUE(b.run_quiet(50, 1000000)) << b.summary();
    EXPECT_TRUE(b.ok()) << b.summary();
    const auto& d = b.sim().dut();
    EXPECT_TRUE(
        lossy_stream_ok(b.model().out(), b.sink().beats(), d.overflow_count_o, d.overflow_o != 0));
    // 8 colors ending a run every other pixel is 4 words per clock: it must overflow.
    EXPECT_GT(d.overflow_count_o, 0u);
    EXPECT_EQ(d.frame_err_o, 0);
}

TEST(StreakOverflow, EndOfFrameSurvivesAStallOfAWholeFrame) {
    // The sink takes nothing until the frame is in: 16 FIFO places, thousands of records.
    StreakBench b({}, 5);
    b.set_exact(false);
    b.hold_sink(true);
    b.push_frame(checker_labels(64, 32, 8));
    ASSERT_TRUE(b.sim().run_until([&] { return b.source().idle(); }, 10000));
    ASSERT_TRUE(b.sim().run_until([] { return false; }, 100) == false);
    EXPECT_EQ(b.sink().received(), 0u);
    b.hold_sink(false);
    ASSERT_TRUE(b.run_quiet(50, 10000)) << b.summary();
    EXPECT_TRUE(b.ok()) << b.summary();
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
    b.push_frame(checker_labels(40, 8, 8));
    ASSERT_TRUE(b.run_quiet(50, 10000)) << b.summary();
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
    b.push_frame(blob_labels(200, 50, 8, 6));
    ASSERT_TRUE(b.run_quiet(50, 100000)) << b.summary();
    EXPECT_TRUE(b.ok()) << b.summary();
    const std::vector<Beat> got(b.sink().beats().begin() + static_cast<long>(before),
                                b.sink().beats().end());
    ASSERT_EQ(got.size(), b.model().out().size() - golden_before);
    for (size_t i = 0; i < got.size(); ++i) {
        const auto& w = b.model().out()[golden_before + i];
        EXPECT_EQ(got[i], (Beat{w.data, w.last, w.user})) << "word " << i;
    }
    EXPECT_EQ(d.overflow_count_o, 0u);
}

HELIOS_STALL_SWEEP(StreakFraming);

// Pixels outside a frame, a misplaced tlast, a frame cut short by the next tuser (with runs
// open), and a frame with nothing in it: words and error flags as the golden model says.
TEST_P(StreakFraming, BrokenStreamsFollowTheSpec) {
    const uint64_t seed = this->seed(990);
    StreakBench b(stall(seed), seed);
    auto& d = b.sim().dut();
    const StreakSizes size{10, 4};
    const int w = size.width, h = size.height;
    for (int i = 0; i < 3; ++i) b.push_beat(0x5a, false, false, size);  // outside a frame
    // A frame cut after 2.5 rows, colors 0..2 open at the cut, tlast once in the wrong place.
    for (int i = 0; i < 25; ++i) {
        const int x = i % w;
        b.push_beat(static_cast<uint8_t>(x >= 3 ? 0x07 : 0x80), x == w - 1 || i == 13, i == 0,
                    size);
    }
    // The frame that cut it, complete (runs of three in two colors: sparse enough that no
    // stall pattern overflows), then an empty one.
    for (int i = 0; i < w * h; ++i)
        b.push_beat(static_cast<uint8_t>(((i / 3) & 1) ? 0x21 : 0x00), i % w == w - 1, i == 0,
                    size);
    for (int i = 0; i < w * h; ++i) b.push_beat(0, i % w == w - 1, i == 0, size);
    ASSERT_TRUE(b.run(10000)) << "hang: " << b.summary();
    EXPECT_EQ(d.overflow_count_o, 0u);
    HELIOS_ASSERT_BENCH(b);
    EXPECT_EQ(d.frame_err_o, b.model().frame_err());
    EXPECT_EQ(b.model().frame_err(), fr::kErrSofLate | fr::kErrEolEarly | fr::kErrSofEarly);
    d.err_clear_i = 1;
    b.sim().tick();
    d.err_clear_i = 0;
    b.sim().tick();
    EXPECT_EQ(d.frame_err_o, 0);
}

// docs/framing.md section 2: an error raised in the cycle err_clear_i is high stays set, the
// older ones go.
TEST(StreakFraming, ClearInTheCycleOfANewErrorKeepsTheNewOne) {
    StreakBench b({}, 4);
    auto& d = b.sim().dut();
    b.push_beat(0, false, false, {10, 4});  // outside a frame
    ASSERT_TRUE(b.run(100)) << b.summary();
    ASSERT_EQ(d.frame_err_o, fr::kErrSofLate);
    // The source is idle: drive one beat by hand, a tuser with tlast and an illegal width, in
    // the cycle of the clear.
    d.s_axis_tvalid = 1;
    d.s_axis_tuser = 1;
    d.s_axis_tlast = 1;
    d.s_axis_tdata = 0;
    d.width_i = 1;
    d.err_clear_i = 1;
    b.sim().tick();
    d.err_clear_i = 0;
    d.s_axis_tvalid = 0;
    EXPECT_EQ(d.frame_err_o, fr::kErrEolEarly | fr::kErrSize);
}

TEST(StreakFraming, BadSizeUsesTheMaximum) {
    StreakBench b({}, 3);
    LabelFrame f = blob_labels(640, 480, 8, 3);
    auto& d = b.sim().dut();
    // A width below the minimum of 2 on the ports.
    b.push_frame(f, {1, 480});
    ASSERT_TRUE(b.run(2000000)) << b.summary();
    HELIOS_ASSERT_BENCH(b);
    EXPECT_EQ(d.frame_err_o, fr::kErrSize);
    EXPECT_EQ(b.model().frame_err(), fr::kErrSize);
}

TEST(StreakCycles, RecordTwoCyclesAfterItsPixelAndOnePixelPerClock) {
    StreakBench b({}, 2);
    // One record, ended by the zero at pixel 1; the end of frame after pixel 15.
    LabelFrame f{std::vector<uint8_t>(16, 0), 8, 2};
    f.labels[0] = 1;
    b.push_frame(f);
    ASSERT_TRUE(b.run(1000)) << b.summary();
    HELIOS_ASSERT_BENCH(b);
    ASSERT_EQ(b.sink().received(), 2u);
    const uint64_t first_in = b.source().first_cycle();
    EXPECT_EQ(b.source().last_cycle() - first_in, 15u) << "one pixel per clock";
    EXPECT_EQ(static_cast<int64_t>(b.sink().beat_cycles()[0] - first_in),
              1 + StreakBench::kLatency);
    EXPECT_EQ(static_cast<int64_t>(b.sink().beat_cycles()[1] - b.source().last_cycle()),
              StreakBench::kLatency);
}

}  // namespace
