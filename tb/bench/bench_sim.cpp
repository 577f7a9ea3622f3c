// SPDX-License-Identifier: Apache-2.0
// Simulated cycles per second of each core and of the system top: the bare verilated model, the
// same model through the harness, each with and without FST tracing, and Icarus Verilog on the
// bare loop's stimulus (docs/performance.md, make profile).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "Vcolor_path.h"
#include "Vharris_core.h"
#include "Vhelios_top.h"
#include "Vrgb565_to_gray.h"
#include "Vtm_core.h"
#include "bare.hpp"
#include "color_path_bench.hpp"
#include "gray_bench.hpp"
#include "harris_bench.hpp"
#include "helios/golden/rgb565.hpp"
#include "helios/tb/system/rtl_device.hpp"
#include "helios/tb/test_images.hpp"
#include "icarus_run.hpp"
#include "tm_bench.hpp"
#include "verilated.h"
#include "verilated_fst_c.h"

namespace {

namespace tb = helios::tb;
namespace fs = std::filesystem;
using namespace helios::bench;

fs::path trace_path(const std::string& name) {
    return fs::temp_directory_path() / ("helios_bench_" + name + ".fst");
}

constexpr uint64_t kBareCycles = 200'000;

template <class M, class Stim>
void bare(benchmark::State& state, const std::string& name, bool trace) {
    uint64_t cycles = 0;
    for (auto _ : state) {
        Bare<M> b(trace ? trace_path(name).string() : "");
        Stim s;
        Stim::setup(b.m());
        b.run(s, 4);
        b.m().rst = 0;
        b.run(s, kBareCycles);
        cycles += kBareCycles + 4;
        benchmark::DoNotOptimize(s.r.in);
    }
    state.counters["cycles_per_second"] =
        benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
    if (trace) fs::remove(trace_path(name));
}

// Through the harness: a Bench with its source, sink, monitors and scoreboards, on a photograph
// (golden predictions are made before the clock starts and are not timed).
cv::Mat photo_gray() {
    return helios::tb::images::load_vector("aero1_640x480.png");
}

std::vector<uint16_t> photo_rgb565() {
    cv::Mat g = photo_gray(), rgb;
    cv::cvtColor(g, rgb, cv::COLOR_GRAY2RGB);
    return helios::golden::rgb888_to_rgb565(rgb);
}

template <class B>
void finish(benchmark::State& state, B& b, const std::string& what, uint64_t& cycles) {
    const uint64_t c0 = b.sim().cycle();
    if (!b.run(20'000'000) || !b.passed()) {
        state.SkipWithError((what + ": " + b.summary()).c_str());
        return;
    }
    cycles += b.sim().cycle() - c0;
}

void rate(benchmark::State& state, uint64_t cycles) {
    state.counters["cycles_per_second"] =
        benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
}

void harness_harris(benchmark::State& state, bool trace) {
    const cv::Mat g = photo_gray();
    uint64_t cycles = 0;
    std::unique_ptr<tb::HarrisBench<Vharris_core>> b;
    for (auto _ : state) {
        state.PauseTiming();
        b.reset();  // the last run's bench, its predictions and its trace: not timed either
        b = std::make_unique<tb::HarrisBench<Vharris_core>>();
        if (trace) b->sim().open_trace(trace_path("harris").string());
        b->push_frame(g, {640, 480, 0, true});
        state.ResumeTiming();
        finish(state, *b, "harris_core", cycles);
    }
    rate(state, cycles);
    if (trace) fs::remove(trace_path("harris"));
}

void harness_gray(benchmark::State& state, bool trace) {
    const std::vector<uint16_t> px = photo_rgb565();
    uint64_t cycles = 0;
    std::unique_ptr<tb::GrayBench> b;
    for (auto _ : state) {
        state.PauseTiming();
        b.reset();
        b = std::make_unique<tb::GrayBench>();
        if (trace) b->sim().open_trace(trace_path("gray").string());
        b->push(px, 640, 480);
        state.ResumeTiming();
        finish(state, *b, "rgb565_to_gray", cycles);
    }
    rate(state, cycles);
    if (trace) fs::remove(trace_path("gray"));
}

void harness_color(benchmark::State& state, bool trace) {
    const std::vector<uint16_t> px = photo_rgb565();
    uint64_t cycles = 0;
    std::unique_ptr<tb::color::ColorPathBench> b;
    for (auto _ : state) {
        state.PauseTiming();
        b.reset();
        b = std::make_unique<tb::color::ColorPathBench>(tb::StallConfig{}, 4);
        if (trace) b->sim().open_trace(trace_path("color").string());
        b->push_frame({px, 640, 480}, helios::color_scenes::thesis_bounds());
        state.ResumeTiming();
        finish(state, *b, "color_path", cycles);
    }
    rate(state, cycles);
    if (trace) fs::remove(trace_path("color"));
}

// tm_core through its bench only (its bare loop would need the SRAM model): two images, then
// 400 features matched with the camera idle.
void harness_tm(benchmark::State& state, bool trace) {
    const cv::Mat a = photo_gray();
    cv::Mat b2;
    const cv::Mat t = (cv::Mat_<double>(2, 3) << 1, 0, 2, 0, 1, -1);
    cv::warpAffine(a, b2, t, a.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    std::vector<helios::golden::TmFeature> f;
    for (int i = 0; i < 400; ++i) f.push_back({16 + (i % 40) * 15, 16 + (i / 40) * 44});
    const helios::golden::TmFrame g = helios::golden::tm_match(a, b2, f);
    uint64_t cycles = 0;
    std::unique_ptr<tb::TmBench<Vtm_core>> b;
    for (auto _ : state) {
        state.PauseTiming();
        b.reset();
        b = std::make_unique<tb::TmBench<Vtm_core>>(tb::StallConfig{}, 9, 3,
                                                    tb::FeatureRelease::AfterImages);
        if (trace) b->sim().open_trace(trace_path("tm").string());
        b->push_image(a);
        b->push_image(b2);
        b->push_features(f);
        b->expect(g);
        state.ResumeTiming();
        finish(state, *b, "tm_core", cycles);
    }
    rate(state, cycles);
    if (trace) fs::remove(trace_path("tm"));
}

// The system top through the on-board software's RTL back end: frame 0, then frame 1 with the
// matcher busy on frame 0's features (the frame that is timed).
void harness_top(benchmark::State& state, bool trace) {
    const std::vector<uint16_t> f0 = photo_rgb565();
    cv::Mat g = photo_gray(), moved, rgb;
    const cv::Mat t = (cv::Mat_<double>(2, 3) << 1, 0, 2, 0, 1, -1);
    cv::warpAffine(g, moved, t, g.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    cv::cvtColor(moved, rgb, cv::COLOR_GRAY2RGB);
    const std::vector<uint16_t> f1 = helios::golden::rgb888_to_rgb565(rgb);
    uint64_t cycles = 0;
    std::unique_ptr<tb::system::RtlDevice> rtl;
    for (auto _ : state) {
        state.PauseTiming();
        rtl.reset();
        tb::system::RtlDeviceOptions o;
        if (trace) {
            o.trace_path = trace_path("top").string();
            o.trace_first = 1;
            o.trace_last = 1;
        }
        rtl = std::make_unique<tb::system::RtlDevice>(o);
        rtl->configure(helios::sw::system::Settings{});
        (void)rtl->process(f0);
        const uint64_t c0 = rtl->cycle();
        state.ResumeTiming();
        const auto hf = rtl->process(f1);
        cycles += rtl->cycle() - c0;
        benchmark::DoNotOptimize(hf.features);
    }
    rate(state, cycles);
    if (trace) fs::remove(trace_path("top"));
}

// Icarus Verilog running tb/icarus/<core>_tb.v for a fixed number of cycles, timed from outside
// (vvp's start-up, well under 0.1 s, included). The bench prints its handshake counts, which
// must equal the bare Verilator loop's over the same cycles: the same RTL on the same stimulus.
template <class M, template <class> class Stim>
void icarus(benchmark::State& state, const std::string& core, uint64_t cycles_run) {
    const std::string vvp = std::string(HELIOS_ICARUS_DIR) + "/" + core + "_tb.vvp";
    uint64_t cycles = 0;
    std::string line;
    // vvp's own CPU time (user + system of the finished child), not this process's: the
    // Verilator rates are CPU-time rates too, so the ratio holds on a loaded machine.
    const auto child_cpu = [] {
        rusage u{};
        getrusage(RUSAGE_CHILDREN, &u);
        return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
               1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    };
    double cpu = 0;
    for (auto _ : state) {
        const double c0 = child_cpu();
        try {
            line = icarus_line(vvp, cycles_run);
        } catch (const std::exception& e) {
            state.SkipWithError(e.what());
            return;
        }
        cpu += child_cpu() - c0;
        cycles += cycles_run + 4;
    }
    state.counters["cycles_per_second"] = static_cast<double>(cycles) / cpu;
    // The same counts and output hashes from Verilator (test_icarus asserts this in ctest).
    const std::string expect = verilator_line<M, Stim>(cycles_run);
    if (line != expect)
        state.SkipWithError(
            ("Icarus and Verilator differ: '" + line + "' against '" + expect + "'").c_str());
}

}  // namespace

// BENCHMARK_CAPTURE takes a function name; the templates are wrapped so the macro sees one.
namespace {
void bare_harris(benchmark::State& s, bool t) {
    bare<Vharris_core, HarrisStim<Vharris_core>>(s, "harris", t);
}
void bare_gray(benchmark::State& s, bool t) {
    bare<Vrgb565_to_gray, GrayStim<Vrgb565_to_gray>>(s, "gray", t);
}
void bare_color(benchmark::State& s, bool t) {
    bare<Vcolor_path, ColorStim<Vcolor_path>>(s, "color", t);
}
void bare_top(benchmark::State& s, bool t) {
    bare<Vhelios_top, TopStim<Vhelios_top>>(s, "top", t);
}
void icarus_harris(benchmark::State& s) {
    icarus<Vharris_core, HarrisStim>(s, "harris_core", 10'000);
}
void icarus_gray(benchmark::State& s) {
    icarus<Vrgb565_to_gray, GrayStim>(s, "rgb565_to_gray", 100'000);
}
void icarus_color(benchmark::State& s) {
    icarus<Vcolor_path, ColorStim>(s, "color_path", 30'000);
}
}  // namespace

#define HELIOS_SPEED(fn, how, core, trace) \
    BENCHMARK_CAPTURE(fn, core, trace)->Name("BM_" how "/" #core)->Unit(benchmark::kMillisecond)

HELIOS_SPEED(bare_harris, "Bare", harris_core, false);
HELIOS_SPEED(bare_harris, "BareFst", harris_core, true);
HELIOS_SPEED(harness_harris, "Harness", harris_core, false);
HELIOS_SPEED(harness_harris, "HarnessFst", harris_core, true);
BENCHMARK(icarus_harris)
    ->Name("BM_Icarus/harris_core")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

HELIOS_SPEED(bare_gray, "Bare", rgb565_to_gray, false);
HELIOS_SPEED(bare_gray, "BareFst", rgb565_to_gray, true);
HELIOS_SPEED(harness_gray, "Harness", rgb565_to_gray, false);
HELIOS_SPEED(harness_gray, "HarnessFst", rgb565_to_gray, true);
BENCHMARK(icarus_gray)
    ->Name("BM_Icarus/rgb565_to_gray")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

HELIOS_SPEED(bare_color, "Bare", color_path, false);
HELIOS_SPEED(bare_color, "BareFst", color_path, true);
HELIOS_SPEED(harness_color, "Harness", color_path, false);
HELIOS_SPEED(harness_color, "HarnessFst", color_path, true);
BENCHMARK(icarus_color)->Name("BM_Icarus/color_path")->Unit(benchmark::kMillisecond)->Iterations(1);

HELIOS_SPEED(harness_tm, "Harness", tm_core, false);
HELIOS_SPEED(harness_tm, "HarnessFst", tm_core, true);

HELIOS_SPEED(bare_top, "Bare", helios_top, false);
HELIOS_SPEED(bare_top, "BareFst", helios_top, true);
HELIOS_SPEED(harness_top, "Harness", helios_top, false);
HELIOS_SPEED(harness_top, "HarnessFst", helios_top, true);

BENCHMARK_MAIN();
