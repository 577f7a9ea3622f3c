// SPDX-License-Identifier: Apache-2.0
// The streak golden model against hand-worked rows, mask reconstruction, and the framing rules;
// the whole-frame and the beat-level model against each other on every color test input.
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "color_scenes.hpp"
#include "helios/formats/framing.hpp"
#include "helios/golden/hsv.hpp"
#include "helios/golden/hsv_threshold.hpp"
#include "helios/golden/streak.hpp"

namespace {

namespace fr = helios::formats::framing;

using helios::golden::Streak;
using helios::golden::StreakFinderModel;
using helios::golden::StreakOut;

TEST(GoldenStreak, HandWorkedRow) {
    // Color 0: 1 1 0 1 0 0 1 1 ; color 1: 0 1 1 1 1 1 1 1
    const std::vector<uint8_t> row{1, 3, 2, 3, 2, 2, 3, 3};
    const std::vector<Streak> s = helios::golden::find_streaks(row, 8, 1, 2);
    const std::vector<Streak> want{{0, 0, 0, 1}, {0, 0, 3, 3}, {0, 0, 6, 7}, {1, 0, 1, 7}};
    EXPECT_EQ(s, want);
}

TEST(GoldenStreak, OrderIsByEndingPixelThenColor) {
    // Color 1's run ends at the zero at x=2, color 0's at the zero at x=3.
    const std::vector<uint8_t> row{3, 3, 1, 0, 0};
    const std::vector<Streak> want{{1, 0, 0, 1}, {0, 0, 0, 2}};
    EXPECT_EQ(helios::golden::find_streaks(row, 5, 1, 2), want);
}

TEST(GoldenStreak, WordLayout) {
    EXPECT_EQ(helios::formats::color::pack_streak({5, 300, 513, 1023}),
              (5u << 29) | (300u << 20) | (513u << 10) | 1023u);
    EXPECT_EQ(helios::formats::color::frame_end(12345, true), 0x80000000u | 12345u);
}

TEST(GoldenStreak, StreaksRebuildTheMask) {
    std::mt19937_64 rng(7);
    const int w = 37, h = 11, colors = 8;
    std::vector<uint8_t> labels(static_cast<size_t>(w * h));
    for (auto& l : labels) l = static_cast<uint8_t>(rng() & rng());
    std::vector<uint8_t> rebuilt(labels.size(), 0);
    for (const Streak& s : helios::golden::find_streaks(labels, w, h, colors)) {
        ASSERT_LE(s.x_start, s.x_end);
        for (int x = s.x_start; x <= s.x_end; ++x) {
            uint8_t& p = rebuilt[static_cast<size_t>(s.y * w + x)];
            ASSERT_FALSE((p >> s.color) & 1) << "overlapping streaks";
            p = static_cast<uint8_t>(p | (1u << s.color));
        }
        // Maximal: the pixels either side are not of the color.
        if (s.x_start > 0) {
            EXPECT_FALSE((labels[static_cast<size_t>(s.y * w + s.x_start - 1)] >> s.color) & 1);
        }
        if (s.x_end < w - 1) {
            EXPECT_FALSE((labels[static_cast<size_t>(s.y * w + s.x_end + 1)] >> s.color) & 1);
        }
    }
    EXPECT_EQ(rebuilt, labels);
}

std::vector<StreakOut> run_frame(StreakFinderModel& m, const std::vector<uint8_t>& labels, int w,
                                 int h) {
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            m.beat(labels[static_cast<size_t>(y * w + x)], x == w - 1, x == 0 && y == 0, w, h);
    return m.out();
}

TEST(GoldenStreak, StreamModelOfACleanFrame) {
    std::mt19937_64 rng(3);
    const int w = 20, h = 6;
    std::vector<uint8_t> labels(static_cast<size_t>(w * h));
    for (auto& l : labels) l = static_cast<uint8_t>(rng() & 3);
    StreakFinderModel m(2, 640, 480);
    const std::vector<StreakOut> out = run_frame(m, labels, w, h);
    const std::vector<Streak> s = helios::golden::find_streaks(labels, w, h, 2);
    ASSERT_EQ(out.size(), s.size() + 1);
    for (size_t i = 0; i < s.size(); ++i)
        EXPECT_EQ(out[i], (StreakOut{helios::formats::color::pack_streak(s[i]), false, i == 0}));
    EXPECT_EQ(out.back(), (StreakOut{static_cast<uint32_t>(s.size()), true, false}));
    EXPECT_EQ(m.frame_err(), 0u);
    EXPECT_FALSE(m.in_frame());
}

// A label frame and what it is: the inputs of the color tests (tb/color and this directory).
struct NamedLabels {
    std::string name;
    std::vector<uint8_t> labels;
    int width = 0, height = 0, colors = 0;
};

NamedLabels thresholded(const std::string& name, const helios::color_scenes::Rgb565Frame& f,
                        const std::vector<helios::golden::HsvBounds>& bounds) {
    const cv::Mat hsv = helios::golden::rgb565_to_hsv(f.pixels, f.width, f.height);
    return {name, helios::golden::hsv_labels(hsv, bounds), f.width, f.height,
            static_cast<int>(bounds.size())};
}

// Every frame the color tests feed to streak_finder or color_path, with the seeds they use
// by default (HELIOS_SEED changes theirs, not these).
std::vector<NamedLabels> color_test_frames() {
    namespace cs = helios::color_scenes;
    const std::string v = HELIOS_VECTORS_DIR;
    std::vector<NamedLabels> out;
    // color_path: RGB565 frames through the golden HSV converter and threshold, 2 colors.
    for (const auto& [bname, bounds] :
         {std::pair{std::string("thesis bounds"), cs::thesis_bounds()},
          std::pair{std::string("photo bounds"), cs::photo_bounds()}}) {
        out.push_back(thresholded("every color, " + bname, cs::every_color(), bounds));
        for (const char* photo : {"fruits_160x120.png", "aero1_640x480.png", "aero3_640x480.png"})
            out.push_back(
                thresholded(std::string(photo) + ", " + bname, cs::photograph(v, photo), bounds));
    }
    for (uint64_t seed = 1100; seed < 1105; ++seed)
        out.push_back(thresholded("two-dot target, seed " + std::to_string(seed),
                                  cs::two_dot_target(640, 480, seed).frame, cs::thesis_bounds()));
    for (int i = 0; i < 3; ++i)
        out.push_back(thresholded("red/cyan stripes " + std::to_string(128 + i) + "x24",
                                  cs::red_cyan_stripes(128 + i, 24), cs::thesis_bounds()));
    cs::Rgb565Frame one_red{std::vector<uint16_t>(64 * 4, 0x8410), 64, 4};
    one_red.pixels[0] = 0xF800;
    out.push_back(thresholded("one red pixel 64x4", one_red, cs::thesis_bounds()));
    // streak_finder: label masks, 8 colors.
    auto mask = [&out](std::string name, const cs::LabelFrame& f) {
        out.push_back({std::move(name), f.labels, f.width, f.height, 8});
    };
    for (uint64_t seed = 900; seed < 905; ++seed) {
        const std::string s = ", seed " + std::to_string(seed);
        mask("blobs 640x480" + s, cs::blob_labels(640, 480, 8, seed));
        mask("blobs 97x31" + s, cs::blob_labels(97, 31, 8, seed + 1));
        mask("blobs 33x7" + s, cs::blob_labels(33, 7, 8, seed + 2));
    }
    mask("2x1", cs::LabelFrame{{0xff, 0x0f}, 2, 1});
    mask("blobs 200x50, seed 6", cs::blob_labels(200, 50, 8, 6));
    mask("blobs 640x480, seed 3", cs::blob_labels(640, 480, 8, 3));
    for (int i = 0; i < 3; ++i)
        mask("checkerboard " + std::to_string(64 + i) + "x16", cs::checker_labels(64 + i, 16, 8));
    mask("checkerboard 64x32", cs::checker_labels(64, 32, 8));
    mask("checkerboard 40x8", cs::checker_labels(40, 8, 8));
    cs::LabelFrame threes{std::vector<uint8_t>(40), 10, 4}, empty{std::vector<uint8_t>(40), 10, 4};
    for (int i = 0; i < 40; ++i) threes.labels[static_cast<size_t>(i)] = ((i / 3) & 1) ? 0x21 : 0;
    mask("runs of three 10x4", threes);
    mask("empty 10x4", empty);
    cs::LabelFrame one{std::vector<uint8_t>(16), 8, 2};
    one.labels[0] = 1;
    mask("one pixel 8x2", one);
    return out;
}

// The beat-level model fed the frames back to back must give, frame by frame, the
// whole-frame model's records, then an end word with their count, tuser on the first word.
TEST(GoldenStreak, BeatModelEqualsWholeFrameModelOnEveryColorTestFrame) {
    const std::vector<NamedLabels> frames = color_test_frames();
    StreakFinderModel two(2, 640, 480), eight(8, 640, 480);
    size_t records = 0, nonempty = 0;
    for (const NamedLabels& f : frames) {
        SCOPED_TRACE(f.name);
        StreakFinderModel& m = f.colors == 2 ? two : eight;
        const size_t before = m.out().size();
        run_frame(m, f.labels, f.width, f.height);
        const std::vector<StreakOut> got(m.out().begin() + static_cast<long>(before),
                                         m.out().end());
        const std::vector<Streak> s =
            helios::golden::find_streaks(f.labels, f.width, f.height, f.colors);
        std::vector<StreakOut> want;
        for (const Streak& r : s)
            want.push_back({helios::formats::color::pack_streak(r), false, want.empty()});
        want.push_back({helios::formats::color::frame_end(s.size(), false), true, want.empty()});
        ASSERT_EQ(got.size(), want.size());
        for (size_t i = 0; i < want.size(); ++i) ASSERT_EQ(got[i], want[i]) << "word " << i;
        EXPECT_EQ(m.frame_err(), 0u);
        EXPECT_FALSE(m.in_frame());
        records += s.size();
        nonempty += !s.empty();
    }
    // Every input has records but the empty mask and the two aerial photographs under both
    // settings: they are gray, saturation 0, so no pixel has a label.
    EXPECT_EQ(frames.size(), 43u);
    EXPECT_EQ(nonempty, frames.size() - 5);
    std::printf("[ streaks  ] %zu frames, %zu records: beat model = whole-frame model\n",
                frames.size(), records);
    RecordProperty("records", std::to_string(records));
}

TEST(GoldenStreak, EmptyFrameIsOneEndWordWithUser) {
    StreakFinderModel m(2, 640, 480);
    run_frame(m, std::vector<uint8_t>(10, 0), 5, 2);
    ASSERT_EQ(m.out().size(), 1u);
    EXPECT_EQ(m.out()[0], (StreakOut{0, true, true}));
}

TEST(GoldenStreak, CutFrameClosesRunsAndEnds) {
    StreakFinderModel m(1, 640, 480);
    m.beat(0, false, true, 8, 4);   // (0,0)
    m.beat(1, false, false, 8, 4);  // (1,0) opens a run
    m.beat(1, false, false, 8, 4);  // (2,0)
    m.beat(1, false, true, 8, 4);   // tuser: cut; this is (0,0) of the next frame
    const std::vector<StreakOut> want{
        {helios::formats::color::pack_streak({0, 0, 1, 2}), false, true},
        {helios::formats::color::frame_end(1, false), true, false}};
    EXPECT_EQ(m.out(), want);
    EXPECT_EQ(m.frame_err(), fr::kErrSofEarly);
    EXPECT_TRUE(m.in_frame());
}

TEST(GoldenStreak, ErrorsOutsideFrameTlastAndSize) {
    StreakFinderModel m(1, 16, 8);
    m.beat(1, false, false, 8, 4);  // outside a frame: ignored
    EXPECT_EQ(m.frame_err(), fr::kErrSofLate);
    EXPECT_TRUE(m.out().empty());
    m.beat(1, true, true, 8, 4);  // tlast on x = 0 of a width-8 frame
    EXPECT_EQ(m.frame_err(), fr::kErrSofLate | fr::kErrEolEarly);
    StreakFinderModel big(1, 16, 8);
    big.beat(0, false, true, 17, 4);  // too wide: uses 16 x 8
    EXPECT_EQ(big.frame_err(), fr::kErrSize);
    for (int i = 1; i < 16 * 8; ++i) big.beat(0, (i % 16) == 15, false, 0, 0);
    ASSERT_EQ(big.out().size(), 1u);
    EXPECT_TRUE(big.out()[0].last);
}

}  // namespace
