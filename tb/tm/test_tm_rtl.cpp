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
#include "harris_bench.hpp"
#include "helios/formats/framing.hpp"
#include "helios/formats/harris.hpp"
#include "helios/golden/harris.hpp"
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
using helios::tb::CameraTiming;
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

// ---- Cycle counts (no stalls, so the figures are the matcher's own): interior features with
// x = 3 mod 4 (16 template reads, 512 search reads), both images already in SRAM. Cycles from
// one record to the record P features later: with round-robin PEs that is the steady period of
// the whole array, P times the cycles per feature.
std::vector<TmFeature> interior_features(size_t n) {
    std::vector<TmFeature> f;
    for (size_t i = 0; i < n; ++i)
        f.push_back({static_cast<int>(103 + 4 * (i % 100)), static_cast<int>(100 + 8 * (i / 100))});
    return f;
}

// What the SRAM port did from the first read to the last: its cycles, the reads, the image
// writes in between, and so the cycles it sat idle.
struct PortUse {
    uint64_t span = 0, reads = 0, writes = 0;
    uint64_t idle() const { return span - reads - writes; }
};

template <class Model>
PortUse port_use(const helios::tb::SramModel<Model>& sram) {
    return {sram.read_span(), sram.reads(), sram.writes_in_read_span()};
}

struct CycleRun {
    std::vector<uint64_t> periods;  // record i - record i-p
    uint64_t first_latency = 0;     // first feature in to its record
    uint64_t span = 0;              // record `warmup` to the last record
    PortUse port;
};

// With `camera`, a third image is written at one pixel per clock with the MT9V022's blanking
// while the features are matched: the image's writes take SRAM cycles from the reads.
template <class Model>
CycleRun cycle_run(unsigned latency, size_t p, size_t n, size_t warmup, bool camera) {
    SCOPED_TRACE(camera ? "with the camera writing" : "images in SRAM");
    TmBench<Model> bench(StallConfig{}, 9, latency, FeatureRelease::AfterImages);
    const cv::Mat a = load("aero1_640x480.png");
    const cv::Mat b = moved(a, 1.0, 1.0, 3, 2);
    const std::vector<TmFeature> f = interior_features(n);
    bench.push_image(a);
    bench.push_image(b);
    EXPECT_TRUE(bench.sim().run_until([&] { return bench.pixels().idle(); }, 1'000'000));
    bench.push_features(f);
    // The camera's first pixel and the features' release in the same drive: every feature is
    // matched while the image comes in (its 480 lines take 352,320 clocks).
    if (camera) bench.push_camera_image(moved(a, -2.0, 1.0, 0, 0), bench.sim().cycle() + 1);
    bench.expect(tm_match(a, b, f));
    EXPECT_TRUE(bench.run(10'000'000)) << bench.summary();
    EXPECT_TRUE(bench.passed()) << bench.summary();
    expect_clean(bench);
    const auto& r = bench.record_cycles();
    CycleRun run;
    for (size_t i = p; i < r.size(); ++i) run.periods.push_back(r[i] - r[i - p]);
    run.first_latency = r.at(0) - bench.features().first_cycle();
    run.span = r.back() - r.at(warmup);
    run.port = port_use(bench.sram());
    return run;
}

// After the first round, every group period is the same.
uint64_t steady(const std::vector<uint64_t>& d, size_t warmup) {
    const uint64_t v = d.at(warmup);
    for (size_t i = warmup; i < d.size(); ++i) EXPECT_EQ(d[i], v) << "period " << i;
    return v;
}

TEST(TmCycles, PerFeatureExact) {
    const CycleRun r1 = cycle_run<Vtm_core_p1>(1, 1, 6, 1, false);
    const CycleRun r2 = cycle_run<Vtm_core_p2>(3, 2, 10, 2, false);
    const CycleRun r3 = cycle_run<Vtm_core>(3, 3, 24, 3, false);
    const uint64_t g1 = steady(r1.periods, 1), g2 = steady(r2.periods, 2),
                   g3 = steady(r3.periods, 3);
    std::cout << "[ cycles ] per feature: P=1 (SRAM latency 1) " << g1 << ", P=2 " << g2 / 2.0
              << ", P=3 " << g3 / 3.0 << "; first result after " << r1.first_latency << " / "
              << r2.first_latency << " / " << r3.first_latency << " cycles; SRAM port idle "
              << r1.port.idle() << " / " << r2.port.idle() << " / " << r3.port.idle()
              << " cycles between the first read and the last\n";
    // docs/tm.md section 6: a PE scans a job in 25 x 58 = 1450 clocks while its next job loads,
    // the dispatcher needs 2 + 16 + 512 = 530 SRAM-port cycles per feature; the period of P
    // features is the larger of 1450 and P x 530.
    EXPECT_EQ(g1, 1450u);      // PE-bound
    EXPECT_EQ(g2, 1450u);      // 725 per feature, PE-bound
    EXPECT_EQ(g3, 3u * 530u);  // 530 per feature: one SRAM read every clock but two
    // A feature's first record: its 530 dispatch cycles, the last word's way back through the
    // SRAM controller (shorter at latency 1), the 1450-clock scan and the PE's pipeline (3
    // clocks longer with LUT squares, P = 1's kind) to the output.
    EXPECT_EQ(r1.first_latency, 2000u);
    EXPECT_EQ(r2.first_latency, 1999u);
    EXPECT_EQ(r3.first_latency, 1999u);
    // P = 3 keeps the port busy but for the dispatcher's two set-up cycles per feature.
    EXPECT_EQ(r3.port.reads, 24u * 528u);
    EXPECT_EQ(r3.port.idle(), 23u * 2u);
}

