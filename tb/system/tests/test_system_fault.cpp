// SPDX-License-Identifier: Apache-2.0
// The system top under faults: every broken camera stream, soft resets in mid-work, and every FIFO
// that software can overflow; after each, the next frames equal the golden back end's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "helios/formats/framing.hpp"
#include "helios/formats/registers.hpp"
#include "helios/golden/rgb565.hpp"
#include "helios/golden/system_device.hpp"
#include "helios/golden/tm.hpp"
#include "helios/tb/gtest_support.hpp"
#include "helios/tb/system/rtl_device.hpp"
#include "helios/tb/vectors.hpp"

namespace hs = helios::sw::system;
namespace hr = helios::formats::regs;
namespace fr = helios::formats::framing;
using helios::golden::GoldenDevice;
using helios::tb::Beat;
using helios::tb::system::AbortPoint;
using helios::tb::system::FaultReport;
using helios::tb::system::RtlDevice;
using helios::tb::system::RtlDeviceOptions;

namespace {

const cv::Size kSize(96, 64);

// The fruits photograph moved by whole pixels, with the red and cyan dots, as RGB565.
std::vector<uint16_t> scene(int k, cv::Size size = kSize) {
    static const cv::Mat photo =
        helios::tb::vectors::load("fruits_160x120.png", helios::tb::vectors::Channels::kColor);
    if (photo.empty()) throw std::runtime_error("cannot read fruits_160x120.png");
    cv::Mat m;
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, k % 3 - 1, 0, 1, (k * 2) % 3 - 1);
    cv::warpAffine(photo, m, shift, size, cv::INTER_NEAREST, cv::BORDER_REFLECT);
    cv::circle(m, {size.width / 3, size.height / 2}, 5, {0, 0, 230}, cv::FILLED);
    cv::circle(m, {2 * size.width / 3, size.height / 2}, 4, {230, 230, 0}, cv::FILLED);
    cv::Mat rgb;
    cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB);
    return helios::golden::rgb888_to_rgb565(rgb);
}

hs::Settings settings(hs::FeatureSource src = hs::FeatureSource::kTemplateMatch) {
    hs::Settings s;
    s.width = kSize.width;
    s.height = kSize.height;
    s.features = src;
    return s;
}

// Every result of a frame equal to the golden one; the pairs only where both frames they join
// were well formed, the status as given.
void expect_same(const hs::HardwareFrame& g, const hs::HardwareFrame& r, bool pairs,
                 const hs::Status& status, const std::string& what) {
    SCOPED_TRACE(what);
    EXPECT_EQ(r.features, g.features);
    ASSERT_EQ(r.pairs.has_value(), g.pairs.has_value());
    if (pairs && g.pairs) {
        EXPECT_EQ(*r.pairs, *g.pairs);
    }
    ASSERT_EQ(r.list.has_value(), g.list.has_value());
    if (g.list) {
        EXPECT_EQ(*r.list, *g.list);
    }
    ASSERT_EQ(r.streaks.has_value(), g.streaks.has_value());
    if (g.streaks) {
        EXPECT_EQ(*r.streaks, *g.streaks);
    }
    EXPECT_EQ(r.status, status);
}

// Both back ends through frames first..last of the scene, every result compared.
void lockstep(RtlDevice& rtl, GoldenDevice& golden, int first, int last, const char* where,
              cv::Size size = kSize) {
    for (int k = first; k <= last; ++k) {
        const std::vector<uint16_t> f = scene(k, size);
        const hs::HardwareFrame g = golden.process(f);
        const hs::HardwareFrame r = rtl.process(f);
        expect_same(g, r, true, g.status, std::string(where) + " frame " + std::to_string(k));
    }
}

// The camera faults of PG278, with what each breaks.
enum class CamFault { EolEarly, EolLate, Unframed, LongFrame, ShortFrame, SofInMidFrame };

struct CamCase {
    const char* name;
    CamFault fault;
    uint8_t flags;  // framing bits every framer of the top must show
};

class SystemCameraFault : public ::testing::TestWithParam<CamCase> {};

