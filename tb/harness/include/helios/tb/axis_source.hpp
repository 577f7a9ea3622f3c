// SPDX-License-Identifier: Apache-2.0
// AXI4-Stream master agent: feeds queued beats into a DUT's slave port, with optional idle cycles.
#pragma once

#include <cstdint>
#include <deque>
#include <stdexcept>
#include <string>
#include <vector>

#include "helios/tb/agent.hpp"
#include "helios/tb/axis_signals.hpp"
#include "helios/tb/format.hpp"
#include "helios/tb/stall.hpp"

namespace helios::tb {

template <class T>
class AxisSource : public Agent {
public:
    explicit AxisSource(AxisSignals<T> sig, StallConfig stall = {})
        : sig_(sig), stall_(stall.idle, stall.max_burst, stall.seed, kStream) {
        // AXI4-Stream requires tvalid low out of reset; the ports come up random otherwise.
        *sig_.tvalid = 0;
        *sig_.tdata = 0;
        set_side(sig_.tlast, false);
        set_side(sig_.tuser, false);
    }

    void push(const Beat& beat) {
        check_width(beat.data);
        queue_.push_back(beat);
    }

    // Raster order; tuser on pixel (0,0), tlast on the last pixel of every line (UG934).
    void push_frame(const std::vector<uint64_t>& pixels, int width, int height) {
        if (width <= 0 || height <= 0 ||
            pixels.size() != static_cast<size_t>(width) * static_cast<size_t>(height))
            throw std::invalid_argument("AxisSource::push_frame: " + std::to_string(pixels.size()) +
                                        " pixels for a " + std::to_string(width) + "x" +
                                        std::to_string(height) + " frame");
        // Checked before queueing anything, so a bad frame is rejected whole.
        for (uint64_t p : pixels) check_width(p);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
                queue_.push_back(Beat{pixels[static_cast<size_t>(y) * static_cast<size_t>(width) +
                                             static_cast<size_t>(x)],
                                      x == width - 1, x == 0 && y == 0});
    }

    bool idle() const { return queue_.empty(); }
    size_t queued() const { return queue_.size(); }
    uint64_t sent() const { return sent_; }
    // Beats ever pushed: the index the next push() will have in the stream.
    uint64_t pushed() const { return sent_ + queue_.size(); }

    // Cycles of the first and last handshake; throw std::logic_error before the first one, so a
    // cycle count taken from a run that never started fails loudly instead of reading 0.
    uint64_t first_cycle() const { return checked(first_cycle_, "first_cycle"); }
    uint64_t last_cycle() const { return checked(last_cycle_, "last_cycle"); }
    // Cycle of every handshake with tuser set, i.e. of every frame start, and with tlast set,
    // i.e. of every line end.
    const std::vector<uint64_t>& user_cycles() const { return user_cycles_; }
    const std::vector<uint64_t>& last_cycles() const { return last_cycles_; }

    void sample(uint64_t cycle) override {
        if (!presenting_ || !*sig_.tvalid || !*sig_.tready) return;
        const Beat& b = queue_.front();
        if (sent_ == 0) first_cycle_ = cycle;
        last_cycle_ = cycle;
        if (b.user) user_cycles_.push_back(cycle);
        if (b.last) last_cycles_.push_back(cycle);
        ++sent_;
        queue_.pop_front();
        presenting_ = false;
    }

    // A beat on the bus but not yet taken stays queued and is presented again after reset.
    void on_reset() override {
        presenting_ = false;
        *sig_.tvalid = 0;
    }

    void drive(uint64_t /*cycle*/) override {
        // The AXI rule: a presented beat stays, unchanged, until it is taken; idling is only
        // decided between beats.
        if (!presenting_ && !queue_.empty() && !stall_.stall()) presenting_ = true;
        if (presenting_) {
            const Beat& b = queue_.front();
            *sig_.tvalid = 1;
            *sig_.tdata = static_cast<T>(b.data);
            set_side(sig_.tlast, b.last);
            set_side(sig_.tuser, b.user);
        } else {
            // Poison the bus while it carries nothing, so a DUT that latches data or sideband
            // without looking at tvalid fails its scoreboard.
            *sig_.tvalid = 0;
            const uint64_t junk = stall_.bits();
            const uint64_t mask =
                sig_.data_bits < 64 ? (uint64_t{1} << sig_.data_bits) - 1 : ~uint64_t{0};
            *sig_.tdata = static_cast<T>(junk & mask);
            set_side(sig_.tlast, (junk >> 62) & 1);
            set_side(sig_.tuser, (junk >> 63) & 1);
        }
    }

private:
    static constexpr uint64_t kStream = 0x534f55524345;  // "SOURCE"

    void check_width(uint64_t data) const {
        if (sig_.data_bits < 64 && (data >> sig_.data_bits) != 0)
            throw std::invalid_argument("AxisSource: data " + hex(data) + " does not fit the " +
                                        std::to_string(sig_.data_bits) + "-bit port");
    }
    static void set_side(CData* p, bool v) {
        if (p) *p = v ? 1 : 0;
    }
    uint64_t checked(uint64_t v, const char* what) const {
        if (sent_ == 0)
            throw std::logic_error(std::string("AxisSource::") + what + ": no beat sent yet");
        return v;
    }

    AxisSignals<T> sig_;
    StallGen stall_;
    std::deque<Beat> queue_;  // front() is the beat on the bus while presenting_
    bool presenting_ = false;
    uint64_t sent_ = 0;
    uint64_t first_cycle_ = 0;
    uint64_t last_cycle_ = 0;
    std::vector<uint64_t> user_cycles_;
    std::vector<uint64_t> last_cycles_;
};

}  // namespace helios::tb
