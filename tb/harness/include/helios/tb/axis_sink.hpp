// SPDX-License-Identifier: Apache-2.0
// AXI4-Stream slave agent: takes beats from a DUT's master port, with optional backpressure.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "helios/tb/agent.hpp"
#include "helios/tb/axis_signals.hpp"
#include "helios/tb/scoreboard.hpp"
#include "helios/tb/stall.hpp"

namespace helios::tb {

template <class T>
class AxisSink : public Agent {
public:
    // keep=false drops the beats after on_beat, for long runs checked on the fly.
    explicit AxisSink(AxisSignals<T> sig, StallConfig stall = {}, bool keep = true)
        : sig_(sig), stall_(stall.backpressure, stall.max_burst, stall.seed, kStream), keep_(keep) {
        *sig_.tready = 0;
    }

    // Called for every handshake, in order, with the cycle it happened at.
    std::function<void(const Beat&, uint64_t cycle)> on_beat;
    // A scoreboard that checks every handshake, before on_beat (null: none): a direct call, as
    // it runs on every beat of every checked output. It must outlive the sink's last handshake.
    void check_with(Scoreboard* sb) { sb_ = sb; }

    uint64_t received() const { return received_; }
    // Throw std::logic_error before the first handshake (see AxisSource).
    uint64_t first_cycle() const { return checked(first_cycle_, "first_cycle"); }
    uint64_t last_cycle() const { return checked(last_cycle_, "last_cycle"); }
    const std::vector<uint64_t>& user_cycles() const { return user_cycles_; }
    const std::vector<uint64_t>& last_cycles() const { return last_cycles_; }

    // While held, tready stays low whatever the stall pattern says: a consumer that has stopped.
    // The pattern keeps being drawn, so holding does not shift the stalls that follow.
    void hold(bool on) { held_ = on; }
    // The same for the cycles [from, to): a consumer that stops for a known window.
    void hold_between(uint64_t from, uint64_t to) {
        hold_from_ = from;
        hold_to_ = to;
    }

    // Only filled when keep is set; beat_cycles()[i] is the handshake cycle of beats()[i].
    const std::vector<Beat>& beats() const { return beats_; }
    const std::vector<uint64_t>& beat_cycles() const { return beat_cycles_; }
    std::vector<uint64_t> data() const {
        std::vector<uint64_t> out;
        out.reserve(beats_.size());
        for (const Beat& b : beats_) out.push_back(b.data);
        return out;
    }

    void sample(uint64_t cycle) override {
        if (!*sig_.tvalid || !*sig_.tready) return;
        const Beat b{static_cast<uint64_t>(*sig_.tdata), sig_.tlast && *sig_.tlast != 0,
                     sig_.tuser && *sig_.tuser != 0};
        if (received_ == 0) first_cycle_ = cycle;
        last_cycle_ = cycle;
        if (b.user) user_cycles_.push_back(cycle);
        if (b.last) last_cycles_.push_back(cycle);
        ++received_;
        if (keep_) {
            beats_.push_back(b);
            beat_cycles_.push_back(cycle);
        }
        if (sb_) sb_->check(b, cycle);
        if (on_beat) on_beat(b, cycle);
    }

    void on_reset() override { *sig_.tready = 0; }

    // tready does not look at tvalid, which AXI allows and which also exercises a DUT that
    // raises tvalid into a sink that is already stalling.
    void drive(uint64_t cycle) override {
        const bool stall = stall_.stall();
        const bool held = held_ || (cycle >= hold_from_ && cycle < hold_to_);
        *sig_.tready = stall || held ? 0 : 1;
    }

private:
    static constexpr uint64_t kStream = 0x53494e4b;  // "SINK"

    uint64_t checked(uint64_t v, const char* what) const {
        if (received_ == 0)
            throw std::logic_error(std::string("AxisSink::") + what + ": no beat received yet");
        return v;
    }

    AxisSignals<T> sig_;
    StallGen stall_;
    Scoreboard* sb_ = nullptr;
    bool keep_;
    bool held_ = false;
    uint64_t hold_from_ = 0;
    uint64_t hold_to_ = 0;
    uint64_t received_ = 0;
    uint64_t first_cycle_ = 0;
    uint64_t last_cycle_ = 0;
    std::vector<uint64_t> user_cycles_;
    std::vector<uint64_t> last_cycles_;
    std::vector<Beat> beats_;
    std::vector<uint64_t> beat_cycles_;
};

}  // namespace helios::tb
