// SPDX-License-Identifier: Apache-2.0
// docs/pq.md section 7 as a model: the edges at which pq_core lowers s_axis_tready, predicted from
// the streams it saw.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "helios/golden/pq_stream.hpp"
#include "helios/tb/agent.hpp"
#include "helios/tb/axis_signals.hpp"

namespace helios::tb {

// Output FIFO words of a build with N slots: 2N + 1 rounded up to a power of two, at least 4
// (docs/pq.md section 6).
constexpr uint64_t pq_out_fifo_words(int n) {
    uint64_t d = 4;
    while (d < 2 * static_cast<uint64_t>(n) + 1) d *= 2;
    return d;
}

// What happened on pq_core's ports, cycle by cycle, as the model needs it.
struct PqPortHistory {
    std::vector<golden::PqWord> in;    // every input word, in order
    std::vector<uint64_t> in_cycles;   // the handshake edge of each
    std::vector<uint64_t> out_cycles;  // the handshake edge of every output word, in order
    std::vector<size_t> list_sizes;    // entries of each list, in order (the golden model's)
    uint64_t first_edge = 0;           // the first and last edge observed (out of reset)
    uint64_t last_edge = 0;
};

// Section 7's statement, edge by edge: s_axis_tready is low at an edge exactly when the input
// register holds a frame end (a marker, or a word with tuser while a frame is open: a cut) that
// cannot be executed at that edge because the readout buffer is busy, and at the edge at which a
// cut is executed (its word stays one more clock, as the next frame's first word). Executing a
// frame end loads its list into the readout, which is busy from the next edge until the edge
// at which it hands its marker on; it hands on one word per edge (the entries, then the
// marker) at every edge at which the output side (the readout's output register and a FIFO of
// `fifo_words`) holds at most `fifo_words` words. Returns the predicted low edges.
inline std::vector<uint64_t> pq_predict_ready_low(const PqPortHistory& h, uint64_t fifo_words) {
    std::vector<uint64_t> low;
    size_t next_word = 0, list = 0, taken = 0;
    long reg = -1;           // the word in the input register, if any
    bool open = false;       // a frame has had a word since the last frame end
    bool active = false;     // the readout holds a list not yet handed on
    uint64_t remaining = 0;  // its words still to hand on, marker included
    uint64_t entered = 0;    // words handed to the output side so far
    for (uint64_t c = h.first_edge; c <= h.last_edge; ++c) {
        if (reg < 0 && next_word < h.in.size() && h.in_cycles[next_word] < c)
            reg = static_cast<long>(next_word++);
        while (taken < h.out_cycles.size() && h.out_cycles[taken] < c) ++taken;
        bool load = false;
        if (reg >= 0) {
            const golden::PqWord& w = h.in[static_cast<size_t>(reg)];
            const bool cut = w.user && open;
            if (!w.last && !cut) {
                open = true;
                reg = -1;
            } else if (active) {
                low.push_back(c);
            } else {
                load = true;
                open = false;
                if (cut)
                    low.push_back(c);
                else
                    reg = -1;
            }
        }
        if (active && entered - taken <= fifo_words) {
            ++entered;
            if (--remaining == 0) active = false;
        }
        if (load) {
            active = true;
            remaining = (list < h.list_sizes.size() ? h.list_sizes[list] : 0) + 1;
            ++list;
        }
    }
    return low;
}

// Records, at every edge out of reset, whether s_axis_tready was low and whether the source
// presented a word.
template <class T>
class PqReadyProbe : public Agent {
public:
    explicit PqReadyProbe(AxisSignals<T> in) : in_(in) {}
    void sample(uint64_t cycle) override {
        if (!seen_) first_ = cycle;
        seen_ = true;
        last_ = cycle;
        if (!*in_.tready) low_.push_back(cycle);
        if (*in_.tvalid) valid_.push_back(cycle);
    }
    void drive(uint64_t /*cycle*/) override {}

    const std::vector<uint64_t>& low() const { return low_; }
    // Of `edges`, those at which the source presented a word: the stalls they make.
    uint64_t stalls_at(const std::vector<uint64_t>& edges) const {
        uint64_t n = 0;
        size_t j = 0;
        for (uint64_t e : edges) {
            while (j < valid_.size() && valid_[j] < e) ++j;
            if (j < valid_.size() && valid_[j] == e) ++n;
        }
        return n;
    }
    uint64_t first_edge() const { return first_; }
    uint64_t last_edge() const { return last_; }

private:
    AxisSignals<T> in_;
    bool seen_ = false;
    uint64_t first_ = 0;
    uint64_t last_ = 0;
    std::vector<uint64_t> low_;
    std::vector<uint64_t> valid_;
};

// The model against the probe: empty if every edge agrees, else the first edge that does not.
inline std::string pq_ready_mismatch(const std::vector<uint64_t>& predicted,
                                     const std::vector<uint64_t>& observed) {
    size_t i = 0;
    while (i < predicted.size() && i < observed.size() && predicted[i] == observed[i]) ++i;
    if (i == predicted.size() && i == observed.size()) return {};
    const uint64_t p = i < predicted.size() ? predicted[i] : UINT64_MAX;
    const uint64_t o = i < observed.size() ? observed[i] : UINT64_MAX;
    const uint64_t edge = std::min(p, o);
    return "s_axis_tready at edge " + std::to_string(edge) + ": docs/pq.md section 7 says " +
           (p == edge ? "low" : "high") + ", the RTL has it " + (o == edge ? "low" : "high") +
           " (" + std::to_string(predicted.size()) + " low edges predicted, " +
           std::to_string(observed.size()) + " observed)";
}

}  // namespace helios::tb
