// SPDX-License-Identifier: Apache-2.0
// Wall-clock speed of the golden back end (docs/performance.md): the whole hover chain of a
// 640x480 frame (device and main loop), each stage alone, and beside each stage the OpenCV
// function doing the same work on one thread (the golden models' target: within 3x of it).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/formats/harris.hpp"
#include "helios/golden/harris.hpp"
#include "helios/golden/hsv.hpp"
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

// OpenCV's functions on one thread, as the golden models run.
cv::Mat rgb565_mat(const std::vector<uint16_t>& px) {
    return cv::Mat(480, 640, CV_8UC2, const_cast<uint16_t*>(px.data()));
}

void BM_OpenCvGray640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    const cv::Mat src = rgb565_mat(sequence().rgb565[1]);
    cv::Mat gray;
    for (auto _ : state) {
        cv::cvtColor(src, gray, cv::COLOR_BGR5652GRAY);
        benchmark::DoNotOptimize(gray.data);
    }
}
BENCHMARK(BM_OpenCvGray640x480)->Unit(benchmark::kMillisecond);

void BM_Rgb565ToHsv640x480(benchmark::State& state) {
    const Sequence& s = sequence();
    for (auto _ : state) benchmark::DoNotOptimize(golden::rgb565_to_hsv(s.rgb565[1], 640, 480));
}
BENCHMARK(BM_Rgb565ToHsv640x480)->Unit(benchmark::kMillisecond);

// RGB565 to 8-bit BGR, then to HSV: OpenCV has no direct RGB565 to HSV conversion.
void BM_OpenCvHsv640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    const cv::Mat src = rgb565_mat(sequence().rgb565[1]);
    cv::Mat bgr, hsv;
    for (auto _ : state) {
        cv::cvtColor(src, bgr, cv::COLOR_BGR5652BGR);
        cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
        benchmark::DoNotOptimize(hsv.data);
    }
}
BENCHMARK(BM_OpenCvHsv640x480)->Unit(benchmark::kMillisecond);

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

// The response alone (3x3 Sobel, 3x3 box, k = 0.04, in float): the golden model's run adds the
// threshold, the non-maximum suppression and the feature words.
void BM_OpenCvCornerHarris640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    const cv::Mat& g = sequence().gray[1];
    cv::Mat r;
    for (auto _ : state) {
        cv::cornerHarris(g, r, 3, 3, 0.04);
        benchmark::DoNotOptimize(r.data);
    }
}
BENCHMARK(BM_OpenCvCornerHarris640x480)->Unit(benchmark::kMillisecond);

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

// The same searches with cv::matchTemplate (TM_SQDIFF, float) and cv::minMaxLoc: each
// feature's 8x8 template (columns x-3 .. x+4, rows y-3 .. y+4) over the 64x32 area about it in
// the next frame (docs/tm.md section 1), the area clamped into the image rather than cut, so
// every feature costs the full 1,425 windows (an upper bound on the golden model's work).
void BM_OpenCvMatchTemplate640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    const Sequence& s = sequence();
    const auto f = features_of(s.gray[0]);
    cv::Mat res;
    for (auto _ : state) {
        for (const golden::TmFeature& p : f) {
            const int tx = std::clamp(p.x - 3, 0, 640 - 8), ty = std::clamp(p.y - 3, 0, 480 - 8);
            const int sx = std::clamp(p.x - 31, 0, 640 - 64),
                      sy = std::clamp(p.y - 15, 0, 480 - 32);
            cv::matchTemplate(s.gray[1](cv::Rect(sx, sy, 64, 32)),
                              s.gray[0](cv::Rect(tx, ty, 8, 8)), res, cv::TM_SQDIFF);
            double lo = 0;
            cv::Point at;
            cv::minMaxLoc(res, &lo, nullptr, &at);
            benchmark::DoNotOptimize(lo);
        }
    }
    state.counters["features"] = static_cast<double>(f.size());
}
BENCHMARK(BM_OpenCvMatchTemplate640x480)->Unit(benchmark::kMillisecond);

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