// Frames 0 and 1, the fault, frames 2..4: every frame equal to the golden back end's (a tlast
// fault changes no result at all), the error in every framer's sticky bits, read over the
// register bus and counted by CNT_CAM_ERRORS, cleared, and frame 2's list (which joins the
// broken frame) the only one not compared.
TEST_P(SystemCameraFault, FlaggedCountedAndTheNextFramesExact) {
    const CamCase c = GetParam();
    RtlDeviceOptions o;
    o.sram_junk = true;
    RtlDevice rtl(o);
    GoldenDevice golden;
    const hs::Settings s = settings();
    rtl.configure(s);
    golden.configure(s);
    lockstep(rtl, golden, 0, 1, "before");

    const std::vector<uint16_t> bad = scene(7);
    const size_t w = static_cast<size_t>(s.width), n = bad.size();
    if (c.fault == CamFault::EolEarly || c.fault == CamFault::EolLate) {
        // Frame 2 itself carries the fault: one tlast too early, one missing.
        const size_t at = c.fault == CamFault::EolEarly ? 3 * w + 7 : 5 * w - 1;
        const hs::HardwareFrame g = golden.process(scene(2));
        const hs::HardwareFrame r = rtl.process_with_tlast_faults(scene(2), {at});
        hs::Status st = g.status;
        st.harris_frame_err = st.tm_frame_err = st.streak_frame_err = c.flags;
        st.top_err = c.flags;
        expect_same(g, r, true, st, "tlast fault frame");
        EXPECT_EQ(rtl.read_reg(hr::kCntCamErrors), 1u);
        EXPECT_EQ(rtl.read_reg(hr::kErrHarris), 0u) << "cleared after the frame";
        lockstep(rtl, golden, 3, 4, "after");
        return;
    }
    std::vector<Beat> beats;
    const auto frame = [&](size_t pixels) {
        for (size_t i = 0; i < pixels; ++i) beats.push_back({bad[i], (i + 1) % w == 0, i == 0});
    };
    size_t expected_errors = 0;
    switch (c.fault) {
        case CamFault::Unframed:
            for (int i = 0; i < 37; ++i)
                beats.push_back({static_cast<uint64_t>(i), i % 9 == 8, false});
            expected_errors = 37;
            break;
        case CamFault::LongFrame:
            frame(n);
            for (int i = 0; i < 45; ++i) beats.push_back({static_cast<uint64_t>(i), false, false});
            expected_errors = 45;
            break;
        case CamFault::ShortFrame:
            frame(n / 2 + 5);
            break;
        case CamFault::SofInMidFrame:
            frame(n / 3);
            frame(n);
            expected_errors = 1;
            break;
        default:
            break;
    }
    const FaultReport rep = rtl.inject_camera(beats);
    const bool open = c.fault == CamFault::ShortFrame;
    EXPECT_EQ(rep.left_open, open);
    const uint8_t now = open ? 0 : c.flags;
    EXPECT_EQ(rep.err_harris, now);
    EXPECT_EQ(hr::ErrFrame::get(rep.err_tm), now);
    EXPECT_EQ(hr::ErrTmMarkerLost::get(rep.err_tm), 0u);
    EXPECT_EQ(rep.err_streak, now);
    EXPECT_EQ(hr::ErrTopCamera::get(rep.err_top), now);
    EXPECT_EQ(rep.cam_errors, expected_errors);

    // Frame 2: its list joins the broken frame; a short frame is cut by its tuser.
    {
        const std::vector<uint16_t> f = scene(2);
        const hs::HardwareFrame g = golden.process(f);
        const hs::HardwareFrame r = rtl.process(f);
        EXPECT_TRUE(rtl.followed_fault());
        EXPECT_EQ(rtl.cut_a_fault(), open);
        hs::Status st = g.status;
        if (open) {
            st.harris_frame_err = st.tm_frame_err = st.streak_frame_err = c.flags;
            st.top_err = c.flags;
        }
        expect_same(g, r, false, st, "first frame after the fault");
        if (open) {
            EXPECT_EQ(rtl.read_reg(hr::kCntCamErrors), 1u) << "the cut";
        }
    }
    lockstep(rtl, golden, 3, 4, "after");
    EXPECT_EQ(rtl.read_reg(hr::kErrTop), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, SystemCameraFault,
    ::testing::Values(CamCase{"EolEarly", CamFault::EolEarly, fr::kErrEolEarly},
                      CamCase{"EolLate", CamFault::EolLate, fr::kErrEolLate},
                      CamCase{"Unframed", CamFault::Unframed, fr::kErrSofLate},
                      CamCase{"LongFrame", CamFault::LongFrame, fr::kErrSofLate},
                      CamCase{"ShortFrame", CamFault::ShortFrame, fr::kErrSofEarly},
                      CamCase{"SofInMidFrame", CamFault::SofInMidFrame, fr::kErrSofEarly}),
    [](const ::testing::TestParamInfo<CamCase>& i) { return std::string(i.param.name); });

struct ResetCase {
    const char* name;
    AbortPoint point;
    hs::FeatureSource source;
};

class SystemSoftReset : public ::testing::TestWithParam<ResetCase> {};

// CONTROL.SOFT_RESET while the camera is in mid-frame, while the matcher searches a frame
// (after FRAME_DONE, before PAIRS_DONE) and while software is reading a list and streaks: the
// hardware starts afresh, so the next frames equal a golden back end built anew, and nothing
// of the cut work is left (RtlDevice fails a frame that finds another frame's results in a
// FIFO, and takes pairs only with this frame's PAIRS_FRAME).
TEST_P(SystemSoftReset, NoStaleResultAndTheNextFramesExact) {
    const ResetCase c = GetParam();
    RtlDevice rtl;
    const hs::Settings s = settings(c.source);
    rtl.configure(s);
    {
        GoldenDevice before;
        before.configure(s);
        lockstep(rtl, before, 0, 1, "before");
    }
    const std::vector<uint16_t> f = scene(5);
    EXPECT_TRUE(rtl.abort(f, c.point, f.size() / 2 + 9)) << "the reset cut no work";
    EXPECT_EQ(rtl.read_reg(hr::kPairsFrame), 0u);
    EXPECT_EQ(rtl.read_reg(hr::kListLevel), 0u);
    EXPECT_EQ(rtl.read_reg(hr::kStreakLevel), 0u);
    EXPECT_EQ(rtl.read_reg(hr::kErrTop), 0u);
    GoldenDevice golden;
    golden.configure(s);
    lockstep(rtl, golden, 6, 8, "after");
}

INSTANTIATE_TEST_SUITE_P(
    Where, SystemSoftReset,
    ::testing::Values(
        ResetCase{"MidFrame", AbortPoint::kMidFrame, hs::FeatureSource::kTemplateMatch},
        ResetCase{"MidSearch", AbortPoint::kMidSearch, hs::FeatureSource::kTemplateMatch},
        ResetCase{"MidReadout", AbortPoint::kMidReadout, hs::FeatureSource::kPriorityQueue}),
    [](const ::testing::TestParamInfo<ResetCase>& i) { return std::string(i.param.name); });

// A frame of narrow red and black stripes: every other pair of columns a run in every row,
// 24 runs a row, 1536 records: more than STREAK_DATA's 1024 hold while software waits for the
// frame's end. The records that find it full are dropped and counted, the frame's end still
// arrives (no lock-up) marked DROPPED with the frame's true count, the kept records are the
// golden ones minus a counted few, and the next frame is exact.
TEST(SystemOverflow, StreakFifoFullDropsCountsAndRecovers) {
    RtlDevice rtl;
    GoldenDevice golden;
    hs::Settings s = settings();
    rtl.configure(s);
    golden.configure(s);
    cv::Mat m(kSize, CV_8UC3, cv::Scalar(0, 0, 0));
    for (int x = 0; x < kSize.width; x += 4) m.colRange(x, x + 2).setTo(cv::Scalar(0, 0, 230));
    cv::Mat rgb;
    cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB);
    const std::vector<uint16_t> stripes = helios::golden::rgb888_to_rgb565(rgb);
    const hs::HardwareFrame g = golden.process(stripes);
    const hs::HardwareFrame r = rtl.process(stripes);
    ASSERT_TRUE(g.streaks && r.streaks);
    ASSERT_EQ(g.streaks->streaks.size(), 24u * 64u);
    EXPECT_TRUE(r.streaks->dropped);
    EXPECT_EQ(r.streaks->count, g.streaks->count);
    const uint32_t lost = rtl.read_reg(hr::kCntStreakDropped);
    EXPECT_GT(lost, 0u);
    EXPECT_EQ(r.streaks->streaks.size() + lost, g.streaks->streaks.size());
    // What was kept is the golden list with the lost ones taken out, in order.
    size_t j = 0;
    for (const auto& st : r.streaks->streaks) {
        while (j < g.streaks->streaks.size() && !(g.streaks->streaks[j] == st)) ++j;
        ASSERT_LT(j, g.streaks->streaks.size()) << "a record that is not the golden one's";
        ++j;
    }
    rtl.write_reg(hr::kErrClear, static_cast<uint32_t>(hr::ErrClearStreak::put(1)));
    lockstep(rtl, golden, 1, 3, "after");
}

