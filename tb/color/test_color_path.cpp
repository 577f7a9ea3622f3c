// SPDX-License-Identifier: Apache-2.0
// color_path RTL (RGB565 to streaks, 2 colors) against the golden chain on every color,
// photographs and two-dot targets.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>
#include <utility>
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
using namespace helios::color_scenes;
using helios::golden::HsvBounds;
namespace swc = helios::sw::color;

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

HELIOS_STALL_SWEEP(PathStall);

// Frames back to back, the bounds changing from frame to frame: each frame's settings are on the
// ports from the moment the previous frame's first pixel has been taken.
TEST_P(PathStall, EveryColorPhotographsAndTargetsBitExact) {
    const uint64_t seed = this->seed(1100);
    ColorPathBench b(stall(seed), seed);
    b.push_frame(every_color(), thesis_bounds());
    b.push_frame(every_color(), photo_bounds());
    b.push_frame(photograph(HELIOS_VECTORS_DIR, "fruits_160x120.png"), photo_bounds());
    b.push_frame(photograph(HELIOS_VECTORS_DIR, "aero1_640x480.png"), photo_bounds());
    const TwoDotTarget t = two_dot_target(640, 480, seed);
    b.push_frame(t.frame, thesis_bounds());
    ASSERT_TRUE(b.run(12'000'000)) << "hang: " << b.summary();
    HELIOS_ASSERT_BENCH(b);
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

// Bounds and sizes both change on every frame, back to back, smallest and largest sizes
// included: settings of random boxes (wrapping hues, empty and disabled colors among them) on
// crops of a photograph, every color and two-dot targets; every record against the golden chain.
TEST_P(PathStall, BoundsAndSizesChangeOnBackToBackFrames) {
    const uint64_t seed = this->seed(1300);
    ColorPathBench b(stall(seed), seed);
    std::mt19937_64 rng(seed);
    const Rgb565Frame fruits = photograph(HELIOS_VECTORS_DIR, "fruits_160x120.png");
    const Rgb565Frame all = every_color();
    auto crop = [](const Rgb565Frame& f, int x0, int y0, int w, int h) {
        Rgb565Frame c{std::vector<uint16_t>(static_cast<size_t>(w) * static_cast<size_t>(h)), w, h};
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                c.pixels[static_cast<size_t>(y * w + x)] =
                    f.pixels[static_cast<size_t>((y0 + y) * f.width + x0 + x)];
        return c;
    };
    auto random_bounds = [&rng] {
        std::vector<HsvBounds> bounds(ColorPathBench::kColors);
        for (HsvBounds& x : bounds) {
            x = HsvBounds{static_cast<uint8_t>(rng() % 180),
                          static_cast<uint8_t>(rng() % 180),
                          static_cast<uint8_t>(rng() % 128),
                          static_cast<uint8_t>(128 + rng() % 128),
                          static_cast<uint8_t>(rng() % 128),
                          static_cast<uint8_t>(128 + rng() % 128),
                          (rng() % 6) != 0};
        }
        return bounds;
    };
    const TwoDotTarget wide = two_dot_target(640, 60, seed);
    const TwoDotTarget tall = two_dot_target(64, 480, seed + 1);
    std::vector<std::pair<Rgb565Frame, std::vector<HsvBounds>>> frames = {
        {crop(fruits, 10, 20, 97, 31), random_bounds()},
        {crop(fruits, 0, 0, 2, 1), photo_bounds()},
        {wide.frame, thesis_bounds()},
        {crop(all, 0, 0, 256, 3), random_bounds()},
        {tall.frame, thesis_bounds()},
        {crop(fruits, 50, 7, 33, 7), photo_bounds()},
        {crop(fruits, 0, 0, 160, 120), random_bounds()},
        {crop(fruits, 100, 100, 2, 2), random_bounds()},
        {crop(all, 0, 128, 256, 64), thesis_bounds()},
        {crop(fruits, 3, 3, 61, 23), photo_bounds()},
    };
    for (const auto& [f, bounds] : frames) b.push_frame(f, bounds);
    expect_every_record(b, b.source().pushed(), frames.size(), 500);
}

// The densest two-color mask (1-pixel red/cyan stripes: a record every pixel) with a
// stalling consumer overflows; the loss must be exact and visible.
TEST_P(PathStall, StripesOverflowIsCounted) {
    const StallMode mode = this->mode();
    const uint64_t seed = this->seed(1200);
    ColorPathBench b(stall(seed), seed);
    b.set_exact(false);
    for (int i = 0; i < 3; ++i) b.push_frame(red_cyan_stripes(128 + i, 24), thesis_bounds());
    ASSERT_TRUE(b.run_quiet(50, 1'000'000)) << b.summary();
    EXPECT_TRUE(b.ok()) << b.summary();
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

TEST(PathCycles, EightCyclesPixelToRecordOnePixelPerClock) {
    ColorPathBench b({}, 4);
    // Pixel (0,0) red, the rest grey: one record, ended by pixel 1.
    Rgb565Frame f{std::vector<uint16_t>(64 * 4, 0x8410), 64, 4};
    f.pixels[0] = 0xF800;
    b.push_frame(f, thesis_bounds());
    ASSERT_TRUE(b.run(10000)) << b.summary();
    HELIOS_ASSERT_BENCH(b);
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
