// SPDX-License-Identifier: Apache-2.0
// Test bench around a verilated rgb565_to_hsv: drives RGB565 frames, checks every HSV word against
// the golden model.
#pragma once

#include <cstdint>
#include <vector>

#include "Vrgb565_to_hsv.h"
#include "helios/golden/hsv.hpp"
#include "helios/tb/axis_sink.hpp"
#include "helios/tb/axis_source.hpp"
#include "helios/tb/cycles.hpp"
#include "helios/tb/scoreboard.hpp"
#include "helios/tb/sim.hpp"
#include "helios/tb/stall.hpp"

namespace helios::tb::color {

class HsvBench {
public:
    // Five register stages (the thesis's count).
    static constexpr int64_t kLatency = 5;

    explicit HsvBench(StallConfig stall = {}, uint64_t x_seed = 1)
        : sim_(x_seed),
          src_(HELIOS_AXIS_SLAVE(sim_.dut(), s_axis), stall),
          sink_(sink_signals(sim_.dut()), stall, false),
          sb_("hsv") {
        sink_.on_beat = sb_.checker();
        sim_.add(src_);
        sim_.add(sink_);
        sim_.reset();
    }

    void push(const std::vector<uint16_t>& rgb565, int w, int h) {
        src_.push_frame(std::vector<uint64_t>(rgb565.begin(), rgb565.end()), w, h);
        std::vector<uint64_t> words;
        words.reserve(rgb565.size());
        for (uint16_t p : rgb565)
            words.push_back(helios::formats::color::pack_hsv(golden::rgb565_to_hsv(p)));
        sb_.expect_frame(words, w, h);
    }

    bool run(uint64_t max_cycles) {
        return sim_.run_until([this] { return !sb_.ok() || (src_.idle() && sb_.done()); },
                              max_cycles);
    }

    Sim<Vrgb565_to_hsv>& sim() { return sim_; }
    AxisSink<IData>& sink() { return sink_; }
    Scoreboard& scoreboard() { return sb_; }
    FrameCycles cycles() const { return measure_cycles(src_, sink_); }

private:
    static AxisSignals<IData> sink_signals(Vrgb565_to_hsv& d) {
        AxisSignals<IData> s = HELIOS_AXIS_MASTER(d, m_axis);
        s.data_bits = 24;
        return s;
    }

    Sim<Vrgb565_to_hsv> sim_;
    AxisSource<SData> src_;
    AxisSink<IData> sink_;
    Scoreboard sb_;
};

}  // namespace helios::tb::color
