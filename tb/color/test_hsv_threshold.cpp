// SPDX-License-Identifier: Apache-2.0
// hsv_threshold RTL (8 colors) against the golden model: wrapping hues, per-frame sampling of the
// bounds, all stall modes.
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "Vhsv_threshold8.h"
#include "bounds_ports.hpp"
#include "helios/golden/hsv.hpp"
#include "helios/golden/hsv_threshold.hpp"
#include "helios/tb/bench.hpp"
#include "helios/tb/gtest_support.hpp"

namespace {

using namespace helios::tb;
using namespace helios::tb::color;
using helios::golden::Hsv;
using helios::golden::HsvBounds;

// Every kind of setting: wrapping red, cyan, everything, one hue, empty, disabled, the two
// hues either side of 0, and a box in the middle.
std::vector<HsvBounds> fixed_bounds() {
    return {{170, 10, 100, 255, 60, 255, true}, {80, 100, 80, 255, 60, 255, true},
            {0, 179, 0, 255, 0, 255, true},     {30, 30, 0, 255, 0, 255, true},
            {20, 40, 200, 100, 0, 255, true},   {0, 179, 0, 255, 0, 255, false},
            {179, 0, 1, 254, 1, 254, true},     {100, 140, 50, 150, 20, 200, true}};
}

std::vector<HsvBounds> random_bounds(std::mt19937_64& rng) {
    std::vector<HsvBounds> b(8);
    for (auto& x : b) {
        auto byte = [&rng](unsigned m) {
            return static_cast<uint8_t>(rng() % m);
        };
        x = HsvBounds{byte(180),       byte(180),
                      byte(128),       static_cast<uint8_t>(128 + byte(128)),
                      byte(128),       static_cast<uint8_t>(128 + byte(128)),
                      (rng() % 8) != 0};
    }
    return b;
}

// hsv_threshold's streams and its per-frame bounds; everything else is the Bench base.
class ThresholdBench : public Bench<Vhsv_threshold8> {
public:
    ThresholdBench(StallConfig stall, uint64_t seed)
        : Bench(seed),
          src_(add_input("threshold.s_axis", source_signals(dut()), stall)),
          out_(add_output("threshold.m_axis", HELIOS_AXIS_MASTER(dut(), m_axis), stall)),
          bounds_(add_frame_settings<std::vector<HsvBounds>>(
              src_, [this](const std::vector<HsvBounds>& b) {
                  apply_bounds(dut(), std::span<const HsvBounds>(b));
              })) {
        start();
    }

    // Queues a frame behind whatever is queued already, with its bounds (on the ports from the
    // moment the previous frame's first pixel has been taken) and the golden labels.
    void push(const std::vector<Hsv>& hsv, int w, int h, const std::vector<HsvBounds>& bounds) {
        std::vector<uint64_t> in, want;
        for (const Hsv& p : hsv) {
            in.push_back(helios::formats::color::pack_hsv(p));
            want.push_back(helios::golden::hsv_label(p, bounds));
        }
        src_.push_frame(in, w, h);
        bounds_.add(bounds);
        out_.scoreboard().expect_frame(want, w, h);
    }

    FrameCycles cycles() const { return Bench::cycles(src_, out_); }

private:
    static AxisSignals<IData> source_signals(Vhsv_threshold8& d) {
        AxisSignals<IData> s = HELIOS_AXIS_SLAVE(d, s_axis);
        s.data_bits = 24;
        return s;
    }

    Input<IData>& src_;
    Output<CData>& out_;
    FrameSettings<std::vector<HsvBounds>>& bounds_;
};

HELIOS_STALL_SWEEP(ThresholdStall);

TEST_P(ThresholdStall, BitExactAndBoundsSampledPerFrame) {
    const uint64_t seed = this->seed(800);
    std::mt19937_64 rng(seed);
    ThresholdBench b(stall(seed), seed);

    // Frame 1: every RGB565 color's HSV with the fixed settings. Frame 2: random HSV triples
    // (values the converter may never produce) with random settings, on the ports from the
    // moment frame 1's first pixel has been taken: frame 1 must not see them.
    std::vector<Hsv> colors;
    for (uint32_t i = 0; i < 65536; ++i)
        colors.push_back(helios::golden::rgb565_to_hsv(static_cast<uint16_t>(i)));
    std::vector<Hsv> triples(128 * 64);
    for (Hsv& p : triples)
        p = Hsv{static_cast<uint8_t>(rng() % 180), static_cast<uint8_t>(rng()),
                static_cast<uint8_t>(rng())};
    const std::vector<HsvBounds> first = fixed_bounds();
    const std::vector<HsvBounds> second = random_bounds(rng);

    b.push(colors, 256, 256, first);
    b.push(triples, 128, 64, second);
    ASSERT_TRUE(b.run(10 * (65536 + 128 * 64))) << "hang: " << b.summary();
    HELIOS_ASSERT_BENCH(b);
}

TEST(ThresholdCycles, OneStageOnePixelPerClock) {
    ThresholdBench b({}, 1);
    std::vector<Hsv> px(100 * 10, Hsv{0, 255, 255});
    b.push(px, 100, 10, fixed_bounds());
    ASSERT_TRUE(b.run(10000)) << b.summary();
    HELIOS_ASSERT_BENCH(b);
    const FrameCycles c = b.cycles();
    EXPECT_EQ(c.latency(), 1);
    EXPECT_EQ(c.frame_cycles(), 1000u + 1);
}

}  // namespace
