// SPDX-License-Identifier: Apache-2.0
// Test bench around a verilated harris_core: drives frames, predicts both output streams with the
// golden model, checks them.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/golden/harris.hpp"
#include "helios/tb/agent.hpp"
#include "helios/tb/axis_sink.hpp"
#include "helios/tb/axis_source.hpp"
#include "helios/tb/cycles.hpp"
#include "helios/tb/scoreboard.hpp"
#include "helios/tb/sim.hpp"
#include "helios/tb/stall.hpp"

namespace helios::tb {

// Cycle figures that follow from the design (docs/harris.md sections 3 and 6), asserted by the
// tests and printed by the tools: 17 register edges from an input handshake to the output
// handshake of its result, three windows of W + 1 positions each, the 3W + 3 flush.
struct HarrisTiming {
    static constexpr uint64_t kPipelineEdges = 17;
    static uint64_t flush(int width) { return 3ull * width + 3; }
    // Input cycles one frame occupies: its pixels, then the flush.
    static uint64_t frame_period(int width, int height) {
        return static_cast<uint64_t>(width) * height + flush(width);
    }
    // First pixel in to the strength of (0, 0) out.
    static uint64_t strength_latency(int width) { return flush(width) + kPipelineEdges; }
    // First pixel in to the end-of-frame marker out, inclusive of both edges.
    static uint64_t frame_cycles(int width, int height) {
        return frame_period(width, height) + kPipelineEdges;
    }
};

// The frame geometry and the run-time settings the core samples with a frame's first pixel.
struct HarrisSettings {
    int width = 0;
    int height = 0;
    uint16_t threshold = 0;
    bool nms = false;
    golden::HarrisConfig golden() const { return {width, height, threshold, nms}; }
};

// Presents, on every cycle, the settings of the frame whose first pixel is next to be taken.
template <class Model>
class HarrisSettingsAgent : public Agent {
public:
    HarrisSettingsAgent(Model& dut, const AxisSource<CData>& src) : dut_(dut), src_(src) {}
    void add(const HarrisSettings& s) { frames_.push_back(s); }
    void sample(uint64_t) override {}
    void drive(uint64_t) override {
        if (frames_.empty()) return;
        const size_t k = std::min(src_.user_cycles().size(), frames_.size() - 1);
        dut_.width_i = static_cast<SData>(frames_[k].width);
        dut_.height_i = static_cast<SData>(frames_[k].height);
        dut_.threshold_i = frames_[k].threshold;
        dut_.nms_en_i = frames_[k].nms ? 1 : 0;
    }

private:
    Model& dut_;
    const AxisSource<CData>& src_;
    std::vector<HarrisSettings> frames_;
};

template <class Model>
class HarrisBench {
public:
    // keep: the sinks also store every beat (for tools that write the RTL's output out).
    explicit HarrisBench(StallConfig stall = {}, uint64_t x_seed = 1, bool keep = false)
        : sim_(x_seed),
          src_(HELIOS_AXIS_SLAVE(sim_.dut(), s_axis), stall),
          feat_(HELIOS_AXIS_MASTER(sim_.dut(), m_axis_feat), stall, keep),
          strength_(HELIOS_AXIS_MASTER(sim_.dut(), m_axis_strength), other_stream(stall), keep),
          settings_(sim_.dut(), src_),
          feat_sb_("features"),
          strength_sb_("strength") {
        sim_.dut().err_clear_i = 0;
        sim_.dut().width_i = 0;
        sim_.dut().height_i = 0;
        sim_.dut().threshold_i = 0;
        sim_.dut().nms_en_i = 0;
        feat_.on_beat = feat_sb_.checker();
        strength_.on_beat = strength_sb_.checker();
        sim_.add(src_);
        sim_.add(feat_);
        sim_.add(strength_);
        sim_.add(settings_);
        sim_.reset();
    }

    Sim<Model>& sim() { return sim_; }
    Model& dut() { return sim_.dut(); }
    AxisSource<CData>& source() { return src_; }
    AxisSink<IData>& features() { return feat_; }
    AxisSink<SData>& strength() { return strength_; }
    Scoreboard& feature_scoreboard() { return feat_sb_; }
    Scoreboard& strength_scoreboard() { return strength_sb_; }

    // Queues a well-formed frame and what the golden model says the core makes of it.
    // Returns the golden result, so a caller can also write it out.
    golden::HarrisFrame push_frame(const cv::Mat& gray8, const HarrisSettings& s) {
        golden::HarrisFrame g = golden::harris(gray8, s.golden());
        push_pixels(gray8);
        settings_.add(s);
        expect(g);
        return g;
    }

    // Lower-level pieces for malformed streams: raw beats, and predictions made by the caller.
    void push_beat(const Beat& b) { src_.push(b); }
    void push_pixels(const cv::Mat& gray8) {
        std::vector<uint64_t> pixels(gray8.begin<uint8_t>(), gray8.end<uint8_t>());
        src_.push_frame(pixels, gray8.cols, gray8.rows);
    }
    void add_settings(const HarrisSettings& s) { settings_.add(s); }
    void expect(const golden::HarrisFrame& g) {
        for (size_t i = 0; i < g.features.size(); ++i) {
            const formats::Feature f = formats::harris::unpack(g.features[i]);
            feat_sb_.expect({g.features[i], false, i == 0, f.x, f.y});
        }
        feat_sb_.expect({g.eof_marker(), true, g.features.empty(), -1, -1});
        std::vector<uint64_t> s(g.strength.begin(), g.strength.end());
        strength_sb_.expect_frame(s, g.width, g.height);
    }

    // Clocks until every queued beat is sent and every predicted word has come out (or a
    // mismatch). False on a hang: nothing may take longer than `max_cycles`.
    bool run(uint64_t max_cycles) {
        return sim_.run_until(
            [this] {
                return !feat_sb_.ok() || !strength_sb_.ok() ||
                       (src_.idle() && feat_sb_.done() && strength_sb_.done());
            },
            max_cycles);
    }

    bool passed() const { return feat_sb_.passed() && strength_sb_.passed(); }
    std::string summary() const {
        return "features: " + feat_sb_.summary() + "; strength: " + strength_sb_.summary();
    }

    // Input stream against the strength stream (one result per pixel, so latency is the
    // pipeline's) and against the feature stream (whose last word is the marker).
    FrameCycles strength_cycles() const { return measure_cycles(src_, strength_); }
    FrameCycles feature_cycles() const { return measure_cycles(src_, feat_); }

private:
    static StallConfig other_stream(StallConfig s) {
        s.seed ^= 0x9e3779b97f4a7c15ull;  // the two sinks stall independently
        return s;
    }

    Sim<Model> sim_;
    AxisSource<CData> src_;
    AxisSink<IData> feat_;
    AxisSink<SData> strength_;
    HarrisSettingsAgent<Model> settings_;
    Scoreboard feat_sb_;
    Scoreboard strength_sb_;
};

}  // namespace helios::tb
