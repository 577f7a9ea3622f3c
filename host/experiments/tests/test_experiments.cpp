// SPDX-License-Identifier: Apache-2.0
// Controlled-motion experiments: motion design, rendering, metrics, front ends, and shortened
// runs with accuracy bounds (ours against the thesis and both OpenCV pipelines).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <numeric>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "helios/experiments/metrics.hpp"
#include "helios/experiments/motion.hpp"
#include "helios/experiments/pipelines.hpp"
#include "helios/experiments/report.hpp"
#include "helios/experiments/runner.hpp"
#include "helios/experiments/scene.hpp"
#include "helios/golden/tm.hpp"
#include "helios/sw/estimation/search_prediction.hpp"

namespace hx = helios::experiments;
namespace sw = helios::sw;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const cv::Size kFrame{640, 480};
const sw::Point2 kCentre{319.5, 239.5};

cv::Mat load_source(const std::string& name = "aloeL.jpg") {
    const std::string path = std::string(HELIOS_OPENCV_SAMPLE_DATA) + "/" + name;
    cv::Mat m = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (m.empty()) ADD_FAILURE() << "cannot read " << path << " (package opencv-doc)";
    return m;
}

// Largest displacement of any frame pixel (the four corners bound it) under one step, split
// into its horizontal and vertical parts.
std::pair<double, double> max_corner_shift(const sw::Similarity& s) {
    double mx = 0.0, my = 0.0;
    for (const sw::Point2 p :
         {sw::Point2{0, 0}, sw::Point2{639, 0}, sw::Point2{0, 479}, sw::Point2{639, 479}}) {
        const sw::Point2 q = s.apply(p);
        mx = std::max(mx, std::abs(q.x - p.x));
        my = std::max(my, std::abs(q.y - p.y));
    }
    return {mx, my};
}

}  // namespace

TEST(SpeedProfile, SumsToOneSymmetricWithSoftEnds) {
    const auto w = hx::speed_profile(40);
    ASSERT_EQ(w.size(), 40u);
    EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-12);
    for (std::size_t k = 0; k < w.size(); ++k) EXPECT_NEAR(w[k], w[w.size() - 1 - k], 1e-15);
    const double peak = *std::max_element(w.begin(), w.end());
    EXPECT_LT(w.front(), 0.05 * peak);  // starts almost at rest
    // Mean over peak is 0.75 for 25 % ramps (the frame counts in motion.cpp rely on it).
    EXPECT_NEAR((1.0 / 40.0) / peak, 0.75, 0.01);
    const auto flat = hx::speed_profile(8, 0.0);
    for (double v : flat) EXPECT_DOUBLE_EQ(v, 1.0 / 8.0);
    EXPECT_TRUE(hx::speed_profile(0).empty());
    EXPECT_THROW(hx::speed_profile(4, 0.6), std::invalid_argument);
}

TEST(Motion, LegsAddUpToTheThesisTotals) {
    const auto check = [](const hx::Experiment& e, double truth) -> hx::Totals {
        const hx::Motion m = hx::build_motion(kCentre, e.legs);
        EXPECT_EQ(m.leg_ends.size(), e.legs.size());
        sw::Similarity c;
        std::vector<double> curve{hx::curve_value(e.quantities[0], c, kCentre)};
        for (const auto& s : m.steps) {
            c = s.compose(c);
            curve.push_back(hx::curve_value(e.quantities[0], c, kCentre));
        }
        const hx::Totals t = hx::totals(curve, m.leg_ends);
        EXPECT_NEAR(t.total, truth, 1e-9 * truth) << e.name;
        EXPECT_NEAR(t.total, e.thesis_truth, 1e-9 * truth) << e.name;
        // Every leg goes one way, so the frame-by-frame path is the same figure.
        EXPECT_NEAR(t.path, t.total, 1e-9 * truth) << e.name;
        return t;
    };
    EXPECT_NEAR(check(hx::thesis_rotation(), 636.0).net, 636.0, 1e-9);
    const hx::Totals s = check(hx::thesis_scale(), 4.08);
    EXPECT_NEAR(s.net, 1.36, 1e-12);  // 1 -> 2.36 -> 1 -> 2.36
    EXPECT_NEAR(check(hx::thesis_translation(), 225.0).net, 0.0, 1e-9);
}

