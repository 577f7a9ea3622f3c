// SPDX-License-Identifier: Apache-2.0
// Prints the accuracy tables of docs/estimation.md (synthetic, seeded; takes a seed argument).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "helios/experiments/synthetic_sequence.hpp"
#include "helios/sw/estimation/ransac.hpp"
#include "helios/sw/estimation/subpixel.hpp"
#include "helios/sw/tracking/brown_conrady.hpp"
#include "helios/sw/tracking/radial_quadratic.hpp"
#include "helios_sw_test/ssd_matcher.hpp"
#include "helios_sw_test/synthetic_pairs.hpp"

using namespace helios::sw;
using helios::experiments::SyntheticSequence;
using helios_sw_test::error_of;

namespace {

struct Tally {
    double theta = 0, scale = 0, corner = 0, us = 0;
    int fails = 0, n = 0;
    void add(const std::optional<Similarity>& est, const Similarity& truth, double us_taken,
             double w = 640, double h = 480) {
        ++n;
        us += us_taken;
        if (!est) {
            ++fails;
            return;
        }
        const auto e = error_of(*est, truth, w, h);
        if (e.corner_px > 5.0) {
            ++fails;
            return;
        }  // a wrong consensus, counted apart
        theta += e.theta_deg;
        scale += e.scale;
        corner += e.corner_px;
    }
    void row(const char* name) const {
        const int ok = n - fails;
        std::printf("| %-34s | %8.4f | %8.4f | %8.3f | %4d/%d | %8.1f |\n", name,
                    ok ? theta / ok : 0, ok ? 100 * scale / ok : 0, ok ? corner / ok : 0, fails, n,
                    us / n);
    }
};

template <typename F>
auto timed(F&& f, double& us) {
    const auto t0 = std::chrono::steady_clock::now();
    auto r = f();
    us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

void header() {
    std::printf("| %-34s | %8s | %8s | %8s | %6s | %8s |\n", "method", "dθ (°)", "ds (%)", "px RMS",
                "fails", "µs");
    std::printf("|%s|---------:|---------:|---------:|-------:|---------:|\n",
                std::string(36, '-').c_str());
}

void synthetic_table(uint64_t seed, int trials) {
    std::printf(
        "\n### Synthetic pairs: 100 pairs, integer coordinates, inlier noise 0.5 px, %d trials\n\n",
        trials);
    for (double ratio : {0.0, 0.3, 0.6, 0.8, 0.9}) {
        std::mt19937_64 rng(seed + static_cast<uint64_t>(ratio * 100));
        helios_sw_test::PairScenario sc;
        sc.outlier_ratio = ratio;
        sc.quantise = true;
        Tally thesis, fixed, dflt, cvt;
        for (int t = 0; t < trials; ++t) {
            const Similarity truth = helios_sw_test::random_motion(rng);
            const auto set = helios_sw_test::make_pairs(sc, truth, rng);
            RansacConfig cfg;
            cfg.seed = rng();
            double us;
            RansacConfig th = cfg;
            th.refine_lsq = false;
            th.subpixel = false;
            auto a = timed([&] { return estimate_similarity_ransac(set.pairs, th); }, us);
            thesis.add(a.estimate, truth, us);
            RansacConfig fx = cfg;
            fx.mode = IterationMode::kFixed;
            fx.iterations = 500;
            auto f = timed([&] { return estimate_similarity_ransac(set.pairs, fx); }, us);
            fixed.add(f.estimate, truth, us);
            auto b = timed([&] { return estimate_similarity_ransac(set.pairs, cfg); }, us);
            dflt.add(b.estimate, truth, us);
            auto o = timed(
                [&] { return helios_sw_test::opencv_similarity(set.pairs, cfg.inlier_threshold); },
                us);
            cvt.add(o, truth, us);
        }
        std::printf("\n%.0f %% outliers:\n\n", ratio * 100);
        header();
        thesis.row("thesis (best pair, adaptive)");
        fixed.row("helios, LS, fixed 500 samples");
        dflt.row("helios default (adaptive + LS)");
        cvt.row("cv::estimateAffinePartial2D");
    }
}

void matched_table(uint64_t seed, int trials) {
    std::printf("\n### Matched texture (reference 8x8 SSD matcher, 320x240, %d frame pairs)\n\n",
                trials);
    std::mt19937_64 rng(seed);
    const cv::Mat base = helios_sw_test::random_texture(rng, 320, 240);
    Tally none, sub, lsq, both, cv_int, cv_sub;
    double match_int = 0, match_sub = 0;
    int matches = 0;
    for (int t = 0; t < trials; ++t) {
        std::uniform_real_distribution<double> th(-0.03, 0.03), sc(0.98, 1.02), d(-6, 6);
        const Similarity truth = Similarity::about({160, 120}, th(rng), sc(rng), d(rng), d(rng));
        const SyntheticSequence seq(base, {truth});
        const auto pairs = helios_sw_test::match_frames(seq.frame(0), seq.frame(1), 80);
        for (const auto& rec : pairs) {
            const PointPair p = integer_points(rec);
            const Point2 q = truth.apply(p.from());
            const auto r = refine_subpixel(rec);
            if (distance(p.to(), q) < 2) {  // only true matches measure the sub-pixel step
                match_int += distance(p.to(), q);
                match_sub += distance(r.to(), q);
                ++matches;
            }
        }
        RansacConfig cfg;
        cfg.seed = rng();
        double us;
        auto run = [&](bool s, bool l, Tally& tally) {
            RansacConfig c = cfg;
            c.subpixel = s;
            c.refine_lsq = l;
            auto r = timed([&] { return estimate_similarity_ransac(pairs, c); }, us);
            tally.add(r.estimate, truth, us, 320, 240);
        };
        run(false, false, none);
        run(true, false, sub);
        run(false, true, lsq);
        run(true, true, both);
        auto o =
            timed([&] { return helios_sw_test::opencv_similarity(integer_points(pairs)); }, us);
        cv_int.add(o, truth, us, 320, 240);
        const auto refined = refine_subpixel(pairs);
        auto o2 = timed([&] { return helios_sw_test::opencv_similarity(refined); }, us);
        cv_sub.add(o2, truth, us, 320, 240);
    }
    std::printf("Mean error of true matches: integer %.3f px, sub-pixel %.3f px (%d matches)\n\n",
                match_int / matches, match_sub / matches, matches);
    header();
    none.row("thesis (integer, best pair)");
    sub.row("sub-pixel only");
    lsq.row("least squares only");
    both.row("helios default (sub-pixel + LS)");
    cv_int.row("OpenCV on integer matches");
    cv_sub.row("OpenCV on sub-pixel matches");
}

std::vector<Point2> grid(double w, double h, double step) {
    std::vector<Point2> g;
    for (double y = 0; y <= h; y += step)
        for (double x = 0; x <= w; x += step) g.push_back({x, y});
    return g;
}

void distortion_table() {
    const auto file = std::filesystem::path(HELIOS_OPENCV_SAMPLE_DATA) / "left_intrinsics.yml";
    const BrownConrady bc = load_brown_conrady(file);
    std::printf("\n### Distortion (%s)\n\n", file.filename().c_str());
    const cv::Matx33d K(bc.fx, 0, bc.cx, 0, bc.fy, bc.cy, 0, 0, 1);
    const cv::Vec<double, 5> D(bc.k1, bc.k2, bc.p1, bc.p2, bc.k3);
    const auto g = grid(640, 480, 10);
    std::vector<cv::Point2d> src, dst200, dst5;
    for (const auto& p : g) src.emplace_back(p.x, p.y);
    cv::undistortPoints(src, dst200, K, D, cv::noArray(), K,
                        cv::TermCriteria(cv::TermCriteria::COUNT, 200, 0));
    cv::undistortPoints(src, dst5, K, D, cv::noArray(), K);
    double worst = 0, worst5 = 0, maxcorr = 0;
    std::vector<Point2> u;
    for (std::size_t i = 0; i < g.size(); ++i) {
        u.push_back(bc.undistort(g[i]));
        worst = std::max(worst, distance(u.back(), {dst200[i].x, dst200[i].y}));
        worst5 = std::max(worst5, std::hypot(dst5[i].x - dst200[i].x, dst5[i].y - dst200[i].y));
        maxcorr = std::max(maxcorr, distance(u.back(), g[i]));
    }
    std::printf(
        "Grid of %zu distorted pixels (every 10 px over 640x480). Largest correction %.1f px.\n",
        g.size(), maxcorr);
    std::printf("helios Brown-Conrady vs cv::undistortPoints (200 iterations): max %.2e px\n",
                worst);
    std::printf("cv::undistortPoints default (5 iterations) vs converged: max %.3f px\n\n", worst5);
    std::printf(
        "| quadratic fit (thesis eq 5.6) | α1 | α2 | α3 | radial RMS px | RMS px | max px |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|\n");
    auto row = [&](const char* name, const std::vector<Point2>& target, double cx, double cy) {
        const auto f = fit_quadratic_radial(g, target, cx, cy);
        std::printf("| %s | %.4e | %.6f | %.4f | %.3f | %.3f | %.3f |\n", name, f->model.alpha1,
                    f->model.alpha2, f->model.alpha3, f->rms_radial_px, f->rms_px, f->max_px);
    };
    row("about image centre (320, 240), as the thesis", u, 320, 240);
    row("about the principal point", u, bc.cx, bc.cy);
    BrownConrady radial = bc;
    radial.p1 = radial.p2 = 0;
    std::vector<Point2> ur;
    for (const auto& p : g) ur.push_back(radial.undistort(p));
    row("principal point, p1 = p2 = 0 (radial only)", ur, bc.cx, bc.cy);
    // Within the central region only (the thesis's dots are mostly there).
    std::vector<Point2> gc, uc;
    for (std::size_t i = 0; i < g.size(); ++i)
        if (std::hypot(g[i].x - 320, g[i].y - 240) <= 200) {
            gc.push_back(g[i]);
            uc.push_back(u[i]);
        }
    const auto fc = fit_quadratic_radial(gc, uc, 320, 240);
    std::printf(
        "| image centre, points within r <= 200 px only | %.4e | %.6f | %.4f | %.3f | %.3f | %.3f "
        "|\n",
        fc->model.alpha1, fc->model.alpha2, fc->model.alpha3, fc->rms_radial_px, fc->rms_px,
        fc->max_px);
}

}  // namespace

int main(int argc, char** argv) {
    const uint64_t seed = argc > 1 ? std::stoull(argv[1], nullptr, 0) : 20240601;
    const int trials = argc > 2 ? std::atoi(argv[2]) : 200;
    std::printf("helios_sw_accuracy seed=%llu trials=%d\n", static_cast<unsigned long long>(seed),
                trials);
    synthetic_table(seed, trials);
    matched_table(seed, std::max(10, trials / 10));
    distortion_table();
    return 0;
}
