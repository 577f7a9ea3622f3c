// SPDX-License-Identifier: Apache-2.0
// Test bench around a verilated harris_core: drives frames, predicts both output streams with the
// golden model, checks them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/golden/harris.hpp"
#include "helios/tb/bench.hpp"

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

// The settings ports of a harris_core (a verilated model, or one inside a chain of models).
template <class Ports>
void apply_harris_settings(Ports& p, const HarrisSettings& s) {
    p.width_i = static_cast<SData>(s.width);
    p.height_i = static_cast<SData>(s.height);
    p.threshold_i = s.threshold;
    p.nms_en_i = s.nms ? 1 : 0;
}

// The feature stream of a frame as docs/harris.md section 2 defines it: the feature words with
// tuser on the first, then the marker (with tuser when there is no feature).
inline void expect_harris_features(Scoreboard& sb, const golden::HarrisFrame& g) {
    for (size_t i = 0; i < g.features.size(); ++i) {
        const formats::Feature f = formats::harris::unpack(g.features[i]);
        sb.expect({g.features[i], false, i == 0, static_cast<int>(f.x), static_cast<int>(f.y)});
    }
    sb.expect({g.eof_marker(), true, g.features.empty(), -1, -1});
}

inline void expect_harris_strength(Scoreboard& sb, const golden::HarrisFrame& g) {
    sb.expect_frame(std::vector<uint64_t>(g.strength.begin(), g.strength.end()), g.width, g.height);
}

// The harris_core's three streams and its settings; everything else is the Bench base.
template <class Model>
class HarrisBench : public Bench<Model> {
public:
    // keep: the sinks also store every beat (for tools that write the RTL's output out). The two
    // sinks stall independently with the same probabilities.
    explicit HarrisBench(StallConfig stall = {}, uint64_t x_seed = 1, bool keep = false)
        : HarrisBench(stall, stall, other_stream(stall), x_seed, keep) {}

    // Each stream's own pattern (e.g. an always-ready feature sink beside a stalling strength
    // sink, as a reference for a chain whose feature consumer is another core).
    HarrisBench(StallConfig source, StallConfig features, StallConfig strength, uint64_t x_seed,
                bool keep)
        : Bench<Model>(x_seed),
          src_(this->add_input("harris.s_axis", HELIOS_AXIS_SLAVE(this->dut(), s_axis), source)),
          feat_(this->add_output("harris.m_axis_feat", HELIOS_AXIS_MASTER(this->dut(), m_axis_feat),
                                 features, keep)),
          strength_(this->add_output("harris.m_axis_strength",
                                     HELIOS_AXIS_MASTER(this->dut(), m_axis_strength), strength,
                                     keep)),
          settings_(this->template add_frame_settings<HarrisSettings>(
              src_, [this](const HarrisSettings& s) { apply_harris_settings(this->dut(), s); })) {
        apply_harris_settings(this->dut(), HarrisSettings{});
        this->dut().err_clear_i = 0;
        this->start();
    }

    AxisSource<CData>& source() { return src_.source(); }
    const AxisMonitor<CData>& input_monitor() const { return src_.monitor(); }
    AxisSink<IData>& features() { return feat_.sink(); }
    AxisSink<SData>& strength() { return strength_.sink(); }
    const AxisMonitor<IData>& feature_monitor() const { return feat_.monitor(); }
    const AxisMonitor<SData>& strength_monitor() const { return strength_.monitor(); }
    Scoreboard& feature_scoreboard() { return feat_.scoreboard(); }
    Scoreboard& strength_scoreboard() { return strength_.scoreboard(); }

    // Queues a well-formed frame and what the golden model says the core makes of it.
    // Returns the golden result, so a caller can also write it out.
    golden::HarrisFrame push_frame(const cv::Mat& gray8, const HarrisSettings& s) {
        golden::HarrisFrame g = golden::harris(gray8, s.golden());
        push_pixels(gray8);
        settings_.add(s);
        expect(g);
        return g;
    }

    // Lower-level pieces for malformed streams: raw beats (a tuser beat starts a frame, which
    // takes the next add_settings()), and predictions made by the caller.
    void push_beat(const Beat& b) { src_.push(b); }
    void push_pixels(const cv::Mat& gray8) {
        src_.push_frame(std::vector<uint64_t>(gray8.begin<uint8_t>(), gray8.end<uint8_t>()),
                        gray8.cols, gray8.rows);
    }
    void add_settings(const HarrisSettings& s) { settings_.add(s); }
    void expect(const golden::HarrisFrame& g) {
        expect_harris_features(feat_.scoreboard(), g);
        expect_harris_strength(strength_.scoreboard(), g);
    }

    // Input stream against the strength stream (one result per pixel, so latency is the
    // pipeline's) and against the feature stream (whose last word is the marker).
    FrameCycles strength_cycles() const { return Bench<Model>::cycles(src_, strength_); }
    FrameCycles feature_cycles() const { return Bench<Model>::cycles(src_, feat_); }

private:
    static StallConfig other_stream(StallConfig s) {
        s.seed ^= 0x9e3779b97f4a7c15ull;
        return s;
    }

    Input<CData>& src_;
    Output<IData>& feat_;
    Output<SData>& strength_;
    FrameSettings<HarrisSettings>& settings_;
};

}  // namespace helios::tb
