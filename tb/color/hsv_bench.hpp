// SPDX-License-Identifier: Apache-2.0
// Test bench around a verilated rgb565_to_hsv: drives RGB565 frames, checks every HSV word against
// the golden model.
#pragma once

#include <cstdint>
#include <vector>

#include "Vrgb565_to_hsv.h"
#include "helios/golden/hsv.hpp"
#include "helios/tb/bench.hpp"

namespace helios::tb::color {

class HsvBench : public Bench<Vrgb565_to_hsv> {
public:
    // Five register stages (the thesis's count).
    static constexpr int64_t kLatency = 5;

    explicit HsvBench(StallConfig stall = {}, uint64_t x_seed = 1)
        : Bench(x_seed),
          src_(add_input("hsv.s_axis", HELIOS_AXIS_SLAVE(dut(), s_axis), stall)),
          out_(add_output("hsv.m_axis", sink_signals(dut()), stall)) {
        start();
    }

    void push(const std::vector<uint16_t>& rgb565, int w, int h) {
        src_.push_frame(std::vector<uint64_t>(rgb565.begin(), rgb565.end()), w, h);
        std::vector<uint64_t> words;
        words.reserve(rgb565.size());
        for (uint16_t p : rgb565)
            words.push_back(helios::formats::color::pack_hsv(golden::rgb565_to_hsv(p)));
        out_.scoreboard().expect_frame(words, w, h);
    }

    AxisSink<IData>& sink() { return out_.sink(); }
    Scoreboard& scoreboard() { return out_.scoreboard(); }
    FrameCycles cycles() const { return Bench::cycles(src_, out_); }

private:
    static AxisSignals<IData> sink_signals(Vrgb565_to_hsv& d) {
        AxisSignals<IData> s = HELIOS_AXIS_MASTER(d, m_axis);
        s.data_bits = 24;
        return s;
    }

    Input<SData>& src_;
    Output<IData>& out_;
};

}  // namespace helios::tb::color
