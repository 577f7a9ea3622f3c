// SPDX-License-Identifier: Apache-2.0
// `helios profile`: cycles and latency (deterministic) and simulation speed (wall clock, as ratios
// within one run).
#include "profile_command.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "Vharris_core.h"
#include "gray_bench.hpp"
#include "harris_bench.hpp"
#include "helios/golden/harris.hpp"
#include "output_dir.hpp"

namespace helios::app {

namespace {

template <class F>
double best_seconds(int repeats, F&& f) {
    double best = 1e30;
    for (int i = 0; i < repeats; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        best = std::min(
            best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return best;
}

}  // namespace

int run_profile(const ProfileOptions& opt) {
    const cv::Mat gray = cv::imread(opt.image, cv::IMREAD_GRAYSCALE);
    if (gray.empty())
        throw std::runtime_error("'" + opt.image + "' is not an image OpenCV can read");
    if (gray.cols != 640 || gray.rows != 480)
        throw std::runtime_error("profile needs a 640x480 image");
    OutputDir out(opt.out);
    const int repeats = std::max(1, opt.repeats);

    // Harris: one frame, neither side stalling.
    tb::FrameCycles hc{};
    uint64_t harris_sim_cycles = 0;
    const double harris_rtl_s = best_seconds(repeats, [&] {
        tb::HarrisBench<Vharris_core> b;
        b.push_frame(gray, {640, 480, 0, false});
        if (!b.run(10'000'000) || !b.passed())
            throw std::runtime_error("harris_core RTL mismatch: " + b.summary());
        hc = b.strength_cycles();
        harris_sim_cycles = b.sim().cycle();
    });
    const double harris_golden_s = best_seconds(repeats, [&] {
        (void)golden::harris(gray, {640, 480, 0, false});
    });

    // RGB565 to gray: every color once.
    std::vector<uint16_t> all(65536);
    for (uint32_t i = 0; i < all.size(); ++i) all[i] = static_cast<uint16_t>(i);
    tb::FrameCycles gc{};
    uint64_t gray_sim_cycles = 0;
    const double gray_rtl_s = best_seconds(repeats, [&] {
        tb::GrayBench b;
        b.push(all, 256, 256);
        if (!b.run(1'000'000) || !b.scoreboard().passed())
            throw std::runtime_error("rgb565_to_gray RTL mismatch");
        gc = b.cycles();
        gray_sim_cycles = b.sim().cycle();
    });

    const double frame_us_100mhz = static_cast<double>(hc.frame_cycles()) / 100.0;
    nlohmann::json j = {
        {"harris_core",
         {{"frame", "640x480"},
          {"cycles_per_frame", hc.frame_cycles()},
          {"latency_cycles", hc.latency()},
          {"pixels_per_clock", hc.pixels_per_clock()},
          {"frame_us_at_100mhz", frame_us_100mhz},
          {"max_fps_at_100mhz", 1e6 / frame_us_100mhz},
          {"rtl_sim_seconds", harris_rtl_s},
          {"rtl_sim_mcycles_per_second", harris_sim_cycles / harris_rtl_s / 1e6},
          {"golden_seconds", harris_golden_s},
          {"rtl_over_golden_time", harris_rtl_s / harris_golden_s}}},
        {"rgb565_to_gray",
         {{"frame", "256x256"},
          {"cycles_per_frame", gc.frame_cycles()},
          {"latency_cycles", gc.latency()},
          {"pixels_per_clock", gc.pixels_per_clock()},
          {"rtl_sim_seconds", gray_rtl_s},
          {"rtl_sim_mcycles_per_second", gray_sim_cycles / gray_rtl_s / 1e6}}},
    };
    out.write_text("profile.json", j.dump(2) + "\n");

    std::printf("%-16s %10s %12s %9s %8s %14s %12s\n", "core", "frame", "cycles", "latency",
                "px/clk", "sim Mcycles/s", "RTL/golden");
    std::printf("%-16s %10s %12llu %9lld %8.4f %14.2f %11.0fx\n", "harris_core", "640x480",
                static_cast<unsigned long long>(hc.frame_cycles()),
                static_cast<long long>(hc.latency()), hc.pixels_per_clock(),
                harris_sim_cycles / harris_rtl_s / 1e6, harris_rtl_s / harris_golden_s);
    std::printf("%-16s %10s %12llu %9lld %8.4f %14.2f %12s\n", "rgb565_to_gray", "256x256",
                static_cast<unsigned long long>(gc.frame_cycles()),
                static_cast<long long>(gc.latency()), gc.pixels_per_clock(),
                gray_sim_cycles / gray_rtl_s / 1e6, "-");
    std::printf(
        "harris_core at 100 MHz: %.1f us per 640x480 frame, %.0f frames/s (the thesis needed 30)\n",
        frame_us_100mhz, 1e6 / frame_us_100mhz);
    std::printf(
        "profile: wrote %s/profile.json (wall-clock figures are best of %d runs on this machine)\n",
        out.path().c_str(), repeats);
    return 0;
}

}  // namespace helios::app
