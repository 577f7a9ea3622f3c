// SPDX-License-Identifier: Apache-2.0
// The main loop against a scripted device: configuration, estimates, the mode rule, the link,
// and the comparison of two records.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <vector>

#include "helios/sw/link/packet.hpp"
#include "helios/sw/system/compare.hpp"
#include "helios/sw/system/firmware.hpp"
#include "helios_sw_test/tm_records.hpp"

namespace {

using namespace helios::sw;
using namespace helios::sw::system;
using helios::formats::tm::Pair;

// Returns the frames it was given, in order, and loops the link back.
class ScriptedDevice : public Device {
public:
    std::deque<HardwareFrame> script;
    std::vector<Settings> configured;
    std::vector<uint8_t> sent;

    std::string name() const override { return "scripted"; }
    void configure(const Settings& s) override { configured.push_back(s); }
    HardwareFrame process(std::span<const uint16_t>) override {
        HardwareFrame f = script.empty() ? HardwareFrame{} : script.front();
        if (!script.empty()) script.pop_front();
        f.index = processed++;
        return f;
    }
    void send_link(std::span<const uint8_t> b) override {
        sent.insert(sent.end(), b.begin(), b.end());
        pending.insert(pending.end(), b.begin(), b.end());
    }
    std::vector<uint8_t> received_link() override { return std::exchange(pending, {}); }
    std::array<GrayImage, 2> matcher_images() override { return {}; }

private:
    uint64_t processed = 0;
    std::vector<uint8_t> pending;
};

// Pairs of a grid of features moved by `s`, rounded to whole pixels as the core reports them.
PairList pairs_of(const Similarity& s) {
    PairList l;
    for (int y = 20; y < 220; y += 20)
        for (int x = 20; x < 300; x += 20) {
            l.pairs.push_back(helios_sw_test::interior_record(
                x, y, s.apply({static_cast<double>(x), static_cast<double>(y)})));
        }
    return l;
}

// Two square dots (red colour 0, cyan colour 1) as streaks; either may be left out.
color::StreakFrame dots(bool red, bool cyan, int dx = 0) {
    color::StreakFrame f;
    for (int y = 100; y < 110; ++y) {
        if (red) f.streaks.push_back({0, y, 100 + dx, 109 + dx});
        if (cyan) f.streaks.push_back({1, y, 200 + dx, 209 + dx});
    }
    f.count = static_cast<uint32_t>(f.streaks.size());
    return f;
}

const std::vector<uint16_t> kFrame(320 * 240, 0);

TEST(Firmware, ConfiguresTheDeviceOnlyWhenASettingChanges) {
    ScriptedDevice dev;
    Firmware fw(dev, {});
    for (int k = 0; k < 3; ++k) fw.step(kFrame, 320, 240);
    ASSERT_EQ(dev.configured.size(), 1u);
    EXPECT_EQ(dev.configured[0].width, 320);
    EXPECT_EQ(dev.configured[0].height, 240);
    EXPECT_EQ(dev.configured[0].harris_threshold, Settings{}.harris_threshold);
    const std::vector<uint16_t> small(64 * 48, 0);
    fw.step(small, 64, 48);
    ASSERT_EQ(dev.configured.size(), 2u);
    EXPECT_EQ(dev.configured[1].width, 64);
}

TEST(Firmware, HoverEstimatesTheSceneAndSendsOnePacketPerFrame) {
    ScriptedDevice dev;
    const Similarity step = Similarity::about({160, 120}, 0.02, 1.01, 3.0, -2.0);
    dev.script.push_back({});  // frame 0: no earlier features, no pairs
    for (int k = 1; k < 4; ++k) {
        HardwareFrame f;
        f.pairs = pairs_of(step);
        dev.script.push_back(f);
    }
    Firmware fw(dev, {});
    std::vector<FrameRecord> recs;
    for (int k = 0; k < 4; ++k) recs.push_back(fw.step(kFrame, 320, 240));
    EXPECT_FALSE(recs[0].hover.ran);
    EXPECT_FALSE(recs[0].hover.estimate);
    EXPECT_FALSE(recs[0].setpoint.valid);
    for (int k = 1; k < 4; ++k) {
        const FrameRecord& r = recs[static_cast<size_t>(k)];
        ASSERT_TRUE(r.hover.estimate) << k;
        // Integer rounding of the pairs: the least-squares fit over 140 pairs recovers the step
        // to a small fraction of the 0.5 px rounding.
        EXPECT_NEAR(r.hover.estimate->theta, step.theta, 2e-3);
        EXPECT_NEAR(r.hover.estimate->scale, step.scale, 2e-3);
        EXPECT_EQ(r.hover.inliers.size(), r.hover.points.size());
        EXPECT_EQ(r.mode, Mode::kHover);
        EXPECT_TRUE(r.setpoint.valid);
    }
    // The accumulated pose composes the three steps.
    EXPECT_NEAR(recs[3].hover.sample.rotation, 3 * step.theta, 6e-3);
    // One 19-byte frame per camera frame, sequence = frame number, looped back at once.
    ASSERT_EQ(dev.sent.size(), 4 * kSetpointFrameSize);
    StreamDecoder dec;
    const auto frames = dec.push(dev.sent);
    ASSERT_EQ(frames.size(), 4u);
    for (size_t k = 0; k < 4; ++k) {
        const auto p = parse_setpoint_payload(frames[k].payload);
        ASSERT_TRUE(p);
        EXPECT_EQ(p->sequence, k);
        EXPECT_EQ((p->flags & kFlagValid) != 0, k > 0);
        EXPECT_EQ(p->flags & kFlagTargetMode, 0);
        EXPECT_EQ(recs[k].link_received, recs[k].packet_bytes);
    }
}

TEST(Firmware, SwitchesToTheTargetOnceBothDotsAreSeenAndBackWhenBothAreGone) {
    ScriptedDevice dev;
    // Frames 0-1 nothing, 2 only red, 3-9 both dots, 10-11 only cyan, then nothing for 30.
    for (int k = 0; k < 42; ++k) {
        HardwareFrame f;
        const bool red = k == 2 || (k >= 3 && k <= 9);
        const bool cyan = (k >= 3 && k <= 11);
        f.streaks = dots(red, cyan, k);
        dev.script.push_back(f);
    }
    Firmware fw(dev, {});
    std::vector<FrameRecord> recs;
    for (int k = 0; k < 42; ++k) recs.push_back(fw.step(kFrame, 320, 240));
    // acquire_frames = 3: both seen on 3, 4, 5: track from frame 5.
    for (int k = 0; k < 5; ++k) EXPECT_EQ(recs[static_cast<size_t>(k)].mode, Mode::kHover) << k;
    EXPECT_TRUE(recs[5].switched);
    EXPECT_EQ(recs[5].mode, Mode::kTrack);
    EXPECT_NE(recs[5].packet.flags & kFlagTargetMode, 0);
    // One dot lost (10, 11) keeps track mode and flags the packet as coasting.
    EXPECT_EQ(recs[10].mode, Mode::kTrack);
    EXPECT_NE(recs[10].packet.flags & kFlagCoasting, 0);
    EXPECT_TRUE(recs[10].track.target.dots[0].valid);
    EXPECT_EQ(recs[10].track.target.dots[0].status, DotStatus::kMissing);
    // lose_frames = 30: nothing seen from 12 on, hover again on frame 41.
    EXPECT_EQ(recs[40].mode, Mode::kTrack);
    EXPECT_TRUE(recs[41].switched);
    EXPECT_EQ(recs[41].mode, Mode::kHover);
    EXPECT_EQ(recs[41].packet.flags & kFlagTargetMode, 0);
    // The target's pose follows the dots' shift of 1 px per frame.
    ASSERT_TRUE(recs[9].track.target.valid);
    EXPECT_GT(recs[9].track.target.reference_to_current.tx, 0.0);
}

TEST(Firmware, StaysInItsModeWhenSwitchingIsOff) {
    ScriptedDevice dev;
    for (int k = 0; k < 10; ++k) {
        HardwareFrame f;
        f.streaks = dots(true, true);
        dev.script.push_back(f);
    }
    FirmwareConfig cfg;
    cfg.switching.enabled = false;
    Firmware fw(dev, cfg);
    for (int k = 0; k < 10; ++k) EXPECT_EQ(fw.step(kFrame, 320, 240).mode, Mode::kHover);
    cfg.start_mode = Mode::kTrack;
    ScriptedDevice dev2;
    Firmware fw2(dev2, cfg);
    for (int k = 0; k < 40; ++k) EXPECT_EQ(fw2.step(kFrame, 320, 240).mode, Mode::kTrack);
}

TEST(Firmware, PriorityQueueListsAreCorrelatedFrameToFrame) {
    ScriptedDevice dev;
    for (int k = 0; k < 3; ++k) {
        HardwareFrame f;
        std::vector<helios::formats::Feature> l;
        for (uint32_t i = 0; i < 20; ++i)
            l.push_back({100 - i, 20 + 13 * i + 2 * static_cast<uint32_t>(k), 30 + 9 * i});
        f.list = l;
        dev.script.push_back(f);
    }
    FirmwareConfig cfg;
    cfg.settings.features = FeatureSource::kPriorityQueue;
    Firmware fw(dev, cfg);
    EXPECT_FALSE(fw.step(kFrame, 320, 240).hover.ran);
    const FrameRecord r = fw.step(kFrame, 320, 240);
    ASSERT_TRUE(r.hover.ran);
    EXPECT_EQ(r.hover.points.size(), 20u);
    ASSERT_TRUE(r.hover.estimate);
    EXPECT_NEAR(r.hover.estimate->tx, 2.0, 1e-9);
    EXPECT_NEAR(r.hover.estimate->ty, 0.0, 1e-9);
}

TEST(Compare, FindsTheFirstDifferenceAndNamesIt) {
    ScriptedDevice a, b;
    for (ScriptedDevice* d : {&a, &b}) {
        d->script.push_back({});
        HardwareFrame f;
        f.pairs = pairs_of(Similarity::about({160, 120}, 0.01, 1.0, 1.0, 0.0));
        f.streaks = dots(true, true);
        d->script.push_back(f);
    }
    b.script[1].pairs->pairs[37].x2 += 1;
    Firmware fa(a, {}), fb(b, {});
    const FrameRecord a0 = fa.step(kFrame, 320, 240), b0 = fb.step(kFrame, 320, 240);
    EXPECT_FALSE(compare_records(a0, b0));
    const FrameRecord a1 = fa.step(kFrame, 320, 240), b1 = fb.step(kFrame, 320, 240);
    const auto m = compare_records(a1, b1);
    ASSERT_TRUE(m);
    EXPECT_EQ(m->frame, 1u);
    EXPECT_EQ(m->block, "pairs");
    EXPECT_EQ(m->item, "37.x2");
    EXPECT_EQ(std::stoul(m->actual), std::stoul(m->expected) + 1);
    EXPECT_EQ(m->describe("golden", "rtl").rfind("frame 1, block pairs, item 37.x2: golden ", 0),
              0u);

    // A record equal except for one packet byte.
    FrameRecord c = a1;
    c.packet_bytes[5] ^= 0x10;
    const auto p = compare_records(a1, c);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->block, "packet");
    EXPECT_EQ(p->item, "byte.5");
    // A streak, and presence of a whole block.
    FrameRecord s = a1;
    s.hw.streaks->streaks[3].x_end += 1;
    ASSERT_TRUE(compare_records(a1, s));
    EXPECT_EQ(compare_records(a1, s)->item, "3.x_end");
    s = a1;
    s.hw.pairs.reset();
    EXPECT_EQ(compare_records(a1, s)->actual, "absent");
    // Cycles are not compared, but reported.
    s = a1;
    s.hw.cycles = 1234;
    EXPECT_FALSE(compare_records(a1, s));
}

}  // namespace

namespace {

TEST(Compare, LinkBytesMayLagButNeverDiffer) {
    FrameRecord a, b;
    LinkComparison link;
    a.link_received = {1, 2, 3};
    b.link_received = {1};  // two bytes still on the line
    EXPECT_FALSE(link.push(a, b));
    a.link_received = {4};
    b.link_received = {2, 3, 4};
    EXPECT_FALSE(link.push(a, b));
    a.frame = b.frame = 2;
    a.link_received = {5, 6};
    b.link_received = {5, 7};
    const auto m = link.push(a, b);
    ASSERT_TRUE(m);
    EXPECT_EQ(m->frame, 2u);
    EXPECT_EQ(m->block, "link");
    EXPECT_EQ(m->item, "received byte 5");
    EXPECT_EQ(m->expected, "6");
    EXPECT_EQ(m->actual, "7");
}

}  // namespace
