// SPDX-License-Identifier: Apache-2.0
// Test bench around a verilated tm_core: image and feature sources, the SRAM model, the pair sink
// and its golden predictions.
#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/golden/tm.hpp"
#include "helios/tb/agent.hpp"
#include "helios/tb/axis_monitor.hpp"
#include "helios/tb/axis_sink.hpp"
#include "helios/tb/axis_source.hpp"
#include "helios/tb/scoreboard.hpp"
#include "helios/tb/sim.hpp"
#include "helios/tb/stall.hpp"
#include "sram_model.hpp"

namespace helios::tb {

// When a feature frame's words are handed to the feature source.
enum class FeatureRelease {
    Immediately,      // all at once from cycle 0: the FIFO must hold them while images arrive
    WithSearch,       // frame k once image k+1 has started (as Harris would deliver them)
    AfterImages,      // once every queued image is in SRAM: matching alone, for cycle counts
    OneFrameAtATime,  // as WithSearch, and only after frame k-1's marker left (small FIFOs)
};

// Harris feature words for a list of positions (strength 1), then the end-of-frame marker.
inline std::vector<Beat> feature_beats(const std::vector<golden::TmFeature>& f) {
    std::vector<Beat> b;
    for (const auto& p : f)
        b.push_back(
            {(uint64_t{1} << 19) | (static_cast<uint64_t>(p.x) << 9) | static_cast<uint64_t>(p.y),
             false, b.empty()});
    b.push_back({f.size() & 0x7FFFF, true, f.empty()});
    return b;
}

// Presents each image's size while its first pixel is next, and releases feature frames.
template <class Model>
class TmFeeder : public Agent {
public:
    TmFeeder(Model& dut, const AxisSource<CData>& pix, AxisSource<IData>& feat, FeatureRelease rel,
             const std::vector<uint64_t>& markers_out)
        : dut_(dut), pix_(pix), feat_(feat), release_(rel), markers_(markers_out) {}
    void add_image(cv::Size s) { sizes_.push_back(s); }
    void add_features(std::vector<Beat> beats) { frames_.push_back(std::move(beats)); }
    bool idle() const { return released_ == frames_.size(); }

    void sample(uint64_t) override {}
    void drive(uint64_t) override {
        if (!sizes_.empty()) {
            const size_t k = std::min(pix_.user_cycles().size(), sizes_.size() - 1);
            dut_.width_i = static_cast<SData>(sizes_[k].width);
            dut_.height_i = static_cast<SData>(sizes_[k].height);
        }
        while (released_ < frames_.size() && may_release(released_)) {
            for (const Beat& b : frames_[released_]) feat_.push(b);
            ++released_;
        }
    }

private:
    bool may_release(size_t k) const {
        switch (release_) {
            case FeatureRelease::Immediately:
                return true;
            case FeatureRelease::WithSearch:
                return pix_.user_cycles().size() >= k + 2;
            case FeatureRelease::AfterImages:
                return pix_.idle();
            case FeatureRelease::OneFrameAtATime:
                return pix_.user_cycles().size() >= k + 2 && markers_.size() >= k;
        }
        return true;
    }

    Model& dut_;
    const AxisSource<CData>& pix_;
    AxisSource<IData>& feat_;
    FeatureRelease release_;
    const std::vector<uint64_t>& markers_;
    std::vector<cv::Size> sizes_;
    std::vector<std::vector<Beat>> frames_;
    size_t released_ = 0;
};

template <class Model>
class TmBench {
public:
    TmBench(StallConfig stall, uint64_t x_seed, unsigned sram_latency,
            FeatureRelease rel = FeatureRelease::WithSearch)
        : sim_(x_seed),
          pix_(HELIOS_AXIS_SLAVE(sim_.dut(), s_axis_pix), stall),
          feat_(HELIOS_AXIS_SLAVE(sim_.dut(), s_axis_feat), other(stall, 1)),
          pairs_(HELIOS_AXIS_MASTER(sim_.dut(), m_axis_pair), stall),
          pair_mon_(HELIOS_AXIS_MASTER(sim_.dut(), m_axis_pair), "m_axis_pair"),
          sram_(sim_.dut(), sram_latency, size_t{1} << 20, x_seed),
          feeder_(sim_.dut(), pix_, feat_, rel, marker_cycles_),
          sb_("pairs") {
        auto& d = sim_.dut();
        d.width_i = 0;
        d.height_i = 0;
        d.search_dx_i = 0;
        d.search_dy_i = 0;
        d.err_clear_i = 0;
        d.aux_wr_valid_i = 0;  // no result write-back outside the system top
        pairs_.on_beat = [this](const Beat& b, uint64_t c) {
            sb_.check(b, c);
            if (b.last)
                marker_cycles_.push_back(c);
            else if (beat_in_record_ == 0)
                record_cycles_.push_back(c);
            beat_in_record_ = b.last ? 0 : (beat_in_record_ + 1) % 3;
        };
        sim_.add(pix_);
        sim_.add(feat_);
        sim_.add(pairs_);
        sim_.add(pair_mon_);
        sim_.add(sram_);
        sim_.add(feeder_);
        sim_.reset();
    }

