// SPDX-License-Identifier: Apache-2.0
// Cycle accounting of one input stream against one output stream (latency, throughput).
#include "helios/tb/cycles.hpp"

#include <cstdio>

namespace helios::tb {

std::string FrameCycles::to_string() const {
    using ull = unsigned long long;
    using ll = long long;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "in [%llu, %llu] out [%llu, %llu] pixels=%llu latency=%lld drain=%lld "
                  "frame_cycles=%llu pixels/clock=%.4f",
                  ull{first_in}, ull{last_in}, ull{first_out}, ull{last_out}, ull{pixels},
                  ll{latency()}, ll{drain()}, ull{frame_cycles()}, pixels_per_clock());
    return buf;
}

}  // namespace helios::tb
