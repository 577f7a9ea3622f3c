// SPDX-License-Identifier: Apache-2.0
// hsv_threshold RTL (8 colors) against the golden model: wrapping hues, per-frame sampling of the
// bounds, all stall modes.
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "Vhsv_threshold8.h"
#include "bounds_ports.hpp"
#include "helios/golden/hsv.hpp"
#include "helios/golden/hsv_threshold.hpp"
#include "helios/tb/axis.hpp"
#include "helios/tb/cycles.hpp"
#include "helios/tb/gtest_support.hpp"
#include "helios/tb/scoreboard.hpp"
#include "helios/tb/sim.hpp"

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

class ThresholdBench {
public:
    explicit ThresholdBench(StallConfig stall, uint64_t seed)
        : sim_(seed),
          src_(source_signals(sim_.dut()), stall),
          sink_(HELIOS_AXIS_MASTER(sim_.dut(), m_axis), stall, false),
          sb_("labels") {
        sink_.on_beat = sb_.checker();
        sim_.add(src_);
        sim_.add(sink_);
        sim_.reset();
    }

    void push(const std::vector<Hsv>& hsv, int w, int h, const std::vector<HsvBounds>& bounds) {
        std::vector<uint64_t> in, want;
        for (const Hsv& p : hsv) {
            in.push_back(helios::formats::color::pack_hsv(p));
            want.push_back(helios::golden::hsv_label(p, bounds));
        }
        src_.push_frame(in, w, h);
        sb_.expect_frame(want, w, h);
    }

    Sim<Vhsv_threshold8>& sim() { return sim_; }
    AxisSource<IData>& source() { return src_; }
    AxisSink<CData>& sink() { return sink_; }
    Scoreboard& scoreboard() { return sb_; }

private:
    static AxisSignals<IData> source_signals(Vhsv_threshold8& d) {
        AxisSignals<IData> s = HELIOS_AXIS_SLAVE(d, s_axis);
        s.data_bits = 24;
        return s;
    }

    Sim<Vhsv_threshold8> sim_;
    AxisSource<IData> src_;
    AxisSink<CData> sink_;
    Scoreboard sb_;
};

class ThresholdStall : public ::testing::TestWithParam<StallMode> {};

TEST_P(ThresholdStall, BitExactAndBoundsSampledPerFrame) {
    const StallMode mode = GetParam();
    const uint64_t seed = seed_from_env(800 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    std::mt19937_64 rng(seed);
    ThresholdBench b(make_stall(mode, seed), seed);

    // Frame 1: every RGB565 color's HSV with the fixed settings. Frame 2: random HSV triples
    // (values the converter may never produce) with random settings, written while frame 1
    // is still streaming: frame 1 must not see them.
    std::vector<Hsv> colors;
    for (uint32_t i = 0; i < 65536; ++i)
        colors.push_back(helios::golden::rgb565_to_hsv(static_cast<uint16_t>(i)));
    std::vector<Hsv> triples(128 * 64);
    for (Hsv& p : triples)
        p = Hsv{static_cast<uint8_t>(rng() % 180), static_cast<uint8_t>(rng()),
                static_cast<uint8_t>(rng())};
    const std::vector<HsvBounds> first = fixed_bounds();
    const std::vector<HsvBounds> second = random_bounds(rng);

    apply_bounds(b.sim().dut(), std::span<const HsvBounds>(first));
    b.push(colors, 256, 256, first);
    b.push(triples, 128, 64, second);
    ASSERT_TRUE(b.sim().run_until([&] { return b.source().sent() >= 100; }, 10000));
    apply_bounds(b.sim().dut(), std::span<const HsvBounds>(second));
    ASSERT_TRUE(b.sim().run_until(
        [&] { return !b.scoreboard().ok() || (b.source().idle() && b.scoreboard().done()); },
        10 * (65536 + 128 * 64)))
        << "hang: " << b.scoreboard().summary();
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
}

INSTANTIATE_TEST_SUITE_P(Modes, ThresholdStall, ::testing::ValuesIn(all_stall_modes()),
                         helios::tb::gtest::StallModeName{});

TEST(ThresholdCycles, OneStageOnePixelPerClock) {
    ThresholdBench b({}, 1);
    std::vector<Hsv> px(100 * 10, Hsv{0, 255, 255});
    apply_bounds(b.sim().dut(), std::span<const HsvBounds>(fixed_bounds()));
    b.push(px, 100, 10, fixed_bounds());
    ASSERT_TRUE(
        b.sim().run_until([&] { return b.source().idle() && b.scoreboard().done(); }, 10000));
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    const FrameCycles c = measure_cycles(b.source(), b.sink());
    EXPECT_EQ(c.latency(), 1);
    EXPECT_EQ(c.frame_cycles(), 1000u + 1);
}

}  // namespace
