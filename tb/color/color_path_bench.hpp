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
#include "helios/tb/bench.hpp"

namespace helios::tb::color {

// The frame size color_path's streak finder samples.
struct ColorPathSize {
    int width = 0;
    int height = 0;
};

class ColorPathBench : public Bench<Vcolor_path> {
public:
    static constexpr int kColors = 2;
    // Pixel handshake to the handshake of a record that pixel ends: 5 HSV stages, 1 threshold
    // stage, then the streak finder's 2.
    static constexpr int64_t kLatency = 8;
    // Each stage samples its settings with the frame's first pixel as it reaches that stage
    // (docs/color.md section 4); the path never stalls, so that is a fixed number of edges after
    // the pixel's input handshake: the bounds at hsv_threshold after the 5 HSV stages, the size
    // at the streak finder one edge later.
    static constexpr uint64_t kBoundsSampleDelay = 5;
    static constexpr uint64_t kSizeSampleDelay = 6;

    ColorPathBench(StallConfig stall, uint64_t seed)
        : Bench(seed),
          src_(add_input("color_path.s_axis", HELIOS_AXIS_SLAVE(dut(), s_axis), stall)),
          out_(add_output("color_path.m_axis", HELIOS_AXIS_MASTER(dut(), m_axis), stall, true)),
          bounds_(add_frame_settings<std::vector<golden::HsvBounds>>(
              src_,
              [this](const std::vector<golden::HsvBounds>& b) {
                  apply_bounds(dut(), std::span<const golden::HsvBounds>(b));
              },
              kBoundsSampleDelay)),
          sizes_(add_frame_settings<ColorPathSize>(
              src_,
              [this](const ColorPathSize& s) {
                  dut().width_i = static_cast<SData>(s.width);
                  dut().height_i = static_cast<SData>(s.height);
              },
              kSizeSampleDelay)),
          model_(kColors, 640, 480) {
        // Inputs come up random (randReset(2)); a clear held high would hide every count.
        dut().err_clear_i = 0;
        start();
    }

    void set_exact(bool on) { out_.set_checked(on); }

    // Queues a frame behind whatever is queued already, with its settings (on the ports from the
    // edge after the previous frame's stage sampled them) and its golden words: HSV, labels,
    // streaks, the three golden models in a chain.
    void push_frame(const color_scenes::Rgb565Frame& f,
                    const std::vector<golden::HsvBounds>& bounds) {
        const cv::Mat hsv = golden::rgb565_to_hsv(f.pixels, f.width, f.height);
        const std::vector<uint8_t> labels = golden::hsv_labels(hsv, bounds);
        src_.push_frame(std::vector<uint64_t>(f.pixels.begin(), f.pixels.end()), f.width, f.height);
        bounds_.add(bounds);
        sizes_.add({f.width, f.height});
        const size_t before = model_.out().size();
        for (int y = 0; y < f.height; ++y)
            for (int x = 0; x < f.width; ++x)
                model_.beat(labels[static_cast<size_t>(y * f.width + x)], x == f.width - 1,
                            x == 0 && y == 0, f.width, f.height);
        for (size_t i = before; i < model_.out().size(); ++i) {
            const golden::StreakOut& o = model_.out()[i];
            out_.expect({o.data, o.last, o.user});
        }
    }

    AxisSource<SData>& source() { return src_.source(); }
    AxisSink<IData>& sink() { return out_.sink(); }
    Scoreboard& scoreboard() { return out_.scoreboard(); }
    const golden::StreakFinderModel& model() const { return model_; }

private:
    Input<SData>& src_;
    Output<IData>& out_;
    FrameSettings<std::vector<golden::HsvBounds>>& bounds_;
    FrameSettings<ColorPathSize>& sizes_;
    golden::StreakFinderModel model_;
};

}  // namespace helios::tb::color
