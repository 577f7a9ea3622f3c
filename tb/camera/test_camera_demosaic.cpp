// SPDX-License-Identifier: Apache-2.0
// camera_demosaic RTL against the golden model (docs/camera.md sections 3 and 4): photographs in
// every pattern, random, flat and odd-sized frames, every stall mode, the 8-bit build against
// OpenCV itself, exact cycles, and broken streams.
#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "Vcamera_demosaic.h"
#include "Vcamera_demosaic8.h"
#include "Vcamera_demosaic_17x9.h"
#include "camera_bench.hpp"
#include "camera_scenes.hpp"
#include "helios/formats/framing.hpp"
#include "helios/golden/camera.hpp"
#include "helios/golden/camera_stream.hpp"
#include "helios/tb/clear_race.hpp"
#include "helios/tb/gtest_support.hpp"

namespace {

using namespace helios::tb;
namespace images = helios::camera_scenes;
namespace hg = helios::golden;
namespace hfr = helios::formats::framing;
using P = helios::formats::camera::BayerPattern;
using helios::formats::camera::kAllPatterns;
using helios::formats::camera::pattern_code;

// The demosaicer with its golden stream model beside it: every pushed beat goes to both.
template <class Model>
class DemosaicBench : public StreamBench<Model, hg::DemosaicSettings> {
public:
    using Base = StreamBench<Model, hg::DemosaicSettings>;

    DemosaicBench(int max_w, int max_h, int bits, StallConfig stall = {}, uint64_t x_seed = 1)
        : Base(static_cast<unsigned>(bits), stall, x_seed, apply, "demosaic"),
          model_(max_w, max_h, bits),
          bits_(bits) {
        this->dut().err_clear_i = 0;
    }

    static void apply(Model& d, const hg::DemosaicSettings& s) {
        d.width_i = static_cast<SData>(s.width);
        d.height_i = static_cast<SData>(s.height);
        d.pattern_i = static_cast<CData>(pattern_code(s.pattern));
    }

