// SPDX-License-Identifier: Apache-2.0
// harris_core RTL against the golden model: every output word of both streams, all stall modes,
// cycle counts, bad streams.
#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "Vharris_core.h"
#include "Vharris_core_17x9.h"
#include "harris_bench.hpp"
#include "helios/formats/framing.hpp"
#include "helios/golden/harris.hpp"
#include "helios/tb/gtest_support.hpp"
#include "helios/tb/test_images.hpp"

namespace {

using helios::tb::Beat;
using helios::tb::HarrisBench;
using helios::tb::HarrisSettings;
using helios::tb::HarrisTiming;
using helios::tb::StallMode;
using namespace helios::tb::images;
namespace fr = helios::formats::framing;

// Generous: the slowest stall mode stays below four cycles per input beat.
uint64_t cycle_budget(uint64_t beats) {
    return 8 * beats + 100000;
}

// Every feature of a test must come from a frame with something in it, or the check is weak.
size_t total_features(const std::vector<helios::golden::HarrisFrame>& frames) {
    size_t n = 0;
    for (const auto& f : frames) n += f.features.size();
    return n;
}

HELIOS_STALL_SWEEP(HarrisStall);

// The thesis's geometry: eight different frames back to back, with the settings changing
// from frame to frame, through the 640x480 build.
TEST_P(HarrisStall, FullSizeFramesBitExact) {
    const uint64_t seed = this->seed(1000);
    HarrisBench<Vharris_core> bench(stall(seed), seed);

    const int w = 640, h = 480;
    const cv::Mat aero = load_vector("aero1_640x480.png");
    std::vector<helios::golden::HarrisFrame> g;
    g.push_back(bench.push_frame(aero, {w, h, 0, false}));
    g.push_back(bench.push_frame(checkerboard(w, h, 8), {w, h, 0, true}));
    g.push_back(bench.push_frame(rotated_squares(w, h, seed), {w, h, 3, false}));
    g.push_back(bench.push_frame(bright_pixels(w, h, seed), {w, h, 0, true}));
    g.push_back(bench.push_frame(noise(w, h, seed), {w, h, 20, false}));
    g.push_back(bench.push_frame(flat(w, h, 0), {w, h, 0, false}));
    g.push_back(bench.push_frame(flat(w, h, 255), {w, h, 0, true}));
    g.push_back(bench.push_frame(aero, {w, h, 2, true}));

    ASSERT_TRUE(bench.run(cycle_budget(8ull * w * h))) << "hang: " << bench.summary();
    HELIOS_ASSERT_BENCH(bench);
    EXPECT_EQ(bench.dut().frame_err_o, 0);
    EXPECT_GT(total_features(g), 1000u);
    EXPECT_EQ(bench.strength().received(), 8ull * w * h);
}

// Small and odd sizes (widths that are not multiples of 4, the 5x5 minimum, extreme aspect
// ratios) through the same 640x480 build, set at run time.
TEST_P(HarrisStall, SmallFramesBitExact) {
    const uint64_t seed = this->seed(2000);
    HarrisBench<Vharris_core> bench(stall(seed), seed);

    const cv::Mat crop = load_vector("aero1_crop_61x23.png");
    const std::vector<cv::Size> sizes = {{17, 9},  {5, 5},   {61, 23}, {33, 7},
                                         {640, 5}, {6, 480}, {13, 13}};
    std::vector<helios::golden::HarrisFrame> g;
    uint64_t beats = 0;
    g.push_back(bench.push_frame(crop, {crop.cols, crop.rows, 0, false}));
    for (const cv::Size& s : sizes) {
        g.push_back(bench.push_frame(noise(s.width, s.height, seed + beats),
                                     {s.width, s.height, 0, false}));
        g.push_back(
            bench.push_frame(checkerboard(s.width, s.height, 3), {s.width, s.height, 0, true}));
        g.push_back(bench.push_frame(rotated_squares(s.width, s.height, seed),
                                     {s.width, s.height, 1, true}));
        beats += 3ull * s.area();
    }
    ASSERT_TRUE(bench.run(cycle_budget(beats + 10000))) << "hang: " << bench.summary();
    HELIOS_ASSERT_BENCH(bench);
    EXPECT_EQ(bench.dut().frame_err_o, 0);
    EXPECT_GT(total_features(g), 100u);
}

// A build whose maximum is itself small and odd: the line buffers are 17 deep.
TEST_P(HarrisStall, ParameterVariant17x9BitExact) {
    const uint64_t seed = this->seed(3000);
    HarrisBench<Vharris_core_17x9> bench(stall(seed), seed);

    const cv::Mat crop = load_vector("aero1_crop_17x9.png");
    std::vector<helios::golden::HarrisFrame> g;
    g.push_back(bench.push_frame(crop, {17, 9, 0, false}));
    for (int i = 0; i < 20; ++i) {
        g.push_back(bench.push_frame(noise(17, 9, seed + i),
                                     {17, 9, static_cast<uint16_t>(i % 4), (i & 1) != 0}));
        g.push_back(bench.push_frame(noise(5 + i % 12, 5 + i % 4, seed + 100 + i),
                                     {5 + i % 12, 5 + i % 4, 0, (i & 2) != 0}));
    }
    g.push_back(bench.push_frame(checkerboard(17, 9, 2), {17, 9, 0, false}));
    g.push_back(bench.push_frame(flat(17, 9, 255), {17, 9, 0, false}));
    ASSERT_TRUE(bench.run(cycle_budget(50 * 17 * 9))) << "hang: " << bench.summary();
    HELIOS_ASSERT_BENCH(bench);
    EXPECT_EQ(bench.dut().frame_err_o, 0);
    EXPECT_GT(total_features(g), 50u);
}

// Cycle counts are deterministic: with neither side stalling, a 640x480 frame takes exactly
// the pixels, the flush and the pipeline, and frames follow each other with no gap.
TEST(HarrisCycles, FullFrameNoStallsExact) {
    HarrisBench<Vharris_core> bench;
    const int w = 640, h = 480;
    const cv::Mat aero = load_vector("aero1_640x480.png");
    bench.push_frame(aero, {w, h, 0, false});
    ASSERT_TRUE(bench.run(cycle_budget(w * h))) << bench.summary();
    HELIOS_ASSERT_BENCH(bench);

    const auto c = bench.strength_cycles();
    EXPECT_EQ(c.latency(), static_cast<int64_t>(HarrisTiming::strength_latency(w)));  // 1940
    EXPECT_EQ(c.frame_cycles(), HarrisTiming::frame_cycles(w, h));                    // 309140
    EXPECT_EQ(HarrisTiming::frame_cycles(w, h), 309140u);
    EXPECT_EQ(c.last_in - c.first_in + 1, static_cast<uint64_t>(w) * h);  // no input bubble
    // The marker leaves with the last strength value.
    EXPECT_EQ(bench.feature_cycles().last_out, c.last_out);
    std::cout << "[ cycles ] 640x480 frame: " << c.to_string() << "\n";
}

TEST(HarrisCycles, BackToBackFramePeriodExact) {
    HarrisBench<Vharris_core> bench;
    const int w = 61, h = 23;
    const cv::Mat crop = load_vector("aero1_crop_61x23.png");
    for (int i = 0; i < 4; ++i) bench.push_frame(crop, {w, h, 0, false});
    ASSERT_TRUE(bench.run(cycle_budget(4 * w * h))) << bench.summary();
    HELIOS_ASSERT_BENCH(bench);
    const auto& starts = bench.source().user_cycles();
    ASSERT_EQ(starts.size(), 4u);
    for (size_t i = 1; i < starts.size(); ++i)
        EXPECT_EQ(starts[i] - starts[i - 1], HarrisTiming::frame_period(w, h)) << "frame " << i;
    const auto c = bench.strength_cycles();
    EXPECT_EQ(c.frame_cycles(),
              3 * HarrisTiming::frame_period(w, h) + HarrisTiming::frame_cycles(w, h));
}

// docs/harris.md sections 3 and 6 over the range of sizes a build allows, smallest and largest
// included, frames back to back with the size changing from frame to frame and neither side
// stalling. For every frame: the strength of (0,0) leaves 3W + 20 cycles after the frame's first
// pixel, the marker leaves with the frame's last strength value, W*H + 3W + 20 cycles after the
// first pixel (inclusive), its W*H pixels are taken on consecutive edges (no input bubble), and
// the next frame's first pixel is taken W*H + 3W + 3 cycles after this frame's. The source never
// waits but for the flushes.
template <class Model>
void expect_timing_over_sizes(const std::vector<cv::Size>& sizes) {
    HarrisBench<Model> bench;
    uint64_t beats = 0;
    for (size_t i = 0; i < sizes.size(); ++i) {
        const int w = sizes[i].width, h = sizes[i].height;
        bench.push_frame(noise(w, h, 77 + i), {w, h, 0, (i & 1) != 0});
        beats += HarrisTiming::frame_period(w, h);
    }
    ASSERT_TRUE(bench.run(beats + 1000)) << "hang: " << bench.summary();
    HELIOS_ASSERT_BENCH(bench);
    const auto& first_pixel = bench.source().user_cycles();
    const auto& line_end = bench.source().last_cycles();
    const auto& strength_first = bench.strength().user_cycles();
    const auto& strength_line_end = bench.strength().last_cycles();
    const auto& marker = bench.features().last_cycles();
    ASSERT_EQ(first_pixel.size(), sizes.size());
    ASSERT_EQ(strength_first.size(), sizes.size());
    ASSERT_EQ(marker.size(), sizes.size());
    size_t lines = 0;
    uint64_t flushes = 0;
    for (size_t f = 0; f < sizes.size(); ++f) {
        const int w = sizes[f].width, h = sizes[f].height;
        SCOPED_TRACE("frame " + std::to_string(f) + ": " + std::to_string(w) + "x" +
                     std::to_string(h));
        lines += static_cast<size_t>(h);
        ASSERT_LE(lines, line_end.size());
        EXPECT_EQ(line_end[lines - 1] - first_pixel[f] + 1, static_cast<uint64_t>(w) * h)
            << "an input bubble inside the frame";
        EXPECT_EQ(strength_first[f] - first_pixel[f], HarrisTiming::strength_latency(w));
        EXPECT_EQ(marker[f], strength_line_end[lines - 1]);
        EXPECT_EQ(marker[f] - first_pixel[f] + 1, HarrisTiming::frame_cycles(w, h));
        if (f + 1 < sizes.size()) {
            EXPECT_EQ(first_pixel[f + 1] - first_pixel[f], HarrisTiming::frame_period(w, h));
            flushes += HarrisTiming::flush(w);
        }
    }
    EXPECT_EQ(bench.input_monitor().bubble_cycles(), 0u);
    EXPECT_EQ(bench.input_monitor().stall_cycles(), flushes);
}

TEST(HarrisCycles, LatencyAndPeriodOverSizes640x480Build) {
    expect_timing_over_sizes<Vharris_core>({{5, 5},
                                            {640, 480},
                                            {5, 5},
                                            {6, 5},
                                            {640, 5},
                                            {640, 5},
                                            {5, 480},
                                            {61, 23},
                                            {33, 7},
                                            {13, 13},
                                            {5, 5}});
}

TEST(HarrisCycles, LatencyAndPeriodOverSizes17x9Build) {
    expect_timing_over_sizes<Vharris_core_17x9>(
        {{5, 5}, {17, 9}, {17, 9}, {5, 5}, {17, 5}, {5, 9}, {6, 7}, {11, 9}, {5, 5}});
}

// Two different random power-up states give the same, correct output: the reset covers
// every piece of control state.
TEST(HarrisReset, RandomInitialStateIrrelevant) {
    const cv::Mat crop = load_vector("aero1_crop_61x23.png");
    for (uint64_t x_seed : {11u, 12345u, 987654321u}) {
        HELIOS_SCOPED_SEED_ONLY(x_seed);
        HarrisBench<Vharris_core> bench({}, x_seed);
        bench.push_frame(crop, {61, 23, 0, true});
        ASSERT_TRUE(bench.run(cycle_budget(61 * 23))) << bench.summary();
        HELIOS_EXPECT_BENCH(bench);
    }
}

// docs/harris.md section 4, as a model of its own: which frames a stream of beats makes.
std::vector<cv::Mat> frames_from_stream(const std::vector<Beat>& beats, int w, int h) {
    std::vector<cv::Mat> frames;
    bool in_frame = false;
    int n = 0;
    for (const Beat& b : beats) {
        if (b.user) {
            frames.emplace_back(h, w, CV_8UC1, cv::Scalar(0));  // a cut frame keeps its zero tail
            in_frame = true;
            n = 0;
        } else if (!in_frame) {
            continue;  // outside a frame: dropped
        }
        frames.back().at<uint8_t>(n / w, n % w) = static_cast<uint8_t>(b.data);
        if (++n == w * h) in_frame = false;
    }
    return frames;
}

HELIOS_STALL_SWEEP(HarrisBadStream);

TEST_P(HarrisBadStream, GarbageNeverHangsAndResynchronises) {
    const uint64_t seed = this->seed(4000);
    HarrisBench<Vharris_core_17x9> bench(stall(seed), seed);
    const int w = 17, h = 9;
    std::mt19937_64 rng(seed);

    // Random sideband on random data, then a cut frame, then clean frames.
    std::vector<Beat> beats;
    for (int i = 0; i < 3000; ++i)
        beats.push_back({rng() & 0xff, (rng() % 7) == 0, (rng() % 97) == 0});
    beats.push_back({9, false, true});
    for (int i = 0; i < 40; ++i) beats.push_back({rng() & 0xff, false, false});
    const cv::Mat crop = load_vector("aero1_crop_17x9.png");
    for (int k = 0; k < 2; ++k)
        for (int i = 0; i < w * h; ++i) beats.push_back({crop.data[i], (i % w) == w - 1, i == 0});

    for (const Beat& b : beats) bench.push_beat(b);
    const std::vector<cv::Mat> frames = frames_from_stream(beats, w, h);
    ASSERT_GE(frames.size(), 4u);
    for (const cv::Mat& f : frames) {
        bench.add_settings({w, h, 0, false});
        bench.expect(helios::golden::harris(f, {w, h, 0, false}));
    }
    ASSERT_TRUE(bench.run(cycle_budget(beats.size() + frames.size() * 300)))
        << "hang: " << bench.summary();
    HELIOS_ASSERT_BENCH(bench);
    // Cut frames, tlast early and late, and beats outside a frame were all seen.
    EXPECT_EQ(bench.dut().frame_err_o,
              fr::kErrSofEarly | fr::kErrEolEarly | fr::kErrEolLate | fr::kErrSofLate);
}

// Each error bit on its own, and err_clear_i.
TEST(HarrisErrors, EachFlagAndClear) {
    const int w = 17, h = 9;
    const cv::Mat crop = load_vector("aero1_crop_17x9.png");
    enum class Fault { Cut, Tlast, Outside, Size };
    struct Case {
        const char* name;
        Fault fault;
        uint8_t flags;
    };
    for (const Case c : {Case{"cut", Fault::Cut, fr::kErrSofEarly},
                         Case{"tlast", Fault::Tlast, fr::kErrEolEarly | fr::kErrEolLate},
                         Case{"outside", Fault::Outside, fr::kErrSofLate},
                         Case{"size", Fault::Size, fr::kErrSize}}) {
        SCOPED_TRACE(c.name);
        HarrisBench<Vharris_core_17x9> bench;
        std::vector<Beat> beats;
        if (c.fault == Fault::Outside) beats.push_back({1, false, false});
        if (c.fault == Fault::Cut) {
            beats.push_back({5, false, true});
            beats.push_back({6, false, false});
        }
        for (int i = 0; i < w * h; ++i) {
            const bool eol = (i % w) == w - 1;
            beats.push_back({crop.data[i], c.fault == Fault::Tlast ? (i == 3) : eol, i == 0});
        }
        for (const Beat& b : beats) bench.push_beat(b);
        const auto frames = frames_from_stream(beats, w, h);
        for (const cv::Mat& f : frames) {
            // A size outside 5..17 x 5..9 is processed as the build's 17x9.
            bench.add_settings(c.fault == Fault::Size ? HarrisSettings{18, 9, 0, false}
                                                      : HarrisSettings{w, h, 0, false});
            bench.expect(helios::golden::harris(f, {w, h, 0, false}));
        }
        ASSERT_TRUE(bench.run(cycle_budget(4 * w * h))) << bench.summary();
        HELIOS_EXPECT_BENCH(bench);
        EXPECT_EQ(bench.dut().frame_err_o, c.flags);
        bench.dut().err_clear_i = 1;
        bench.sim().tick();
        bench.dut().err_clear_i = 0;
        bench.sim().tick();
        EXPECT_EQ(bench.dut().frame_err_o, 0);
    }
}

}  // namespace