// Software that reads no list for four frames of 20 features each: LIST_DATA (64 words) holds
// three lists of 21 words, the fourth is dropped whole, flagged in ERR_TOP.LIST_LOST and
// counted; the three kept are the golden ones, and the next frame's list is exact.
TEST(SystemOverflow, ListFifoFullDropsWholeListsAndRecovers) {
    RtlDevice rtl;
    GoldenDevice golden;
    hs::Settings s = settings(hs::FeatureSource::kPriorityQueue);
    s.pq_min_dist = 1;
    s.color_enable = false;
    rtl.configure(s);
    golden.configure(s);
    std::vector<std::vector<helios::formats::Feature>> lists;
    for (int k = 0; k < 4; ++k) {
        const std::vector<uint16_t> f = scene(k);
        lists.push_back(*golden.process(f).list);
        ASSERT_EQ(lists.back().size(), 20u) << "a full list";
        rtl.stream_unread(f);
    }
    EXPECT_EQ(rtl.read_reg(hr::kCntListLost), 1u);
    EXPECT_EQ(hr::ErrTopListLost::get(rtl.read_reg(hr::kErrTop)), 1u);
    EXPECT_EQ(rtl.read_reg(hr::kListLevel), 63u);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(rtl.read_list(), lists[k]) << "list " << k;
    EXPECT_EQ(rtl.read_reg(hr::kListLevel), 0u);
    rtl.write_reg(hr::kErrClear, static_cast<uint32_t>(hr::ErrClearTop::put(1)));
    rtl.drain_results();
    lockstep(rtl, golden, 4, 5, "after");
}

