// SPDX-License-Identifier: Apache-2.0
// Test bench around a verilated 8-color streak_finder: label frames in, record words checked
// against the golden model.
#pragma once

#include <cstdint>
#include <vector>

#include "Vstreak_finder8.h"
#include "color_scenes.hpp"
#include "helios/golden/streak.hpp"
#include "helios/tb/bench.hpp"

namespace helios::tb::color {

// What width_i/height_i present for a frame (not necessarily its real size: bad sizes too).
struct StreakSizes {
    int width = 0;
    int height = 0;
};

class StreakBench : public Bench<Vstreak_finder8> {
public:
    static constexpr int kColors = 8;
    static constexpr int kMaxWidth = 640;
    static constexpr int kMaxHeight = 480;
    // Pixel handshake to record handshake: event FIFO write, then the output register.
    static constexpr int64_t kLatency = 2;

    StreakBench(StallConfig stall, uint64_t seed)
        : Bench(seed),
          src_(add_input("streak.s_axis", HELIOS_AXIS_SLAVE(dut(), s_axis), stall)),
          out_(add_output("streak.m_axis", HELIOS_AXIS_MASTER(dut(), m_axis), stall, true)),
          sizes_(add_frame_settings<StreakSizes>(src_,
                                                 [this](const StreakSizes& s) {
                                                     dut().width_i = static_cast<SData>(s.width);
                                                     dut().height_i = static_cast<SData>(s.height);
                                                 })),
          model_(kColors, kMaxWidth, kMaxHeight) {
        // Inputs come up random (randReset(2)); a clear held high would hide every count.
        dut().err_clear_i = 0;
        dut().width_i = 0;
        dut().height_i = 0;
        start();
    }

    // Lossy runs compare afterwards (streak_check.hpp) instead of word by word.
    void set_exact(bool on) { out_.set_checked(on); }
    // A consumer that has stopped: tready low until released.
    void hold_sink(bool on) { out_.sink().hold(on); }

    // A beat as the source will present it, and the same beat into the golden model; a tuser
    // beat starts a frame whose size ports carry `sizes` (the model sees them on every beat, the
    // core samples them with that beat).
    void push_beat(uint8_t label, bool last, bool user, StreakSizes sizes) {
        if (user) sizes_.add(sizes);
        src_.push(Beat{label, last, user});
        const size_t before = model_.out().size();
        model_.beat(label, last, user, sizes.width, sizes.height);
        for (size_t i = before; i < model_.out().size(); ++i) {
            const golden::StreakOut& o = model_.out()[i];
            out_.expect({o.data, o.last, o.user});
        }
    }

    // A whole frame, queued behind whatever is queued already: its size is on the ports from the
    // moment the previous frame's first pixel has been taken.
    void push_frame(const color_scenes::LabelFrame& f) { push_frame(f, {f.width, f.height}); }
    void push_frame(const color_scenes::LabelFrame& f, StreakSizes sizes) {
        for (int y = 0; y < f.height; ++y)
            for (int x = 0; x < f.width; ++x)
                push_beat(f.labels[static_cast<size_t>(y * f.width + x)], x == f.width - 1,
                          x == 0 && y == 0, sizes);
    }

    AxisSource<CData>& source() { return src_.source(); }
    AxisSink<IData>& sink() { return out_.sink(); }
    Scoreboard& scoreboard() { return out_.scoreboard(); }
    const golden::StreakFinderModel& model() const { return model_; }

private:
    Input<CData>& src_;
    Output<IData>& out_;
    FrameSettings<StreakSizes>& sizes_;
    golden::StreakFinderModel model_;
};

}  // namespace helios::tb::color
