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

// Every core here samples its settings ports with a frame's first beat. This agent presents, on
// every cycle, the settings of the frame whose first beat is the next one its source hands over,
// so settings change on back-to-back frames at the last possible moment: a core that samples
// them with its frame's first beat sees its own frame's values, one that samples them later
// sees the next frame's and fails its scoreboard. With junk_between(), cycles on which no first
// beat is next carry random settings instead, for cores whose spec says the value matters at the
// first beat only (pq_core's D).
template <class Settings>
class FrameSettings : public Agent {
public:
    using Apply = std::function<void(const Settings&)>;

    // `starts` holds the beat index (0-based, in stream order, increasing) of every frame's first
    // beat, as the core's framing rule places them; the bench fills it as it pushes (Input does
    // it for tuser-framed streams). `taken` counts the beats the source has handed over
    // (AxisSource::sent(), or a monitor's handshakes() on a stream between two models); `apply`
    // writes one frame's settings to the ports. Both must outlive the agent.
    FrameSettings(const std::vector<uint64_t>& starts, std::function<uint64_t()> taken,
                  Apply apply)
        : starts_(starts), taken_(std::move(taken)), apply_(std::move(apply)) {}

    // The k-th settings belong to the frame of the k-th start; frames after the last settings
    // keep the last settings.
    void add(const Settings& s) { settings_.push_back(s); }

    void junk_between(std::function<Settings(std::mt19937_64&)> draw, std::mt19937_64 rng) {
        draw_ = std::move(draw);
        rng_ = rng;
    }

    void sample(uint64_t /*cycle*/) override {}

    void drive(uint64_t /*cycle*/) override {
        const uint64_t next_beat = taken_();
        while (next_ < starts_.size() && starts_[next_] < next_beat) ++next_;
        const bool first_is_next = next_ < starts_.size() && starts_[next_] == next_beat;
        if (draw_ && !first_is_next) {
            apply_(draw_(rng_));
            return;
        }
        if (settings_.empty()) return;
        apply_(settings_[std::min(next_, settings_.size() - 1)]);
    }

private:
    const std::vector<uint64_t>& starts_;
    std::function<uint64_t()> taken_;
    Apply apply_;
    std::vector<Settings> settings_;
    size_t next_ = 0;  // the first frame whose first beat has not been taken yet
    std::function<Settings(std::mt19937_64&)> draw_;
    std::mt19937_64 rng_;
};

}  // namespace helios::tb
