// SPDX-License-Identifier: Apache-2.0
// Wall-clock speed of the golden back end (docs/performance.md): the whole hover chain of a
// 640x480 frame (device and main loop), and each stage alone.
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/formats/harris.hpp"
#include "helios/golden/harris.hpp"
#include "helios/golden/rgb565.hpp"
#include "helios/golden/streak.hpp"
#include "helios/golden/system_device.hpp"
#include "helios/golden/tm.hpp"
#include "helios/sw/system/firmware.hpp"

namespace {

using namespace helios;

// aero1 (640x480) and four views of it turned by 0.5 degrees, zoomed by 0.5 % and shifted by
// (2, -1) px per frame about its centre: the camera drifting over the scene.
struct Sequence {
    std::vector<cv::Mat> gray;
    std::vector<std::vector<uint16_t>> rgb565;
};

const Sequence& sequence() {
    static const Sequence seq = [] {
        const cv::Mat a = cv::imread(std::string(HELIOS_VECTORS_DIR) + "/aero1_640x480.png",
                                     cv::IMREAD_GRAYSCALE);
        if (a.empty()) throw std::runtime_error("cannot read aero1_640x480.png");
        Sequence s;
        for (int k = 0; k < 5; ++k) {
            cv::Mat M = cv::getRotationMatrix2D({319.5, 239.5}, 0.5 * k, 1.0 + 0.005 * k);
            M.at<double>(0, 2) += 2.0 * k;
            M.at<double>(1, 2) -= 1.0 * k;
            cv::Mat g, rgb;
            cv::warpAffine(a, g, M, a.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
            cv::cvtColor(g, rgb, cv::COLOR_GRAY2RGB);
            s.rgb565.push_back(golden::rgb888_to_rgb565(rgb));
            s.gray.push_back(golden::rgb565_to_gray(s.rgb565.back(), 640, 480));
        }
        return s;
    }();
    return seq;
}

// Device (gray, Harris, template matcher, colour path) and the main loop (RANSAC with
// sub-pixel and least-squares refinement, the accumulator, connected components, the tracker,
// the setpoint packet) on one frame after another.
void BM_HoverChain640x480(benchmark::State& state) {
    const Sequence& s = sequence();
    golden::GoldenDevice dev;
    sw::system::Firmware fw(dev, {});
    size_t k = 0, pairs = 0, features = 0, frames = 0;
    fw.step(s.rgb565[0], 640, 480);
    for (auto _ : state) {
        k = k % (s.rgb565.size() - 1) + 1;
        const sw::system::FrameRecord r = fw.step(s.rgb565[k], 640, 480);
        pairs += r.hw.pairs ? r.hw.pairs->pairs.size() : 0;
        features += r.hw.features;
        ++frames;
        benchmark::DoNotOptimize(r.packet_bytes.data());
    }
    state.counters["features/frame"] = static_cast<double>(features) / static_cast<double>(frames);
    state.counters["pairs/frame"] = static_cast<double>(pairs) / static_cast<double>(frames);
    state.counters["frames/s"] =
        benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HoverChain640x480)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_Rgb565ToGray640x480(benchmark::State& state) {
    const Sequence& s = sequence();
    golden::GoldenDevice dev;
    sw::system::Settings st;
    st.color_enable = false;
    st.features = sw::system::FeatureSource::kPriorityQueue;
    dev.configure(st);
    // The device's look-up table is internal; time the model's own image conversion instead.
    for (auto _ : state) benchmark::DoNotOptimize(golden::rgb565_to_gray(s.rgb565[1], 640, 480));
}
BENCHMARK(BM_Rgb565ToGray640x480)->Unit(benchmark::kMillisecond);

void BM_Harris640x480(benchmark::State& state) {
    const Sequence& s = sequence();
    for (auto _ : state) benchmark::DoNotOptimize(golden::harris(s.gray[1], {640, 480, 0, true}));
}
BENCHMARK(BM_Harris640x480)->Unit(benchmark::kMillisecond);

void BM_HarrisPlanes640x480(benchmark::State& state) {
    const Sequence& s = sequence();
    for (auto _ : state) benchmark::DoNotOptimize(golden::harris_planes(s.gray[1]));
}
BENCHMARK(BM_HarrisPlanes640x480)->Unit(benchmark::kMillisecond);

std::vector<golden::TmFeature> features_of(const cv::Mat& g) {
    std::vector<golden::TmFeature> f;
    for (uint32_t w : golden::harris(g, {640, 480, 0, true}).features) {
        const auto d = formats::harris::unpack(w);
        f.push_back({static_cast<int>(d.x), static_cast<int>(d.y)});
    }
    return f;
}

void BM_TemplateMatch640x480(benchmark::State& state) {
    const Sequence& s = sequence();
    const auto f = features_of(s.gray[0]);
    for (auto _ : state) benchmark::DoNotOptimize(golden::tm_match(s.gray[0], s.gray[1], f));
    state.counters["features"] = static_cast<double>(f.size());
}
BENCHMARK(BM_TemplateMatch640x480)->Unit(benchmark::kMillisecond);

void BM_TemplateMatchLiteral640x480(benchmark::State& state) {
    const Sequence& s = sequence();
    const auto f = features_of(s.gray[0]);
    for (auto _ : state)
        benchmark::DoNotOptimize(golden::tm_match_literal(s.gray[0], s.gray[1], f));
    state.counters["features"] = static_cast<double>(f.size());
}
BENCHMARK(BM_TemplateMatchLiteral640x480)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
