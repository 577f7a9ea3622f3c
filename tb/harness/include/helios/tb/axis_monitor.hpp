// SPDX-License-Identifier: Apache-2.0
// Passive AXI4-Stream checker: handshake rules and traffic statistics for one stream.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>

#include "helios/tb/agent.hpp"
#include "helios/tb/axis_signals.hpp"
#include "helios/tb/format.hpp"
#include "helios/tb/scoreboard.hpp"

namespace helios::tb {

// Watches either side of a DUT: on its slave port it checks our source, on its master port the
// DUT. Register it with Sim::add like any agent; it drives nothing.
template <class T>
class AxisMonitor : public Agent {
public:
    explicit AxisMonitor(AxisSignals<T> sig, std::string name = "axis")
        : sig_(sig), name_(std::move(name)) {}

    // AXI4-Stream: once tvalid is high it stays high, with tdata/tlast/tuser unchanged, until the
    // handshake. Only the first violation is kept; later ones are usually its echo.
    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }

    // Called for every handshake, in order, with the cycle it happened at: how a bench checks a
    // stream between two models that no agent of its own consumes.
    std::function<void(const Beat&, uint64_t cycle)> on_beat;
    // A scoreboard that checks every handshake, before on_beat (null: none), called directly;
    // it must outlive the monitor's last handshake.
    void check_with(Scoreboard* sb) { sb_ = sb; }

    uint64_t handshakes() const { return handshakes_; }
    // Edges with tvalid && !tready: the sink side holding the stream back.
    uint64_t stall_cycles() const { return stall_cycles_; }
    // Edges with !tvalid strictly between the first and the last handshake: the source side
    // starving the stream (idle time before the first or after the last beat is not counted).
    uint64_t bubble_cycles() const { return bubble_cycles_; }

    void sample(uint64_t cycle) override {
        const bool valid = *sig_.tvalid != 0;
        if (!valid) {
            if (pending_ && error_.empty())
                fail(cycle, "tvalid dropped before the handshake of the beat presented at cycle " +
                                std::to_string(pending_since_));
            pending_ = false;
            if (handshakes_ > 0) ++open_bubbles_;
            return;
        }
        const bool ready = *sig_.tready != 0;
        const Beat now{static_cast<uint64_t>(*sig_.tdata), sig_.tlast && *sig_.tlast != 0,
                       sig_.tuser && *sig_.tuser != 0};
        if (pending_ && error_.empty() && !(now == held_))
            fail(cycle, "beat changed while waiting for tready: was data=" + hex(held_.data) +
                            " last=" + std::to_string(held_.last) +
                            " user=" + std::to_string(held_.user) + ", now data=" + hex(now.data) +
                            " last=" + std::to_string(now.last) +
                            " user=" + std::to_string(now.user));
        if (ready) {
            ++handshakes_;
            bubble_cycles_ += open_bubbles_;
            open_bubbles_ = 0;
            if (sb_) sb_->check(now, cycle);
            if (on_beat) on_beat(now, cycle);
            pending_ = false;
            return;
        }
        // Only a beat left waiting is compared on the next edge.
        ++stall_cycles_;
        if (!pending_) pending_since_ = cycle;
        pending_ = true;
        held_ = now;
    }

    void drive(uint64_t /*cycle*/) override {}
    bool drives() const override { return false; }

    // Reset is the one thing allowed to withdraw a presented beat.
    void on_reset() override { pending_ = false; }

private:
    void fail(uint64_t cycle, const std::string& what) {
        error_ =
            name_ + ": AXI4-Stream rule broken at cycle " + std::to_string(cycle) + ": " + what;
    }

    AxisSignals<T> sig_;
    Scoreboard* sb_ = nullptr;
    std::string name_;
    std::string error_;
    bool pending_ = false;
    uint64_t pending_since_ = 0;
    Beat held_;
    uint64_t handshakes_ = 0;
    uint64_t stall_cycles_ = 0;
    uint64_t bubble_cycles_ = 0;
    uint64_t open_bubbles_ = 0;
};

}  // namespace helios::tb
