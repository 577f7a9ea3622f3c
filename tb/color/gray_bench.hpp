// SPDX-License-Identifier: Apache-2.0
// Test bench around a verilated rgb565_to_gray: drives RGB565 frames, checks the gray stream
// against the golden model.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "Vrgb565_to_gray.h"
#include "helios/golden/rgb565.hpp"
#include "helios/tb/bench.hpp"

namespace helios::tb {

class GrayBench : public Bench<Vrgb565_to_gray> {
public:
    // Two register stages: an input handshake's result is taken by the sink two edges later.
    static constexpr int64_t kLatency = 2;

    // keep: the sink also stores every gray pixel (for tools that use the RTL's output).
    explicit GrayBench(StallConfig stall = {}, uint64_t x_seed = 1, bool keep = false)
        : Bench(x_seed),
          src_(add_input("gray.s_axis", HELIOS_AXIS_SLAVE(dut(), s_axis), stall)),
          out_(add_output("gray.m_axis", HELIOS_AXIS_MASTER(dut(), m_axis), stall, keep)) {
        start();
    }

    // Queues a frame and the golden model's gray image for it; returns that image.
    cv::Mat push(const std::vector<uint16_t>& rgb565, int w, int h) {
        src_.push_frame(std::vector<uint64_t>(rgb565.begin(), rgb565.end()), w, h);
        cv::Mat gray = golden::rgb565_to_gray(rgb565, w, h);
        out_.scoreboard().expect_frame(
            std::vector<uint64_t>(gray.begin<uint8_t>(), gray.end<uint8_t>()), w, h);
        return gray;
    }

    AxisSource<SData>& source() { return src_.source(); }
    AxisSink<CData>& sink() { return out_.sink(); }
    Scoreboard& scoreboard() { return out_.scoreboard(); }
    FrameCycles cycles() const { return Bench::cycles(src_, out_); }

private:
    Input<SData>& src_;
    Output<CData>& out_;
};

}  // namespace helios::tb