TEST(Motion, EveryStepStaysInsideTheTemplateMatchingSearchArea) {
    // docs/tm.md: the zero-motion window is column 28..31 of 57 and row 12 of 25, so a match
    // can be found for shifts of up to 25 px horizontally and 12 px vertically.
    for (const hx::Experiment& e :
         {hx::thesis_rotation(), hx::thesis_scale(), hx::thesis_translation(), hx::short_rotation(),
          hx::short_scale(), hx::short_translation()}) {
        double mx = 0.0, my = 0.0;
        for (const auto& s : hx::build_motion(kCentre, e.legs).steps) {
            const auto [x, y] = max_corner_shift(s);
            mx = std::max(mx, x);
            my = std::max(my, y);
        }
        std::cout << "[ MEASURED ] " << e.name << ": largest step " << mx << " px horizontally, "
                  << my << " px vertically\n";
        EXPECT_LE(mx, 25.0) << e.name;
        EXPECT_LE(my, 11.0) << e.name;
    }
}

TEST(Motion, TheFastRotationLeavesTheSearchAreaWithoutPrediction) {
    // At the 4-degree peak the corners move 22 px vertically, the area reaches 12 rows; the
    // matcher's per-feature offsets for the same step leave at most a pixel (their rounding).
    double my = 0.0, residual = 0.0;
    for (const auto& s : hx::build_motion(kCentre, hx::fast_rotation().legs).steps) {
        my = std::max(my, max_corner_shift(s).second);
        const sw::SearchPrediction p = sw::search_prediction(s);
        for (const sw::Point2 c :
             {sw::Point2{3, 3}, sw::Point2{636, 3}, sw::Point2{3, 476}, sw::Point2{636, 476}}) {
            const helios::golden::TmOffset o = helios::golden::tm_offset(
                {static_cast<int>(c.x), static_cast<int>(c.y)}, {p.dx, p.dy, p.a, p.b});
            const sw::Point2 q = s.apply(c);
            residual = std::max({residual, std::abs(c.x + o.dx - q.x), std::abs(c.y + o.dy - q.y)});
        }
    }
    EXPECT_GT(my, 20.0);
    EXPECT_LE(residual, 1.0);
}

TEST(Scene, NoFrameOfAnyExperimentShowsTheSourceBorder) {
    const cv::Mat src = load_source();
    ASSERT_FALSE(src.empty());
    std::vector<hx::Experiment> all{hx::thesis_rotation(),
                                    hx::thesis_scale(),
                                    hx::thesis_translation(),
                                    hx::subpixel_translation(),
                                    hx::fast_rotation(),
                                    hx::zoom(),
                                    hx::wander()};
    for (const std::string& p : hx::extra_photographs())
        for (hx::Experiment& e : hx::photo_experiments(p)) all.push_back(std::move(e));
    for (const hx::Experiment& e : all) {
        const cv::Mat img = load_source(e.source);
        ASSERT_FALSE(img.empty()) << e.source;
        const hx::Scene scene(img, {e.frame_width, e.frame_height}, e.view_scale);
        sw::Similarity c;
        std::size_t k = 0;
        for (const auto& s :
             hx::build_motion(scene.frame_centre(), e.legs, e.ramp_fraction).steps) {
            c = s.compose(c);
            ++k;
            ASSERT_TRUE(scene.covers(c)) << e.name << " frame " << k;
        }
    }
    // And a pose that does show it is refused rather than rendered.
    const hx::Scene scene(src, kFrame, 1.0);
    EXPECT_FALSE(scene.covers(sw::Similarity::about(kCentre, 0.0, 0.5)));
    EXPECT_THROW((void)scene.render(sw::Similarity{0.0, 1.0, 400.0, 0.0}), std::domain_error);
}

TEST(Scene, FramesAreTheSourceMovedByTheMotion) {
    const cv::Mat src = load_source();
    ASSERT_FALSE(src.empty());
    const hx::Scene scene(src, kFrame, 1.0);
    // 1282 x 1110 source: frame 0 is the centred crop at (321, 315), exactly (integer offset).
    const cv::Mat f0 = scene.render(sw::Similarity::identity());
    EXPECT_EQ(cv::norm(f0, src(cv::Rect(321, 315, 640, 480)), cv::NORM_INF), 0.0);
    // A motion of (+7, -4) px moves the content right and up.
    const cv::Mat f1 = scene.render(sw::Similarity{0.0, 1.0, 7.0, -4.0});
    EXPECT_EQ(cv::norm(f1, src(cv::Rect(321 - 7, 315 + 4, 640, 480)), cv::NORM_INF), 0.0);
    // The caller's image is copied, not shared.
    cv::Mat mine = src.clone();
    const hx::Scene s2(mine, kFrame, 1.0);
    mine.setTo(0);
    EXPECT_EQ(cv::norm(s2.render({}), f0, cv::NORM_INF), 0.0);
}

