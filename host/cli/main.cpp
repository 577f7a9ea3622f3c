// SPDX-License-Identifier: Apache-2.0
// The helios command: runs images through the co-simulated cores and reports what they did.
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>
#include <opencv2/core/utils/logger.hpp>

#include "harris_command.hpp"
#include "profile_command.hpp"
#include "run_command.hpp"

int main(int argc, char** argv) {
    // Bad input is reported in one line by the command itself; OpenCV's own warnings (a file
    // a decoder or video back end rejects) would add more.
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    CLI::App app{
        "Helios Vision: the micro-UAV vision cores, co-simulated against their golden models"};
    app.require_subcommand(1);

    helios::app::HarrisOptions h;
    CLI::App* harris = app.add_subcommand(
        "harris", "one image through the verilated Harris core, checked bit for bit");
    harris
        ->add_option("image", h.image,
                     "image file (any format OpenCV reads; color goes through RGB565-to-gray)")
        ->required();
    harris->add_option("--out", h.out, "output directory")->capture_default_str();
    harris->add_option("--trace", h.trace, "write an FST waveform of the Harris core");
    harris->add_option("--trace-from", h.trace_from, "first cycle in the trace");
    harris->add_option("--trace-to", h.trace_to, "last cycle in the trace");
    harris->add_option("--threshold", h.threshold, "strength threshold (threshold_i), 0..8191")
        ->capture_default_str();
    harris->add_flag("--nms", h.nms, "3x3 non-maximum suppression (nms_en_i)");
    harris->add_option("--top", h.top, "features drawn on overlay.png")->capture_default_str();

    helios::app::ProfileOptions p;
    p.image = std::string(HELIOS_VECTORS_DIR) + "/aero1_640x480.png";
    CLI::App* profile =
        app.add_subcommand("profile", "cycles, latency and simulation speed of every core");
    profile->add_option("--image", p.image, "640x480 image")->capture_default_str();
    profile->add_option("--out", p.out, "output directory")->capture_default_str();
    profile->add_option("--repeats", p.repeats, "wall-clock runs (best is reported)")
        ->capture_default_str();
    profile->add_flag("--quick", p.quick, "the camera-overlap runs on 400 features, P = 3 only");

    helios::app::RunOptions r;
    CLI::App* run = app.add_subcommand(
        "run",
        "the whole system: frames through the on-board main loop to estimates, setpoints, "
        "pictures and plots (docs/run.md)");
    run->add_option("input", r.input,
                    "directory of images (by name) or a video; none: a built-in scenario");
    run->add_option("--scenario", r.scenario, "built-in scenario without INPUT: hover or track");
    run->add_option("--mode", r.mode,
                    "start mode: hover or track (default: track for the track scenario, else "
                    "hover; without INPUT it also picks the scenario)");
    run->add_option("--backend", r.backend, "golden, rtl, both (golden and rtl in lockstep) or A,B")
        ->capture_default_str();
    run->add_option("--frames", r.frames, "at most this many frames (0: all)")
        ->capture_default_str();
    run->add_option("--out", r.out, "output directory, replaced whole")->capture_default_str();
    run->add_option("--trace", r.trace, "FST waveform of the RTL back end");
    run->add_option("--trace-frames", r.trace_frames, "frames A:B (0-based, inclusive) to trace");
    run->add_option("--calibration", r.calibration,
                    "lens (OpenCV YAML: camera_matrix, distortion_coefficients)");
    run->add_option("--config", r.config, "register settings (JSON, docs/run.md)");
    run->add_option("--overlays", r.overlays, "frames drawn as overlays")->capture_default_str();
    run->add_flag("--raw", r.raw,
                  "mosaic each frame with the config's Bayer pattern and send it as 10-bit raw "
                  "sensor data through the camera front end");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        if (*harris) return helios::app::run_harris(h);
        if (*profile) return helios::app::run_profile(p);
        if (*run) return helios::app::run_run(r);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "helios: error: %s\n", e.what());
        return 2;
    }
    return 2;
}