// The shipped builds while the camera writes the next image at one pixel per clock with its
// blanking: the writes win the port, so P = 3, bound by the SRAM, gives each written word's
// cycle to the write and idles the port at most for its two set-up cycles per feature; P = 1,
// bound by its PE, loses nothing.
TEST(TmCycles, PerFeatureWithCameraWriting) {
    const CycleRun r1 = cycle_run<Vtm_core_p1>(1, 1, 6, 1, true);
    const CycleRun r3 = cycle_run<Vtm_core>(3, 3, 120, 3, true);
    const uint64_t g1 = steady(r1.periods, 1);
    std::cout << "[ cycles ] with the camera writing: P=1 (SRAM latency 1) " << g1
              << " per feature; P=3 " << r3.span << " cycles from record 3 to record 119 ("
              << static_cast<double>(r3.span) / 116 << " per feature); SRAM port from the first "
              << "read to the last: " << r3.port.span << " cycles, " << r3.port.reads << " reads, "
              << r3.port.writes << " image writes, " << r3.port.idle() << " idle\n";
    EXPECT_EQ(g1, 1450u);
    EXPECT_EQ(r3.port.reads, 120u * 528u);
    EXPECT_EQ(r3.port.writes, 17'720u);
    // Fewer idle cycles than the 2 x 119 set-up cycles: a write that falls on one uses it.
    EXPECT_EQ(r3.port.idle(), 140u);
    EXPECT_EQ(r3.span, 78'493u);  // 676.7 cycles per feature while the image comes in
}

// ---- Frame rate: a frame dense enough to need twice the thesis's 2,636 matches per frame,
// matched while the camera writes the next image (docs/tm.md section 6). Frame 0 comes as the
// sensor sends it, frame 1 follows one sensor frame later (525 lines of 734 clocks; the 30-fps
// vertical blanking only delays it), and frame 0's pairs must all be out within one 30-fps
// frame period (3,333,333 clocks at 100 MHz) of frame 1's first pixel.
struct DenseRun {
    size_t pairs = 0;
    uint64_t cycles = 0;  // frame 1's first pixel to frame 0's marker
    PortUse port;
};

DenseRun dense_frame(const cv::Mat& a, const cv::Mat& b, uint16_t threshold, bool nms) {
    const std::vector<uint32_t> words =
        helios::golden::harris(a, {a.cols, a.rows, threshold, nms}).features;
    std::vector<TmFeature> f;
    for (uint32_t w : words) {
        const helios::formats::Feature d = helios::formats::harris::unpack(w);
        f.push_back({static_cast<int>(d.x), static_cast<int>(d.y)});
    }
    TmBench<Vtm_core> bench(StallConfig{}, 11, 3, FeatureRelease::Immediately);
    const CameraTiming cam;
    const uint64_t sensor_frame = (480 + 45) * (640 + cam.h_blank);
    bench.push_camera_image(a, 100, cam);
    bench.push_camera_image(b, 100 + sensor_frame, cam);
    bench.push_features(f);
    const TmFrame g = tm_match(a, b, f);
    bench.expect(g);
    EXPECT_TRUE(bench.run(2 * cam.frame_period + sensor_frame)) << bench.summary();
    EXPECT_TRUE(bench.passed()) << bench.summary();
    expect_clean(bench);
    DenseRun run;
    run.pairs = g.pairs.size();
    run.cycles = bench.marker_cycles().at(0) - bench.pixels().user_cycles().at(1);
    run.port = port_use(bench.sram());
    std::cout << "[ cycles ] " << f.size() << " features, " << run.pairs << " pairs matched "
              << run.cycles << " cycles after the next image's first pixel ("
              << static_cast<double>(run.cycles) / static_cast<double>(run.pairs)
              << " per pair; a 30-fps frame period is " << cam.frame_period
              << "); SRAM port from the first read to the last: " << run.port.span << " cycles, "
              << run.port.reads << " reads, " << run.port.writes << " image writes, "
              << run.port.idle() << " idle\n";
    EXPECT_LT(run.cycles, cam.frame_period);
    return run;
}

TEST(TmFrameRate, SyntheticTextureTwiceTheThesis) {
    cv::Mat m = noise(640, 480, 42), tex;
    cv::GaussianBlur(m, tex, cv::Size(0, 0), 1.25);
    cv::normalize(tex, tex, 0, 255, cv::NORM_MINMAX);
    const DenseRun r = dense_frame(tex, moved(tex, 0.5, 1.0, 3, -2), 0, true);
    EXPECT_GE(r.pairs, 5272u);
    EXPECT_EQ(r.pairs, 5822u);  // of 5,924 Harris features; 102 too close to the border
    EXPECT_EQ(r.cycles, 3'130'830u);
    EXPECT_EQ(r.port.idle(), 20'055u);
}

TEST(TmFrameRate, PhotographLowThresholdTwiceTheThesis) {
    const cv::Mat a = load("aero1_640x480.png");
    const DenseRun r = dense_frame(a, moved(a, 1.0, 1.0, 3, 2), 1, false);
    EXPECT_GE(r.pairs, 5272u);
    EXPECT_EQ(r.pairs, 5440u);  // of 5,463 Harris features
    EXPECT_EQ(r.cycles, 2'943'760u);
    EXPECT_EQ(r.port.idle(), 13'703u);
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
