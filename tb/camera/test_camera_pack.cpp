// SPDX-License-Identifier: Apache-2.0
// camera_balance and camera_rgb565 RTL against the golden models (docs/camera.md sections 5 and
// 6): demosaiced photographs and random words, gains changing per frame (including saturation),
// every stall mode, exact latency.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "Vcamera_balance.h"
#include "Vcamera_rgb565.h"
#include "camera_bench.hpp"
#include "camera_scenes.hpp"
#include "helios/golden/camera.hpp"
#include "helios/tb/gtest_support.hpp"

namespace {

using namespace helios::tb;
namespace hg = helios::golden;
namespace images = helios::camera_scenes;
using P = helios::formats::camera::BayerPattern;
using helios::formats::camera::kGainMax;
using helios::formats::camera::kGainOne;

struct NoSettings {};

void apply_gains(Vcamera_balance& d, const hg::Gains& g) {
    d.gain_r_i = g.r;
    d.gain_g_i = g.g;
    d.gain_b_i = g.b;
}

// 10-bit RGB frames to balance: demosaiced photographs and random words.
std::vector<cv::Mat> rgb_frames(uint64_t seed) {
    std::vector<cv::Mat> f;
    f.push_back(
        hg::bayer_demosaic(images::raw10(images::mosaic(images::fruits(), P::kRggb)), P::kRggb));
    std::mt19937_64 rng(seed);
    for (auto [w, h] : {std::pair{37, 11}, {3, 3}, {64, 64}}) {
        cv::Mat m(h, w, CV_16UC3);
        for (auto it = m.begin<cv::Vec3w>(); it != m.end<cv::Vec3w>(); ++it)
            *it = cv::Vec3w(rng() & 1023, rng() & 1023, rng() & 1023);
        f.push_back(m);
    }
    f.emplace_back(8, 8, CV_16UC3, cv::Scalar(1023, 1023, 1023));
    f.emplace_back(8, 8, CV_16UC3, cv::Scalar(0, 0, 0));
    return f;
}

void push_rgb_frame(StreamBench<Vcamera_balance, hg::Gains>& b, const cv::Mat& rgb) {
    const std::vector<uint64_t> words = hg::rgb_words(rgb, 10);
    for (size_t i = 0; i < words.size(); ++i)
        b.push_beat({words[i], static_cast<int>(i) % rgb.cols == rgb.cols - 1, i == 0});
}

class BalanceStall : public ::testing::TestWithParam<StallMode> {};

// Each frame under its own gains; the inputs change to the next frame's gains right after a
// frame's first pixel, so a core that does not hold them for the frame fails.
TEST_P(BalanceStall, GainsPerFrameRoundedAndSaturatedBitExact) {
    const StallMode mode = GetParam();
    const uint64_t seed = seed_from_env(6600 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    StreamBench<Vcamera_balance, hg::Gains> b(30, make_stall(mode, seed), seed, apply_gains,
                                              "balance");
    std::mt19937_64 rng(seed);
    const std::vector<hg::Gains> fixed = {{kGainOne, kGainOne, kGainOne},
                                          {kGainMax, kGainMax, kGainMax},
                                          {0, 0, 0},
                                          {384, 256, 511},
                                          {127, 128, 129}};
    uint64_t beats = 0;
    int k = 0;
    for (int round = 0; round < 3; ++round)
        for (const cv::Mat& rgb : rgb_frames(seed + static_cast<uint64_t>(round))) {
            const hg::Gains g = k < static_cast<int>(fixed.size())
                                    ? fixed[static_cast<size_t>(k)]
                                    : hg::Gains{static_cast<uint16_t>(rng() & kGainMax),
                                                static_cast<uint16_t>(rng() & 1023),
                                                static_cast<uint16_t>(rng() & kGainMax)};
            ++k;
            b.add_settings(g);
            push_rgb_frame(b, rgb);
            b.scoreboard().expect_frame(hg::rgb_words(hg::color_balance(rgb, g, 10), 10), rgb.cols,
                                        rgb.rows);
            beats += rgb.total();
        }
    ASSERT_TRUE(b.run(8 * beats + 1000)) << "hang: " << b.scoreboard().summary();
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    EXPECT_TRUE(b.settle());
    EXPECT_TRUE(b.protocol_ok()) << b.protocol_error();
}

INSTANTIATE_TEST_SUITE_P(Modes, BalanceStall, ::testing::ValuesIn(all_stall_modes()),
                         gtest::StallModeName{});

class PackStall : public ::testing::TestWithParam<StallMode> {};

TEST_P(PackStall, TruncatesEveryChannelBitExact) {
    const StallMode mode = GetParam();
    const uint64_t seed = seed_from_env(6700 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    StreamBench<Vcamera_rgb565, NoSettings> b(
        30, make_stall(mode, seed), seed, [](Vcamera_rgb565&, const NoSettings&) {}, "rgb565");
    // Every value of each channel once (the others random), then the demosaiced photograph.
    std::mt19937_64 rng(seed);
    std::vector<hg::Rgb> px;
    for (int v = 0; v < 1024; ++v) {
        const uint16_t u = static_cast<uint16_t>(v);
        px.push_back({u, static_cast<uint16_t>(rng() & 1023), static_cast<uint16_t>(rng() & 1023)});
        px.push_back({static_cast<uint16_t>(rng() & 1023), u, static_cast<uint16_t>(rng() & 1023)});
        px.push_back({static_cast<uint16_t>(rng() & 1023), static_cast<uint16_t>(rng() & 1023), u});
    }
    const cv::Mat photo =
        hg::bayer_demosaic(images::raw10(images::mosaic(images::fruits(), P::kGbrg)), P::kGbrg);
    for (int y = 0; y < photo.rows; ++y)
        for (int x = 0; x < photo.cols; ++x) px.push_back(hg::rgb_at(photo, x, y));
    const int w = 96;
    ASSERT_EQ(px.size() % w, 0u);
    for (size_t i = 0; i < px.size(); ++i) {
        const Beat beat{helios::formats::camera::pack_rgb(px[i], 10), i % w == w - 1, i == 0};
        b.push_beat(beat);
        b.expect({hg::to_rgb565(px[i], 10), beat.last, beat.user});
    }
    ASSERT_TRUE(b.run(8 * px.size() + 1000)) << "hang: " << b.scoreboard().summary();
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    EXPECT_TRUE(b.settle());
    EXPECT_TRUE(b.protocol_ok()) << b.protocol_error();
}

INSTANTIATE_TEST_SUITE_P(Modes, PackStall, ::testing::ValuesIn(all_stall_modes()),
                         gtest::StallModeName{});

// Two register stages in the balance, one in the packer, at one pixel per clock.
TEST(PackCycles, LatencyAndThroughputExact) {
    StreamBench<Vcamera_balance, hg::Gains> bal(30, {}, 1, apply_gains, "balance");
    StreamBench<Vcamera_rgb565, NoSettings> pack(
        30, {}, 1, [](Vcamera_rgb565&, const NoSettings&) {}, "rgb565");
    const cv::Mat rgb = rgb_frames(5)[0];
    bal.add_settings({300, 256, 200});
    push_rgb_frame(bal, rgb);
    bal.scoreboard().expect_frame(hg::rgb_words(hg::color_balance(rgb, {300, 256, 200}, 10), 10),
                                  rgb.cols, rgb.rows);
    const std::vector<uint64_t> words = hg::rgb_words(rgb, 10);
    for (size_t i = 0; i < words.size(); ++i) {
        pack.push_beat({words[i], false, false});
        pack.expect({hg::to_rgb565(hg::rgb_at(rgb, static_cast<int>(i) % rgb.cols,
                                              static_cast<int>(i) / rgb.cols),
                                   10),
                     false, false});
    }
    ASSERT_TRUE(bal.run(100000));
    ASSERT_TRUE(pack.run(100000));
    HELIOS_ASSERT_SCOREBOARD(bal.scoreboard());
    HELIOS_ASSERT_SCOREBOARD(pack.scoreboard());
    EXPECT_EQ(bal.cycles().latency(), 2);
    EXPECT_EQ(bal.cycles().frame_cycles(), rgb.total() + 2);
    EXPECT_EQ(pack.cycles().latency(), 1);
    EXPECT_EQ(pack.cycles().frame_cycles(), rgb.total() + 1);
}

}  // namespace