TEST(Metrics, LegTotalsNetAndPath) {
    const std::vector<double> curve{0, 1, 3, 2.5, 3, 0};
    const std::vector<std::size_t> legs{2, 5};
    const hx::Totals t = hx::totals(curve, legs);
    EXPECT_DOUBLE_EQ(t.total, 6.0);  // 0 -> 3, 3 -> 0
    EXPECT_DOUBLE_EQ(t.net, 0.0);
    EXPECT_DOUBLE_EQ(t.path, 7.0);  // the wobble in the second leg counts only here
    EXPECT_THROW(hx::totals(curve, std::vector<std::size_t>{6}), std::out_of_range);
    EXPECT_DOUBLE_EQ(hx::error_percent(98.0, 100.0), 2.0);
    // A turn about the centre does not move the centre: no x translation.
    const auto turn = sw::Similarity::about(kCentre, 30 * kDeg, 1.2);
    EXPECT_NEAR(hx::curve_value(hx::Quantity::kTranslationX, turn, kCentre), 0.0, 1e-9);
    EXPECT_NEAR(hx::curve_value(hx::Quantity::kRotation, turn, kCentre), 30.0, 1e-12);
    EXPECT_DOUBLE_EQ(hx::curve_value(hx::Quantity::kScale, turn, kCentre), 1.2);
}

TEST(Pipelines, SimilarityFromOpenCvAffine) {
    const sw::Similarity s{0.3, 1.1, 5.0, -2.0};
    const double a = s.scale * std::cos(s.theta), b = s.scale * std::sin(s.theta);
    const cv::Mat m = (cv::Mat_<double>(2, 3) << a, -b, s.tx, b, a, s.ty);
    const auto r = hx::similarity_from_affine(m);
    ASSERT_TRUE(r.has_value());
    EXPECT_NEAR(r->theta, s.theta, 1e-12);
    EXPECT_NEAR(r->scale, s.scale, 1e-12);
    EXPECT_DOUBLE_EQ(r->tx, s.tx);
    EXPECT_DOUBLE_EQ(r->ty, s.ty);
    EXPECT_FALSE(hx::similarity_from_affine(cv::Mat()).has_value());
}

TEST(Pipelines, AnIntegerShiftIsFoundExactlyByEveryFrontEnd) {
    const cv::Mat src = load_source();
    ASSERT_FALSE(src.empty());
    const hx::Scene scene(src, kFrame, 1.0);
    const cv::Mat f0 = scene.render({}), f1 = scene.render(sw::Similarity{0.0, 1.0, 5.0, -3.0});
    const hx::HeliosPairs hp = hx::helios_pairs(f0, f1);
    ASSERT_GT(hp.pairs.size(), 300u);
    EXPECT_EQ(hp.features, hp.pairs.size() + hp.dropped);
    std::size_t exact = 0;
    for (const auto& p : hp.pairs)
        exact += (static_cast<int>(p.x2) - static_cast<int>(p.x) == 5 &&
                  static_cast<int>(p.y2) - static_cast<int>(p.y) == -3);
    std::cout << "[ MEASURED ] " << exact << " of " << hp.pairs.size() << " pairs exact\n";
    // Deterministic; measured 12 of 1,093 pairs off the true shift, bound +25%.
    EXPECT_LE(hp.pairs.size() - exact, 15u);
    // The image centre's shift, the angle and the scale (tx, ty are the origin's, where a
    // 1e-5 rad angle error already moves the answer by a hundredth of a pixel). Each bound is
    // the residual measured (the [ MEASURED ] lines) plus 25%.
    struct Tolerance {
        double centre_px, angle_rad, scale;
    };
    const auto expect_shift = [](const std::optional<sw::Similarity>& e, Tolerance tol,
                                 const char* who) {
        ASSERT_TRUE(e.has_value()) << who;
        const sw::Point2 c = e->apply(kCentre);
        std::cout << "[ MEASURED ] " << who << ": centre shift error (" << c.x - kCentre.x - 5.0
                  << ", " << c.y - kCentre.y + 3.0 << ") px, angle " << e->theta << ", scale - 1 "
                  << e->scale - 1.0 << "\n";
        EXPECT_NEAR(c.x - kCentre.x, 5.0, tol.centre_px) << who;
        EXPECT_NEAR(c.y - kCentre.y, -3.0, tol.centre_px) << who;
        EXPECT_NEAR(e->theta, 0.0, tol.angle_rad) << who;
        EXPECT_NEAR(e->scale, 1.0, tol.scale) << who;
    };
    // Measured: 0.0025 px, 1.55e-5 rad, 1.29e-5.
    expect_shift(sw::estimate_similarity_ransac(hp.pairs).estimate, {0.0031, 1.94e-5, 1.61e-5},
                 "ours");
    const auto corners = hx::opencv_harris_corners(f0, static_cast<int>(hp.features));
    EXPECT_EQ(corners.size(), hp.features);
    // Measured: 0.0053 px, 6.1e-6 rad, 3.29e-5.
    expect_shift(hx::opencv_tm_step(f0, f1, corners).estimate, {0.0067, 7.6e-6, 4.12e-5},
                 "OpenCV TM");
    // LK iterates to 0.01 px per feature and interpolates: close, not exact. Measured: 0.0125
    // px, 1.16e-5 rad, 9.64e-5.
    expect_shift(hx::opencv_lk_step(f0, f1, corners).estimate, {0.0157, 1.45e-5, 1.21e-4},
                 "OpenCV LK");
}

