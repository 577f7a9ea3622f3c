// SPDX-License-Identifier: Apache-2.0
// rgb565_to_gray RTL against the golden model: all 65,536 colors and a real photograph, all stall
// modes, exact cycles.
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "gray_bench.hpp"
#include "helios/golden/rgb565.hpp"
#include "helios/tb/gtest_support.hpp"
#include "helios/tb/vectors.hpp"

namespace {

using namespace helios::tb;

std::vector<uint16_t> every_color() {
    std::vector<uint16_t> v(65536);
    for (uint32_t i = 0; i < v.size(); ++i) v[i] = static_cast<uint16_t>(i);
    return v;
}

HELIOS_STALL_SWEEP(GrayStall);

TEST_P(GrayStall, EveryColorAndAPhotographBitExact) {
    const uint64_t seed = this->seed(500);
    GrayBench b(stall(seed), seed);

    b.push(every_color(), 256, 256);
    cv::Mat rgb =
        helios::tb::vectors::load("fruits_160x120.png", helios::tb::vectors::Channels::kColor);
    ASSERT_FALSE(rgb.empty());
    cv::cvtColor(rgb, rgb, cv::COLOR_BGR2RGB);
    b.push(helios::golden::rgb888_to_rgb565(rgb), rgb.cols, rgb.rows);

    ASSERT_TRUE(b.run(10 * (65536 + 160 * 120))) << "hang: " << b.summary();
    HELIOS_ASSERT_BENCH(b);
    EXPECT_EQ(b.sink().received(), 65536u + 160 * 120);
}

TEST(GrayCycles, OnePixelPerClockExact) {
    GrayBench b({}, 1);
    b.push(every_color(), 256, 256);
    ASSERT_TRUE(b.run(200000));
    HELIOS_ASSERT_BENCH(b);
    const FrameCycles c = b.cycles();
    EXPECT_EQ(c.latency(), GrayBench::kLatency);
    EXPECT_EQ(c.frame_cycles(), 65536u + GrayBench::kLatency);
}

}  // namespace
