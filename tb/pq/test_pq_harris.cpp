// SPDX-License-Identifier: Apache-2.0
// pq_core fed by the Harris RTL: the two verilated cores ticked in lockstep on real and synthetic
// frames, all stall modes.
#include <algorithm>
#include <cstdint>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "Vharris_core.h"
#include "Vpq_core.h"
#include "harris_bench.hpp"
#include "helios/golden/harris.hpp"
#include "helios/golden/pq.hpp"
#include "helios/golden/pq_stream.hpp"
#include "helios/tb/axis.hpp"
#include "helios/tb/gtest_support.hpp"
#include "helios/tb/scoreboard.hpp"
#include "helios/tb/sim.hpp"
#include "helios/tb/test_images.hpp"
#include "pq_bench.hpp"

namespace {

namespace hg = helios::golden;
using helios::tb::AxisSink;
using helios::tb::AxisSource;
using helios::tb::Beat;
using helios::tb::HarrisSettings;
using helios::tb::HarrisSettingsAgent;
using helios::tb::Scoreboard;
using helios::tb::Sim;
using helios::tb::StallConfig;
using helios::tb::StallMode;

const hg::PqConfig kCfg{};

cv::Mat load_gray(const std::string& name) {
    return helios::tb::images::load_vector(name);
}
cv::Mat checkerboard(int w, int h, int cell) {
    return helios::tb::images::checkerboard(w, h, cell, 20, 200);
}
using helios::tb::images::noise;

// The wire between the two models. Registered with the Harris Sim, so sample() runs just before
// the Harris edge, and the PQ Sim is ticked right after: both models take the same edge with the
// same values. Harris's m_axis_feat_* are registered FIFO outputs and pq_core's s_axis_tready
// depends on registers only, so copying them before the edge is exact.
class HarrisToPq : public helios::tb::Agent {
public:
    HarrisToPq(Vharris_core& h, Vpq_core& p, std::vector<uint64_t> dist_per_frame)
        : h_(h), p_(p), dist_(std::move(dist_per_frame)) {
        on_reset();
    }

    void sample(uint64_t cycle) override {
        h_.m_axis_feat_tready = p_.s_axis_tready;
        p_.s_axis_tdata = h_.m_axis_feat_tdata;
        p_.s_axis_tvalid = h_.m_axis_feat_tvalid;
        p_.s_axis_tlast = h_.m_axis_feat_tlast;
        p_.s_axis_tuser = h_.m_axis_feat_tuser;
        // The frame's D is on the bus with its first word, where the core samples it.
        p_.min_dist_i = static_cast<SData>(dist_[std::min(frame_, dist_.size() - 1)]);
        if (!h_.m_axis_feat_tvalid) return;
        if (!p_.s_axis_tready) {
            ++stalls_;
            return;
        }
        words_.push_back(
            {h_.m_axis_feat_tdata, h_.m_axis_feat_tlast != 0, h_.m_axis_feat_tuser != 0});
        if (h_.m_axis_feat_tlast) {
            ++frame_;
            marker_cycles_.push_back(cycle);
        }
    }
    void drive(uint64_t) override {}
    void on_reset() override {
        h_.m_axis_feat_tready = 0;
        p_.s_axis_tvalid = 0;
    }

