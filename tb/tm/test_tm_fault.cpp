// SPDX-License-Identifier: Apache-2.0
// tm_core under faults: every broken pixel stream, a marker that finds its FIFO full, and resets in
// the middle of an image, of a search and of a readout; afterwards every frame bit-exact.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "Vtm_core_p1.h"
#include "helios/formats/framing.hpp"
#include "helios/golden/tm.hpp"
#include "helios/tb/clear_race.hpp"
#include "helios/tb/gtest_support.hpp"
#include "helios/tb/test_images.hpp"
#include "tm_bench.hpp"

namespace {

using helios::golden::tm_match;
using helios::golden::TmFeature;
using helios::golden::TmFrame;
using helios::tb::Beat;
using helios::tb::FeatureRelease;
using helios::tb::StallConfig;
using helios::tb::TmBench;
namespace fr = helios::formats::framing;

using Bench = TmBench<Vtm_core_p1>;  // P = 1, SRAM latency 1, a 16-entry feature FIFO

cv::Mat crop() {
    return helios::tb::images::load_vector("aero1_crop_61x23.png");
}

// The crop moved by whole pixels: image k of a sequence.
cv::Mat shifted(const cv::Mat& m, int dx, int dy) {
    const cv::Mat t = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
    cv::Mat out;
    cv::warpAffine(m, out, t, m.size(), cv::INTER_NEAREST, cv::BORDER_REFLECT);
    return out;
}

std::vector<cv::Mat> sequence(int n) {
    const cv::Mat a = crop();
    std::vector<cv::Mat> v;
    for (int k = 0; k < n; ++k) v.push_back(shifted(a, k % 3 - 1, (k * 2) % 3 - 1));
    return v;
}

// Interior features that fit the FIFO a few frames at a time.
std::vector<TmFeature> features(int k) {
    return {{10 + k, 8}, {25, 12 - k % 2}, {40 - k, 15}, {52, 9 + k % 3}};
}

// 40 interior features, more than the 16-entry FIFO holds: into an empty FIFO that nothing
// leaves, the first kFloodKept are kept (one entry is the marker's) and the other 25 lost.
constexpr size_t kFloodKept = 15;
std::vector<TmFeature> flood_features() {
    std::vector<TmFeature> f;
    for (int i = 0; i < 40; ++i) f.push_back({5 + i, 8 + i % 8});
    return f;
}

void pulse_clear(Bench& b) {
    b.dut().err_clear_i = 1;
    b.sim().tick();
    b.dut().err_clear_i = 0;
    b.sim().tick();
}

// The image stream's faults of PG278, each between well-formed images: what the stream carries
// and the sticky flags it must leave.
enum class PixelFault { EolEarly, EolLate, Unframed, LongFrame, ShortFrame };

struct PixelCase {
    const char* name;
    PixelFault fault;
    uint8_t flags;
};

class TmPixelFault : public ::testing::TestWithParam<PixelCase> {};

// Images 0..4, image 1 broken. tlast errors change nothing, and beats outside a frame are
// dropped, so every frame stays bit-exact; a short frame is cut by image 2's tuser, counts as
// complete, and only the two lists that read it (0 -> 1, 1 -> 2) carry matches from pixels no
// model has: their feature positions, valid-window bits and markers are still exact, and the
// lists after them are bit-exact again.
TEST_P(TmPixelFault, FlaggedAndTheNextFramesExact) {
    const PixelCase c = GetParam();
    Bench bench(StallConfig{}, 21, 1, FeatureRelease::OneFrameAtATime);
    bench.sram().power_up_junk();
    const std::vector<cv::Mat> img = sequence(5);
    const int w = img[0].cols, h = img[0].rows;
    for (int k = 0; k < 5; ++k) {
        if (k != 1) {
            bench.push_image(img[k]);
            continue;
        }
        const cv::Mat& m = img[1];
        if (c.fault == PixelFault::Unframed)
            for (int i = 0; i < 30; ++i)
                bench.push_beat({static_cast<uint64_t>(i), i % 7 == 6, false});
        const int n = c.fault == PixelFault::ShortFrame ? w * h / 2 + 3 : w * h;
        for (int i = 0; i < n; ++i) {
            bool last = (i % w) == w - 1;
            if (c.fault == PixelFault::EolEarly && i == 3 * w + 5) last = true;
            if (c.fault == PixelFault::EolLate && i == 5 * w - 1) last = false;
            bench.push_beat({m.data[i], last, i == 0});
        }
        bench.add_image_size(m.size());
        if (c.fault == PixelFault::LongFrame)
            for (int i = 0; i < 45; ++i)
                bench.push_beat({static_cast<uint64_t>(i), i % w == w - 1, false});
    }
    const bool garbled = c.fault == PixelFault::ShortFrame;
    for (int k = 0; k < 4; ++k) {
        bench.push_features(features(k));
        const TmFrame g = tm_match(img[k], img[k + 1], features(k));
        if (garbled && k < 2)
            bench.expect_geometry_only(g);
        else
            bench.expect(g);
    }
    ASSERT_TRUE(bench.run(2'000'000)) << "hang: " << bench.summary();
    HELIOS_EXPECT_BENCH(bench);
    EXPECT_EQ(bench.dut().frame_err_o, c.flags);
    EXPECT_EQ(bench.dut().overflow_o, 0);
    EXPECT_EQ(bench.dut().marker_lost_o, 0);
    pulse_clear(bench);
    EXPECT_EQ(bench.dut().frame_err_o, 0);
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, TmPixelFault,
    ::testing::Values(PixelCase{"EolEarly", PixelFault::EolEarly, fr::kErrEolEarly},
                      PixelCase{"EolLate", PixelFault::EolLate, fr::kErrEolLate},
                      PixelCase{"Unframed", PixelFault::Unframed, fr::kErrSofLate},
                      PixelCase{"LongFrame", PixelFault::LongFrame, fr::kErrSofLate},
                      PixelCase{"ShortFrame", PixelFault::ShortFrame, fr::kErrSofEarly}),
    [](const ::testing::TestParamInfo<PixelCase>& i) { return std::string(i.param.name); });

// A marker that finds the 16-entry FIFO full is owed, not lost: frame 0 fills the FIFO (15
// features and its marker) while image 1 has not started, and frames 1..3 arrive behind it.
// Their features are dropped and counted, their markers wait and enter as the FIFO drains, so
// frames 1..3 end as empty lists and frame 4, sent once the FIFO has room, is matched exactly:
// feature frames stay aligned with images.
TEST(TmMarkerLost, OwedMarkersKeepFramesAlignedWithImages) {
    Bench bench(StallConfig{}, 22, 1, FeatureRelease::Immediately);
    const std::vector<cv::Mat> img = sequence(6);
    const std::vector<TmFeature> flood = flood_features();
    const std::vector<TmFeature> kept(flood.begin(), flood.begin() + kFloodKept);
    bench.push_image(img[0]);
    bench.push_features(flood);
    bench.expect(tm_match(img[0], img[1], kept));
    for (int k = 1; k <= 3; ++k) {
        bench.push_features(features(k));
        bench.expect(TmFrame{});
    }
    // Every feature word and marker is in (the feature port never stalls).
    ASSERT_TRUE(
        bench.sim().run_until([&] { return bench.features().sent() == 41 + 3 * 5; }, 100'000));
    for (int i = 0; i < 10; ++i) bench.sim().tick();
    EXPECT_EQ(bench.dut().marker_lost_o, 1);
    EXPECT_EQ(bench.dut().overflow_count_o, 25u + 4 + 4 + 4);
    for (int k = 1; k <= 4; ++k) bench.push_image(img[k]);
    ASSERT_TRUE(bench.run(2'000'000)) << "hang: " << bench.summary();
    HELIOS_ASSERT_BENCH(bench);
    // Frame 4's features arrive once the FIFO has room again: matched into image 5 exactly.
    bench.push_features(features(4));
    bench.expect(tm_match(img[4], img[5], features(4)));
    bench.push_image(img[5]);
    ASSERT_TRUE(bench.run(2'000'000)) << "hang: " << bench.summary();
    HELIOS_EXPECT_BENCH(bench);
    EXPECT_EQ(bench.dut().overflow_count_o, 37u);
    EXPECT_EQ(bench.dut().frame_err_o, 0);
    pulse_clear(bench);
    EXPECT_EQ(bench.dut().marker_lost_o, 0);
    EXPECT_EQ(bench.dut().overflow_count_o, 0u);
}

// A clear at the edge that raises marker_lost_o leaves it set (docs/framing.md section 2): the
// stimulus above, cleared exactly when frame 1's marker finds the FIFO full.
TEST(TmMarkerLost, ClearInTheCycleOfANewLossKeepsIt) {
    const std::vector<cv::Mat> img = sequence(2);
    const auto race = helios::tb::clear_on_the_raising_edge(
        [&] {
            auto b = std::make_unique<Bench>(StallConfig{}, 22, 1, FeatureRelease::Immediately);
            b->push_image(img[0]);
            b->push_features(flood_features());
            b->push_features(features(1));
            return b;
        },
        [](Bench& b) { return uint64_t{b.dut().marker_lost_o}; }, 100'000);
    ASSERT_TRUE(race.has_value());
    EXPECT_EQ(race->raised, 1u);
    EXPECT_EQ(race->after_clear, race->raised) << "edge " << race->edge;
}

// A flood into a FIFO that holds nothing, while the frame's search image has not begun (so
// nothing leaves it): exactly its first 15 features are kept and 25 counted, its marker goes in
// (the entry kept for it), and the frames after it are bit-exact with no reset in between, the
// count unchanged by them. A second flood later behaves the same: the first one left nothing
// behind (issue 15; docs/tm.md section 4).
TEST(TmFlood, EveryFloodCountedAndTheNextFramesExactWithoutReset) {
    Bench bench(StallConfig{}, 24, 1, FeatureRelease::Immediately);
    const std::vector<cv::Mat> img = sequence(6);
    const std::vector<TmFeature> flood = flood_features();
    const std::vector<TmFeature> kept(flood.begin(), flood.begin() + kFloodKept);
    // Every feature word pushed so far is in (the feeder holds them until it releases them).
    size_t words = 0;
    const auto all_in = [&] {
        return bench.sim().run_until(
            [&] { return bench.features().sent() == words && bench.pixels().idle(); }, 100'000);
    };
    const auto markers_out = [&](size_t n) {
        return bench.sim().run_until([&] { return bench.marker_cycles().size() >= n; }, 2'000'000);
    };
    // Frame 0 floods while image 1 has not begun.
    bench.push_image(img[0]);
    bench.push_features(flood);
    words += flood.size() + 1;
    bench.expect(tm_match(img[0], img[1], kept));
    ASSERT_TRUE(all_in());
    EXPECT_EQ(bench.dut().overflow_count_o, 25u);
    EXPECT_EQ(bench.dut().marker_lost_o, 0) << "the kept entry took the marker";
    for (int k = 1; k <= 3; ++k) bench.push_image(img[k]);
    ASSERT_TRUE(markers_out(1)) << bench.summary();
    // Frames 1 and 2, once the flood's list is out: every pair and marker exact.
    for (int k = 1; k <= 2; ++k) {
        bench.push_features(features(k));
        words += features(k).size() + 1;
        bench.expect(tm_match(img[k], img[k + 1], features(k)));
    }
    ASSERT_TRUE(markers_out(3)) << bench.summary();
    EXPECT_EQ(bench.dut().overflow_count_o, 25u);
    // Frame 3 floods the same way, image 4 held back until it is in.
    bench.push_features(flood);
    words += flood.size() + 1;
    bench.expect(tm_match(img[3], img[4], kept));
    ASSERT_TRUE(all_in());
    EXPECT_EQ(bench.dut().overflow_count_o, 50u);
    bench.push_image(img[4]);
    bench.push_image(img[5]);
    ASSERT_TRUE(markers_out(4)) << bench.summary();
    bench.push_features(features(4));
    bench.expect(tm_match(img[4], img[5], features(4)));
    ASSERT_TRUE(bench.run(2'000'000)) << "hang: " << bench.summary();
    HELIOS_EXPECT_BENCH(bench);
    EXPECT_EQ(bench.dut().overflow_count_o, 50u);
    EXPECT_EQ(bench.dut().marker_lost_o, 0);
    EXPECT_EQ(bench.dut().frame_err_o, 0);
    pulse_clear(bench);
    EXPECT_EQ(bench.dut().overflow_o, 0);
    EXPECT_EQ(bench.dut().overflow_count_o, 0u);
}

// Where the reset cuts in, and how far the work before it got.
enum class Cut { MidImage, MidSearch, MidReadout };

class TmReset : public ::testing::TestWithParam<Cut> {};

// After a reset the core starts afresh: its first image goes to slot 0 and its first feature
// frame is that image's. Nothing of the work the reset cut off may come out (the scoreboard
// has no prediction left for it), and the next pair of images is matched exactly.
TEST_P(TmReset, NoStaleResultAndTheNextFramesExact) {
    const Cut cut = GetParam();
    Bench bench(StallConfig{}, 23, 1, FeatureRelease::Immediately);
    const std::vector<cv::Mat> img = sequence(4);
    const cv::Mat& a = img[0];
    bench.push_image(a);
    if (cut == Cut::MidImage) {
        // Image 1 stops in its ninth row.
        for (int i = 0; i < a.cols * 8 + 11; ++i)
            bench.push_beat({img[1].data[i], (i % a.cols) == a.cols - 1, i == 0});
        bench.add_image_size(a.size());
        ASSERT_TRUE(bench.sim().run_until([&] { return bench.pixels().idle(); }, 100'000));
    } else {
        std::vector<TmFeature> f;
        for (int i = 0; i < 12; ++i) f.push_back({6 + 4 * i, 6 + i % 10});
        bench.push_image(img[1]);
        bench.push_features(f);
        bench.expect(tm_match(a, img[1], f));
        if (cut == Cut::MidSearch) {
            // Three of the twelve records are out, the others still being searched.
            ASSERT_TRUE(bench.sim().run_until([&] { return bench.record_cycles().size() >= 3; },
                                              1'000'000));
            EXPECT_LT(bench.record_cycles().size(), f.size());
        } else {
            // The sink has stopped: records wait in the output FIFO (a PE needs about 2150
            // cycles per feature), none taken.
            bench.pair_sink().hold(true);
            const uint64_t until = bench.sim().cycle() + 15'000;
            ASSERT_TRUE(
                bench.sim().run_until([&] { return bench.sim().cycle() >= until; }, 20'000));
            EXPECT_TRUE(bench.dut().m_axis_pair_tvalid) << "records must be waiting";
            EXPECT_EQ(bench.scoreboard().matched(), 0u);
        }
    }
    bench.reset_dut();
    bench.pair_sink().hold(false);
    for (int i = 0; i < 3000; ++i) bench.sim().tick();
    EXPECT_TRUE(bench.passed()) << "stale output after the reset: " << bench.summary();
    EXPECT_EQ(bench.dut().frame_err_o, 0);

    bench.push_image(img[2]);
    bench.push_image(img[3]);
    bench.push_features(features(2));
    bench.expect(tm_match(img[2], img[3], features(2)));
    ASSERT_TRUE(bench.run(2'000'000)) << "hang: " << bench.summary();
    HELIOS_EXPECT_BENCH(bench);
    EXPECT_EQ(bench.dut().frame_err_o, 0);
    EXPECT_EQ(bench.dut().overflow_o, 0);
}

INSTANTIATE_TEST_SUITE_P(Where, TmReset,
                         ::testing::Values(Cut::MidImage, Cut::MidSearch, Cut::MidReadout),
                         [](const ::testing::TestParamInfo<Cut>& i) {
                             switch (i.param) {
                                 case Cut::MidImage:
                                     return std::string("MidImage");
                                 case Cut::MidSearch:
                                     return std::string("MidSearch");
                                 case Cut::MidReadout:
                                     return std::string("MidReadout");
                             }
                             return std::string("?");
                         });

}  // namespace
