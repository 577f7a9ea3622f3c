// SPDX-License-Identifier: Apache-2.0
// The agent that presents a core's per-frame settings (sizes, thresholds, bounds, distances).
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <random>
#include <utility>
#include <vector>

#include "helios/tb/agent.hpp"

namespace helios::tb {

// A core samples its settings ports with a frame's first beat, or a fixed number of edges after
// its input handshake where a pipeline that never stalls carries the beat to the stage that
// samples (color_path: the bounds 5 edges later, at hsv_threshold). This agent presents, on every
// cycle, the settings of the frame whose sampling edge is the next to come: the frame whose first
// beat is the next one the source hands over, or one whose first beat was taken less than
// `delay` edges ago. Settings thus change on back-to-back frames at the last moment the spec
// allows: a core that samples at its spec's edge sees its own frame's values, one that samples
// later sees the next frame's and fails its scoreboard. With junk_between(), cycles on which no
// frame is due carry random settings instead, for cores whose spec says the value matters at the
// sampling edge only (pq_core's D).
template <class Settings>
class FrameSettings : public Agent {
public:
    using Apply = std::function<void(const Settings&)>;

    // `starts` holds the beat index (0-based, in stream order, increasing) of every frame's first
    // beat, as the core's framing rule places them; the bench fills it as it pushes (Input does
    // it for tuser-framed streams). `taken` counts the beats the source has handed over
    // (AxisSource::sent(), or a monitor's handshakes() on a stream between two models); `apply`
    // writes one frame's settings to the ports. Both must outlive the agent. `delay`: edges from
    // the first beat's handshake to the edge at which the core samples (0: the same edge).
    FrameSettings(const std::vector<uint64_t>& starts, std::function<uint64_t()> taken, Apply apply,
                  uint64_t delay = 0)
        : starts_(starts), taken_(std::move(taken)), apply_(std::move(apply)), delay_(delay) {}

    // The k-th settings belong to the frame of the k-th start; frames after the last settings
    // keep the last settings.
    void add(const Settings& s) { settings_.push_back(s); }

    void junk_between(std::function<Settings(std::mt19937_64&)> draw, std::mt19937_64 rng) {
        draw_ = std::move(draw);
        rng_ = rng;
    }

    void sample(uint64_t /*cycle*/) override {}
    bool samples() const override { return false; }

    void drive(uint64_t cycle) override {
        // drive(c) follows edge c - 1: a first beat first seen taken now was taken at c - 1.
        const uint64_t next_beat = taken_();
        while (next_ < starts_.size() && starts_[next_] < next_beat) {
            sample_edges_.push_back(cycle - 1 + delay_);
            ++next_;
        }
        // Frames taken whose sampling edge has passed are done with.
        while (due_ < next_ && sample_edges_[due_] < cycle) ++due_;
        const bool first_is_next = next_ < starts_.size() && starts_[next_] == next_beat;
        if (draw_ && due_ == next_ && !first_is_next) {
            apply_(draw_(rng_));
            applied_ = kNone;
            return;
        }
        if (settings_.empty()) return;
        // The ports keep what was written last; only a change of frame writes them again.
        const size_t k = std::min(due_, settings_.size() - 1);
        if (k == applied_) return;
        apply_(settings_[k]);
        applied_ = k;
    }

private:
    const std::vector<uint64_t>& starts_;
    std::function<uint64_t()> taken_;
    Apply apply_;
    std::vector<Settings> settings_;
    uint64_t delay_;
    size_t next_ = 0;  // the first frame whose first beat is not taken yet
    static constexpr size_t kNone = static_cast<size_t>(-1);
    size_t due_ = 0;                      // the first frame not yet sampled by the core
    size_t applied_ = kNone;              // the index into settings_ on the ports
    std::vector<uint64_t> sample_edges_;  // of every frame whose first beat was taken
    std::function<Settings(std::mt19937_64&)> draw_;
    std::mt19937_64 rng_;
};

}  // namespace helios::tb