    const std::vector<hg::PqWord>& words() const { return words_; }
    const std::vector<uint64_t>& marker_cycles() const { return marker_cycles_; }
    uint64_t stalls() const { return stalls_; }

private:
    Vharris_core& h_;
    Vpq_core& p_;
    std::vector<uint64_t> dist_;
    size_t frame_ = 0;
    std::vector<hg::PqWord> words_;
    std::vector<uint64_t> marker_cycles_;
    uint64_t stalls_ = 0;
};

// Holds the PQ's sink off for a window of cycles (registered after the sink, so its tready
// overrides the sink's): a stall far longer than any readout.
class HoldReady : public helios::tb::Agent {
public:
    HoldReady(CData& tready, uint64_t from, uint64_t to) : tready_(tready), from_(from), to_(to) {}
    void sample(uint64_t) override {}
    void drive(uint64_t cycle) override {
        if (cycle >= from_ && cycle < to_) tready_ = 0;
    }

private:
    CData& tready_;
    uint64_t from_;
    uint64_t to_;
};

struct ChainFrame {
    cv::Mat gray;
    bool nms;
    uint64_t min_dist;
};

// Harris's feature stream for a frame, as docs/harris.md section 2 defines it.
std::vector<hg::PqWord> harris_words(const hg::HarrisFrame& g) {
    std::vector<hg::PqWord> w;
    for (size_t i = 0; i < g.features.size(); ++i) w.push_back({g.features[i], false, i == 0});
    w.push_back({g.eof_marker(), true, g.features.empty()});
    return w;
}

struct ChainResult {
    bool finished = false;
    uint64_t link_stalls = 0;
    std::vector<uint64_t> marker_cycles;
    std::vector<uint64_t> out_user_cycles;
    size_t candidates = 0;
    uint64_t pixel_stalls = 0;  // Harris's own input held back
};

// Runs the frames through Harris RTL -> pq_core RTL, checking the link against the golden
// Harris model and pq_core's output against the golden PQ model fed by the golden Harris model.
ChainResult run_chain(const std::vector<ChainFrame>& frames, StallConfig stall, uint64_t seed,
                      uint64_t hold_from = 0, uint64_t hold_to = 0) {
    Sim<Vharris_core> hsim(seed);
    Sim<Vpq_core> psim(seed ^ 0x5051);
    hsim.dut().err_clear_i = 0;
    psim.dut().err_clear_i = 0;
    AxisSource<CData> pixels(HELIOS_AXIS_SLAVE(hsim.dut(), s_axis), stall);
    StallConfig other = stall;
    other.seed ^= 0x9e3779b97f4a7c15ull;
    AxisSink<SData> strength(HELIOS_AXIS_MASTER(hsim.dut(), m_axis_strength), other, false);
    HarrisSettingsAgent<Vharris_core> settings(hsim.dut(), pixels);
    std::vector<uint64_t> dists;
    for (const ChainFrame& f : frames) dists.push_back(f.min_dist);
    HarrisToPq link(hsim.dut(), psim.dut(), dists);
    AxisSink<IData> out(HELIOS_AXIS_MASTER(psim.dut(), m_axis), stall);
    HoldReady hold(psim.dut().m_axis_tready, hold_from, hold_to);
    helios::tb::AxisMonitor<CData> pix_mon(HELIOS_AXIS_SLAVE(hsim.dut(), s_axis), "harris.s_axis");
    helios::tb::AxisMonitor<IData> out_mon(HELIOS_AXIS_MASTER(psim.dut(), m_axis), "pq.m_axis");
    Scoreboard sb("pq.list");
    out.on_beat = sb.checker();

    std::vector<hg::PqWord> link_expected;
    ChainResult r;
    for (const ChainFrame& f : frames) {
        const hg::HarrisFrame g = hg::harris(f.gray, {f.gray.cols, f.gray.rows, 0, f.nms});
        const auto w = harris_words(g);
        link_expected.insert(link_expected.end(), w.begin(), w.end());
        r.candidates += g.features.size();
        pixels.push_frame(std::vector<uint64_t>(f.gray.begin<uint8_t>(), f.gray.end<uint8_t>()),
                          f.gray.cols, f.gray.rows);
        settings.add(HarrisSettings{f.gray.cols, f.gray.rows, 0, f.nms});
    }
    const hg::PqStreamResult want = hg::pq_stream(
        link_expected, [&](size_t k) { return dists.at(k); }, kCfg);
    EXPECT_EQ(want.lists.size(), frames.size());
    for (const hg::PqWord& w : want.out) sb.expect({w.data, w.last, w.user});

    hsim.add(pixels);
    hsim.add(strength);
    hsim.add(settings);
    hsim.add(link);
    hsim.add(pix_mon);
    psim.add(out);
    psim.add(hold);
    psim.add(out_mon);
    psim.reset();
    hsim.reset();

    uint64_t budget = hold_to;
    for (const ChainFrame& f : frames) budget += 8ull * f.gray.total() + 20000;
    for (uint64_t i = 0; i < budget && !r.finished; ++i) {
        hsim.tick();
        psim.tick();
        r.finished = !sb.ok() || (pixels.idle() && sb.done());
    }
    EXPECT_TRUE(r.finished) << "hang: " << sb.summary();
    EXPECT_TRUE(sb.passed()) << sb.summary();
    EXPECT_TRUE(out_mon.ok()) << out_mon.error();
    // The link carried exactly the golden Harris stream: the PQ saw Harris's real output.
    EXPECT_EQ(link.words().size(), link_expected.size());
    EXPECT_TRUE(link.words() == link_expected) << "Harris RTL output differs from the golden model";
    EXPECT_EQ(hsim.dut().frame_err_o, 0);
    EXPECT_EQ(psim.dut().frame_err_o, 0);
    EXPECT_TRUE(pix_mon.ok()) << pix_mon.error();
    r.pixel_stalls = pix_mon.stall_cycles();
    r.link_stalls = link.stalls();
    r.marker_cycles = link.marker_cycles();
    r.out_user_cycles = out.user_cycles();
    return r;
}

class PqHarrisChain : public ::testing::TestWithParam<StallMode> {};

// Two full-size aerial photographs (13,132 candidates in aero1 without NMS), a checkerboard
// whose corners all have one strength, the fruits image, tiny and empty frames right after
// full lists, through both RTL cores in lockstep.
TEST_P(PqHarrisChain, RealAndSyntheticFramesBitExact) {
    const StallMode mode = GetParam();
    const uint64_t seed = helios::tb::seed_from_env(600 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    std::vector<ChainFrame> frames = {
        {load_gray("aero1_640x480.png"), false, 16},
        {noise(5, 5, seed), false, 3},
        {load_gray("aero3_640x480.png"), true, 8},
        {checkerboard(96, 64, 6), false, 4},
        {noise(17, 9, seed + 1), false, 0},
        {load_gray("fruits_160x120.png"), false, 10},
        {cv::Mat(9, 9, CV_8UC1, cv::Scalar(77)), false, 5},  // no features: an empty list
        {load_gray("aero1_crop_61x23.png"), true, 2047},
    };
    const ChainResult r = run_chain(frames, helios::tb::make_stall(mode, seed), seed);
    EXPECT_GT(r.candidates, 15000u);
    // With a sink that never stalls, the PQ never holds Harris back, even for the 5x5 frame
    // right after a full list.
    if (mode == StallMode::None || mode == StallMode::SourceIdle) {
        EXPECT_EQ(r.link_stalls, 0u);
    }
    std::cout << "[ chain ] " << helios::tb::to_string(mode) << ": " << r.candidates
              << " candidates, link stalls " << r.link_stalls << "\n";
    if (mode == StallMode::None) {
        // Each list's first word leaves exactly 3 clocks after its Harris marker.
        ASSERT_EQ(r.out_user_cycles.size(), frames.size());
        for (size_t i = 0; i < frames.size(); ++i)
            EXPECT_EQ(r.out_user_cycles[i] - r.marker_cycles[i],
                      helios::tb::PqTiming::kMarkerToFirstOut);
    }
}

// Backpressure end to end: the PQ's sink stops for 7,500 cycles while dozens of tiny Harris
// frames (one list every 43 cycles) keep coming. The PQ holds its marker, Harris's feature FIFO
// fills, Harris stops taking pixels; when the sink resumes, every list of every frame comes
// out, bit-exact.
TEST(PqHarrisBackpressure, LongSinkStallLosesNothing) {
    const uint64_t seed = helios::tb::seed_from_env(700);
    HELIOS_SCOPED_SEED_ONLY(seed);
    std::vector<ChainFrame> frames = {{load_gray("aero1_crop_61x23.png"), true, 4}};
    for (int i = 0; i < 40; ++i) frames.push_back({noise(5, 5, seed + i), false, 2});
    for (int i = 0; i < 10; ++i) frames.push_back({noise(17, 9, seed + 100 + i), false, 3});
    const ChainResult free_run = run_chain(frames, {}, seed);
    const ChainResult r = run_chain(frames, {}, seed, 1500, 9000);
    EXPECT_EQ(free_run.link_stalls, 0u);
    EXPECT_GT(r.link_stalls, 5000u);  // the PQ held Harris back ...
    // ... and Harris its pixel source, beyond its own end-of-frame flushes.
    EXPECT_GT(r.pixel_stalls, free_run.pixel_stalls + 5000u);
    std::cout << "[ chain ] held sink: link stalls " << r.link_stalls << ", pixel stalls "
              << r.pixel_stalls << " (" << free_run.pixel_stalls << " without the hold)\n";
}

INSTANTIATE_TEST_SUITE_P(Modes, PqHarrisChain, ::testing::ValuesIn(helios::tb::all_stall_modes()),
                         helios::tb::gtest::StallModeName{});

}  // namespace
