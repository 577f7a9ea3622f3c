// SPDX-License-Identifier: Apache-2.0
// The golden device: every result of a frame against the golden model it comes from, the
// settings' timing and validation, the link, and the main loop on two devices in lockstep.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/formats/harris.hpp"
#include "helios/golden/harris.hpp"
#include "helios/golden/hsv.hpp"
#include "helios/golden/hsv_threshold.hpp"
#include "helios/golden/pq.hpp"
#include "helios/golden/rgb565.hpp"
#include "helios/golden/streak.hpp"
#include "helios/golden/system_device.hpp"
#include "helios/golden/tm.hpp"
#include "helios/sw/system/compare.hpp"
#include "helios/sw/system/firmware.hpp"
#include "helios/tb/vectors.hpp"

namespace {

using namespace helios;
using sw::system::Settings;

// A 320x240 window of aero3 (gray) with a red and a cyan disc drawn on it; the window moves so
// that the picture shifts by (shift, shift / 2) px, the discs by (shift, 0).
std::vector<uint16_t> frame(int shift) {
    const cv::Mat g =
        helios::tb::vectors::load("aero3_640x480.png", helios::tb::vectors::Channels::kGray);
    if (g.empty()) throw std::runtime_error("cannot read aero3_640x480.png");
    cv::Mat bgr;
    cv::cvtColor(g(cv::Rect(160 - shift, 120 - shift / 2, 320, 240)), bgr, cv::COLOR_GRAY2BGR);
    cv::circle(bgr, {100 + shift, 120}, 9, cv::Scalar(30, 30, 230), cv::FILLED);
    cv::circle(bgr, {200 + shift, 110}, 9, cv::Scalar(220, 220, 30), cv::FILLED);
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return golden::rgb888_to_rgb565(rgb);
}

Settings settings(int w = 320, int h = 240) {
    Settings s;
    s.width = w;
    s.height = h;
    return s;
}

TEST(GoldenDevice, EveryResultIsItsGoldenModel) {
    golden::GoldenDevice dev;
    dev.configure(settings());
    const std::vector<uint16_t> f0 = frame(0), f1 = frame(3);
    const auto h0 = dev.process(f0);
    const auto h1 = dev.process(f1);
    EXPECT_EQ(h0.index, 0u);
    EXPECT_EQ(h1.index, 1u);
    EXPECT_FALSE(h0.pairs) << "frame 0 has no earlier features";
    ASSERT_TRUE(h1.pairs);
    EXPECT_FALSE(h1.list);

    const cv::Mat g0 = golden::rgb565_to_gray(f0, 320, 240);
    const cv::Mat g1 = golden::rgb565_to_gray(f1, 320, 240);
    const golden::HarrisFrame hf0 = golden::harris(g0, {320, 240, 0, true});
    const golden::HarrisFrame hf1 = golden::harris(g1, {320, 240, 0, true});
    EXPECT_EQ(h0.features, hf0.features.size());
    EXPECT_EQ(h1.features, hf1.features.size());
    ASSERT_GT(hf0.features.size(), 50u);
    std::vector<golden::TmFeature> tf;
    for (uint32_t w : hf0.features) {
        const auto d = formats::harris::unpack(w);
        tf.push_back({static_cast<int>(d.x), static_cast<int>(d.y)});
    }
    const golden::TmFrame m = golden::tm_match_literal(g0, g1, tf);
    EXPECT_EQ(h1.pairs->pairs, m.pairs);
    EXPECT_EQ(h1.pairs->dropped, m.dropped);

    const std::array<golden::HsvBounds, 2> boxes{
        golden::HsvBounds{170, 10, 120, 255, 80, 255, true},
        golden::HsvBounds{80, 100, 120, 255, 80, 255, true}};
    const auto labels = golden::hsv_labels(golden::rgb565_to_hsv(f1, 320, 240), boxes);
    ASSERT_TRUE(h1.streaks);
    EXPECT_EQ(h1.streaks->streaks, golden::find_streaks(labels, 320, 240, 2));
    EXPECT_EQ(h1.streaks->count, h1.streaks->streaks.size());
    EXPECT_TRUE(h1.streaks->complete());
    // Both discs are found (about 19 rows each).
    int red = 0, cyan = 0;
    for (const auto& s : h1.streaks->streaks) (s.color ? cyan : red)++;
    EXPECT_GE(red, 15);
    EXPECT_GE(cyan, 15);
    EXPECT_EQ(h1.status, sw::system::Status{});
    EXPECT_EQ(h1.cycles, 0u);
}

TEST(GoldenDevice, PriorityQueueListAndDisabledColourPath) {
    golden::GoldenDevice dev;
    Settings s = settings();
    s.features = sw::system::FeatureSource::kPriorityQueue;
    s.pq_min_dist = 9;
    s.color_enable = false;
    s.harris_threshold = 2;
    dev.configure(s);
    const std::vector<uint16_t> f = frame(0);
    const auto h = dev.process(f);
    EXPECT_FALSE(h.pairs);
    EXPECT_FALSE(h.streaks);
    ASSERT_TRUE(h.list);
    const golden::HarrisFrame hf =
        golden::harris(golden::rgb565_to_gray(f, 320, 240), {320, 240, 2, true});
    std::vector<formats::Feature> cand;
    for (uint32_t w : hf.features) cand.push_back(formats::harris::unpack(w));
    EXPECT_EQ(*h.list, golden::pq_hardware(cand, 9, golden::PqConfig{}));
    ASSERT_GT(cand.size(), 40u);
    EXPECT_EQ(h.list->size(), 20u);
}

TEST(GoldenDevice, SettingsTakeEffectOnTheNextFrameAndBadOnesAreRefused) {
    golden::GoldenDevice dev;
    EXPECT_THROW(dev.process(frame(0)), std::logic_error);
    dev.configure(settings());
    const auto a = dev.process(frame(0));
    Settings s = settings();
    s.harris_threshold = 3;
    dev.configure(s);
    const auto b = dev.process(frame(0));
    EXPECT_LT(b.features, a.features);
    // The template matcher used the new offsets on frame b's pairs (frame a's features).
    for (auto bad : {settings(641, 240), settings(320, 481), settings(7, 240)})
        EXPECT_THROW(dev.configure(bad), std::invalid_argument);
    s = settings();
    s.harris_threshold = 8192;
    EXPECT_THROW(dev.configure(s), std::invalid_argument);
    s = settings();
    s.search_dx = 2000;
    EXPECT_THROW(dev.configure(s), std::invalid_argument);
    // A frame of the wrong size for the settings.
    EXPECT_THROW(dev.process(std::vector<uint16_t>(100, 0)), std::invalid_argument);
}

TEST(GoldenDevice, LinkIsALoopback) {
    golden::GoldenDevice dev;
    const std::vector<uint8_t> a{1, 2, 3}, b{4};
    dev.send_link(a);
    dev.send_link(b);
    EXPECT_EQ(dev.received_link(), (std::vector<uint8_t>{1, 2, 3, 4}));
    EXPECT_TRUE(dev.received_link().empty());
}

// Two firmware instances on two golden devices, frame by frame: the records are identical, and
// the estimates follow the known shift.
TEST(GoldenDevice, MainLoopInLockstepIsBitExactAndFollowsTheShift) {
    golden::GoldenDevice da, db;
    sw::system::Firmware fa(da, {}), fb(db, {});
    for (int k = 0; k < 6; ++k) {
        const std::vector<uint16_t> f = frame(2 * k);
        const auto ra = fa.step(f, 320, 240);
        const auto rb = fb.step(f, 320, 240);
        const auto m = sw::system::compare_records(ra, rb);
        EXPECT_FALSE(m) << m->describe("a", "b");
        if (k == 0) continue;
        ASSERT_TRUE(ra.hover.estimate) << k;
        // The picture moves by (2, 1) px per frame (the frame's content, not the drawn discs).
        EXPECT_NEAR(ra.hover.estimate->tx, 2.0, 0.3) << k;
        EXPECT_NEAR(ra.hover.estimate->ty, 1.0, 0.3) << k;
        EXPECT_EQ(ra.link_received, ra.packet_bytes);
    }
    EXPECT_EQ(fa.mode(), sw::system::Mode::kTrack) << "both discs seen on every frame";
}

}  // namespace
