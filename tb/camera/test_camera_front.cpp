// SPDX-License-Identifier: Apache-2.0
// camera_front, the whole chain from the MT9V022 bus to RGB565, against the golden chain: the
// photographs in every pattern with gains per frame, every stall mode, the 8-bit VGA build against
// OpenCV, broken frames cut through the chain, and the latency from the sensor's pins.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>
#include <vector>

#include "Vcamera_front.h"
#include "Vcamera_front8.h"
#include "camera_bench.hpp"
#include "camera_scenes.hpp"
#include "helios/formats/framing.hpp"
#include "helios/golden/camera.hpp"
#include "helios/golden/camera_stream.hpp"
#include "helios/tb/gtest_support.hpp"
#include "sensor_model.hpp"

namespace {

using namespace helios::tb;
namespace hg = helios::golden;
namespace hfr = helios::formats::framing;
namespace images = helios::camera_scenes;
using P = helios::formats::camera::BayerPattern;
using helios::formats::camera::kAllPatterns;
using helios::formats::camera::pattern_code;

// Everything camera_front samples: the expected size at FRAME_VALID's rise, the pattern and the
// gains with the frame's first pixel.
struct FrontSettings {
    int width = 0;
    int height = 0;
    P pattern = P::kRggb;
    hg::Gains gains;
};

FrontSettings sized(int w, int h) {
    return {w, h, P::kRggb, {}};
}

template <class Model>
void apply(Model& d, const FrontSettings& s) {
    d.width_i = static_cast<SData>(s.width);
    d.height_i = static_cast<SData>(s.height);
    d.pattern_i = static_cast<CData>(pattern_code(s.pattern));
    d.gain_r_i = s.gains.r;
    d.gain_g_i = s.gains.g;
    d.gain_b_i = s.gains.b;
    d.err_clear_i = 0;
}

template <class Model>
using Bench = SensorBench<Model, FrontSettings>;

// The golden chain at stream level (docs/camera.md 2.2, 4.1, 5, 6): the sensor interface's beats
// go through the demosaicer's framing with the frame size the interface used; every output
// pixel is balanced with the gains of the frame it belongs to and packed.
struct ChainPrediction {
    std::vector<Expected> words;
    hg::SensorIfModel sensor;
    hg::DemosaicStreamModel demosaic;
};

template <class Model>
ChainPrediction predict(const Bench<Model>& b, int max_w, int max_h, int bits) {
    ChainPrediction c{
        {}, hg::SensorIfModel(max_w, max_h, bits), hg::DemosaicStreamModel(max_w, max_h, bits)};
    std::vector<std::pair<hg::CameraBeat, hg::Gains>> rgb;  // demosaiced pixel, its frame's gains
    hg::Gains open;  // the gains of the frame open in the demosaicer
    size_t taken = 0;
    for (const auto& d : b.queued()) {
        c.sensor.sample(d.sample, d.settings.width, d.settings.height);
        for (; taken < c.sensor.out().size(); ++taken) {
            const hg::CameraBeat& in = c.sensor.out()[taken];
            const hg::Gains before = open;
            const size_t emitted = c.demosaic.out().size();
            if (in.user) open = d.settings.gains;
            c.demosaic.beat(in.data, in.last, in.user,
                            {c.sensor.frame_w(), c.sensor.frame_h(), d.settings.pattern});
            // What came out belongs to the frame this beat ended: the one before a tuser.
            for (size_t i = emitted; i < c.demosaic.out().size(); ++i)
                rgb.emplace_back(c.demosaic.out()[i], in.user ? before : open);
        }
    }
    const std::vector<hg::CameraBeat> all = c.demosaic.expected();
    for (size_t i = rgb.size(); i < all.size(); ++i) rgb.emplace_back(all[i], open);
    for (const auto& [px, g] : rgb) {
        const hg::Rgb v = helios::formats::camera::unpack_rgb(px.data, static_cast<unsigned>(bits));
        const hg::Rgb bal{hg::balance_channel(v.r, g.r, bits), hg::balance_channel(v.g, g.g, bits),
                          hg::balance_channel(v.b, g.b, bits)};
        c.words.push_back({hg::to_rgb565(bal, bits), px.last, px.user});
    }
    return c;
}

template <class Model>
void load(Bench<Model>& b, const ChainPrediction& c) {
    for (const Expected& e : c.words) b.expect(e);
}

class FrontStall : public ::testing::TestWithParam<StallMode> {};

// The photographs in each pattern with different gains per frame, then the sensor's full
// 752x480 window at the datasheet's default timing; every RGB565 word against the golden chain
// (which for whole frames is golden::camera_front, checked below too).
TEST_P(FrontStall, PhotographsThroughTheWholeChainBitExact) {
    const StallMode mode = GetParam();
    const uint64_t seed = seed_from_env(6900 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    const StallConfig stall = make_stall(mode, seed);
    Bench<Vcamera_front> b(sensor_clock_for(stall), stall, seed, sized(160, 120),
                           apply<Vcamera_front>);
    const SensorTiming fast{SensorTiming::kMinHblank, SensorTiming::kMinVblankRows};
    const std::vector<hg::Gains> gains = {
        {256, 256, 256}, {300, 256, 420}, {4095, 128, 0}, {512, 512, 512}};
    std::vector<cv::Mat> raws;
    std::vector<FrontSettings> settings;
    b.push(blanking_samples(8), sized(160, 120));
    size_t samples = 8;
    for (size_t k = 0; k < 4; ++k) {
        const P p = kAllPatterns[k];
        raws.push_back(images::raw10(images::mosaic(images::fruits(), p)));
        settings.push_back({160, 120, p, gains[k]});
        const auto s = sensor_samples({raws.back()}, fast, seed + k);
        samples += s.size();
        b.push(s, settings.back());
    }
    raws.push_back(images::raw10(images::mosaic(images::aero1_rgb(752, 480), P::kGbrg)));
    settings.push_back({752, 480, P::kGbrg, {280, 256, 330}});
    const auto s = sensor_samples({raws.back()}, SensorTiming{}, seed + 9);
    samples += s.size();
    b.push(s, settings.back());

    const ChainPrediction c = predict(b, 752, 480, 10);
    // Whole frames: the stream prediction is the frame-level golden chain, frame after frame.
    std::vector<uint16_t> frames;
    for (size_t k = 0; k < raws.size(); ++k) {
        const std::vector<uint16_t> f =
            hg::camera_front(raws[k], settings[k].pattern, settings[k].gains, 10);
        frames.insert(frames.end(), f.begin(), f.end());
    }
    ASSERT_EQ(c.words.size(), frames.size());
    for (size_t i = 0; i < frames.size(); ++i) ASSERT_EQ(c.words[i].data, frames[i]) << i;
    load(b, c);
    ASSERT_TRUE(b.run(4 * samples * sensor_clock_for(stall).den + 100000))
        << "hang: " << b.scoreboard().summary();
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    EXPECT_TRUE(b.protocol_ok()) << b.protocol_error();
    EXPECT_EQ(b.dut().sensor_err_o, 0);
    EXPECT_EQ(b.dut().demosaic_err_o, 0);
    EXPECT_EQ(b.dut().overflow_o, 0);
    EXPECT_EQ(b.dut().frames_o, 5);
    EXPECT_EQ(b.dut().size_w_o, 752);
    EXPECT_EQ(b.dut().size_h_o, 480);
}

INSTANTIATE_TEST_SUITE_P(Modes, FrontStall, ::testing::ValuesIn(all_stall_modes()),
                         gtest::StallModeName{});

// The system's geometry and 8-bit data: the chain's RGB565 frame equals OpenCV's demosaicing of
// the same raw frame, truncated to RGB565, word for word (unity gains).
TEST(Front8, VgaFramesEqualOpenCVThenTruncation) {
    Bench<Vcamera_front8> b({1, 1}, {}, 1, sized(640, 480), apply<Vcamera_front8>);
    b.push(blanking_samples(8), sized(640, 480));
    std::vector<uint16_t> want;
    for (P p : kAllPatterns) {
        const cv::Mat raw8 = images::mosaic(images::aero1_rgb(), p);
        // The bus carries 10-bit words; the 8-bit build takes DOUT[9:2], the 8-bit frame.
        b.push(sensor_samples({images::raw10(raw8)}, SensorTiming{}, pattern_code(p)),
               {640, 480, p, {}});
        const std::vector<uint16_t> f = hg::rgb_to_rgb565(images::opencv_demosaic(raw8, p), 8);
        want.insert(want.end(), f.begin(), f.end());
    }
    const ChainPrediction c = predict(b, 640, 480, 8);
    ASSERT_EQ(c.words.size(), want.size());
    size_t differing = 0;
    for (size_t i = 0; i < want.size(); ++i) differing += c.words[i].data != want[i];
    EXPECT_EQ(differing, 0u);
    load(b, c);
    ASSERT_TRUE(b.run(5 * 444154ull)) << b.scoreboard().summary();
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    EXPECT_EQ(b.dut().frames_o, 4);
    std::cout << "[ opencv ] camera_front (8-bit, 640x480): " << b.scoreboard().matched()
              << " RGB565 words equal to cvtColor + truncation\n";
}

// Each sensor fault between good frames: the broken frame is cut at the sensor interface, the
// demosaicer sees it cut short (and cuts its own output), and the frames around it are whole.
TEST(FrontFaults, BrokenFramesAreCutThroughTheChain) {
    const SensorTiming t{SensorTiming::kMinHblank, SensorTiming::kMinVblankRows};
    for (SensorFault f :
         {SensorFault::kShortLine, SensorFault::kLongLine, SensorFault::kMissingFrameValid,
          SensorFault::kCutShort, SensorFault::kTallFrame}) {
        SCOPED_TRACE(to_string(f));
        Bench<Vcamera_front> b({1, 2}, {}, 1, sized(24, 10), apply<Vcamera_front>);
        b.push(blanking_samples(8), sized(24, 10));
        const FrontSettings s{24, 10, P::kGrbg, {300, 256, 200}};
        b.push(sensor_samples({images::noise(24, 10, 10, 1)}, t, 1), s);
        b.push(sensor_samples({images::noise(24, 10, 10, 2), f, 6, 2}, t, 2), s);
        b.push(sensor_samples({images::noise(24, 10, 10, 3)}, t, 3), s);
        const ChainPrediction c = predict(b, 752, 480, 10);
        load(b, c);
        ASSERT_TRUE(b.run(200000)) << b.scoreboard().summary();
        HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
        EXPECT_TRUE(b.protocol_ok()) << b.protocol_error();
        EXPECT_EQ(b.dut().sensor_err_o, c.sensor.frame_err());
        EXPECT_EQ(b.dut().demosaic_err_o, c.demosaic.frame_err());
        EXPECT_EQ(b.dut().frames_o, 2);
        // A frame that reached the demosaicer in part was cut there as well.
        EXPECT_EQ(c.demosaic.frame_err(),
                  f == SensorFault::kMissingFrameValid ? 0u : hfr::kErrSofEarly);
        // The two good frames and no more than part of the broken one.
        EXPECT_GE(b.sink().received(), 2u * 240);
        EXPECT_LT(b.sink().received(), 3u * 240);
    }
}

// From the sensor's pins to the first RGB565 word, nothing stalling, clk = PIXCLK: the first
// output needs pixel (2, 2), which the sensor sends 2 (W + Q) + 2 pixel clocks after (0, 0);
// then the sensor interface's 2 cycles (input register, FIFO), the demosaicer's 5 stages, the
// balance's 2 and the packer's 1.
TEST(FrontCycles, LatencyFromTheSensorPinsExact) {
    for (int w : {160, 752}) {
        SCOPED_TRACE(w);
        Bench<Vcamera_front> b({1, 1}, {}, 1, sized(w, 16), apply<Vcamera_front>);
        b.push(blanking_samples(8), sized(w, 16));
        b.push(sensor_samples({images::noise(w, 16, 10, 5)}, SensorTiming{}, 5),
               {w, 16, P::kRggb, {}});
        load(b, predict(b, 752, 480, 10));
        ASSERT_TRUE(b.run(100000)) << b.scoreboard().summary();
        HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
        const uint64_t first_pixel = b.driver().driven_cycles()[8 + 71];
        const int q = SensorTiming{}.hblank;
        EXPECT_EQ(b.sink().first_cycle() - first_pixel, static_cast<uint64_t>(2 * (w + q) + 12));
    }
}

}  // namespace