    // The settings of the next frame, i.e. of the next beat with tuser.
    void add_settings(const hg::DemosaicSettings& s) {
        Base::add_settings(s);
        settings_.push_back(s);
    }
    void push_beat(const Beat& b) {
        if (b.user && users_ >= settings_.size())
            throw std::logic_error("DemosaicBench: a tuser beat without settings");
        if (b.user) ++users_;
        // A beat without tuser ignores the settings; any will do.
        model_.beat(b.data, b.last, b.user,
                    users_ == 0 ? hg::DemosaicSettings{3, 3, P::kRggb} : settings_[users_ - 1]);
        Base::push_beat(b);
    }
    // A well-formed frame of `raw` (its own size) in pattern p.
    void push_frame(const cv::Mat& raw, P p) {
        add_settings({raw.cols, raw.rows, p});
        for (int y = 0; y < raw.rows; ++y)
            for (int x = 0; x < raw.cols; ++x)
                push_beat({images::raw_value(raw, x, y), x == raw.cols - 1, x == 0 && y == 0});
        pixels_ += static_cast<uint64_t>(raw.total());
    }
    // Loads what the model says into the scoreboard (once), then runs.
    bool run(uint64_t max_cycles) {
        if (!armed_)
            for (const hg::CameraBeat& b : model_.expected())
                this->expect({b.data, b.last, b.user});
        armed_ = true;
        return Base::run(max_cycles);
    }
    const hg::DemosaicStreamModel& model() const { return model_; }
    uint64_t pixels() const { return pixels_; }

private:
    hg::DemosaicStreamModel model_;
    int bits_;
    std::vector<hg::DemosaicSettings> settings_;
    size_t users_ = 0;
    uint64_t pixels_ = 0;
    bool armed_ = false;
};

template <class Bench>
void expect_clean_run(Bench& b, uint64_t beats, const StallConfig& stall = {}) {
    ASSERT_TRUE(b.run(cycle_budget(stall, beats))) << "hang: " << b.scoreboard().summary();
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    EXPECT_TRUE(b.settle()) << "output after the last expected word";
    EXPECT_TRUE(b.protocol_ok()) << b.protocol_error();
    EXPECT_EQ(b.dut().frame_err_o, 0);
}

class DemosaicStall : public ::testing::TestWithParam<StallMode> {};

// Real photographs mosaiced into each pattern, at 10 bits, through the sensor-sized build.
TEST_P(DemosaicStall, PhotographsInEveryPatternBitExact) {
    const StallMode mode = GetParam();
    const uint64_t seed = seed_from_env(6100 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    const StallConfig stall = make_stall(mode, seed);
    DemosaicBench<Vcamera_demosaic> b(752, 480, 10, stall, seed);
    for (P p : kAllPatterns) {
        b.push_frame(images::raw10(images::mosaic(images::fruits(), p)), p);
        b.push_frame(images::raw10(images::mosaic(images::aero1_rgb(), p)), p);
    }
    b.push_frame(images::raw10(images::mosaic(images::aero1_rgb(752, 480), P::kGbrg)), P::kGbrg);
    expect_clean_run(b, b.pixels(), stall);
    EXPECT_EQ(b.sink().received(), b.pixels());
}

// Random data, all-0 and all-full-scale frames and odd sizes set at run time on the same build.
TEST_P(DemosaicStall, RandomFlatAndOddSizesBitExact) {
    const StallMode mode = GetParam();
    const uint64_t seed = seed_from_env(6200 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    const StallConfig stall = make_stall(mode, seed);
    DemosaicBench<Vcamera_demosaic> b(752, 480, 10, stall, seed);
    const std::vector<cv::Size> sizes = {{3, 3},   {4, 3},  {3, 4},   {5, 7},   {17, 9},
                                         {61, 23}, {33, 7}, {752, 3}, {3, 480}, {752, 480}};
    int k = 0;
    for (const cv::Size& s : sizes) {
        const P p = kAllPatterns[static_cast<size_t>(k++ % 4)];
        b.push_frame(images::noise(s.width, s.height, 10, seed + static_cast<uint64_t>(k)), p);
        b.push_frame(cv::Mat(s, CV_16UC1, cv::Scalar(0)), p);
        b.push_frame(cv::Mat(s, CV_16UC1, cv::Scalar(1023)), p);
    }
    expect_clean_run(b, b.pixels(), stall);
}

INSTANTIATE_TEST_SUITE_P(Modes, DemosaicStall, ::testing::ValuesIn(all_stall_modes()),
                         gtest::StallModeName{});

class Demosaic8Stall : public ::testing::TestWithParam<StallMode> {};

// The 8-bit build against OpenCV's own output, not only the golden model: every word of
// cv::cvtColor(COLOR_Bayer..2RGB) on the same raw frames, border included.
TEST_P(Demosaic8Stall, EqualsOpenCVEverywhere) {
    const StallMode mode = GetParam();
    const uint64_t seed = seed_from_env(6300 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    const StallConfig stall = make_stall(mode, seed);
    StreamBench<Vcamera_demosaic8, hg::DemosaicSettings> b(
        8, stall, seed, DemosaicBench<Vcamera_demosaic8>::apply, "demosaic8");
    b.dut().err_clear_i = 0;
    std::vector<std::pair<cv::Mat, P>> frames;
    for (P p : kAllPatterns) {
        frames.emplace_back(images::mosaic(images::fruits(), p), p);
        frames.emplace_back(images::mosaic(images::aero1_rgb(), p), p);
        frames.emplace_back(images::noise(37, 11, 8, seed + pattern_code(p)), p);
    }
    uint64_t pixels = 0;
    for (const auto& [raw, p] : frames) {
        b.add_settings({raw.cols, raw.rows, p});
        for (int y = 0; y < raw.rows; ++y)
            for (int x = 0; x < raw.cols; ++x)
                b.push_beat({raw.at<uint8_t>(y, x), x == raw.cols - 1, x == 0 && y == 0});
        const cv::Mat cv_rgb = images::opencv_demosaic(raw, p);
        b.scoreboard().expect_frame(hg::rgb_words(cv_rgb, 8), raw.cols, raw.rows);
        pixels += raw.total();
    }
    expect_clean_run(b, pixels, stall);
    std::cout << "[ opencv ] RTL 8-bit demosaicer: " << b.scoreboard().matched()
              << " pixels equal to cv::cvtColor, 0 differ\n";
}

INSTANTIATE_TEST_SUITE_P(Modes, Demosaic8Stall, ::testing::ValuesIn(all_stall_modes()),
                         gtest::StallModeName{});

class DemosaicSmallBuild : public ::testing::TestWithParam<StallMode> {};

// A build whose maximum is small and odd: a 17-deep line buffer, every size up to it.
TEST_P(DemosaicSmallBuild, EverySizeUpTo17x9BitExact) {
    const StallMode mode = GetParam();
    const uint64_t seed = seed_from_env(6400 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    const StallConfig stall = make_stall(mode, seed);
    DemosaicBench<Vcamera_demosaic_17x9> b(17, 9, 10, stall, seed);
    b.push_frame(images::raw10(images::load_gray("aero1_crop_17x9.png")), P::kRggb);
    int k = 0;
    for (int h = 3; h <= 9; ++h)
        for (int w = 3; w <= 17; w += 2 + (h & 1)) {
            b.push_frame(images::noise(w, h, 10, seed + static_cast<uint64_t>(k)),
                         kAllPatterns[static_cast<size_t>(k % 4)]);
            ++k;
        }
    b.push_frame(cv::Mat(9, 17, CV_16UC1, cv::Scalar(1023)), P::kBggr);
    expect_clean_run(b, b.pixels(), stall);
}

INSTANTIATE_TEST_SUITE_P(Modes, DemosaicSmallBuild, ::testing::ValuesIn(all_stall_modes()),
                         gtest::StallModeName{});

// docs/camera.md section 4.4 and 4.5, with neither side stalling: output pixel o leaves with
// slot o + 2W + 2, five register stages after its slot; a frame takes W*H + 2W + 2 input cycles.
TEST(DemosaicCycles, LatencyAndFramePeriodExact) {
    DemosaicBench<Vcamera_demosaic> b(752, 480, 10);
    const int w = 640, h = 480;
    const cv::Mat raw = images::raw10(images::mosaic(images::aero1_rgb(), P::kRggb));
    for (int i = 0; i < 3; ++i) b.push_frame(raw, P::kRggb);
    expect_clean_run(b, b.pixels());
    const FrameCycles c = b.cycles();
    EXPECT_EQ(c.latency(), 2 * w + 2 + 5);  // 1,287
    const std::vector<uint64_t>& starts = b.source().user_cycles();
    ASSERT_EQ(starts.size(), 3u);
    for (size_t i = 1; i < starts.size(); ++i)
        EXPECT_EQ(starts[i] - starts[i - 1], static_cast<uint64_t>(w * h + 2 * w + 2)) << i;
    // First pixel in to the last frame's last pixel out, inclusive.
    EXPECT_EQ(c.frame_cycles(), 2ull * (w * h + 2 * w + 2) + (w * h + 2 * w + 2) + 5);
    EXPECT_EQ(c.last_in - c.first_in + 1, 2ull * (w * h + 2 * w + 2) + w * h);  // no input bubble
    std::cout << "[ cycles ] 640x480 frames: " << c.to_string() << "\n";
}

class DemosaicBadStream : public ::testing::TestWithParam<StallMode> {};

// Random data with random tuser/tlast, frames of random sizes (some out of range), cut frames;
// then clean frames, which must come through whole. Every word and the flags against the model.
TEST_P(DemosaicBadStream, BrokenFramesAreCutAndTheCoreResynchronises) {
    const StallMode mode = GetParam();
    const uint64_t seed = seed_from_env(6500 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    const StallConfig stall = make_stall(mode, seed);
    DemosaicBench<Vcamera_demosaic_17x9> b(17, 9, 10, stall, seed);
    std::mt19937_64 rng(seed);
    uint64_t beats = 0;
    for (int f = 0; f < 300; ++f) {
        const int w = 1 + static_cast<int>(rng() % 19), h = 1 + static_cast<int>(rng() % 11);
        b.add_settings({w, h, kAllPatterns[rng() % 4]});
        // Out-of-range sizes run as the build's 17x9.
        const int ww = (w < 3 || w > 17) ? 17 : w, hh = (h < 3 || h > 9) ? 9 : h;
        const int n = ww * hh;
        // Each break in turn, at a random beat: tlast missing at a line end, tlast inside a
        // line, tuser inside the frame, the frame simply stopping; every fifth frame is whole.
        const int how = f % 5;
        int broken = static_cast<int>(rng() % static_cast<uint64_t>(n));
        if (how == 0) broken = broken / ww * ww + ww - 1;
        if (how == 1 && broken % ww == ww - 1) --broken;
        for (int i = 0; i < n; ++i) {
            Beat bt{rng() & 1023, (i % ww) == ww - 1, i == 0};
            if (i == broken && how <= 1) bt.last = !bt.last;
            if (i == broken && how == 2 && i > 0) {
                bt.user = true;  // this beat starts another frame
                b.add_settings({ww, hh, P::kRggb});
            }
            b.push_beat(bt);
            ++beats;
            if (i == broken && how == 3) break;  // the next frame's tuser cuts it
        }
        // After a whole frame these beats find no frame open.
        if (how == 4 || rng() % 4 == 0)
            for (int i = 0; i < 7; ++i, ++beats)
                b.push_beat({rng() & 1023, (rng() & 3) == 0, false});
    }
    for (int k = 0; k < 3; ++k) {
        b.push_frame(images::noise(17, 9, 10, seed + 100 + static_cast<uint64_t>(k)), P::kGrbg);
        beats += 17 * 9;
    }
    ASSERT_TRUE(b.run(cycle_budget(stall, beats))) << "hang: " << b.scoreboard().summary();
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    EXPECT_TRUE(b.settle());
    EXPECT_TRUE(b.protocol_ok()) << b.protocol_error();
    EXPECT_EQ(b.dut().frame_err_o, b.model().frame_err());
    // Every flag occurred, so each rule was exercised.
    EXPECT_EQ(b.model().frame_err(), 0x1Fu);
}

INSTANTIATE_TEST_SUITE_P(Modes, DemosaicBadStream, ::testing::ValuesIn(all_stall_modes()),
                         gtest::StallModeName{});

// Each flag of section 4.1 on its own, and err_clear_i.
TEST(DemosaicErrors, EachFlagAndClear) {
    const cv::Mat raw = images::noise(17, 9, 10, 77);
    struct Case {
        const char* name;
        unsigned flag;
    };
    for (const Case c : {Case{"sof early", hfr::kErrSofEarly}, Case{"eol early", hfr::kErrEolEarly},
                         Case{"eol late", hfr::kErrEolLate}, Case{"sof late", hfr::kErrSofLate},
                         Case{"size", hfr::kErrSize}}) {
        SCOPED_TRACE(c.name);
        DemosaicBench<Vcamera_demosaic_17x9> b(17, 9, 10);
        if (c.flag == hfr::kErrSofLate) b.push_beat({1, false, false});
        if (c.flag == hfr::kErrSofEarly) {
            b.add_settings({17, 9, P::kRggb});
            b.push_beat({5, false, true});
            b.push_beat({6, false, false});
        }
        b.add_settings(c.flag == hfr::kErrSize ? hg::DemosaicSettings{18, 9, P::kRggb}
                                               : hg::DemosaicSettings{17, 9, P::kRggb});
        for (int i = 0; i < 17 * 9; ++i) {
            bool last = (i % 17) == 16;
            if (c.flag == hfr::kErrEolEarly && i == 60) last = true;
            if (c.flag == hfr::kErrEolLate && i == 67) last = false;
            b.push_beat({images::raw_value(raw, i % 17, i / 17), last, i == 0});
        }
        ASSERT_TRUE(b.run(cycle_budget({}, 400))) << b.scoreboard().summary();
        HELIOS_EXPECT_SCOREBOARD(b.scoreboard());
        EXPECT_EQ(b.dut().frame_err_o, c.flag);
        EXPECT_EQ(b.model().frame_err(), c.flag);
        pulse_err_clear(b.sim());
        EXPECT_EQ(b.dut().frame_err_o, 0);
    }
}

// A clear at the edge that raises a flag leaves it set (docs/framing.md section 2): a short line,
// cleared exactly when its error is raised.
TEST(DemosaicErrors, ClearInTheCycleOfANewErrorKeepsTheNewOne) {
    const cv::Mat raw = images::noise(17, 9, 10, 77);
    using B = DemosaicBench<Vcamera_demosaic_17x9>;
    const auto race = clear_on_the_raising_edge(
        [&] {
            auto b = std::make_unique<B>(17, 9, 10);
            b->add_settings({17, 9, P::kRggb});
            for (int i = 0; i < 17 * 9; ++i)
                b->push_beat(
                    {images::raw_value(raw, i % 17, i / 17), (i % 17) == 16 || i == 60, i == 0});
            return b;
        },
        [](B& b) { return uint64_t{b.dut().frame_err_o}; }, 10000);
    ASSERT_TRUE(race.has_value());
    EXPECT_EQ(race->raised, hfr::kErrEolEarly);
    EXPECT_EQ(race->after_clear, race->raised) << "edge " << race->edge;
}

// Different random power-up states give the same, correct output: reset covers the control.
TEST(DemosaicReset, RandomInitialStateIrrelevant) {
    const cv::Mat raw = images::raw10(images::mosaic(images::fruits(), P::kBggr));
    for (uint64_t x_seed : {11u, 12345u, 987654321u}) {
        HELIOS_SCOPED_SEED_ONLY(x_seed);
        DemosaicBench<Vcamera_demosaic> b(752, 480, 10, {}, x_seed);
        b.push_frame(raw, P::kBggr);
        expect_clean_run(b, b.pixels());
    }
}

}  // namespace