// The shortened experiments (same per-frame speeds as the full ones, fewer frames): the
// accumulated error of the total with both refinements must beat the thesis's figure by a wide
// margin and both OpenCV pipelines where the full runs do (docs/estimation.md section 9).
namespace {

hx::ExperimentResult run_short(const hx::Experiment& e) {
    const cv::Mat src = load_source(e.source);
    if (src.empty()) return {};
    hx::ExperimentResult r = hx::run_experiment(e, src);
    hx::print_result_table(std::cout, r);
    for (const auto& m : r.methods) {
        ::testing::Test::RecordProperty(
            std::string(hx::method_name(m.method)).substr(0, 40) + " error %",
            std::to_string(m.q().error_pct));
        EXPECT_EQ(m.unmeasured, 0u) << hx::method_name(m.method);
    }
    // The bounds below need more digits than the table's three decimals.
    std::cout << "[ MEASURED ] " << e.name << ", default chain, error %:";
    for (const auto& q : r.at(hx::Method::kDefault).quantities) std::cout << ' ' << q.error_pct;
    std::cout << '\n';
    return r;
}

double err(const hx::ExperimentResult& r, hx::Method m, std::size_t q = 0) {
    return r.at(m).q(q).error_pct;
}

}  // namespace

TEST(ShortExperiment, Rotation) {
    const hx::ExperimentResult r = run_short(hx::short_rotation());
    ASSERT_EQ(r.frames, 67u);
    EXPECT_NEAR(r.truth[0].total, 90.0, 1e-9);
    EXPECT_LT(err(r, hx::Method::kBoth), 0.040);  // measured 0.0323 %, +25%
    EXPECT_LT(err(r, hx::Method::kBoth), err(r, hx::Method::kThesis));
    EXPECT_LT(err(r, hx::Method::kBoth), err(r, hx::Method::kOpenCvTm));
    // Pyramidal LK is better than that chain (0.011 % against 0.032 %).
    EXPECT_LT(err(r, hx::Method::kOpenCvLk), 0.0135);  // measured 0.0108 %, +25%
    // Without keyframes: measured 0.021 %, +25%, still behind LK.
    EXPECT_LT(err(r, hx::Method::kPredicted), 0.027);
    EXPECT_LT(err(r, hx::Method::kPredicted), err(r, hx::Method::kBoth));
    // The default chain (keyframes): measured 0.00084 %, bound 1.25 x + 0.005.
    EXPECT_LT(err(r, hx::Method::kDefault), 0.0061);
    EXPECT_LT(err(r, hx::Method::kDefault), err(r, hx::Method::kOpenCvLk));
}

TEST(ShortExperiment, Scale) {
    const hx::ExperimentResult r = run_short(hx::short_scale());
    ASSERT_EQ(r.frames, 44u);
    EXPECT_NEAR(r.truth[0].total, 1.0, 1e-9);
    EXPECT_LT(err(r, hx::Method::kBoth), 0.121);  // measured 0.0968 %, +25%
    EXPECT_LT(err(r, hx::Method::kBoth), err(r, hx::Method::kOpenCvTm));
    EXPECT_LT(err(r, hx::Method::kBoth), err(r, hx::Method::kOpenCvLk));
    EXPECT_LT(err(r, hx::Method::kPredicted), 0.072);  // measured 0.057 %, +25%
    EXPECT_LT(err(r, hx::Method::kDefault), 0.0150);   // measured 0.0080 %, 1.25 x + 0.005
    EXPECT_LT(err(r, hx::Method::kDefault), err(r, hx::Method::kOpenCvLk));
}

