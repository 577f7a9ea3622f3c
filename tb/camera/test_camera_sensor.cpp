// SPDX-License-Identifier: Apache-2.0
// camera_sensor_if RTL against the golden model (docs/camera.md section 2), driven by the MT9V022
// model: the datasheet's timing and blanking, each fault, random faults in every stall mode,
// overflow, reset in mid-frame and the clear.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <random>
#include <vector>

#include "Vcamera_sensor_if.h"
#include "Vcamera_sensor_if_small.h"
#include "camera_bench.hpp"
#include "camera_scenes.hpp"
#include "helios/formats/framing.hpp"
#include "helios/golden/camera.hpp"
#include "helios/golden/camera_stream.hpp"
#include "helios/tb/clear_race.hpp"
#include "helios/tb/gtest_support.hpp"
#include "sensor_model.hpp"

namespace {

using namespace helios::tb;
namespace hg = helios::golden;
namespace hfr = helios::formats::framing;
namespace images = helios::camera_scenes;
using P = helios::formats::camera::BayerPattern;

struct Size {
    int width = 0;
    int height = 0;
};

template <class Model>
void apply_size(Model& d, const Size& s) {
    d.width_i = static_cast<SData>(s.width);
    d.height_i = static_cast<SData>(s.height);
    d.err_clear_i = 0;
}

template <class Model>
using Bench = SensorBench<Model, Size>;

// The golden model over every sample the bench queued; its output goes into the scoreboard.
template <class Model>
hg::SensorIfModel predict(Bench<Model>& b, int max_w, int max_h, bool load = true) {
    hg::SensorIfModel m(max_w, max_h, 10);
    for (const auto& d : b.queued()) m.sample(d.sample, d.settings.width, d.settings.height);
    if (load)
        for (const hg::CameraBeat& beat : m.out()) b.expect({beat.data, beat.last, beat.user});
    return m;
}

template <class Model>
void expect_status(Model& d, const hg::SensorIfModel& m) {
    EXPECT_EQ(d.frame_err_o, m.frame_err());
    EXPECT_EQ(d.frames_o, m.frames());
    EXPECT_EQ(d.bad_frames_o, m.bad_frames());
    EXPECT_EQ(d.bad_lines_o, m.bad_lines());
    EXPECT_EQ(d.size_w_o, m.size_w());
    EXPECT_EQ(d.size_h_o, m.size_h());
    EXPECT_EQ(d.frame_w_o, m.frame_w());
    EXPECT_EQ(d.frame_h_o, m.frame_h());
    EXPECT_EQ(d.overflow_o, 0);
}

// The datasheet's default timing at the full 752x480 window: the model's frame is the
// datasheet's figures, and the core delivers both frames whole at one per frame time.
TEST(SensorDatasheet, FullFramesAtDefaultTimingExact) {
    const SensorTiming t;  // R0x05 = 94, R0x06 = 45
    const cv::Mat photo = images::raw10(images::mosaic(images::aero1_rgb(752, 480), P::kRggb));
    const std::vector<hg::SensorSample> f0 = sensor_samples({photo}, t, 1);
    // Datasheet Table 4: F = 444,154 pixel clocks, FRAME_VALID high 406,080, P1 = 71, P2 = 23.
    EXPECT_EQ(t.frame_time(752, 480), 444154);
    ASSERT_EQ(f0.size(), 444154u);
    size_t fv_high = 0, first_lv = 0, last_lv = 0;
    for (size_t i = 0; i < f0.size(); ++i) {
        fv_high += f0[i].fv;
        if (f0[i].lv && first_lv == 0) first_lv = i;
        if (f0[i].lv) last_lv = i;
    }
    EXPECT_EQ(fv_high, 406080u);
    EXPECT_EQ(first_lv, 71u);
    EXPECT_EQ(fv_high - 1 - last_lv, 23u);
    for (unsigned den : {1u, 3u}) {
        SCOPED_TRACE("pixel clock 1/" + std::to_string(den) + " of clk");
        Bench<Vcamera_sensor_if> b({1, den}, {}, 1, {752, 480}, apply_size<Vcamera_sensor_if>);
        b.push(blanking_samples(8), {752, 480});
        b.push(f0, {752, 480});
        b.push(sensor_samples({images::noise(752, 480, 10, 3)}, t, 2), {752, 480});
        const hg::SensorIfModel m = predict(b, 752, 480);
        ASSERT_EQ(m.out().size(), 2u * 752 * 480);
        ASSERT_TRUE(b.run(3 * 444154ull * den)) << b.scoreboard().summary();
        HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
        EXPECT_TRUE(b.protocol_ok()) << b.protocol_error();
        expect_status(b.dut(), m);
        EXPECT_EQ(b.dut().frames_o, 2);
        EXPECT_EQ(b.dut().size_w_o, 752);
        EXPECT_EQ(b.dut().size_h_o, 480);
        // One frame per frame time; the first pixel leaves two clocks after its sample (input
        // register, FIFO), the frame's last pixel two clocks after FRAME_VALID's fall.
        const std::vector<uint64_t>& starts = b.sink().user_cycles();
        ASSERT_EQ(starts.size(), 2u);
        EXPECT_EQ(starts[1] - starts[0], 444154ull * den);
        const uint64_t first_pixel = b.driver().driven_cycles()[8 + 71];
        EXPECT_EQ(b.sink().first_cycle() - first_pixel, 2u);
        const uint64_t fv_fall = b.driver().driven_cycles()[8 + 444154 + 406080];
        EXPECT_EQ(b.sink().last_cycle() - fv_fall, 2u);
    }
}

// Each fault of section 2.2 between two good frames, at the datasheet's minimum blanking: the
// faulty frame is cut, the good ones come through whole, flags and counts as the model says.
TEST(SensorFaults, EachFaultCutsItsFrameOnly) {
    struct Case {
        SensorFault fault;
        int line, amount;
        unsigned flag;
        uint32_t bad_frames, bad_lines;
    };
    const SensorTiming t{SensorTiming::kMinHblank, SensorTiming::kMinVblankRows};
    for (const Case c : {Case{SensorFault::kShortLine, 3, 1, hfr::kErrEolEarly, 1, 1},
                         Case{SensorFault::kShortLine, 0, 15, hfr::kErrEolEarly, 1, 1},
                         Case{SensorFault::kLongLine, 5, 1, hfr::kErrEolLate, 1, 1},
                         Case{SensorFault::kLongLine, 7, 9, hfr::kErrEolLate, 1, 1},
                         Case{SensorFault::kMissingFrameValid, 0, 0, hfr::kErrSofLate, 0, 8},
                         Case{SensorFault::kCutShort, 5, 0, hfr::kErrSofEarly, 1, 0},
                         Case{SensorFault::kCutShort, 0, 0, hfr::kErrSofEarly, 1, 0},
                         Case{SensorFault::kTallFrame, 0, 2, hfr::kErrSofLate, 1, 2}}) {
        SCOPED_TRACE(std::string(to_string(c.fault)) + " line " + std::to_string(c.line) +
                     " amount " + std::to_string(c.amount));
        Bench<Vcamera_sensor_if> b({1, 1}, {}, 1, {16, 8}, apply_size<Vcamera_sensor_if>);
        b.push(blanking_samples(8), {16, 8});
        b.push(sensor_samples({images::noise(16, 8, 10, 1)}, t, 1), {16, 8});
        b.push(sensor_samples({images::noise(16, 8, 10, 2), c.fault, c.line, c.amount}, t, 2),
               {16, 8});
        b.push(sensor_samples({images::noise(16, 8, 10, 3)}, t, 3), {16, 8});
        const hg::SensorIfModel m = predict(b, 752, 480);
        ASSERT_TRUE(b.run(100000)) << b.scoreboard().summary();
        HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
        EXPECT_TRUE(b.protocol_ok()) << b.protocol_error();
        expect_status(b.dut(), m);
        // The model's figures are the spec's (section 2.2) for each fault.
        EXPECT_EQ(m.frame_err(), c.flag);
        EXPECT_EQ(m.frames(), 2u);
        EXPECT_EQ(m.bad_frames(), c.bad_frames);
        EXPECT_EQ(m.bad_lines(), c.bad_lines);
        EXPECT_LT(b.sink().received(), 3u * 128);
        EXPECT_GE(b.sink().received(), 2u * 128);
    }
}

class SensorStall : public ::testing::TestWithParam<StallMode> {};

// Forty frames of random sizes with random faults and random blanking, some with an expected
// size that is not the one sent (or out of range), under every stall mode.
TEST_P(SensorStall, RandomFaultsAgainstTheModel) {
    const StallMode mode = GetParam();
    const uint64_t seed = seed_from_env(6800 + static_cast<uint64_t>(mode));
    HELIOS_SCOPED_SEED(seed, mode);
    const StallConfig stall = make_stall(mode, seed);
    Bench<Vcamera_sensor_if> b(sensor_clock_for(stall), stall, seed, {16, 8},
                               apply_size<Vcamera_sensor_if>);
    std::mt19937_64 rng(seed);
    b.push(blanking_samples(8), {16, 8});
    size_t samples = 8;
    for (int f = 0; f < 40; ++f) {
        const int w = 1 + static_cast<int>(rng() % 40), h = 1 + static_cast<int>(rng() % 12);
        Size expected{w, h};
        if (rng() % 6 == 0) expected.width = static_cast<int>(rng() % 60);
        if (rng() % 6 == 0) expected.height = static_cast<int>(rng() % 16);
        SensorFrame fr{images::noise(w, h, 10, seed + static_cast<uint64_t>(f))};
        if (f % 3 == 1) {
            fr.fault = static_cast<SensorFault>(1 + rng() % 5);
            fr.line = static_cast<int>(rng() % static_cast<uint64_t>(h + 1));
            fr.amount = 1 + static_cast<int>(rng() % 5);
        }
        const SensorTiming t{SensorTiming::kMinHblank + static_cast<int>(rng() % 60),
                             SensorTiming::kMinVblankRows + static_cast<int>(rng() % 4)};
        const std::vector<hg::SensorSample> s = sensor_samples(fr, t, rng());
        samples += s.size();
        b.push(s, expected);
    }
    const hg::SensorIfModel m = predict(b, 752, 480);
    const SensorClock c = sensor_clock_for(stall);
    ASSERT_TRUE(b.run(4 * samples * c.den + 100000)) << "hang: " << b.scoreboard().summary();
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    EXPECT_TRUE(b.protocol_ok()) << b.protocol_error();
    expect_status(b.dut(), m);
    // Both paths well exercised: whole frames and cut ones.
    EXPECT_GE(m.frames(), 10u);
    EXPECT_GE(m.bad_frames(), 10u);
}

INSTANTIATE_TEST_SUITE_P(Modes, SensorStall, ::testing::ValuesIn(all_stall_modes()),
                         gtest::StallModeName{});

// Holds m_axis_tready low for a window of cycles, whatever the sink wants.
template <class Model>
class ReadyGate : public Agent {
public:
    ReadyGate(Model& d, uint64_t from, uint64_t to) : d_(d), from_(from), to_(to) {}
    void sample(uint64_t) override {}
    void drive(uint64_t cycle) override {
        if (cycle >= from_ && cycle < to_) d_.m_axis_tready = 0;
    }

private:
    Model& d_;
    uint64_t from_, to_;
};

// A consumer that stops for longer than the 4-entry FIFO lasts: the pixel that finds it full is
// lost and cuts its frame; the frames before and after are delivered whole.
TEST(SensorOverflow, ALostPixelCutsItsFrame) {
    const SensorTiming t{SensorTiming::kMinHblank, SensorTiming::kMinVblankRows};
    Bench<Vcamera_sensor_if_small> b({1, 1}, {}, 1, {16, 8}, apply_size<Vcamera_sensor_if_small>,
                                     false);
    std::vector<std::vector<hg::SensorSample>> frames;
    for (int k = 0; k < 4; ++k)
        frames.push_back(
            sensor_samples({images::noise(16, 8, 10, static_cast<uint64_t>(k))}, t, 9));
    b.push(blanking_samples(8), {16, 8});
    for (const auto& f : frames) b.push(f, {16, 8});
    // Stop in the middle of the second frame's fourth line.
    const uint64_t stop = 8 + frames[0].size() + 20 + 3 * (16 + 43) + 5;
    ReadyGate<Vcamera_sensor_if_small> gate(b.dut(), stop, stop + 30);
    b.add(gate);
    ASSERT_TRUE(b.run(20000));
    const hg::SensorIfModel m = predict(b, 16, 8, false);  // what would come without the stop
    ASSERT_EQ(m.out().size(), 4u * 128);
    EXPECT_EQ(b.dut().overflow_o, 1);
    EXPECT_EQ(b.dut().frames_o, 3);
    EXPECT_EQ(b.dut().bad_frames_o, 1);
    EXPECT_EQ(b.dut().frame_err_o, 0);
    // Frame 1 whole, a strict prefix of frame 2 with no frame end, frames 3 and 4 whole.
    const std::vector<Beat>& got = b.sink().beats();
    ASSERT_GT(got.size(), 3u * 128);
    ASSERT_LT(got.size(), 4u * 128);
    const size_t cut = got.size() - 3 * 128;
    auto same = [&](size_t got_i, size_t model_i) {
        const hg::CameraBeat& e = m.out()[model_i];
        return got[got_i] == Beat{e.data, e.last, e.user};
    };
    for (size_t i = 0; i < 128 + cut; ++i) EXPECT_TRUE(same(i, i)) << "beat " << i;
    for (size_t i = 0; i < 2 * 128; ++i) EXPECT_TRUE(same(128 + cut + i, 2 * 128 + i)) << i;
    pulse_err_clear(b.sim());
    EXPECT_EQ(b.dut().overflow_o, 0);
    EXPECT_EQ(b.dut().bad_frames_o, 0);
    EXPECT_EQ(b.dut().frames_o, 3);
}

// The pixel lost to a full FIFO may be its frame's last: the frame is then cut like any other,
// neither counted nor ended on m_axis (docs/camera.md section 2). A 150-cycle stop
// of the consumer is swept over the end of frame 2, one bench per start, so that one start
// loses exactly that last pixel; on every start that loses a pixel, two frames are whole and
// the third a strict prefix without its end.
TEST(SensorOverflow, ALostLastPixelSpoilsItsFrame) {
    const SensorTiming t{SensorTiming::kMinHblank, SensorTiming::kMinVblankRows};
    std::vector<std::vector<hg::SensorSample>> frames;
    for (int k = 0; k < 3; ++k)
        frames.push_back(
            sensor_samples({images::noise(16, 8, 10, static_cast<uint64_t>(k))}, t, 9));
    const uint64_t end2 = 8 + frames[0].size() + frames[1].size();
    bool last_lost = false;
    int losing = 0;
    for (uint64_t stop = end2 - 300; stop < end2 + 40; ++stop) {
        Bench<Vcamera_sensor_if_small> b({1, 1}, {}, 1, {16, 8},
                                         apply_size<Vcamera_sensor_if_small>, false);
        b.push(blanking_samples(8), {16, 8});
        for (const auto& f : frames) b.push(f, {16, 8});
        ReadyGate<Vcamera_sensor_if_small> gate(b.dut(), stop, stop + 150);
        b.add(gate);
        ASSERT_TRUE(b.run(20000)) << "stop at " << stop;
        if (b.dut().overflow_o == 0) continue;
        ++losing;
        SCOPED_TRACE("stop at " + std::to_string(stop));
        EXPECT_EQ(b.dut().frames_o, 2);
        EXPECT_EQ(b.dut().bad_frames_o, 1);
        // The frames as delivered, split at their tuser beats: all whole but one prefix.
        const std::vector<Beat>& got = b.sink().beats();
        std::vector<size_t> starts;
        for (size_t i = 0; i < got.size(); ++i)
            if (got[i].user) starts.push_back(i);
        ASSERT_EQ(starts.size(), 3u);
        ASSERT_EQ(starts[0], 0u);
        starts.push_back(got.size());
        int short_frames = 0;
        for (size_t f = 0; f < 3; ++f) {
            const size_t len = starts[f + 1] - starts[f];
            if (len == 128) continue;
            ++short_frames;
            ASSERT_LT(len, 128u);
            size_t lasts = 0;
            for (size_t i = starts[f]; i < starts[f + 1]; ++i) lasts += got[i].last ? 1 : 0;
            EXPECT_EQ(lasts, len / 16) << "only the whole lines of the prefix end";
            if (len == 127) last_lost = true;
        }
        EXPECT_EQ(short_frames, 1);
    }
    EXPECT_GT(losing, 0);
    EXPECT_TRUE(last_lost) << "no start lost exactly frame 2's last pixel: move the window";
}

// Out of reset in the middle of a frame: that frame is ignored, nothing is flagged, the next one
// is delivered.
TEST(SensorReset, JoinsAtTheNextFrameStart) {
    const SensorTiming t{SensorTiming::kMinHblank, SensorTiming::kMinVblankRows};
    for (uint64_t x_seed : {3u, 77u, 4242u}) {
        HELIOS_SCOPED_SEED_ONLY(x_seed);
        Bench<Vcamera_sensor_if> b({1, 1}, {}, x_seed, {16, 8}, apply_size<Vcamera_sensor_if>);
        const std::vector<hg::SensorSample> f = sensor_samples({images::noise(16, 8, 10, 1)}, t, 1);
        b.push({f.begin() + 100, f.end()}, {16, 8});
        b.push(sensor_samples({images::noise(16, 8, 10, 2)}, t, 2), {16, 8});
        const hg::SensorIfModel m = predict(b, 752, 480);
        ASSERT_EQ(m.out().size(), 128u);
        ASSERT_TRUE(b.run(10000)) << b.scoreboard().summary();
        HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
        expect_status(b.dut(), m);
        EXPECT_EQ(b.dut().frame_err_o, 0);
    }
}

TEST(SensorErrors, ClearResetsFlagsAndCountsButNotFrames) {
    const SensorTiming t{SensorTiming::kMinHblank, SensorTiming::kMinVblankRows};
    Bench<Vcamera_sensor_if> b({1, 1}, {}, 1, {16, 8}, apply_size<Vcamera_sensor_if>);
    b.push(blanking_samples(8), {16, 8});
    b.push(sensor_samples({images::noise(16, 8, 10, 1)}, t, 1), {16, 8});
    b.push(sensor_samples({images::noise(16, 8, 10, 2), SensorFault::kLongLine, 2, 3}, t, 2),
           {0, 8});
    const hg::SensorIfModel m = predict(b, 752, 480);
    ASSERT_TRUE(b.run(10000)) << b.scoreboard().summary();
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    expect_status(b.dut(), m);
    // width_i = 0 used the 752 maximum, so every line of the second frame was short.
    EXPECT_EQ(m.frame_err(), hfr::kErrSize | hfr::kErrEolEarly);
    pulse_err_clear(b.sim());
    EXPECT_EQ(b.dut().frame_err_o, 0);
    EXPECT_EQ(b.dut().bad_frames_o, 0);
    EXPECT_EQ(b.dut().bad_lines_o, 0);
    EXPECT_EQ(b.dut().frames_o, 1);
}

// A clear at the edge that raises a flag leaves it set, and the bad frame of that edge counted
// (docs/framing.md section 2): a long line, cleared exactly when its error is raised.
TEST(SensorErrors, ClearInTheCycleOfANewErrorKeepsTheNewOne) {
    const SensorTiming t{SensorTiming::kMinHblank, SensorTiming::kMinVblankRows};
    using B = Bench<Vcamera_sensor_if>;
    const auto race = clear_on_the_raising_edge(
        [&] {
            auto b = std::make_unique<B>(SensorClock{1, 1}, StallConfig{}, 1, Size{16, 8},
                                         apply_size<Vcamera_sensor_if>);
            b->push(blanking_samples(8), {16, 8});
            b->push(
                sensor_samples({images::noise(16, 8, 10, 2), SensorFault::kLongLine, 2, 3}, t, 2),
                {16, 8});
            return b;
        },
        [](B& b) {
            return uint64_t{b.dut().frame_err_o} | uint64_t{b.dut().bad_frames_o} << 8 |
                   uint64_t{b.dut().bad_lines_o} << 24;
        },
        100000);
    ASSERT_TRUE(race.has_value());
    EXPECT_NE(race->raised & 0xff, 0u);
    EXPECT_EQ(race->after_clear, race->raised) << "edge " << race->edge;
}

// The bad-frame and bad-line counts saturate at 65,535 instead of wrapping (docs/camera.md
// section 2): 65,540 tiny frames, each with one short line, so both counts pass the limit,
// against the golden model, whose counts are written from the same spec.
TEST(SensorErrors, BadFrameAndLineCountsSaturate) {
    constexpr int kFrames = 65'540;
    const SensorTiming t{SensorTiming::kMinHblank, SensorTiming::kMinVblankRows};
    Bench<Vcamera_sensor_if> b({1, 1}, {}, 1, {4, 2}, apply_size<Vcamera_sensor_if>);
    b.push(blanking_samples(8), {4, 2});
    const std::vector<hg::SensorSample> bad =
        sensor_samples({images::noise(4, 2, 10, 1), SensorFault::kShortLine, 1, 1}, t, 1);
    for (int i = 0; i < kFrames; ++i) b.push(bad, {4, 2});
    const hg::SensorIfModel m = predict(b, 752, 480);
    EXPECT_EQ(m.bad_frames(), 65'535u) << "the spec's limit";
    EXPECT_EQ(m.bad_lines(), 65'535u);
    ASSERT_TRUE(b.run(uint64_t{kFrames} * bad.size() + 10'000)) << b.scoreboard().summary();
    HELIOS_ASSERT_SCOREBOARD(b.scoreboard());
    expect_status(b.dut(), m);
}

}  // namespace
