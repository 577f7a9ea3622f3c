// SPDX-License-Identifier: Apache-2.0
// color_path RTL (RGB565 to streaks, 2 colors) against the golden chain on every color,
// photographs and two-dot targets.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <vector>

#include <gtest/gtest.h>

#include "color_path_bench.hpp"
#include "color_scenes.hpp"
#include "helios/sw/color/components.hpp"
#include "helios/tb/gtest_support.hpp"
#include "streak_check.hpp"

namespace {

using namespace helios::tb;
using namespace helios::tb::color;
using helios::golden::HsvBounds;
namespace swc = helios::sw::color;

// Settings that find something in the photographs: orange-red (wrapping) and yellow-green.
std::vector<HsvBounds> photo_bounds() {
    return {{165, 12, 60, 255, 50, 255, true}, {20, 45, 60, 255, 50, 255, true}};
}

std::vector<swc::StreakWord> words_of(const std::vector<Beat>& beats, size_t from) {
    std::vector<swc::StreakWord> w;
    for (size_t i = from; i < beats.size(); ++i)
        w.push_back({static_cast<uint32_t>(beats[i].data), beats[i].last});
    return w;
}

// The largest component of a color.
const swc::Component* largest(const std::vector<swc::Component>& comps, int color) {
    const swc::Component* best = nullptr;
    for (const auto& c : comps)
        if (c.color == color && (!best || c.mass > best->mass)) best = &c;
    return best;
}

class PathStall : public ::testing::TestWithParam<StallMode> {};

TEST_P(PathStall, EveryColorPhotographsAndTargetsBitExact) {
    const StallMode mode = GetParam();
    const uint64_t seed = seed_from_env(1100 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    ColorPathBench b(make_stall(mode, seed), seed);
    ASSERT_TRUE(b.frame(every_color(), thesis_bounds(), 1'000'000));
    ASSERT_TRUE(b.frame(every_color(), photo_bounds(), 1'000'000));
    ASSERT_TRUE(
        b.frame(photograph(HELIOS_VECTORS_DIR, "fruits_160x120.png"), photo_bounds(), 1'000'000));
    ASSERT_TRUE(
        b.frame(photograph(HELIOS_VECTORS_DIR, "aero1_640x480.png"), photo_bounds(), 5'000'000));
    const TwoDotTarget t = two_dot_target(640, 480, seed);
    ASSERT_TRUE(b.frame(t.frame, thesis_bounds(), 5'000'000));
    ASSERT_TRUE(b.drain(100000)) << "hang: " << b.scoreboard().summary();
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    const auto& d = b.sim().dut();
    EXPECT_EQ(d.overflow_count_o, 0u);
    EXPECT_EQ(d.overflow_o, 0);
    EXPECT_EQ(d.frame_err_o, 0);
    EXPECT_GT(b.scoreboard().matched(), 1000u);

    // End to end: the records of the target frame, joined in software, give the dots.
    const auto frames = swc::decode_streak_words(words_of(b.sink().beats(), 0));
    ASSERT_EQ(frames.size(), 5u);
    for (const auto& f : frames) EXPECT_TRUE(f.complete());
    const auto comps = swc::connected_components(frames[4].streaks, {swc::Connectivity::Eight, 20});
    const swc::Component* red = largest(comps, 0);
    const swc::Component* cyan = largest(comps, 1);
    ASSERT_TRUE(red && cyan);
    EXPECT_EQ(std::count_if(comps.begin(), comps.end(), [](const auto& c) { return c.mass >= 20; }),
              2)
        << "noise above the mass threshold";
    // Informational, for docs/color.md: how close the two centres come.
    std::cout << "two-dot target r=" << t.radius << ": centroid error red ("
              << red->centroid_x - t.red_centre.x << ", " << red->centroid_y - t.red_centre.y
              << ") cyan (" << cyan->centroid_x - t.cyan_centre.x << ", "
              << cyan->centroid_y - t.cyan_centre.y << "); box-centre error red ("
              << red->box_x - t.red_centre.x << ", " << red->box_y - t.red_centre.y << ") cyan ("
              << cyan->box_x - t.cyan_centre.x << ", " << cyan->box_y - t.cyan_centre.y
              << "); masses " << red->mass << ", " << cyan->mass << "\n";
    EXPECT_NEAR(red->centroid_x, t.red_centre.x, 0.25);
    EXPECT_NEAR(red->centroid_y, t.red_centre.y, 0.25);
    EXPECT_NEAR(cyan->centroid_x, t.cyan_centre.x, 0.25);
    EXPECT_NEAR(cyan->centroid_y, t.cyan_centre.y, 0.25);
    EXPECT_NEAR(red->box_x, t.red_centre.x, 0.75);
    EXPECT_NEAR(cyan->box_y, t.cyan_centre.y, 0.75);
    EXPECT_NEAR(static_cast<double>(red->mass), M_PI * t.radius * t.radius, 2 * M_PI * t.radius);
}

// The densest two-color mask (1-pixel red/cyan stripes: a record every pixel) with a
// stalling consumer overflows; the loss must be exact and visible.
TEST_P(PathStall, StripesOverflowIsCounted) {
    const StallMode mode = GetParam();
    const uint64_t seed = seed_from_env(1200 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    ColorPathBench b(make_stall(mode, seed), seed);
    b.set_exact(false);
    for (int i = 0; i < 3; ++i)
        ASSERT_TRUE(b.frame(red_cyan_stripes(128 + i, 24), thesis_bounds(), 1'000'000));
    ASSERT_TRUE(b.drain_quiet(50, 1'000'000));
    const auto& d = b.sim().dut();
    EXPECT_TRUE(
        lossy_stream_ok(b.model().out(), b.sink().beats(), d.overflow_count_o, d.overflow_o != 0));
    // Two colors produce at most one record per pixel, which the output carries at one per
    // clock: without back-pressure nothing is lost; with a sink that is ready ~60% of the time
    // and a source that never idles, something must be. (Both and Random may or may not lose,
    // depending on how the two stall patterns meet; the stream check above holds either way.)
    if (mode == StallMode::None || mode == StallMode::SourceIdle) {
        EXPECT_EQ(d.overflow_count_o, 0u);
    }
    if (mode == StallMode::SinkBackpressure) {
        EXPECT_GT(d.overflow_count_o, 0u);
    }
}

INSTANTIATE_TEST_SUITE_P(Modes, PathStall, ::testing::ValuesIn(all_stall_modes()),
                         helios::tb::gtest::StallModeName{});

TEST(PathCycles, EightCyclesPixelToRecordOnePixelPerClock) {
    ColorPathBench b({}, 4);
    // Pixel (0,0) red, the rest grey: one record, ended by pixel 1.
    Rgb565Frame f{std::vector<uint16_t>(64 * 4, 0x8410), 64, 4};
    f.pixels[0] = 0xF800;
    ASSERT_TRUE(b.frame(f, thesis_bounds(), 10000));
    ASSERT_TRUE(b.drain(1000));
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    ASSERT_EQ(b.sink().received(), 2u);
    EXPECT_EQ(b.sim().dut().s_axis_tready, 1) << "the path never stalls the camera";
    const uint64_t first_in = b.source().first_cycle();
    EXPECT_EQ(b.source().last_cycle() - first_in, 64u * 4 - 1) << "one pixel per clock";
    EXPECT_EQ(static_cast<int64_t>(b.sink().beat_cycles()[0] - first_in),
              1 + ColorPathBench::kLatency);
    EXPECT_EQ(static_cast<int64_t>(b.sink().beat_cycles()[1] - b.source().last_cycle()),
              ColorPathBench::kLatency);
}

}  // namespace
