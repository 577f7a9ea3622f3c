// SPDX-License-Identifier: Apache-2.0
// pq_core fed by the Harris RTL: both verilated cores as one model on real and synthetic frames,
// all stall modes, and the camera never slowed by the PQ.
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "Vharris_core.h"
#include "harris_bench.hpp"
#include "helios/tb/gtest_support.hpp"
#include "helios/tb/test_images.hpp"
#include "pq_harris_bench.hpp"

namespace {

using helios::tb::ChainStalls;
using helios::tb::HarrisBench;
using helios::tb::PqHarrisBench;
using helios::tb::StallConfig;
using helios::tb::StallMode;
using helios::tb::images::load_vector;
using helios::tb::images::noise;

cv::Mat checkerboard(int w, int h, int cell) {
    return helios::tb::images::checkerboard(w, h, cell, 20, 200);
}

struct ChainFrame {
    cv::Mat gray;
    bool nms;
    uint64_t min_dist;
};

uint64_t cycle_budget(const std::vector<ChainFrame>& frames, uint64_t extra = 0) {
    uint64_t budget = extra;
    for (const ChainFrame& f : frames) budget += 8ull * f.gray.total() + 20000;
    return budget;
}

// The frames through the chain: every word of every stream against the golden models, both
// cores' error flags clear, and pq_core's s_axis_tready low at exactly the edges docs/pq.md
// section 7 says, which gives the link's stall count.
void run_chain(PqHarrisBench& bench, const std::vector<ChainFrame>& frames, uint64_t extra = 0) {
    for (const ChainFrame& f : frames) bench.push_frame(f.gray, f.nms, f.min_dist);
    EXPECT_EQ(bench.expect_lists().lists.size(), frames.size());
    ASSERT_TRUE(bench.run(cycle_budget(frames, extra))) << "hang: " << bench.summary();
    HELIOS_EXPECT_BENCH(bench);
    EXPECT_EQ(bench.dut().harris.frame_err_o, 0);
    EXPECT_EQ(bench.dut().pq.frame_err_o, 0);
    EXPECT_EQ(bench.ready_mismatch(), "");
    EXPECT_EQ(bench.link_monitor().stall_cycles(), bench.predicted_link_stalls());
}

// The same frames through harris_core alone, with the chain's pixel source and strength sink
// and a feature sink that is always ready: the camera's timing when nothing holds Harris's
// feature stream back. The chain's pixel handshakes must be exactly these.
void expect_camera_not_slowed(const PqHarrisBench& chain, const std::vector<ChainFrame>& frames,
                              const ChainStalls& stalls) {
    HarrisBench<Vharris_core> alone(stalls.pixels, StallConfig{}, stalls.strength, 1, false);
    for (const ChainFrame& f : frames)
        alone.push_frame(f.gray, {f.gray.cols, f.gray.rows, 0, f.nms});
    ASSERT_TRUE(alone.run(cycle_budget(frames))) << alone.summary();
    HELIOS_ASSERT_BENCH(alone);
    EXPECT_EQ(chain.pixels().user_cycles(), alone.source().user_cycles())
        << "a frame started later than Harris alone would have taken it";
    EXPECT_EQ(chain.pixels().last_cycle(), alone.source().last_cycle());
    EXPECT_EQ(chain.pixel_monitor().stall_cycles(), alone.input_monitor().stall_cycles());
}

ChainStalls chain_stalls(StallConfig s) {
    StallConfig strength = s;
    strength.seed ^= 0x9e3779b97f4a7c15ull;
    return {s, strength, s};
}

HELIOS_STALL_SWEEP(PqHarrisChain);

// Two full-size aerial photographs (13,132 candidates in aero1 without NMS), a checkerboard
// whose corners all have one strength, the fruits image, tiny and empty frames right after
// full lists, through both RTL cores in lockstep.
TEST_P(PqHarrisChain, RealAndSyntheticFramesBitExact) {
    const uint64_t seed = this->seed(600);
    const std::vector<ChainFrame> frames = {
        {load_vector("aero1_640x480.png"), false, 16},
        {noise(5, 5, seed), false, 3},
        {load_vector("aero3_640x480.png"), true, 8},
        {checkerboard(96, 64, 6), false, 4},
        {noise(17, 9, seed + 1), false, 0},
        {load_vector("fruits_160x120.png"), false, 10},
        {cv::Mat(9, 9, CV_8UC1, cv::Scalar(77)), false, 5},  // no features: an empty list
        {load_vector("aero1_crop_61x23.png"), true, 2047},
    };
    const ChainStalls stalls = chain_stalls(stall(seed));
    PqHarrisBench bench(stalls, seed);
    run_chain(bench, frames);
    EXPECT_GT(bench.candidates(), 15000u);
    // With a sink that never stalls, s_axis_tready never drops, even for the 5x5 frame right
    // after a full list (section 7: frame ends at least 43 clocks apart, readouts of at most 21).
    if (mode() == StallMode::None || mode() == StallMode::SourceIdle) {
        EXPECT_TRUE(bench.ready_low().empty());
    }
    expect_camera_not_slowed(bench, frames, stalls);
    std::cout << "[ chain ] " << helios::tb::to_string(mode()) << ": " << bench.candidates()
              << " candidates, s_axis_tready low at " << bench.ready_low().size()
              << " edges, link stalls " << bench.link_monitor().stall_cycles() << "\n";
    if (mode() == StallMode::None) {
        // Each list's first word leaves exactly 3 clocks after its Harris marker.
        const auto markers = bench.link_marker_cycles();
        const auto& firsts = bench.lists().user_cycles();
        ASSERT_EQ(firsts.size(), frames.size());
        ASSERT_EQ(markers.size(), frames.size());
        for (size_t i = 0; i < frames.size(); ++i)
            EXPECT_EQ(firsts[i] - markers[i], helios::tb::PqTiming::kMarkerToFirstOut);
    }
}

// The hardest stream Harris can send the PQ: full lists (9x9 noise, 25 candidates) alternating
// with the smallest frames (5x5), one frame end every 43 clocks at best, Harris never held up by
// its strength sink, the PQ's sink stalling in the mode's pattern. The output FIFO takes a list
// while the sink works on the previous one, so the camera is never slowed.
TEST_P(PqHarrisChain, ShortFramesAfterFullListsNeverSlowTheCamera) {
    const uint64_t seed = this->seed(650);
    std::vector<ChainFrame> frames;
    for (int i = 0; i < 40; ++i) {
        frames.push_back({noise(9, 9, seed + 2 * i), false, 0});
        frames.push_back({noise(5, 5, seed + 2 * i + 1), false, 0});
    }
    ChainStalls stalls = chain_stalls(stall(seed));
    stalls.strength = {};
    PqHarrisBench bench(stalls, seed);
    run_chain(bench, frames);
    EXPECT_GT(bench.candidates(), 40u * 20u);
    expect_camera_not_slowed(bench, frames, stalls);
    std::cout << "[ chain ] " << helios::tb::to_string(mode())
              << ", short frames: " << bench.candidates() << " candidates, s_axis_tready low at "
              << bench.ready_low().size() << " edges, link stalls "
              << bench.link_monitor().stall_cycles() << "\n";
}

// Backpressure end to end: the PQ's sink stops for 7,500 cycles while dozens of tiny Harris
// frames (one list every 43 cycles) keep coming. The PQ holds its marker, Harris's feature FIFO
// fills, Harris stops taking pixels; when the sink resumes, every list of every frame comes
// out, bit-exact.
TEST(PqHarrisBackpressure, LongSinkStallLosesNothing) {
    const uint64_t seed = helios::tb::gtest::test_seed(700);
    HELIOS_SCOPED_SEED_ONLY(seed);
    std::vector<ChainFrame> frames = {{load_vector("aero1_crop_61x23.png"), true, 4}};
    for (int i = 0; i < 40; ++i) frames.push_back({noise(5, 5, seed + i), false, 2});
    for (int i = 0; i < 10; ++i) frames.push_back({noise(17, 9, seed + 100 + i), false, 3});
    PqHarrisBench free_run(StallConfig{}, seed);
    run_chain(free_run, frames);
    PqHarrisBench held(StallConfig{}, seed);
    held.hold_lists(1500, 9000);
    run_chain(held, frames, 9000);
    EXPECT_EQ(free_run.link_monitor().stall_cycles(), 0u);
    EXPECT_GT(held.link_monitor().stall_cycles(), 5000u);  // the PQ held Harris back ...
    // ... and Harris its pixel source, beyond its own end-of-frame flushes.
    EXPECT_GT(held.pixel_monitor().stall_cycles(), free_run.pixel_monitor().stall_cycles() + 5000u);
    std::cout << "[ chain ] held sink: link stalls " << held.link_monitor().stall_cycles()
              << ", pixel stalls " << held.pixel_monitor().stall_cycles() << " ("
              << free_run.pixel_monitor().stall_cycles() << " without the hold)\n";
}

}  // namespace
