// SPDX-License-Identifier: Apache-2.0
// rgb565_to_hsv RTL against the golden model: all 65,536 colors and photographs, all stall modes,
// exact cycles.
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "color_scenes.hpp"
#include "helios/tb/gtest_support.hpp"
#include "hsv_bench.hpp"

namespace {

using namespace helios::tb;
using namespace helios::tb::color;
using namespace helios::color_scenes;

HELIOS_STALL_SWEEP(HsvStall);

TEST_P(HsvStall, EveryColorAndPhotographsBitExact) {
    const uint64_t seed = this->seed(700);
    HsvBench b(stall(seed), seed);
    const Rgb565Frame all = every_color();
    const Rgb565Frame fruits = photograph(HELIOS_VECTORS_DIR, "fruits_160x120.png");
    const Rgb565Frame aero = photograph(HELIOS_VECTORS_DIR, "aero3_640x480.png");
    b.push(all.pixels, all.width, all.height);
    b.push(fruits.pixels, fruits.width, fruits.height);
    b.push(aero.pixels, aero.width, aero.height);
    const uint64_t n = all.pixels.size() + fruits.pixels.size() + aero.pixels.size();
    ASSERT_TRUE(b.run(10 * n)) << "hang: " << b.summary();
    HELIOS_ASSERT_BENCH(b);
    EXPECT_EQ(b.sink().received(), n);
}

TEST(HsvCycles, FiveStagesOnePixelPerClock) {
    HsvBench b({}, 1);
    const Rgb565Frame all = every_color();
    b.push(all.pixels, all.width, all.height);
    ASSERT_TRUE(b.run(200000));
    HELIOS_ASSERT_BENCH(b);
    const FrameCycles c = b.cycles();
    EXPECT_EQ(c.latency(), HsvBench::kLatency);
    EXPECT_EQ(c.frame_cycles(), 65536u + HsvBench::kLatency);
}

}  // namespace