TEST(ShortExperiment, Translation) {
    const hx::ExperimentResult r = run_short(hx::short_translation());
    ASSERT_EQ(r.frames, 50u);
    EXPECT_NEAR(r.truth[0].total, 112.5, 1e-9);
    EXPECT_LT(err(r, hx::Method::kBoth), 0.0168);  // measured 0.0135 %, +25%
    // The integer pipelines lose about 2 %: every sub-pixel part of a step is rounded away.
    // Measured 2.22 % and 2.03 %, bounds 25% below.
    EXPECT_GT(err(r, hx::Method::kThesis), 1.66);
    EXPECT_GT(err(r, hx::Method::kOpenCvTm), 1.52);
    EXPECT_LT(err(r, hx::Method::kBoth), err(r, hx::Method::kSubpixel));
    EXPECT_LT(err(r, hx::Method::kBoth), err(r, hx::Method::kOpenCvTm));
    EXPECT_LT(err(r, hx::Method::kBoth), err(r, hx::Method::kOpenCvLk));
    // Without keyframes: measured 0.056 % (0.06 px of 112.5), +25%; LK measures 0.036 %.
    EXPECT_LT(err(r, hx::Method::kPredicted), 0.070);
    // The default chain (keyframes): measured 0.00096 %, bound 1.25 x + 0.005.
    EXPECT_LT(err(r, hx::Method::kDefault), 0.0062);
    EXPECT_LT(err(r, hx::Method::kDefault), err(r, hx::Method::kOpenCvLk));
}

// Beyond the thesis (docs/estimation.md 9.6): the biases the previous chain had and the default
// chain removes, and the comparison with pyramidal LK. Bounds: the measured figure + 25 %; for
// the default chain's accumulated errors, which are near 0, 1.25 x the measured figure + 0.005
// percentage points (the tables' last digit).
namespace {

// The default chain's per-frame errors are at most LK's plus 25 %: the accumulated figure
// cannot hide errors that cancel.
void expect_step_errors_like_lk(const hx::ExperimentResult& r) {
    const hx::StepErrors& d = r.at(hx::Method::kDefault).rms;
    const hx::StepErrors& lk = r.at(hx::Method::kOpenCvLk).rms;
    EXPECT_LT(d.rotation_deg, 1.25 * lk.rotation_deg);
    EXPECT_LT(d.scale_pct, 1.25 * lk.scale_pct);
    EXPECT_LT(d.translation_px, 1.25 * lk.translation_px);
}

}  // namespace

TEST(ShortExperiment, SubpixelTranslation) {
    const hx::ExperimentResult r = run_short(hx::subpixel_translation(true));
    ASSERT_EQ(r.frames, 48u);
    EXPECT_NEAR(r.truth[0].total, 120.0, 1e-9);
    EXPECT_NEAR(r.truth[1].total, 36.0, 1e-9);
    // Pixel-locking: 0.75 px every frame, the parabola leaves 24 % of the y motion out (measured
    // 24.15 %, bound 25 % below); the gradient refinement frame to frame 2.60 %, LK 2.41 %: both
    // lose about 0.02 px a frame on these frames (docs/estimation.md 9.7). Keyframes: 0.00002 %.
    EXPECT_GT(err(r, hx::Method::kBoth, 1), 18.1);
    EXPECT_LT(err(r, hx::Method::kPredicted, 0), 0.041);  // measured 0.033 %
    EXPECT_LT(err(r, hx::Method::kPredicted, 1), 3.25);   // measured 2.60 %
    EXPECT_LT(err(r, hx::Method::kPredicted, 1), 1.25 * err(r, hx::Method::kOpenCvLk, 1));
    EXPECT_LT(err(r, hx::Method::kDefault, 0), 0.0051);  // measured 0.0000045 %
    EXPECT_LT(err(r, hx::Method::kDefault, 1), 0.0051);  // measured 0.000015 %
    EXPECT_LT(err(r, hx::Method::kDefault, 0), err(r, hx::Method::kOpenCvLk, 0));
    EXPECT_LT(err(r, hx::Method::kDefault, 1), err(r, hx::Method::kOpenCvLk, 1));
    expect_step_errors_like_lk(r);
}

