// SPDX-License-Identifier: Apache-2.0
// The system top against the golden back end, frame by frame: settings changes, mode switches, a
// soft reset, and its cycles.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/formats/registers.hpp"
#include "helios/formats/sram.hpp"
#include "helios/golden/rgb565.hpp"
#include "helios/golden/system_device.hpp"
#include "helios/tb/fst_names.hpp"
#include "helios/tb/gtest_support.hpp"
#include "helios/tb/random.hpp"
#include "helios/tb/system/rtl_device.hpp"
#include "helios/tb/vectors.hpp"
#include "lockstep.hpp"

namespace hs = helios::sw::system;
namespace hr = helios::formats::regs;
using helios::tb::system::expect_same;
using helios::tb::system::RtlDevice;
using helios::tb::system::RtlDeviceOptions;

namespace {

// The scene as the camera's RGB565 words (raster order).
std::vector<uint16_t> scene(const cv::Mat& bgr, int dx, int dy, cv::Size size) {
    return helios::golden::rgb888_to_rgb565(helios::tb::system::scene_rgb(bgr, dx, dy, size));
}

cv::Mat photograph() {
    const cv::Mat m =
        helios::tb::vectors::load("fruits_160x120.png", helios::tb::vectors::Channels::kColor);
    if (m.empty()) throw std::runtime_error("cannot read fruits_160x120.png");
    return m;
}

// Settings that change from frame to frame, the way firmware would write them: thresholds,
// suppression, the priority queue in place of the matcher and back, search offsets, the color
// boxes and the color path off for a frame. Every result of every frame equals the golden one.
TEST(SystemLockstep, SettingsChangingEveryFrame) {
    const uint64_t seed = helios::tb::seed_from_env(11);
    HELIOS_SCOPED_SEED_ONLY(seed);
    const cv::Mat photo = photograph();
    const cv::Size size(160, 120);
    RtlDeviceOptions ro;
    ro.seed = seed;
    RtlDevice rtl(ro);
    helios::golden::GoldenDevice golden;
    hs::Settings s;
    s.width = size.width;
    s.height = size.height;
    for (int k = 0; k < 12; ++k) {
        switch (k) {
            case 2:
                s.harris_threshold = 3;
                break;
            case 3:
                s.harris_nms = false;
                break;
            case 4:
                s.features = hs::FeatureSource::kPriorityQueue;
                break;
            case 5:
                s.pq_min_dist = 30;
                break;
            case 6:
                s.features = hs::FeatureSource::kTemplateMatch;
                break;  // an empty list
            case 8:
                s.search_dx = 3, s.search_dy = -2;
                break;
            case 9:
                s.colors[1].enable = false, s.colors[0].v_lo = 40;
                break;
            case 10:
                s.color_enable = false;
                break;
            case 11:
                s.color_enable = true, s.harris_nms = true, s.harris_threshold = 0;
                break;
            default:
                break;
        }
        golden.configure(s);
        rtl.configure(s);
        const std::vector<uint16_t> f = scene(photo, k % 5 - 2, (k * 3) % 4 - 1, size);
        const hs::HardwareFrame g = golden.process(f);
        const hs::HardwareFrame r = rtl.process(f);
        expect_same(g, r, static_cast<uint64_t>(k));
        if (k == 6) {
            ASSERT_TRUE(r.pairs.has_value());
            EXPECT_TRUE(r.pairs->pairs.empty()) << "the matcher had no features of frame 5";
        }
        if (k == 7) {
            EXPECT_FALSE(r.pairs->pairs.empty());
        }
    }
}

// The color mask (CONTROL.MASK_EN): every pixel's labels read back from SRAM equal the golden
// thresholds', on a width whose lines end in a short word too; masks alternate between the two
// banks, none is written while the enable is off, and no word is lost.
TEST(SystemColorMask, EveryPixelInSramAlternatingBanks) {
    namespace fsr = helios::formats::sram;
    const cv::Mat photo = photograph();
    RtlDevice rtl;
    helios::golden::GoldenDevice golden;
    hs::Settings s;
    s.width = 160;
    s.height = 120;
    s.color_mask = true;
    std::vector<uint32_t> banks;
    size_t labelled = 0;
    for (int k = 0; k < 6; ++k) {
        if (k == 2) s.width = 157, s.height = 41;  // 157 = 4 * 39 + 1: a one-pixel last word
        if (k == 4) s.color_mask = false;
        if (k == 5) s.color_mask = true;
        golden.configure(s);
        rtl.configure(s);
        const std::vector<uint16_t> f = scene(photo, k, k % 2, {s.width, s.height});
        const hs::HardwareFrame g = golden.process(f);
        const hs::HardwareFrame r = rtl.process(f);
        expect_same(g, r, static_cast<uint64_t>(k));
        ASSERT_EQ(r.mask.has_value(), s.color_mask) << "frame " << k;
        banks.push_back(rtl.read_reg(hr::kMaskAddr));
        if (r.mask)
            for (uint8_t p : r.mask->pixels) labelled += p != 0;
    }
    // Frames 0..3 and 5 wrote masks; frame 4 left MASK_ADDR where frame 3 put it.
    const uint32_t b0 = fsr::mask_bank_base(0), b1 = fsr::mask_bank_base(1);
    EXPECT_EQ(banks, (std::vector<uint32_t>{b0, b1, b0, b1, b1, b0}));
    EXPECT_GT(labelled, 500u) << "the dots' pixels carry labels";
    EXPECT_EQ(rtl.read_reg(hr::kCntMaskDropped), 0u);
}

// A soft reset in the middle of a frame: the next frames are processed as by hardware fresh
// from reset, with nothing of the cut frame left (no stale pairs, list, streaks or errors).
TEST(SystemLockstep, SoftResetInMidFrameThenCorrectFrames) {
    const cv::Mat photo = photograph();
    const cv::Size size(160, 120);
    RtlDevice rtl;
    hs::Settings s;
    s.width = size.width;
    s.height = size.height;
    rtl.configure(s);
    rtl.process(scene(photo, 0, 0, size));
    const std::vector<uint16_t> cut = scene(photo, 1, 0, size);
    rtl.abort_frame(cut, cut.size() / 2 + 17);
    EXPECT_EQ(rtl.read_reg(hr::kErrHarris), 0u);
    EXPECT_EQ(rtl.read_reg(hr::kPairsFrame), 0u) << "the matcher's lists start again";

    helios::golden::GoldenDevice golden;
    golden.configure(s);
    for (int k = 0; k < 3; ++k) {
        const std::vector<uint16_t> f = scene(photo, k, -k, size);
        const hs::HardwareFrame g = golden.process(f);
        hs::HardwareFrame r = rtl.process(f);
        r.index = g.index;  // the device numbers every call; the cut frame took one
        expect_same(g, r, static_cast<uint64_t>(k));
    }
}

// The thesis's frame, 640x480, through the whole top: the camera side takes one pixel per clock
// with no stall, and the frame's cycles are what the design gives (deterministic, asserted
// exactly; docs/system.md gives them). Frame 1 adds the template matcher's pairs of frame 0.
TEST(SystemCycles, FullFrameOnePixelPerClock) {
    cv::Mat gray =
        helios::tb::vectors::load("aero1_640x480.png", helios::tb::vectors::Channels::kGray);
    ASSERT_FALSE(gray.empty());
    cv::Mat bgr;
    cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
    const cv::Size size(640, 480);
    RtlDevice rtl;
    helios::golden::GoldenDevice golden;
    hs::Settings s;  // thesis defaults: 640x480, threshold 0, NMS, the matcher
    rtl.configure(s);
    golden.configure(s);
    std::vector<uint64_t> cycles;
    for (int k = 0; k < 2; ++k) {
        const std::vector<uint16_t> f = scene(bgr, 2 * k, k, size);
        const hs::HardwareFrame g = golden.process(f);
        const hs::HardwareFrame r = rtl.process(f);
        expect_same(g, r, static_cast<uint64_t>(k));
        EXPECT_EQ(rtl.last_stats().camera_cycles, 640u * 480u) << "one pixel per clock";
        cycles.push_back(rtl.last_stats().cycles);
        // The frame's timeline (docs/system.md, "A frame on the bus").
        for (const auto& e : rtl.last_stats().events)
            std::printf("  frame %d cycle %8llu: %s\n", k, static_cast<unsigned long long>(e.cycle),
                        e.what.c_str());
        std::printf("frame %d: %llu cycles, %u features, %zu pairs\n", k,
                    static_cast<unsigned long long>(rtl.last_stats().cycles), r.features,
                    r.pairs ? r.pairs->pairs.size() : size_t{0});
    }
    EXPECT_EQ(rtl.read_reg(hr::kCntCamStall), 0u) << "the camera was never held back";
    // Frame 0: W*H pixels, Harris's 3W + 3 flush, then 52 cycles of pipeline, interrupt and the
    // register reads of its results. Frame 1: matching frame 0's 1,736 features into frame 1
    // takes the frame's arrival and 700,469 cycles more (about 582 cycles a pair, the image's
    // writes and the pair write-back included); at 30 frames per second a frame period is
    // 3.33 M cycles.
    EXPECT_EQ(cycles[0], 309'175u);
    EXPECT_EQ(cycles[1], 1'009'644u);
}

// docs/gtkw/helios_top.gtkw names only signals a trace of the top has.
TEST(SystemTrace, GtkwaveLayoutMatchesTheRtl) {
    const std::string fst = ::testing::TempDir() + "/helios_top_layout.fst";
    {
        RtlDeviceOptions ro;
        ro.trace_path = fst;
        ro.trace_first = 0;
        ro.trace_last = 0;
        RtlDevice rtl(ro);
        hs::Settings s;
        s.width = 16;
        s.height = 8;
        rtl.configure(s);
        rtl.process(std::vector<uint16_t>(16 * 8, 0x1234));
    }
    const std::set<std::string> have = helios::tb::fst_signal_names(fst);
    const std::vector<std::string> want =
        helios::tb::gtkw_signals(std::string(HELIOS_DOCS_DIR) + "/gtkw/helios_top.gtkw");
    ASSERT_GT(want.size(), 20u);
    for (const std::string& w : want) EXPECT_TRUE(have.count(w)) << w << " is not in the trace";
    std::remove(fst.c_str());
}

}  // namespace
