// SPDX-License-Identifier: Apache-2.0
// Test bench around a verilated 8-color streak_finder: label frames in, record words checked
// against the golden model.
#pragma once

#include <cstdint>
#include <vector>

#include "Vstreak_finder8.h"
#include "color_scenes.hpp"
#include "helios/golden/streak.hpp"
#include "helios/tb/axis_sink.hpp"
#include "helios/tb/axis_source.hpp"
#include "helios/tb/scoreboard.hpp"
#include "helios/tb/sim.hpp"
#include "helios/tb/stall.hpp"

namespace helios::tb::color {

class StreakBench {
public:
    static constexpr int kColors = 8;
    static constexpr int kMaxWidth = 640;
    static constexpr int kMaxHeight = 480;
    // Pixel handshake to record handshake: event FIFO write, then the output register.
    static constexpr int64_t kLatency = 2;

    // add_sink=false leaves the sink unclocked (tready low) until attach_sink().
    StreakBench(StallConfig stall, uint64_t seed, bool add_sink = true)
        : sim_(seed),
          src_(HELIOS_AXIS_SLAVE(sim_.dut(), s_axis), stall),
          sink_(HELIOS_AXIS_MASTER(sim_.dut(), m_axis), stall, true),
          sb_("streaks"),
          model_(kColors, kMaxWidth, kMaxHeight) {
        sink_.on_beat = [this](const Beat& b, uint64_t c) {
            if (check_) sb_.check(b, c);
        };
        // Inputs come up random (randReset(2)); a clear held high would hide every count.
        sim_.dut().err_clear_i = 0;
        sim_.add(src_);
        if (add_sink) sim_.add(sink_);
        sim_.reset();
    }

    void attach_sink() { sim_.add(sink_); }
    // Lossy runs compare afterwards (streak_check.hpp) instead of word by word.
    void set_exact(bool on) { check_ = on; }

    // A beat as the source will present it, and the same beat into the golden model.
    void push_beat(uint8_t label, bool last, bool user, int width, int height) {
        src_.push(Beat{label, last, user});
        const size_t before = model_.out().size();
        model_.beat(label, last, user, width, height);
        for (size_t i = before; i < model_.out().size(); ++i) {
            const golden::StreakOut& o = model_.out()[i];
            sb_.expect({o.data, o.last, o.user});
        }
    }

    // Sets the size ports, queues a whole frame and runs until the source has sent it, so the
    // next frame may use other sizes (they are sampled with each frame's first pixel).
    bool frame(const color_scenes::LabelFrame& f, uint64_t max_cycles) {
        sim_.dut().width_i = static_cast<SData>(f.width);
        sim_.dut().height_i = static_cast<SData>(f.height);
        for (int y = 0; y < f.height; ++y)
            for (int x = 0; x < f.width; ++x)
                push_beat(f.labels[static_cast<size_t>(y * f.width + x)], x == f.width - 1,
                          x == 0 && y == 0, f.width, f.height);
        return sim_.run_until([this] { return src_.idle(); }, max_cycles);
    }

    bool drain(uint64_t max_cycles) {
        return sim_.run_until([this] { return !sb_.ok() || (src_.idle() && sb_.done()); },
                              max_cycles);
    }
    // For lossy runs: until nothing has come out for `quiet` cycles.
    bool drain_quiet(uint64_t quiet, uint64_t max_cycles) {
        uint64_t last = sink_.received(), since = 0;
        return sim_.run_until(
            [&] {
                if (sink_.received() != last) {
                    last = sink_.received();
                    since = 0;
                }
                return src_.idle() && ++since > quiet;
            },
            max_cycles);
    }

    Sim<Vstreak_finder8>& sim() { return sim_; }
    AxisSource<CData>& source() { return src_; }
    AxisSink<IData>& sink() { return sink_; }
    Scoreboard& scoreboard() { return sb_; }
    const golden::StreakFinderModel& model() const { return model_; }

private:
    Sim<Vstreak_finder8> sim_;
    AxisSource<CData> src_;
    AxisSink<IData> sink_;
    Scoreboard sb_;
    golden::StreakFinderModel model_;
    bool check_ = true;
};

}  // namespace helios::tb::color
