// SPDX-License-Identifier: Apache-2.0
// In-order comparison of a DUT's output stream against golden-model predictions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "helios/tb/axis_signals.hpp"
#include "helios/tb/format.hpp"

namespace helios::tb {

// x, y: the pixel the item belongs to, only for messages (-1 = not a pixel). mask: the data bits
// compared; a word whose other bits no model can predict (a record computed from an image a
// broken stream garbled) keeps the fields that must still be right.
struct Expected {
    uint64_t data;
    bool last = false;
    bool user = false;
    int x = -1;
    int y = -1;
    uint64_t mask = ~uint64_t{0};
};

// Items are queued from the golden model and popped on each output handshake, so the check does
// not depend on latency or stalls, only on order. The first mismatch (or unexpected extra item)
// is recorded and checking stops: later differences are almost always a consequence of it.
class Scoreboard {
public:
    // check_sideband=false compares data only (for streams whose last/user are not modelled).
    explicit Scoreboard(std::string name, bool check_sideband = true);

    void expect(const Expected& item);
    // A raster frame with UG934 sideband: user on (0,0), last at x = width-1.
    void expect_frame(const std::vector<uint64_t>& pixels, int width, int height);

    // Runs on every handshake of every checked stream: the match is inline, everything else
    // (a mismatch, an extra item, a check after the first error) is check_slow().
    void check(const Beat& actual, uint64_t cycle) {
        if (error_.empty() && head_ < queue_.size()) {
            const Expected& e = queue_[head_];
            if (((actual.data ^ e.data) & e.mask) == 0 &&
                (!check_sideband_ || (actual.last == e.last && actual.user == e.user))) {
                if (++head_ == queue_.size()) drop_pending();
                ++matched_;
                return;
            }
        }
        check_slow(actual, cycle);
    }
    // Forgets every prediction not yet matched: the DUT was reset, so none of them may arrive,
    // and anything that does arrive before the next prediction is a stale result.
    void drop_pending() {
        queue_.clear();
        head_ = 0;
    }
    // For AxisSink::on_beat; the scoreboard must outlive the sink's last handshake.
    std::function<void(const Beat&, uint64_t)> checker();

    bool ok() const { return error_.empty(); }
    bool done() const { return head_ == queue_.size(); }  // nothing pending
    bool passed() const { return ok() && done(); }
    size_t matched() const { return matched_; }
    size_t pending() const { return queue_.size() - head_; }
    const std::string& error() const { return error_; }
    // The error if any, else what is still pending (with the first missing item), else "ok".
    std::string summary() const;
    const std::string& name() const { return name_; }

private:
    std::string describe(const Expected& e) const;
    void check_slow(const Beat& actual, uint64_t cycle);

    std::string name_;
    bool check_sideband_;
    // queue_[head_] is the next item due: a vector read in order rather than a deque popped,
    // which would free a block every few handshakes.
    std::vector<Expected> queue_;
    size_t head_ = 0;
    size_t matched_ = 0;
    std::string error_;
};

}  // namespace helios::tb