// Software that reads no streaks for nine frames: STREAK_END holds eight frame ends
// (docs/system.md), so the ninth frame's first word finds no room for its end and the frame
// is dropped whole: ERR_TOP.STREAK_LOST, each of its words (records and end) counted in
// CNT_STREAK_DROPPED, no record of it left in STREAK_DATA. The eight kept are the golden ones,
// in order, and once the flags are cleared the next frames are exact.
TEST(SystemOverflow, StreakEndFullDropsWholeFramesAndRecovers) {
    constexpr size_t kEnds = 8;
    RtlDevice rtl;
    GoldenDevice golden;
    const hs::Settings s = settings(hs::FeatureSource::kPriorityQueue);
    rtl.configure(s);
    golden.configure(s);
    std::vector<helios::sw::color::StreakFrame> frames;
    for (size_t k = 0; k <= kEnds; ++k) {
        // Two dots on black, moving: a few records a frame, so STREAK_DATA never fills first.
        cv::Mat m(kSize, CV_8UC3, cv::Scalar(0, 0, 0));
        const int x = 20 + 5 * static_cast<int>(k);
        cv::circle(m, {x, 20}, 4, {0, 0, 230}, cv::FILLED);
        cv::circle(m, {x + 30, 40}, 3, {230, 230, 0}, cv::FILLED);
        cv::Mat rgb;
        cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB);
        const std::vector<uint16_t> f = helios::golden::rgb888_to_rgb565(rgb);
        const hs::HardwareFrame g = golden.process(f);
        ASSERT_TRUE(g.streaks);
        frames.push_back(*g.streaks);
        rtl.stream_unread(f);
    }
    size_t kept = 0;
    for (size_t k = 0; k < kEnds; ++k) kept += frames[k].streaks.size();
    ASSERT_LT(kept, 1024u) << "STREAK_DATA (1024 records, docs/system.md) must not fill";
    const size_t records = frames.back().streaks.size();
    ASSERT_GT(records, 0u) << "the dropped frame must have records for the count to show them";
    EXPECT_EQ(hr::ErrTopStreakLost::get(rtl.read_reg(hr::kErrTop)), 1u);
    EXPECT_EQ(rtl.read_reg(hr::kCntStreakDropped), records + 1);
    EXPECT_EQ(hr::StreakLevelEnds::get(rtl.read_reg(hr::kStreakLevel)), kEnds);
    for (size_t k = 0; k < kEnds; ++k) {
        const std::optional<helios::sw::color::StreakFrame> got = rtl.read_streaks();
        ASSERT_TRUE(got) << "frame " << k;
        EXPECT_EQ(*got, frames[k]) << "frame " << k;
    }
    EXPECT_FALSE(rtl.read_streaks()) << "the dropped frame left no end";
    EXPECT_EQ(rtl.read_reg(hr::kStreakLevel), 0u) << "nor a record";
    rtl.write_reg(hr::kErrClear,
                  static_cast<uint32_t>(hr::ErrClearTop::put(1) | hr::ErrClearStreak::put(1)));
    rtl.drain_results();
    lockstep(rtl, golden, static_cast<int>(kEnds) + 1, static_cast<int>(kEnds) + 2, "after");
}

