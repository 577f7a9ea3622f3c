// SPDX-License-Identifier: Apache-2.0
// Test bench around a verilated color_path (2 colors, 640x480): RGB565 frames in, records checked
// against the golden chain.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "Vcolor_path.h"
#include "bounds_ports.hpp"
#include "color_scenes.hpp"
#include "helios/golden/hsv.hpp"
#include "helios/golden/hsv_threshold.hpp"
#include "helios/golden/streak.hpp"
#include "helios/tb/axis_sink.hpp"
#include "helios/tb/axis_source.hpp"
#include "helios/tb/scoreboard.hpp"
#include "helios/tb/sim.hpp"
#include "helios/tb/stall.hpp"

namespace helios::tb::color {

class ColorPathBench {
public:
    static constexpr int kColors = 2;
    // Pixel handshake to the handshake of a record that pixel ends: 5 HSV stages, 1 threshold
    // stage, then the streak finder's 2.
    static constexpr int64_t kLatency = 8;

    ColorPathBench(StallConfig stall, uint64_t seed)
        : sim_(seed),
          src_(HELIOS_AXIS_SLAVE(sim_.dut(), s_axis), stall),
          sink_(HELIOS_AXIS_MASTER(sim_.dut(), m_axis), stall, true),
          sb_("color_path"),
          model_(kColors, 640, 480) {
        sink_.on_beat = [this](const Beat& b, uint64_t c) {
            if (check_) sb_.check(b, c);
        };
        // Inputs come up random (randReset(2)); a clear held high would hide every count.
        sim_.dut().err_clear_i = 0;
        sim_.add(src_);
        sim_.add(sink_);
        sim_.reset();
    }

    void set_exact(bool on) { check_ = on; }

    // Sets the ports (sampled with the frame's first pixel), queues the frame and its golden
    // words (HSV, labels, streaks: the three golden models in a chain), and runs until the
    // source has sent it.
    bool frame(const color_scenes::Rgb565Frame& f, const std::vector<golden::HsvBounds>& bounds,
               uint64_t max_cycles) {
        auto& d = sim_.dut();
        apply_bounds(d, std::span<const golden::HsvBounds>(bounds));
        d.width_i = static_cast<SData>(f.width);
        d.height_i = static_cast<SData>(f.height);
        const cv::Mat hsv = golden::rgb565_to_hsv(f.pixels, f.width, f.height);
        const std::vector<uint8_t> labels = golden::hsv_labels(hsv, bounds);
        src_.push_frame(std::vector<uint64_t>(f.pixels.begin(), f.pixels.end()), f.width, f.height);
        const size_t before = model_.out().size();
        for (int y = 0; y < f.height; ++y)
            for (int x = 0; x < f.width; ++x)
                model_.beat(labels[static_cast<size_t>(y * f.width + x)], x == f.width - 1,
                            x == 0 && y == 0, f.width, f.height);
        for (size_t i = before; i < model_.out().size(); ++i) {
            const golden::StreakOut& o = model_.out()[i];
            sb_.expect({o.data, o.last, o.user});
        }
        return sim_.run_until([this] { return src_.idle(); }, max_cycles);
    }

    bool drain(uint64_t max_cycles) {
        return sim_.run_until([this] { return !sb_.ok() || sb_.done(); }, max_cycles);
    }
    bool drain_quiet(uint64_t quiet, uint64_t max_cycles) {
        uint64_t last = sink_.received(), since = 0;
        return sim_.run_until(
            [&] {
                if (sink_.received() != last) {
                    last = sink_.received();
                    since = 0;
                }
                return ++since > quiet;
            },
            max_cycles);
    }

    Sim<Vcolor_path>& sim() { return sim_; }
    AxisSource<SData>& source() { return src_; }
    AxisSink<IData>& sink() { return sink_; }
    Scoreboard& scoreboard() { return sb_; }
    const golden::StreakFinderModel& model() const { return model_; }

private:
    Sim<Vcolor_path> sim_;
    AxisSource<SData> src_;
    AxisSink<IData> sink_;
    Scoreboard sb_;
    golden::StreakFinderModel model_;
    bool check_ = true;
};

}  // namespace helios::tb::color
