// SPDX-License-Identifier: Apache-2.0
// Test bench around a verilated rgb565_to_gray: drives RGB565 frames, checks the gray stream
// against the golden model.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "Vrgb565_to_gray.h"
#include "helios/golden/rgb565.hpp"
#include "helios/tb/axis_sink.hpp"
#include "helios/tb/axis_source.hpp"
#include "helios/tb/cycles.hpp"
#include "helios/tb/scoreboard.hpp"
#include "helios/tb/sim.hpp"
#include "helios/tb/stall.hpp"

namespace helios::tb {

class GrayBench {
public:
    // Two register stages: an input handshake's result is taken by the sink two edges later.
    static constexpr int64_t kLatency = 2;

    explicit GrayBench(StallConfig stall = {}, uint64_t x_seed = 1, bool keep = false)
        : sim_(x_seed),
          src_(HELIOS_AXIS_SLAVE(sim_.dut(), s_axis), stall),
          sink_(HELIOS_AXIS_MASTER(sim_.dut(), m_axis), stall, keep),
          sb_("gray") {
        sink_.on_beat = sb_.checker();
        sim_.add(src_);
        sim_.add(sink_);
        sim_.reset();
    }

    // Queues a frame and the golden model's gray image for it; returns that image.
    cv::Mat push(const std::vector<uint16_t>& rgb565, int w, int h) {
        src_.push_frame(std::vector<uint64_t>(rgb565.begin(), rgb565.end()), w, h);
        cv::Mat gray = golden::rgb565_to_gray(rgb565, w, h);
        sb_.expect_frame(std::vector<uint64_t>(gray.begin<uint8_t>(), gray.end<uint8_t>()), w, h);
        return gray;
    }

    bool run(uint64_t max_cycles) {
        return sim_.run_until([this] { return !sb_.ok() || (src_.idle() && sb_.done()); },
                              max_cycles);
    }

    Sim<Vrgb565_to_gray>& sim() { return sim_; }
    AxisSource<SData>& source() { return src_; }
    AxisSink<CData>& sink() { return sink_; }
    Scoreboard& scoreboard() { return sb_; }
    FrameCycles cycles() const { return measure_cycles(src_, sink_); }

private:
    Sim<Vrgb565_to_gray> sim_;
    AxisSource<SData> src_;
    AxisSink<CData> sink_;
    Scoreboard sb_;
};

}  // namespace helios::tb