TEST(ShortExperiment, FastRotation) {
    const hx::ExperimentResult r = run_short(hx::fast_rotation(true));
    EXPECT_NEAR(r.truth[0].total, 60.0, 1e-9);
    // The corners leave the search area: the previous chain takes edge minima as matches and
    // under-turns (measured 0.464 %, bound 25 % below); without keyframes 0.002 %, with them
    // (the default) 0.0018 %, LK 0.027 %.
    EXPECT_GT(err(r, hx::Method::kBoth), 0.348);
    EXPECT_LT(err(r, hx::Method::kPredicted), 0.01);  // measured 0.002 %, bound 0.01 %
    EXPECT_LT(err(r, hx::Method::kDefault), 0.0073);  // 1.25 x + 0.005
    EXPECT_LT(err(r, hx::Method::kDefault), err(r, hx::Method::kOpenCvLk));
    expect_step_errors_like_lk(r);
}

TEST(ShortExperiment, Zoom) {
    const hx::ExperimentResult r = run_short(hx::zoom(true));
    EXPECT_LT(err(r, hx::Method::kPredicted), 0.043);  // measured 0.034 %
    EXPECT_LT(err(r, hx::Method::kDefault), 0.0144);   // measured 0.0075 %, 1.25 x + 0.005
    EXPECT_LT(err(r, hx::Method::kDefault), err(r, hx::Method::kOpenCvLk));  // LK 0.169 %
    expect_step_errors_like_lk(r);
}

TEST(ShortExperiment, WanderWithNoise) {
    const hx::ExperimentResult r = run_short(hx::wander(true));
    ASSERT_EQ(r.experiment.quantities.size(), 4u);
    // Measured without keyframes: rotation 0.040 %, scale 0.018 %, x 0.124 %, y 0.211 % (LK
    // 0.041, 0.154, 0.115, 1.098 %); with them (the default) 0.00007, 0.0036, 0.0083, 0.0245 %.
    EXPECT_LT(err(r, hx::Method::kPredicted, 0), 0.050);
    EXPECT_LT(err(r, hx::Method::kPredicted, 1), 0.023);
    EXPECT_LT(err(r, hx::Method::kPredicted, 2), 0.155);
    EXPECT_LT(err(r, hx::Method::kPredicted, 3), 0.264);
    const double bound[] = {0.0051, 0.0095, 0.0154, 0.0357};
    for (std::size_t q = 0; q < 4; ++q) {
        EXPECT_LT(err(r, hx::Method::kDefault, q), bound[q]) << q;
        EXPECT_LT(err(r, hx::Method::kDefault, q), err(r, hx::Method::kOpenCvLk, q)) << q;
    }
    expect_step_errors_like_lk(r);
}

// The four on another photograph at 320 x 240 (graf1.png of opencv-doc).
TEST(ShortExperiment, OtherPhotograph) {
    const std::vector<hx::Experiment> es = hx::photo_experiments("graf1.png", true);
    ASSERT_EQ(es.size(), 4u);
    // Measured (without keyframes / LK): sub-pixel x 0.023 / 0.021 %, y 1.381 / 1.339 %; fast
    // rotation 0.027 / 0.505 %; zoom 0.009 / 0.078 %; wander rotation 0.053 / 0.172 %, scale
    // 0.329 / 1.212 %, x 0.228 / 0.750 %, y 0.196 / 0.869 %. With keyframes (the default):
    // 0.0002, 0.0015; 0.0016; 0.0108; 0.0111, 0.0083, 0.0461, 0.0071 %.
    const std::vector<std::vector<double>> bound{
        {0.029, 1.73}, {0.034}, {0.012}, {0.067, 0.412, 0.285, 0.245}};
    const std::vector<std::vector<double>> key_bound{
        {0.0053, 0.0069}, {0.0070}, {0.0185}, {0.0189, 0.0154, 0.0627, 0.0139}};
    for (std::size_t i = 0; i < es.size(); ++i) {
        const hx::ExperimentResult r = run_short(es[i]);
        for (std::size_t q = 0; q < bound[i].size(); ++q) {
            EXPECT_LT(err(r, hx::Method::kPredicted, q), bound[i][q]) << es[i].name << " " << q;
            EXPECT_LT(err(r, hx::Method::kDefault, q), key_bound[i][q]) << es[i].name << " " << q;
            EXPECT_LT(err(r, hx::Method::kDefault, q), err(r, hx::Method::kOpenCvLk, q))
                << es[i].name << " " << q;
        }
    }
}
