// SPDX-License-Identifier: Apache-2.0
// tm_core RTL against the golden model: every beat of every pair, known motion, Harris-RTL and
// synthetic features, all stall modes, cycle counts.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "Vharris_core.h"
#include "Vtm_core.h"
#include "Vtm_core_p1.h"
#include "Vtm_core_p2.h"
#include "Vtm_core_p8.h"
#include "harris_bench.hpp"
#include "helios/formats/framing.hpp"
#include "helios/formats/harris.hpp"
#include "helios/golden/tm.hpp"
#include "helios/tb/gtest_support.hpp"
#include "helios/tb/test_images.hpp"
#include "tm_bench.hpp"

namespace {

using helios::golden::tm_match;
using helios::golden::TmConfig;
using helios::golden::TmFeature;
using helios::golden::TmFrame;
using helios::tb::Beat;
using helios::tb::FeatureRelease;
using helios::tb::StallConfig;
using helios::tb::TmBench;

using helios::tb::images::noise;
namespace fr = helios::formats::framing;
cv::Mat load(const std::string& name) {
    return helios::tb::images::load_vector(name);
}

// Known motion of a real photograph: rotation (degrees) and scale about the centre, then a
// translation.
cv::Mat moved(const cv::Mat& m, double angle, double scale, double dx, double dy) {
    cv::Mat t = cv::getRotationMatrix2D(cv::Point2f(m.cols / 2.0f, m.rows / 2.0f), angle, scale);
    t.at<double>(0, 2) += dx;
    t.at<double>(1, 2) += dy;
    cv::Mat out;
    cv::warpAffine(m, out, t, m.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    return out;
}

// Features from the Harris RTL itself (checked against its golden model on the way).
std::vector<Beat> harris_rtl_features(const cv::Mat& img, uint16_t threshold) {
    helios::tb::HarrisBench<Vharris_core> hb(StallConfig{}, 7, /*keep=*/true);
    hb.push_frame(img, {img.cols, img.rows, threshold, true});
    if (!hb.run(4ull * img.total() + 100000) || !hb.passed())
        throw std::runtime_error("Harris RTL run failed: " + hb.summary());
    return hb.features().beats();
}

std::vector<TmFeature> positions(const std::vector<Beat>& beats) {
    std::vector<TmFeature> f;
    for (const Beat& b : beats)
        if (!b.last) {
            const helios::formats::Feature w = helios::formats::harris::unpack(b.data);
            f.push_back({static_cast<int>(w.x), static_cast<int>(w.y)});
        }
    return f;
}

// The outermost five rows and columns (dropped or with clamped windows),
// plus a dense 6x6 cluster and random positions.
std::vector<TmFeature> border_and_cluster(cv::Size s, uint64_t seed, size_t random_count) {
    std::vector<TmFeature> f;
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            // Images wider than 20 keep a third of their border band, so a few frames fit the FIFO
            // together.
            const bool thin = s.width <= 20 || (x + 2 * y) % 3 == 0;
            const bool border = thin && (x < 5 || y < 5 || x >= s.width - 5 || y >= s.height - 5);
            const bool cluster = std::abs(x - s.width / 2) < 3 && std::abs(y - s.height / 2) < 3;
            if (border || cluster) f.push_back({x, y});
        }
    std::mt19937_64 rng(seed);
    for (size_t i = 0; i < random_count; ++i)
        f.push_back({static_cast<int>(rng() % s.width), static_cast<int>(rng() % s.height)});
    return f;
}

size_t total_pairs(const std::vector<TmFrame>& g) {
    size_t n = 0;
    for (const auto& f : g) n += f.pairs.size();
    return n;
}

template <class Model>
void expect_clean(TmBench<Model>& bench) {
    EXPECT_TRUE(bench.sram().ok()) << bench.sram().error();
    EXPECT_TRUE(bench.pair_monitor().ok()) << bench.pair_monitor().error();
    EXPECT_EQ(bench.dut().overflow_o, 0);
    EXPECT_EQ(bench.dut().frame_err_o, 0);
    EXPECT_EQ(bench.dut().marker_lost_o, 0);
}

HELIOS_STALL_SWEEP(TmStall);

// 640x480 photographs with known motion (translation, rotation, scale), features from the
// Harris RTL, default build (P = 4, SRAM latency 3).
TEST_P(TmStall, FullSizeHarrisRtlBitExact) {
    const uint64_t seed = this->seed(100);
    TmBench<Vtm_core> bench(stall(seed), seed, 3);

    const cv::Mat a = load("aero1_640x480.png");
    const cv::Mat b = moved(a, 1.5, 1.0, 4, -3);
    const cv::Mat c = moved(b, -1.0, 1.02, -6, 2);
    const std::vector<Beat> fa = harris_rtl_features(a, 4);
    const std::vector<Beat> fb = harris_rtl_features(b, 4);
    std::vector<TmFrame> g;
    g.push_back(tm_match(a, b, positions(fa)));
    g.push_back(tm_match(b, c, positions(fb)));
    for (const cv::Mat* m : {&a, &b, &c}) bench.push_image(*m);
    bench.push_features(fa);
    bench.push_features(fb);
    for (const auto& f : g) bench.expect(f);

    ASSERT_TRUE(bench.run(20'000'000)) << "hang: " << bench.summary();
    HELIOS_ASSERT_BENCH(bench);
    expect_clean(bench);
    EXPECT_GT(total_pairs(g), 300u);
    EXPECT_EQ(bench.dut().done_pairs_o, g.back().pairs.size());
}

// Each image matched into the next under `cfg` (features on every border band and in a
// cluster), every word checked against the golden model; the number of pairs, 0 on a failure.
template <typename Bench>
size_t run_image_chain(Bench& bench, const std::vector<cv::Mat>& img, const TmConfig& cfg,
                       uint64_t seed) {
    bench.set_search(cfg);
    std::vector<TmFrame> g;
    for (size_t k = 0; k + 1 < img.size(); ++k) {
        const std::vector<TmFeature> f = border_and_cluster(img[k].size(), seed + k, 40);
        g.push_back(tm_match(img[k], img[k + 1], f, cfg));
        bench.push_features(f);
    }
    for (const auto& m : img) bench.push_image(m);
    for (const auto& f : g) bench.expect(f);
    if (!bench.run(20'000'000)) {
        ADD_FAILURE() << "hang: " << bench.summary();
        return 0;
    }
    HELIOS_EXPECT_BENCH(bench);
    expect_clean(bench);
    return total_pairs(g);
}

// Small images (smaller than the search area, odd widths, a size change inside a pair),
// synthetic feature lists on every border and in dense clusters, and search offsets.
TEST_P(TmStall, SmallImagesSyntheticBitExact) {
    const uint64_t seed = this->seed(200);
    TmBench<Vtm_core> bench(stall(seed), seed, 3);

    const cv::Mat crop = load("aero1_crop_61x23.png");
    const cv::Mat fruits = load("fruits_160x120.png");
    const std::vector<cv::Mat> img = {
        crop,
        moved(crop, 0, 1, 2, -1),
        moved(fruits, 2.0, 0.98, -3, 5),
        moved(fruits, 0, 1.03, 7, 0),
        load("aero1_crop_17x9.png"),
        noise(17, 9, seed),
        noise(64, 32, seed + 1),
        // Flat images: every window has the same SSD, so only the tie-break decides the match.
        cv::Mat(20, 40, CV_8UC1, cv::Scalar(90)),
        cv::Mat(20, 40, CV_8UC1, cv::Scalar(90)),
    };
    const TmConfig cfg{-5, 3};
    EXPECT_GT(run_image_chain(bench, img, cfg, seed), 150u);
}

// The per-feature search prediction (tm_predict, docs/tm.md section 1) for a motion made with
// moved(): the similarity's linear part minus the identity in Q0.16, its translation rounded.
TmConfig prediction_of(const cv::Mat& m, double angle, double scale, double dx, double dy) {
    const cv::Mat t =
        cv::getRotationMatrix2D(cv::Point2f(m.cols / 2.0f, m.rows / 2.0f), angle, scale);
    // [alpha beta; -beta alpha]: a = alpha - 1, b = -beta in [a -b; b a].
    const double alpha = t.at<double>(0, 0), beta = t.at<double>(0, 1);
    return {static_cast<int>(std::lround(t.at<double>(0, 2) + dx)),
            static_cast<int>(std::lround(t.at<double>(1, 2) + dy)),
            static_cast<int>(std::lround((alpha - 1.0) * 65536.0)),
            static_cast<int>(std::lround(-beta * 65536.0))};
}

// A 4-degree turn of the full frame moves its corners 22 px vertically, past the search area at
// offset 0; with the turn as the per-feature prediction every feature is searched about its
// new place. Then small images under a prediction that moves the areas by up to 11 px across
// one image, the global offsets pulling the other way.
TEST_P(TmStall, PredictedSearchBitExact) {
    const uint64_t seed = this->seed(250);
    {
        TmBench<Vtm_core> bench(stall(seed), seed, 3);
        const cv::Mat a = load("aero1_640x480.png");
        const cv::Mat b = moved(a, 4.0, 1.01, 3, -2);
        const TmConfig cfg = prediction_of(a, 4.0, 1.01, 3, -2);
        bench.set_search(cfg);
        const std::vector<Beat> fa = harris_rtl_features(a, 4);
        const TmFrame g = tm_match(a, b, positions(fa), cfg);
        // Without the prediction the corners' minima are elsewhere: the test would notice a
        // core that ignores pred_a_i / pred_b_i.
        const TmFrame flat = tm_match(a, b, positions(fa), {cfg.search_dx, cfg.search_dy});
        std::size_t differ = 0;
        for (std::size_t k = 0; k < std::min(g.pairs.size(), flat.pairs.size()); ++k)
            differ += !(g.pairs[k] == flat.pairs[k]);
        EXPECT_GT(differ, 100u);
        bench.push_image(a);
        bench.push_image(b);
        bench.push_features(fa);
        bench.expect(g);
        ASSERT_TRUE(bench.run(20'000'000)) << "hang: " << bench.summary();
        HELIOS_ASSERT_BENCH(bench);
        expect_clean(bench);
        EXPECT_GT(g.pairs.size(), 250u);
    }
    {
        TmBench<Vtm_core> bench(stall(seed + 1), seed + 1, 3);
        const cv::Mat fruits = load("fruits_160x120.png");
        const std::vector<cv::Mat> img = {fruits, moved(fruits, -5.0, 0.97, 2, -1),
                                          moved(fruits, 3.0, 1.04, -4, 3)};
        const TmConfig cfg{-5, 4, 3000, -4500};
        EXPECT_GT(run_image_chain(bench, img, cfg, seed), 80u);
    }
}

// The small build: one PE, SRAM latency 1, a 16-entry feature FIFO (so at most one frame's
// 15 features in flight), at 640x480 and small sizes.
HELIOS_STALL_SWEEP(TmP1Stall);

TEST_P(TmP1Stall, OnePeLatencyOneBitExact) {
    const uint64_t seed = this->seed(300);
    TmBench<Vtm_core_p1> bench(stall(seed), seed, 1, FeatureRelease::OneFrameAtATime);

    const cv::Mat a = load("aero1_640x480.png");
    const cv::Mat b = moved(a, 0.5, 1.01, -9, 4);
    std::vector<Beat> fa = harris_rtl_features(a, 4);
    std::vector<TmFeature> pa = positions(fa);
    pa.resize(15);
    const cv::Mat crop = load("aero1_crop_61x23.png");
    const std::vector<cv::Mat> img = {
        a, b, crop, moved(crop, 0, 1, -1, 1), noise(8, 8, seed), noise(8, 8, seed + 1)};
    std::vector<std::vector<TmFeature>> f = {
        pa, {{3, 3}, {57, 19}, {30, 11}, {4, 15}, {2, 2}, {58, 10}, {31, 12}}};
    f.push_back({{3, 3}, {10, 10}, {30, 11}, {57, 19}, {58, 19}, {40, 5}, {20, 17}, {0, 0}});
    f.push_back({{3, 3}, {4, 4}, {1, 1}});
    f.push_back({{3, 3}, {4, 4}});
    std::vector<TmFrame> g;
    for (size_t k = 0; k < f.size(); ++k) {
        g.push_back(tm_match(img[k], img[k + 1], f[k]));
        bench.push_features(f[k]);
    }
    for (const auto& m : img) bench.push_image(m);
    for (const auto& fr : g) bench.expect(fr);

    ASSERT_TRUE(bench.run(10'000'000)) << "hang: " << bench.summary();
    HELIOS_ASSERT_BENCH(bench);
    expect_clean(bench);
    EXPECT_GT(total_pairs(g), 25u);
}

// More features than the FIFO holds: 15 of 40 get in (one entry is kept for the marker), the
// other 25 are counted, the frame still ends, and the next frame is matched normally.
TEST(TmRobust, FifoOverflowCountedFrameSurvives) {
    TmBench<Vtm_core_p1> bench(StallConfig{}, 5, 1, FeatureRelease::Immediately);
    const cv::Mat crop = load("aero1_crop_61x23.png");
    const cv::Mat b = moved(crop, 0, 1, 1, 0);
    std::vector<TmFeature> f;
    for (int i = 0; i < 40; ++i) f.push_back({5 + i, 8 + i % 8});
    const std::vector<TmFeature> kept(f.begin(), f.begin() + 15);
    bench.push_image(crop);
    bench.push_features(f);
    bench.expect(tm_match(crop, b, kept));
    // Everything is in, and the features wait for image 1.
    ASSERT_TRUE(bench.sim().run_until(
        [&] { return bench.pixels().idle() && bench.features().idle(); }, 200'000));
    for (int i = 0; i < 200; ++i) bench.sim().tick();
    EXPECT_EQ(bench.scoreboard().matched(), 0u);
    EXPECT_EQ(bench.dut().overflow_o, 1);
    EXPECT_EQ(bench.dut().overflow_count_o, 25);
    bench.push_image(b);
    ASSERT_TRUE(bench.run(1'000'000)) << "hang: " << bench.summary();
    HELIOS_ASSERT_BENCH(bench);
    EXPECT_TRUE(bench.sram().ok()) << bench.sram().error();
    EXPECT_EQ(bench.dut().overflow_count_o, 25);
    EXPECT_EQ(bench.dut().frame_err_o, 0);
    EXPECT_EQ(bench.dut().marker_lost_o, 0);
}

// A garbled pixel stream (pixels before any tuser, a frame cut short by the next tuser) sets
// sticky error bits but neither hangs the core nor shifts the images: the cut frame counts as
// complete, so its feature frame is dispatched (its one feature, whose template leaves the
// image, is dropped) instead of waiting for rows that never come; err_clear_i clears the bits.
TEST(TmRobust, BadPixelStreamFlaggedNoHang) {
    TmBench<Vtm_core_p1> bench(StallConfig{}, 6, 1);
    const cv::Mat a = load("aero1_crop_61x23.png");
    const cv::Mat b = moved(a, 0, 1, -2, 1);
    for (int i = 0; i < 50; ++i) bench.push_beat({static_cast<uint64_t>(i), false, false});
    // Image 0: seven pixels, then image 1's tuser cuts it.
    for (int i = 0; i < 7; ++i) bench.push_beat({static_cast<uint64_t>(i), false, i == 0});
    bench.add_image_size(a.size());
    bench.push_image(a);
    bench.push_image(b);
    bench.push_features(std::vector<TmFeature>{{1, 1}});
    bench.expect(helios::golden::TmFrame{{}, 1});
    const std::vector<TmFeature> f = {{10, 10}, {30, 12}, {50, 15}};
    bench.push_features(f);
    bench.expect(tm_match(a, b, f));
    ASSERT_TRUE(bench.run(1'000'000)) << "hang: " << bench.summary();
    HELIOS_ASSERT_BENCH(bench);
    EXPECT_TRUE(bench.sram().ok()) << bench.sram().error();
    EXPECT_EQ(bench.dut().frame_err_o, fr::kErrSofLate | fr::kErrSofEarly);
    EXPECT_EQ(bench.dut().marker_lost_o, 0);
    bench.dut().err_clear_i = 1;
    bench.sim().tick();
    bench.dut().err_clear_i = 0;
    bench.sim().tick();
    EXPECT_EQ(bench.dut().frame_err_o, 0);
}

// ---- Cycle counts (no stalls, both images already in SRAM, so the figures are the
// matcher's own): interior features with x = 3 mod 4 (16 template reads, 512 search reads).
// Cycles from one record to the record P features later: with round-robin PEs that is the
// steady period of the whole array, P times the cycles per feature.
template <class Model>
std::vector<uint64_t> group_periods(unsigned latency, size_t p, size_t n, uint64_t* first_latency) {
    TmBench<Model> bench(StallConfig{}, 9, latency, FeatureRelease::AfterImages);
    const cv::Mat a = load("aero1_640x480.png");
    const cv::Mat b = moved(a, 1.0, 1.0, 3, 2);
    std::vector<TmFeature> f;
    for (size_t i = 0; i < n; ++i)
        f.push_back({static_cast<int>(103 + 4 * (i % 100)), static_cast<int>(100 + 8 * (i / 100))});
    bench.push_image(a);
    bench.push_image(b);
    bench.push_features(f);
    bench.expect(tm_match(a, b, f));
    EXPECT_TRUE(bench.run(10'000'000)) << bench.summary();
    EXPECT_TRUE(bench.passed()) << bench.summary();
    const auto& r = bench.record_cycles();
    std::vector<uint64_t> d;
    for (size_t i = p; i < r.size(); ++i) d.push_back(r[i] - r[i - p]);
    *first_latency = r.at(0) - bench.features().first_cycle();
    return d;
}

// After the first round, every group period is the same.
uint64_t steady(const std::vector<uint64_t>& d, size_t warmup) {
    const uint64_t v = d.at(warmup);
    for (size_t i = warmup; i < d.size(); ++i) EXPECT_EQ(d[i], v) << "period " << i;
    return v;
}

TEST(TmCycles, PerFeatureExact) {
    uint64_t lat1 = 0, lat2 = 0, lat4 = 0, lat8 = 0;
    const uint64_t g1 = steady(group_periods<Vtm_core_p1>(1, 1, 6, &lat1), 1);
    const uint64_t g2 = steady(group_periods<Vtm_core_p2>(3, 2, 10, &lat2), 2);
    const uint64_t g4 = steady(group_periods<Vtm_core>(3, 4, 24, &lat4), 4);
    const uint64_t g8 = steady(group_periods<Vtm_core_p8>(3, 8, 32, &lat8), 8);
    std::cout << "[ cycles ] per feature: P=1 (SRAM latency 1) " << g1 << ", P=2 " << g2 / 2.0
              << ", P=4 " << g4 / 4.0 << ", P=8 " << g8 / 8.0 << "; first result after " << lat1
              << " / " << lat2 << " / " << lat4 << " / " << lat8 << " cycles\n";
    // docs/tm.md section 6: a PE is busy 2146 + (latency - 1) cycles per job, the dispatcher
    // needs 2 + 16 + 512 = 530 SRAM-port cycles per feature; the period of P features is the
    // larger of the PE time and P x 530.
    EXPECT_EQ(g1, 2146u);
    EXPECT_EQ(g2, 2148u);      // 1074 per feature, PE-bound
    EXPECT_EQ(g4, 2148u);      // 537 per feature, PE-bound by 28 cycles per 4 features
    EXPECT_EQ(g8, 8u * 530u);  // 530 per feature: one SRAM read every clock
    EXPECT_EQ(lat1, 2146u);
    EXPECT_EQ(lat2, 2148u);
    EXPECT_EQ(lat4, 2148u);
    EXPECT_EQ(lat8, 2148u);
}

// The SRAM model itself: data returns exactly `latency` edges after the read, and each
// protocol violation is reported (tests rely on it staying silent only when all is well).
struct FakeSramPort {
    uint8_t sram_rd_o = 0, sram_wr_o = 0;
    uint32_t sram_addr_o = 0, sram_wdata_o = 0, sram_rdata_i = 0;
};

TEST(TmSramModel, LatencyAndProtocolChecks) {
    for (unsigned lat : {1u, 3u}) {
        FakeSramPort port;
        helios::tb::SramModel<FakeSramPort> sram(port, lat, 64);
        port.sram_wr_o = 1, port.sram_addr_o = 5, port.sram_wdata_o = 0xCAFE;
        sram.sample(10);
        port.sram_wr_o = 0, port.sram_rd_o = 1;
        sram.sample(11);  // read at edge 11: data for edge 11 + lat
        port.sram_rd_o = 0;
        for (uint64_t c = 12; c <= 11 + lat; ++c) {
            sram.drive(c);
            if (c == 11 + lat)
                EXPECT_EQ(port.sram_rdata_i, 0xCAFEu) << "latency " << lat;
            else
                EXPECT_NE(port.sram_rdata_i, 0xCAFEu);
            sram.sample(c);
        }
        EXPECT_TRUE(sram.ok()) << sram.error();
        EXPECT_EQ(sram.reads(), 1u);
        EXPECT_EQ(sram.writes(), 1u);
    }
    const auto violation = [](uint8_t rd, uint8_t wr, uint32_t addr) {
        FakeSramPort port;
        helios::tb::SramModel<FakeSramPort> sram(port, 3, 64);
        port.sram_rd_o = rd, port.sram_wr_o = wr, port.sram_addr_o = addr;
        sram.sample(1);
        return sram.error();
    };
    EXPECT_NE(violation(1, 1, 5).find("same cycle"), std::string::npos);
    EXPECT_NE(violation(1, 0, 6).find("never written"), std::string::npos);
    EXPECT_NE(violation(0, 1, 64).find("beyond"), std::string::npos);
    EXPECT_EQ(violation(0, 1, 63), "");
}

}  // namespace