    Sim<Model>& sim() { return sim_; }
    Model& dut() { return sim_.dut(); }
    SramModel<Model>& sram() { return sram_; }
    Scoreboard& scoreboard() { return sb_; }
    const AxisMonitor<QData>& pair_monitor() const { return pair_mon_; }
    const AxisSource<CData>& pixels() const { return pix_; }
    const AxisSource<IData>& features() const { return feat_; }
    // Handshake cycle of the first beat of every record, and of every marker.
    const std::vector<uint64_t>& record_cycles() const { return record_cycles_; }
    const std::vector<uint64_t>& marker_cycles() const { return marker_cycles_; }

    void set_offsets(int dx, int dy) {
        sim_.dut().search_dx_i = static_cast<SData>(dx & 0x7FF);
        sim_.dut().search_dy_i = static_cast<SData>(dy & 0x3FF);
    }

    void push_image(const cv::Mat& gray8) {
        std::vector<uint64_t> px(gray8.begin<uint8_t>(), gray8.end<uint8_t>());
        pix_.push_frame(px, gray8.cols, gray8.rows);
        feeder_.add_image(gray8.size());
    }
    void push_beat(const Beat& b) { pix_.push(b); }
    void add_image_size(cv::Size s) { feeder_.add_image(s); }
    void push_features(const std::vector<Beat>& beats) { feeder_.add_features(beats); }
    void push_features(const std::vector<golden::TmFeature>& f) { push_features(feature_beats(f)); }

    void expect(const golden::TmFrame& g) {
        bool first = true;
        for (const auto& p : g.pairs) {
            const auto w = formats::tm::pack(p);
            for (int k = 0; k < 3; ++k) {
                sb_.expect({w[k], false, first && k == 0, p.x, p.y});
            }
            first = false;
        }
        sb_.expect({golden::tm_marker(g), true, first, -1, -1});
    }

    // Until everything queued went in and every predicted beat came out, or a mismatch or
    // protocol error. False on a hang.
    bool run(uint64_t max_cycles) {
        return sim_.run_until(
            [this] {
                return !sb_.ok() || !sram_.ok() || !pair_mon_.ok() ||
                       (pix_.idle() && feeder_.idle() && feat_.idle() && sb_.done());
            },
            max_cycles);
    }

    bool passed() const { return sb_.passed() && sram_.ok() && pair_mon_.ok(); }
    std::string summary() const {
        return "pairs: " + sb_.summary() + "; " + (sram_.ok() ? "sram ok" : sram_.error()) + "; " +
               (pair_mon_.ok() ? "axis ok" : pair_mon_.error());
    }

private:
    static StallConfig other(StallConfig s, uint64_t k) {
        s.seed ^= 0x9e3779b97f4a7c15ull * (k + 1);
        return s;
    }

    Sim<Model> sim_;
    AxisSource<CData> pix_;
    AxisSource<IData> feat_;
    AxisSink<QData> pairs_;
    AxisMonitor<QData> pair_mon_;
    SramModel<Model> sram_;
    std::vector<uint64_t> record_cycles_;
    std::vector<uint64_t> marker_cycles_;  // before feeder_, which reads it
    TmFeeder<Model> feeder_;
    Scoreboard sb_;
    int beat_in_record_ = 0;
};

}  // namespace helios::tb
