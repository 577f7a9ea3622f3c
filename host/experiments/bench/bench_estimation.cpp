// SPDX-License-Identifier: Apache-2.0
// Run times: helios RANSAC vs cv::estimateAffinePartial2D on the same pairs, and the per-frame
// parts.
#include <benchmark/benchmark.h>

#include <random>

#include "helios/sw/estimation/ransac.hpp"
#include "helios/sw/estimation/two_point_similarity.hpp"
#include "helios/sw/link/packet.hpp"
#include "helios/sw/tracking/brown_conrady.hpp"
#include "helios/sw/tracking/dot_tracker.hpp"
#include "helios/sw/tracking/radial_quadratic.hpp"
#include "helios_sw_test/synthetic_pairs.hpp"

using namespace helios::sw;

namespace {

helios_sw_test::PairSet pairs_for(int outlier_percent, std::size_t n = 100) {
    std::mt19937_64 rng(1234 + outlier_percent);
    helios_sw_test::PairScenario sc;
    sc.n = n;
    sc.outlier_ratio = outlier_percent / 100.0;
    sc.quantise = true;
    return helios_sw_test::make_pairs(sc, helios_sw_test::random_motion(rng), rng);
}

void BM_HeliosRansac(benchmark::State& st) {
    const auto set = pairs_for(static_cast<int>(st.range(0)));
    RansacConfig cfg;
    for (auto _ : st) {
        auto r = estimate_similarity_ransac(set.pairs, cfg);
        benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(BM_HeliosRansac)->Arg(0)->Arg(30)->Arg(60)->Arg(90)->Unit(benchmark::kMicrosecond);

void BM_HeliosRansacThesisOnly(benchmark::State& st) {
    // The thesis's algorithm alone: no sub-pixel step, no least squares.
    const auto set = pairs_for(static_cast<int>(st.range(0)));
    RansacConfig cfg;
    cfg.subpixel = false;
    cfg.refine_lsq = false;
    for (auto _ : st) {
        auto r = estimate_similarity_ransac(set.pairs, cfg);
        benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(BM_HeliosRansacThesisOnly)
    ->Arg(0)
    ->Arg(30)
    ->Arg(60)
    ->Arg(90)
    ->Unit(benchmark::kMicrosecond);

void BM_OpenCVEstimateAffinePartial2D(benchmark::State& st) {
    const auto set = pairs_for(static_cast<int>(st.range(0)));
    for (auto _ : st) {
        auto r = helios_sw_test::opencv_similarity(set.pairs);
        benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(BM_OpenCVEstimateAffinePartial2D)
    ->Arg(0)
    ->Arg(30)
    ->Arg(60)
    ->Arg(90)
    ->Unit(benchmark::kMicrosecond);

void BM_TwoPointSolve(benchmark::State& st) {
    const auto set = pairs_for(0, 2);
    for (auto _ : st) {
        auto s = solve_two_point(set.pairs[0], set.pairs[1]);
        benchmark::DoNotOptimize(s);
    }
}
BENCHMARK(BM_TwoPointSolve);

void BM_TwoDotTrackerStep(benchmark::State& st) {
    TwoDotTracker t;
    double k = 0;
    for (auto _ : st) {
        k += 1;
        auto e = t.step(
            {Point2{300 + std::sin(k / 50) * 100, 200}, Point2{340 + std::sin(k / 50) * 100, 200}});
        benchmark::DoNotOptimize(e);
    }
}
BENCHMARK(BM_TwoDotTrackerStep);

void BM_SetpointEncodeDecode(benchmark::State& st) {
    SetpointPacket p;
    p.pitch = 0.1;
    p.altitude_m = 1.8;
    for (auto _ : st) {
        const auto f = encode_setpoint(p);
        auto d = decode_setpoint(f);
        benchmark::DoNotOptimize(d);
    }
}
BENCHMARK(BM_SetpointEncodeDecode);

void BM_UndistortQuadratic(benchmark::State& st) {
    const auto m = QuadraticRadialModel::centred(640, 480, 2e-4, 0.98, 0.5);
    Point2 p{100, 50};
    for (auto _ : st) {
        auto u = m.undistort(p);
        benchmark::DoNotOptimize(u);
    }
}
BENCHMARK(BM_UndistortQuadratic);

void BM_UndistortBrownConrady(benchmark::State& st) {
    BrownConrady bc;
    bc.fx = bc.fy = 535.9;
    bc.cx = 342.3;
    bc.cy = 235.6;
    bc.k1 = -0.266;
    bc.k2 = -0.0386;
    bc.p1 = 0.00178;
    bc.p2 = -0.00028;
    bc.k3 = 0.238;
    Point2 p{20, 20};
    for (auto _ : st) {
        auto u = bc.undistort(p);
        benchmark::DoNotOptimize(u);
    }
}
BENCHMARK(BM_UndistortBrownConrady);

}  // namespace

BENCHMARK_MAIN();
