// SPDX-License-Identifier: Apache-2.0
// `helios run`: frames from a directory, a video or a built-in scenario through the on-board main
// loop on one or two back ends, to estimates, setpoints, pictures and plots.
#pragma once

#include <cstdint>
#include <string>

namespace helios::app {

struct RunOptions {
    std::string input;     // directory or video; empty: a built-in scenario
    std::string scenario;  // hover or track; empty: chosen by --mode when there is no input
    std::string mode;      // hover or track (the start mode); empty: track for the track
                           // scenario, hover otherwise
    std::string backend = "golden";  // golden, rtl, both, or A,B
    uint64_t frames = 0;             // at most this many frames; 0 = all
    std::string out = "out/run";
    std::string trace;         // FST file (rtl back end)
    std::string trace_frames;  // A:B, 0-based, inclusive
    std::string calibration;   // OpenCV YAML, Brown-Conrady
    std::string config;        // JSON register settings (docs/run.md)
    int overlays = 5;          // frames drawn as overlays
    bool raw = false;          // frames mosaiced and sent as raw sensor data (docs/run.md)
    bool progress = true;      // on a terminal only
};

// Returns the exit code (0, or 1 when two back ends differ); throws std::runtime_error (one
// line) for bad input, leaving nothing in --out that looks like a finished run.
int run_run(const RunOptions& opt);

}  // namespace helios::app
