// SPDX-License-Identifier: Apache-2.0
// Cycle accounting of one input stream against one output stream (latency, throughput).
#pragma once

#include <cstdint>
#include <string>

#include "helios/tb/axis_sink.hpp"
#include "helios/tb/axis_source.hpp"

namespace helios::tb {

// All values are handshake cycles (Sim cycle numbers of the rising edges where valid && ready).
struct FrameCycles {
    uint64_t first_in = 0;
    uint64_t last_in = 0;
    uint64_t first_out = 0;
    uint64_t last_out = 0;
    uint64_t pixels = 0;  // input beats

    // Edges from the first input handshake to the first output handshake: 0 for a combinational
    // path, 1 per register stage. Signed so that an output that precedes its input shows up
    // negative rather than as a huge number.
    int64_t latency() const { return diff(first_out, first_in); }
    // Edges from the last input handshake to the last output handshake (pipeline drain).
    int64_t drain() const { return diff(last_out, last_in); }
    // Inclusive: both the first input and the last output edge count, so N beats through a
    // pipeline of latency L at one beat per clock take exactly N + L cycles.
    uint64_t frame_cycles() const { return last_out >= first_in ? last_out - first_in + 1 : 0; }
    double pixels_per_clock() const {
        const uint64_t c = frame_cycles();
        return c ? static_cast<double>(pixels) / static_cast<double>(c) : 0.0;
    }
    std::string to_string() const;

private:
    static int64_t diff(uint64_t a, uint64_t b) {
        return static_cast<int64_t>(a) - static_cast<int64_t>(b);
    }
};

// Over everything the source sent and the sink received so far. Throws std::logic_error if either
// has not handshaken yet.
template <class TI, class TO>
FrameCycles measure_cycles(const AxisSource<TI>& in, const AxisSink<TO>& out) {
    return FrameCycles{in.first_cycle(), in.last_cycle(), out.first_cycle(), out.last_cycle(),
                       in.sent()};
}

}  // namespace helios::tb
