// SPDX-License-Identifier: Apache-2.0
// Test bench around a verilated tm_core: image and feature sources, the SRAM model, the pair sink
// and its golden predictions.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/formats/harris.hpp"
#include "helios/formats/tm.hpp"
#include "helios/golden/tm.hpp"
#include "helios/tb/bench.hpp"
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
            {formats::harris::pack({1, static_cast<uint32_t>(p.x), static_cast<uint32_t>(p.y)}),
             false, b.empty()});
    b.push_back({formats::harris::marker(f.size()), true, f.empty()});
    return b;
}

// Hands feature frames to the feature source as the release policy allows.
class TmFeatureFeeder : public Agent {
public:
    TmFeatureFeeder(const AxisSource<CData>& pix, Input<IData>& feat, FeatureRelease rel,
                    const std::vector<uint64_t>& markers_out)
        : pix_(pix), feat_(feat), release_(rel), markers_(markers_out) {}
    void add(std::vector<Beat> beats) { frames_.push_back(std::move(beats)); }
    bool idle() const { return released_ == frames_.size(); }

    void sample(uint64_t) override {}
    bool samples() const override { return false; }
    void drive(uint64_t) override {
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

    const AxisSource<CData>& pix_;
    Input<IData>& feat_;
    FeatureRelease release_;
    const std::vector<uint64_t>& markers_;
    std::vector<std::vector<Beat>> frames_;
    size_t released_ = 0;
};

// The camera's timing (docs/tm.md section 6): an MT9V022 sends a line's pixels on consecutive
// pixel clocks, then waits its horizontal blanking (register R0x05, 94 clocks by default); its
// vertical blanking (R0x06) sets the frame rate. One pixel clock is one core clock here, the
// worst case for the SRAM port: the image's writes come four times as dense as at the board's
// 26.6 MHz pixel clock.
struct CameraTiming {
    uint64_t h_blank = 94;              // clocks between a line's last pixel and the next line
    uint64_t frame_period = 3'333'333;  // first pixel to first pixel: 30 fps at 100 MHz
};

// Puts each pixel of its frames on the pixel input at the cycle the camera sends it. A camera
// cannot wait: a pixel the core has not taken one clock after it was offered is an error.
class CameraFeeder : public Agent {
public:
    explicit CameraFeeder(Input<CData>& pix) : pix_(pix) {}

    // The frame's first pixel goes out at cycle `start`, line y at start + y * (W + h_blank).
    void add(const cv::Mat& gray8, uint64_t start, const CameraTiming& t) {
        frames_.push_back({std::vector<uint8_t>(gray8.begin<uint8_t>(), gray8.end<uint8_t>()),
                           static_cast<uint64_t>(gray8.cols), start, t.h_blank, 0});
    }
    bool idle() const { return frames_.empty(); }
    const std::string& error() const { return error_; }

    void sample(uint64_t) override {}
    bool samples() const override { return false; }
    void drive(uint64_t cycle) override {
        // The source runs first: it offers the pixel pushed in the last drive at this edge, so
        // only that one may still be queued; one clock later the queue must be empty.
        const size_t offered = (pushed_ && last_push_ + 1 == cycle) ? 1 : 0;
        if (pushed_ && cycle <= last_push_ + 2 && pix_.source().queued() > offered &&
            error_.empty())
            error_ = "camera: a pixel before cycle " + std::to_string(cycle) + " was not taken";
        while (!frames_.empty() && frames_.front().next == frames_.front().pixels.size())
            frames_.pop_front();
        if (frames_.empty()) return;
        Frame& f = frames_.front();
        const uint64_t x = f.next % f.width, y = f.next / f.width;
        if (cycle != f.start + y * (f.width + f.h_blank) + x) return;
        if (f.next == 0 && pix_.source().queued() > offered && error_.empty())
            error_ = "camera: frame at cycle " + std::to_string(cycle) + " behind other pixels";
        pix_.push({f.pixels[f.next], x + 1 == f.width, f.next == 0});
        last_push_ = cycle;
        pushed_ = true;
        ++f.next;
    }

private:
    struct Frame {
        std::vector<uint8_t> pixels;
        uint64_t width, start, h_blank;
        size_t next;
    };
    Input<CData>& pix_;
    std::deque<Frame> frames_;
    uint64_t last_push_ = 0;
    bool pushed_ = false;
    std::string error_;
};

// tm_core's two inputs, its pair stream, its SRAM and the image sizes; the rest is the base.
template <class Model>
class TmBench : public Bench<Model> {
public:
    TmBench(StallConfig stall, uint64_t x_seed, unsigned sram_latency,
            FeatureRelease rel = FeatureRelease::WithSearch)
        : Bench<Model>(x_seed),
          pix_(this->add_input("tm.s_axis_pix", HELIOS_AXIS_SLAVE(this->dut(), s_axis_pix), stall)),
          feat_(this->add_input("tm.s_axis_feat", HELIOS_AXIS_SLAVE(this->dut(), s_axis_feat),
                                other(stall, 1))),
          pairs_(this->add_output("tm.m_axis_pair", HELIOS_AXIS_MASTER(this->dut(), m_axis_pair),
                                  stall)),
          sram_(this->dut(), sram_latency, size_t{1} << 20, x_seed),
          feeder_(pix_.source(), feat_, rel, marker_cycles_),
          camera_(pix_),
          sizes_(this->template add_frame_settings<cv::Size>(pix_, [this](const cv::Size& s) {
              this->dut().width_i = static_cast<SData>(s.width);
              this->dut().height_i = static_cast<SData>(s.height);
          })) {
        auto& d = this->dut();
        d.width_i = 0;
        d.height_i = 0;
        d.search_dx_i = 0;
        d.search_dy_i = 0;
        d.pred_a_i = 0;
        d.pred_b_i = 0;
        d.err_clear_i = 0;
        d.aux_wr_valid_i = 0;  // no result write-back outside the system top
        pairs_.on_beat = [this](const Beat& b, uint64_t c) {
            if (b.last)
                marker_cycles_.push_back(c);
            else if (beat_in_record_ == 0)
                record_cycles_.push_back(c);
            beat_in_record_ = b.last ? 0 : (beat_in_record_ + 1) % 3;
        };
        this->add_agent(sram_);
        this->add_agent(feeder_);
        this->add_agent(camera_);
        this->add_check([this] { return sram_.error(); });
        this->add_check([this] { return camera_.error(); });
        this->add_pending([this] { return !feeder_.idle(); });
        this->add_pending([this] { return !camera_.idle(); });
        this->start();
    }