// 40 bytes written to UART_TX without a look at UART_STATUS: the 32-byte queue takes what fits,
// every write that found it full is counted (CNT_UART_LOST, ERR_TOP.UART_LOST), the line carries
// exactly the bytes that were taken, in order, and the link works normally afterwards.
TEST(SystemOverflow, UartQueueFullLosesCountedBytesAndRecovers) {
    RtlDevice rtl;
    std::vector<uint8_t> burst(40);
    for (size_t i = 0; i < burst.size(); ++i) burst[i] = static_cast<uint8_t>(0xA0 + i);
    rtl.push_link_unchecked(burst);
    const uint32_t lost = rtl.read_reg(hr::kCntUartLost);
    EXPECT_GT(lost, 0u);
    EXPECT_EQ(hr::ErrTopUartLost::get(rtl.read_reg(hr::kErrTop)), 1u);
    rtl.idle(40 * 10 * hr::kUartDivDefault + 10'000);
    const std::vector<uint8_t> got = rtl.received_link();
    ASSERT_EQ(got.size() + lost, burst.size());
    EXPECT_TRUE(std::equal(got.begin(), got.end(), burst.begin())) << "the first bytes, in order";
    const std::vector<uint8_t> more = {1, 2, 3};
    rtl.send_link(more);
    rtl.idle(4 * 10 * hr::kUartDivDefault);
    EXPECT_EQ(rtl.received_link(), more);
    EXPECT_EQ(rtl.read_reg(hr::kCntUartLost), lost);
}

// A flood of features into the template matcher: a 128x96 noise frame without suppression gives
// more features than its 8192-entry FIFO (helios_top's FEAT_FIFO_LOG2 = 13) holds while they
// wait for the next image. The FIFO holds nothing when they come and nothing leaves it before
// image 1 begins, so exactly the first 8191 are kept (one entry is the marker's) and the other
// 3216 counted, and the list is the golden matcher's for those (docs/tm.md section 4). Frame
// 1's 57 features come while frame 0's drain; the matcher has made room for all of them by then
// (deterministic cycles: none lost in this run). Every frame after the flood is then bit-exact,
// with no reset and no clear in between: its pairs, its marker's counts and every status
// register, the overflow count still the flood's; then ERR_CLEAR.TM takes the count down, and a
// soft reset afterwards changes nothing either (issue 15, docs/robustness.md).
TEST(SystemOverflow, MatcherFeatureFloodCountedAndTheNextFramesExact) {
    RtlDevice rtl;
    GoldenDevice golden;
    constexpr uint32_t kKept = (1u << 13) - 1;
    const cv::Size big(128, 96);
    hs::Settings s = settings();
    s.width = big.width;
    s.height = big.height;
    s.harris_nms = false;
    rtl.configure(s);
    golden.configure(s);
    std::mt19937_64 rng(5);
    std::vector<uint16_t> noise(static_cast<size_t>(big.area()));
    for (auto& p : noise) p = static_cast<uint16_t>(rng());
    const hs::HardwareFrame g0 = golden.process(noise);
    const hs::HardwareFrame r0 = rtl.process(noise);
    EXPECT_EQ(r0.features, g0.features);
    ASSERT_GT(g0.features, kKept);
    const uint32_t lost0 = g0.features - kKept;
    EXPECT_EQ(r0.status.tm_overflow, lost0) << "the features past the FIFO's 8191, counted";
    // The noise floods the color path's streak FIFO as well (every pixel a run of its own): its
    // losses are counted in CNT_STREAK_DROPPED, which no golden model has (docs/robustness.md).
    const uint32_t streaks_lost = r0.status.streak_dropped;
    EXPECT_GT(streaks_lost, 0u);
    std::printf("frame 0: %u features, %u lost; %u streak words lost\n", g0.features,
                r0.status.tm_overflow, streaks_lost);
    s.harris_nms = true;
    rtl.configure(s);
    golden.configure(s);
    const std::vector<uint16_t> next = scene(1, big);
    const hs::HardwareFrame g1 = golden.process(next);
    const hs::HardwareFrame r1 = rtl.process(next);
    EXPECT_EQ(r1.features, g1.features);
    EXPECT_EQ(r1.status.tm_overflow, lost0) << "frame 1's features all found room";
    EXPECT_EQ(r1.status.streak_dropped, streaks_lost);
    EXPECT_EQ(rtl.read_reg(hr::kErrTm), 0u) << "no marker had to wait";
    ASSERT_TRUE(r1.pairs && g1.pairs);
    // The golden list of all features, cut to the pairs of the first 8191: pairs and dropped
    // features of the kept ones add up to them.
    EXPECT_LT(r1.pairs->pairs.size(), g1.pairs->pairs.size());
    EXPECT_EQ(r1.pairs->pairs.size() + r1.pairs->dropped, kKept);
    for (size_t i = 0; i < r1.pairs->pairs.size(); ++i)
        ASSERT_EQ(r1.pairs->pairs[i], g1.pairs->pairs[i]) << "pair " << i;
    // The next frames, straight on: everything the golden back end has, the count unchanged.
    for (int k = 2; k <= 4; ++k) {
        const std::vector<uint16_t> f = scene(k, big);
        const hs::HardwareFrame g = golden.process(f);
        const hs::HardwareFrame r = rtl.process(f);
        hs::Status st = g.status;
        st.tm_overflow = lost0;
        st.streak_dropped = streaks_lost;
        expect_same(g, r, true, st, "after the flood, frame " + std::to_string(k));
    }
    // ERR_CLEAR.TM and .STREAK take both counts down; then the status is the golden one's too.
    rtl.write_reg(hr::kErrClear,
                  static_cast<uint32_t>(hr::ErrClearTm::put(1) | hr::ErrClearStreak::put(1)));
    EXPECT_EQ(rtl.read_reg(hr::kCntTmOverflow), 0u);
    EXPECT_EQ(rtl.read_reg(hr::kCntStreakDropped), 0u);
    lockstep(rtl, golden, 5, 5, "after ERR_CLEAR", big);
    // A soft reset still restores the same: the next frames equal a golden back end built anew.
    const std::vector<uint16_t> cut = scene(6, big);
    rtl.abort_frame(cut, cut.size() / 2);
    GoldenDevice fresh;
    fresh.configure(s);
    lockstep(rtl, fresh, 7, 8, "after the soft reset", big);
}

// Both back ends with the colour mask on, and a watchdog that fails a hang within 1 M cycles
// rather than the default 20 M.
struct MaskRig {
    static RtlDeviceOptions options() {
        RtlDeviceOptions o;
        o.watchdog = 1'000'000;
        return o;
    }
    MaskRig() {
        s.color_mask = true;
        rtl.configure(s);
        golden.configure(s);
    }
    RtlDevice rtl{options()};
    GoldenDevice golden;
    hs::Settings s = settings();
};

// Soak seed 5: CONTROL.MASK_EN cleared while a frame streams in. The mask writer sampled the
// enable with the frame's first pixel, so that frame's mask is written and announced; the next
// frame has none. (RtlDevice wrote "mid-frame" settings before the frame's first pixel, so the
// frame had no mask and software waited for one: a hang in the bench, not the RTL.)
TEST(SystemMidFrameSettings, MaskEnableClearedInMidFrameKeepsThisFramesMask) {
    MaskRig m;
    RtlDevice& rtl = m.rtl;
    GoldenDevice& golden = m.golden;
    hs::Settings& s = m.s;
    lockstep(rtl, golden, 0, 0, "mask on");
    hs::Settings off = s;
    off.color_mask = false;
    rtl.configure_in_mid_frame(off);
    {
        const std::vector<uint16_t> f = scene(1);
        const hs::HardwareFrame g = golden.process(f);
        const hs::HardwareFrame r = rtl.process(f);
        expect_same(g, r, true, g.status, "the frame of the write");
        ASSERT_TRUE(r.mask.has_value());
        EXPECT_TRUE(*r.mask == *g.mask);
    }
    golden.configure(off);
    lockstep(rtl, golden, 2, 3, "mask off");
}

// Soak seeds 2000216 and 2000532: PQ_MIN_DIST written while a frame streams in. The queue
// samples D with its frame's first feature word, lines after the frame's first pixel, and took
// the register as it was then: the write reached the frame it was written in. D now travels
// with the frame's decisions from its first pixel (helios_top's u_feat_decisions), so the
// frame keeps the old D and the next frame has the new one, as for every setting.
TEST(SystemMidFrameSettings, PqMinDistWrittenInMidFrameIsTheNextFrames) {
    RtlDevice rtl(MaskRig::options());
    GoldenDevice golden;
    hs::Settings s = settings(hs::FeatureSource::kPriorityQueue);
    s.pq_min_dist = 2;
    rtl.configure(s);
    golden.configure(s);
    lockstep(rtl, golden, 0, 0, "D = 2");
    hs::Settings next = s;
    next.pq_min_dist = 30;
    rtl.configure_in_mid_frame(next);
    {
        // The write lands once half the frame's pixels are taken: a frame flat in its first 60 %
        // has no feature word before it, so the old queue took the new D.
        std::vector<uint16_t> f = scene(1);
        std::fill(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(f.size() * 6 / 10), 0x8410);
        const hs::HardwareFrame g = golden.process(f);
        const hs::HardwareFrame r = rtl.process(f);
        expect_same(g, r, true, g.status, "the frame of the write keeps D = 2");
        // D matters on this frame: with D = 30 from its start its list would differ.
        GoldenDevice with30;
        with30.configure(next);
        const hs::HardwareFrame g30 = with30.process(f);
        ASSERT_TRUE(g.list.has_value() && g30.list.has_value());
        EXPECT_NE(*g30.list, *g.list);
    }
    golden.configure(next);
    lockstep(rtl, golden, 2, 3, "D = 30");
}

// Soak seed 6: tlast faults in a frame whose color mask is written. The mask writer took its
// line ends from tlast, so an early one moved the rest of the mask and a missing one on the
// last line kept the mask from completing (software waited for MASK_READY for ever); it frames
// the labels by the frame size now, like every raster core, and the mask is the clean frame's.
TEST(SystemMaskFault, TlastFaultsLeaveTheMaskExact) {
    MaskRig m;
    RtlDevice& rtl = m.rtl;
    GoldenDevice& golden = m.golden;
    hs::Settings& s = m.s;
    const size_t w = static_cast<size_t>(s.width), n = w * static_cast<size_t>(s.height);
    for (int k = 0; k < 3; ++k) {
        const std::vector<uint16_t> f = scene(k);
        const hs::HardwareFrame g = golden.process(f);
        // Frame 1: a tlast early in line 3 and none at the end of the last line.
        const hs::HardwareFrame r =
            k == 1 ? rtl.process_with_tlast_faults(f, {3 * w + 7, n - 1}) : rtl.process(f);
        hs::Status st = g.status;
        if (k == 1) {
            const uint8_t flags = fr::kErrEolEarly | fr::kErrEolLate;
            st.harris_frame_err = st.tm_frame_err = st.streak_frame_err = flags;
            st.top_err = static_cast<uint16_t>(hr::ErrTopCamera::put(flags));
        }
        expect_same(g, r, true, st, "frame " + std::to_string(k));
        ASSERT_TRUE(g.mask && r.mask);
        EXPECT_TRUE(*r.mask == *g.mask) << "frame " << k << ": the masks differ";
    }
    EXPECT_EQ(rtl.read_reg(hr::kCntCamErrors), 2u);
}

}  // namespace
