// SPDX-License-Identifier: Apache-2.0
// `helios harris`: one image through the verilated Harris core, checked against the golden model.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

namespace helios::app {

struct HarrisOptions {
    std::string image;
    std::string out = "out/harris";
    std::string trace;  // FST file; empty = no trace
    uint64_t trace_from = 0;
    uint64_t trace_to = std::numeric_limits<uint64_t>::max();
    int threshold = 0;
    bool nms = false;
    int top = 100;  // features drawn on the overlay
};

// Returns the process exit code; throws std::runtime_error (one line) on bad input.
int run_harris(const HarrisOptions& opt);

}  // namespace helios::app