    SramModel<Model>& sram() { return sram_; }
    Scoreboard& scoreboard() { return pairs_.scoreboard(); }
    const AxisMonitor<QData>& pair_monitor() const { return pairs_.monitor(); }
    AxisSink<QData>& pair_sink() { return pairs_.sink(); }
    const AxisSource<CData>& pixels() const { return pix_.source(); }
    const AxisSource<IData>& features() const { return feat_.source(); }
    // Handshake cycle of the first beat of every record, and of every marker.
    const std::vector<uint64_t>& record_cycles() const { return record_cycles_; }
    const std::vector<uint64_t>& marker_cycles() const { return marker_cycles_; }

    void set_offsets(int dx, int dy) {
        this->dut().search_dx_i = static_cast<SData>(dx & 0x7FF);
        this->dut().search_dy_i = static_cast<SData>(dy & 0x3FF);
    }
    // Global offsets and the per-feature prediction (docs/tm.md section 1).
    void set_search(const golden::TmConfig& c) {
        set_offsets(c.search_dx, c.search_dy);
        this->dut().pred_a_i = static_cast<SData>(c.pred_a & 0xFFFF);
        this->dut().pred_b_i = static_cast<SData>(c.pred_b & 0xFFFF);
    }

    // An image sent as the camera sends it, its first pixel at cycle `start`; the pixels
    // already queued must be gone by then.
    void push_camera_image(const cv::Mat& gray8, uint64_t start, const CameraTiming& t = {}) {
        camera_.add(gray8, start, t);
        sizes_.add(gray8.size());
    }
    void push_image(const cv::Mat& gray8) {
        pix_.push_frame(std::vector<uint64_t>(gray8.begin<uint8_t>(), gray8.end<uint8_t>()),
                        gray8.cols, gray8.rows);
        sizes_.add(gray8.size());
    }
    // Raw pixel beats; a tuser beat starts an image, which takes the next add_image_size().
    void push_beat(const Beat& b) { pix_.push(b); }
    void add_image_size(cv::Size s) { sizes_.add(s); }
    void push_features(const std::vector<Beat>& beats) { feeder_.add(beats); }
    void push_features(const std::vector<golden::TmFeature>& f) { push_features(feature_beats(f)); }

    void expect(const golden::TmFrame& g) { expect_masked(g, {~uint64_t{0}, ~uint64_t{0}}); }

    // A frame matched from or into an image a broken stream garbled: which features are matched
    // and where their windows are depends on the positions and sizes only, so the feature
    // position, the valid-neighbour bits, the zero padding and the marker must still be right;
    // the match and its SSDs come from pixels no model has.
    void expect_geometry_only(const golden::TmFrame& g) {
        namespace ft = formats::tm;
        const auto all = [](auto f) {
            return decltype(f)::put(decltype(f)::max());
        };
        const uint64_t beat0 = all(ft::PairX{}) | all(ft::PairY{}) | all(ft::PairNbrValid{});
        const uint64_t padding = ~(all(ft::PairNbrLo{}) | all(ft::PairNbrHi{}));
        expect_masked(g, {beat0, padding});
    }

private:
    // masks[0] for a record's first beat, masks[1] for its two neighbour beats.
    void expect_masked(const golden::TmFrame& g, std::array<uint64_t, 2> masks) {
        bool first = true;
        for (const auto& p : g.pairs) {
            const auto w = formats::tm::pack(p);
            for (int k = 0; k < 3; ++k)
                pairs_.expect({w[k], false, first && k == 0, static_cast<int>(p.x),
                               static_cast<int>(p.y), masks[k == 0 ? 0 : 1]});
            first = false;
        }
        pairs_.expect({golden::tm_marker(g), true, first, -1, -1});
    }

    static StallConfig other(StallConfig s, uint64_t k) {
        s.seed ^= 0x9e3779b97f4a7c15ull * (k + 1);
        return s;
    }

    Input<CData>& pix_;
    Input<IData>& feat_;
    Output<QData>& pairs_;
    SramModel<Model> sram_;
    std::vector<uint64_t> record_cycles_;
    std::vector<uint64_t> marker_cycles_;  // before feeder_, which reads it
    TmFeatureFeeder feeder_;
    CameraFeeder camera_;
    FrameSettings<cv::Size>& sizes_;
    int beat_in_record_ = 0;
};

}  // namespace helios::tb
