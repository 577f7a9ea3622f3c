// SPDX-License-Identifier: Apache-2.0
// The stream models against hand-worked streams: the demosaicer's framing (docs/camera.md 4.1)
// and the sensor interface's delivery rule and counts (section 2).
#include <gtest/gtest.h>

#include <cstdint>
#include <ostream>
#include <random>
#include <vector>

#include "camera_scenes.hpp"
#include "helios/formats/framing.hpp"
#include "helios/golden/camera.hpp"
#include "helios/golden/camera_stream.hpp"

namespace helios::golden {
// Readable failures: "{0x1a2b last user}" instead of the struct's bytes.
void PrintTo(const CameraBeat& b, std::ostream* os) {
    *os << "{0x" << std::hex << b.data << std::dec << (b.last ? " last" : "")
        << (b.user ? " user" : "") << "}";
}
}  // namespace helios::golden

namespace {

namespace hg = helios::golden;
using helios::camera_scenes::noise;
namespace hfr = helios::formats::framing;
using P = helios::formats::camera::BayerPattern;

cv::Mat noise10(int w, int h, uint64_t seed) {
    return noise(w, h, 10, seed);
}

std::vector<hg::CameraBeat> frame_beats(const cv::Mat& rgb, int bits) {
    const std::vector<uint64_t> words = hg::rgb_words(rgb, bits);
    std::vector<hg::CameraBeat> out;
    for (size_t i = 0; i < words.size(); ++i)
        out.push_back({words[i], static_cast<int>(i % rgb.cols) == rgb.cols - 1, i == 0});
    return out;
}

// Feeds a raw frame; `stop` beats of it (all by default), `bad_last` puts tlast on a wrong beat.
void feed(hg::DemosaicStreamModel& m, const cv::Mat& raw, const hg::DemosaicSettings& s,
          int stop = -1, int bad_last = -1) {
    const int n = stop < 0 ? raw.cols * raw.rows : stop;
    for (int i = 0; i < n; ++i) {
        const int x = i % raw.cols, y = i / raw.cols;
        const bool last = (x == raw.cols - 1) != (i == bad_last);
        m.beat(raw.at<uint16_t>(y, x), last, i == 0, s);
    }
}

TEST(CameraStreamGolden, CleanFramesAreTheDemosaicedFrames) {
    hg::DemosaicStreamModel m(64, 32, 10);
    std::vector<hg::CameraBeat> want;
    const std::vector<std::pair<hg::DemosaicSettings, uint64_t>> frames = {{{17, 9, P::kRggb}, 1},
                                                                           {{3, 3, P::kBggr}, 2},
                                                                           {{64, 32, P::kGbrg}, 3},
                                                                           {{5, 30, P::kGrbg}, 4}};
    for (const auto& [s, seed] : frames) {
        const cv::Mat raw = noise10(s.width, s.height, seed);
        feed(m, raw, s);
        const std::vector<hg::CameraBeat> f = frame_beats(hg::bayer_demosaic(raw, s.pattern), 10);
        want.insert(want.end(), f.begin(), f.end());
    }
    EXPECT_EQ(m.out(), want);
    EXPECT_EQ(m.expected(), want);
    EXPECT_EQ(m.frame_err(), 0u);
}

// Section 4.1: a frame cut after k pixels sends the first k - 2W - 2 outputs, and they are those
// of the whole frame: no output depends on a pixel after its slot.
TEST(CameraStreamGolden, CutFrameSendsThePrefixOfItsOutput) {
    const int w = 11, h = 7;
    const cv::Mat raw = noise10(w, h, 9);
    const std::vector<hg::CameraBeat> whole = frame_beats(hg::bayer_demosaic(raw, P::kGrbg), 10);
    for (int k : {0, 1, 2 * w + 2, 2 * w + 3, 3 * w, w * h - 1}) {
        hg::DemosaicStreamModel m(w, h, 10);
        feed(m, raw, {w, h, P::kGrbg}, k);
        const int n = hg::DemosaicStreamModel::cut_outputs(k, w);
        EXPECT_EQ(n, std::max(0, k - 2 * w - 2));
        const std::vector<hg::CameraBeat> prefix(whole.begin(), whole.begin() + n);
        EXPECT_EQ(m.expected(), prefix) << "open frame, k = " << k;
        // The same k pixels, then a new frame: the cut frame's prefix, then the new frame whole.
        const cv::Mat next = noise10(3, 4, 10);
        feed(m, next, {3, 4, P::kRggb});
        std::vector<hg::CameraBeat> want = prefix;
        const std::vector<hg::CameraBeat> f = frame_beats(hg::bayer_demosaic(next, P::kRggb), 10);
        want.insert(want.end(), f.begin(), f.end());
        EXPECT_EQ(m.out(), want) << "k = " << k;
        EXPECT_EQ(m.frame_err(), k > 0 ? hfr::kErrSofEarly : 0u) << "k = " << k;
    }
}

TEST(CameraStreamGolden, MisplacedTlastCutsAndDropsUntilTuser) {
    const int w = 9, h = 8;
    const cv::Mat raw = noise10(w, h, 5);
    const std::vector<hg::CameraBeat> whole = frame_beats(hg::bayer_demosaic(raw, P::kRggb), 10);
    // tlast on pixel 40 (x = 4): pixels 0..39 are the frame, 40.. are dropped without a flag.
    hg::DemosaicStreamModel early(w, h, 10);
    feed(early, raw, {w, h, P::kRggb}, -1, 40);
    EXPECT_EQ(early.frame_err(), hfr::kErrEolEarly);
    EXPECT_EQ(early.out(), std::vector<hg::CameraBeat>(whole.begin(), whole.begin() + 40 - 20));
    // No tlast on pixel 26 (x = 8).
    hg::DemosaicStreamModel late(w, h, 10);
    feed(late, raw, {w, h, P::kRggb}, -1, 26);
    EXPECT_EQ(late.frame_err(), hfr::kErrEolLate);
    EXPECT_EQ(late.out(), std::vector<hg::CameraBeat>(whole.begin(), whole.begin() + 26 - 20));
    // Beats with no frame open; a bad size falls back to the maximum.
    hg::DemosaicStreamModel idle(w, h, 10);
    idle.beat(1, false, false, {w, h, P::kRggb});
    EXPECT_EQ(idle.frame_err(), hfr::kErrSofLate);
    idle.clear_errors();
    feed(idle, raw, {2, 100, P::kRggb});
    EXPECT_EQ(idle.frame_err(), hfr::kErrSize);
    EXPECT_EQ(idle.out(), whole);
}

// Sensor samples for a frame whose lines are given pixel by pixel (so a fault is a line of the
// wrong length or a missing FRAME_VALID), with the datasheet's blanking shape in small numbers:
// P1 before the first line, Q between lines, P2 after the last, then `vblank` samples.
struct Shape {
    int p1 = 3, q = 4, p2 = 2, vblank = 6;
};
void add_frame(std::vector<hg::SensorSample>& s, const std::vector<std::vector<uint16_t>>& lines,
               bool fv = true, Shape sh = {}) {
    for (int i = 0; i < sh.p1; ++i) s.push_back({fv, false, 0x3AA});
    for (size_t l = 0; l < lines.size(); ++l) {
        for (uint16_t d : lines[l]) s.push_back({fv, true, d});
        for (int i = 0; i < (l + 1 < lines.size() ? sh.q : sh.p2); ++i)
            s.push_back({fv, false, 0x155});
    }
    for (int i = 0; i < sh.vblank; ++i) s.push_back({false, false, 0x2DB});
}

std::vector<std::vector<uint16_t>> lines_of(int w, int h, uint16_t base) {
    std::vector<std::vector<uint16_t>> lines;
    for (int y = 0; y < h; ++y) {
        lines.emplace_back();
        for (int x = 0; x < w; ++x)
            lines.back().push_back(static_cast<uint16_t>(base + 16 * y + x));
    }
    return lines;
}

// The first n pixels of `lines` as beats of a W = 4 frame.
std::vector<hg::CameraBeat> beats_of(const std::vector<std::vector<uint16_t>>& lines, size_t n) {
    std::vector<hg::CameraBeat> out;
    for (size_t y = 0; y < lines.size(); ++y)
        for (size_t x = 0; x < lines[y].size(); ++x)
            if (out.size() < n) out.push_back({lines[y][x], x == 3, x == 0 && y == 0});
    return out;
}

std::vector<std::vector<uint16_t>> with_short_line(std::vector<std::vector<uint16_t>> l) {
    l[1].pop_back();
    return l;
}

hg::SensorIfModel run(const std::vector<hg::SensorSample>& s, int w = 4, int h = 3) {
    hg::SensorIfModel m(16, 8, 10);
    m.sample({false, false, 0}, w, h);  // leaves the wait after reset
    for (const hg::SensorSample& x : s) m.sample(x, w, h);
    return m;
}

TEST(CameraSensorGolden, CleanFramesAreDeliveredWhole) {
    std::vector<hg::SensorSample> s;
    add_frame(s, lines_of(4, 3, 100));
    add_frame(s, lines_of(4, 3, 200));
    const hg::SensorIfModel m = run(s);
    std::vector<hg::CameraBeat> want = beats_of(lines_of(4, 3, 100), 12);
    const std::vector<hg::CameraBeat> b = beats_of(lines_of(4, 3, 200), 12);
    want.insert(want.end(), b.begin(), b.end());
    EXPECT_EQ(m.out(), want);
    EXPECT_EQ(m.frames(), 2u);
    EXPECT_EQ(m.frame_err(), 0u);
    EXPECT_EQ(m.bad_frames(), 0u);
    EXPECT_EQ(m.bad_lines(), 0u);
    EXPECT_EQ(m.size_w(), 4);
    EXPECT_EQ(m.size_h(), 3);
}

// Each fault of section 2.2 on its own, followed by a clean frame that must come through whole.
TEST(CameraSensorGolden, EachFaultCutsItsFrameOnly) {
    struct Case {
        const char* name;
        std::vector<std::vector<uint16_t>> lines;
        bool fv;
        size_t delivered;  // beats of the faulty frame that reach m_axis
        unsigned err;
        uint32_t bad_frames, bad_lines;
        int size_w, size_h;
    };
    auto with = [](std::vector<std::vector<uint16_t>> l, auto edit) {
        edit(l);
        return l;
    };
    const std::vector<Case> cases = {
        // Line 1 has 3 pixels: its first three went out before the short line ended.
        {"short line", with_short_line(lines_of(4, 3, 100)), true, 7, hfr::kErrEolEarly, 1, 1, 4,
         3},
        // Line 1 has 5 pixels: its kept 4th pixel is dropped at the 5th.
        {"long line", with(lines_of(4, 3, 100), [](auto& l) { l[1].push_back(9); }), true, 7,
         hfr::kErrEolLate, 1, 1, 4, 3},
        // FRAME_VALID never rises: every line is outside a frame.
        {"missing FRAME_VALID", lines_of(4, 3, 100), false, 0, hfr::kErrSofLate, 0, 3, 0, 0},
        // FRAME_VALID falls after two lines: both went out whole, the frame never completes.
        {"cut short", with(lines_of(4, 3, 100), [](auto& l) { l.pop_back(); }), true, 8,
         hfr::kErrSofEarly, 1, 0, 4, 2},
        // A fourth line: the frame's last pixel, kept until FRAME_VALID fell, is dropped.
        {"too tall",
         with(lines_of(4, 3, 100),
              [](auto& l) {
                  l.push_back({1, 2, 3, 4});
              }),
         true, 11, hfr::kErrSofLate, 1, 1, 4, 4},
    };
    for (const Case& c : cases) {
        std::vector<hg::SensorSample> s;
        add_frame(s, c.lines, c.fv);
        add_frame(s, lines_of(4, 3, 300));
        const hg::SensorIfModel m = run(s);
        std::vector<hg::CameraBeat> want = beats_of(c.lines, c.delivered);
        const std::vector<hg::CameraBeat> good = beats_of(lines_of(4, 3, 300), 12);
        want.insert(want.end(), good.begin(), good.end());
        EXPECT_EQ(m.out(), want) << c.name;
        EXPECT_EQ(m.frame_err(), c.err) << c.name;
        EXPECT_EQ(m.frames(), 1u) << c.name;
        EXPECT_EQ(m.bad_frames(), c.bad_frames) << c.name;
        EXPECT_EQ(m.bad_lines(), c.bad_lines) << c.name;
        // The clean frame is the last that ended; the faulty one is checked by its own run.
        EXPECT_EQ(m.size_w(), 4) << c.name;
        std::vector<hg::SensorSample> only;
        add_frame(only, c.lines, c.fv);
        const hg::SensorIfModel alone = run(only);
        EXPECT_EQ(alone.size_w(), c.size_w) << c.name;
        EXPECT_EQ(alone.size_h(), c.size_h) << c.name;
    }
}

TEST(CameraSensorGolden, WaitsForFrameValidLowAfterReset) {
    hg::SensorIfModel m(16, 8, 10);
    std::vector<hg::SensorSample> s;
    add_frame(s, lines_of(4, 3, 100));
    // Reset in the middle of a frame: its rest is ignored, flags and counts stay 0.
    for (size_t i = 10; i < s.size(); ++i) m.sample(s[i], 4, 3);
    EXPECT_TRUE(m.out().empty());
    EXPECT_EQ(m.frame_err(), 0u);
    EXPECT_EQ(m.bad_lines(), 0u);
    for (const hg::SensorSample& x : s) m.sample(x, 4, 3);
    EXPECT_EQ(m.out(), beats_of(lines_of(4, 3, 100), 12));
}

// docs/camera.md section 2: the bad-frame and bad-line counts stop at 65,535. Each of these
// frames has one short line, so both counts go one past the limit, then three more.
TEST(CameraSensorGolden, BadFrameAndLineCountsSaturate) {
    std::vector<hg::SensorSample> one;
    add_frame(one, with_short_line(lines_of(4, 3, 100)));
    hg::SensorIfModel m(16, 8, 10);
    m.sample({false, false, 0}, 4, 3);
    for (int i = 0; i < 65'539; ++i) {
        for (const hg::SensorSample& x : one) m.sample(x, 4, 3);
        if (i == 65'533) {
            ASSERT_EQ(m.bad_frames(), 65'534u) << "one below the limit";
            ASSERT_EQ(m.bad_lines(), 65'534u);
        }
    }
    EXPECT_EQ(m.bad_frames(), 65'535u);
    EXPECT_EQ(m.bad_lines(), 65'535u);
    EXPECT_EQ(m.frames(), 0u);
}

TEST(CameraSensorGolden, BadSizeUsesTheMaximumAndEightBitsDropTheLowBits) {
    hg::SensorIfModel m(4, 3, 8);
    std::vector<hg::SensorSample> s;
    add_frame(s, lines_of(4, 3, 0x3C0));
    m.sample({false, false, 0}, 0, 0);
    for (const hg::SensorSample& x : s) m.sample(x, 0, 99);
    EXPECT_EQ(m.frame_err(), hfr::kErrSize);
    EXPECT_EQ(m.frames(), 1u);
    ASSERT_EQ(m.out().size(), 12u);
    EXPECT_EQ(m.out()[0].data, 0x3C0u >> 2);
    EXPECT_EQ(m.out()[5].data, (0x3C0u + 16 + 1) >> 2);
    EXPECT_EQ(m.frame_w(), 4);
    EXPECT_EQ(m.frame_h(), 3);
}

}  // namespace
