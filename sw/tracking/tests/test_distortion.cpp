// SPDX-License-Identifier: Apache-2.0
// Radial distortion: the thesis's quadratic inverse map and its fit; Brown-Conrady vs OpenCV.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "helios/sw/tracking/brown_conrady.hpp"
#include "helios/sw/tracking/radial_quadratic.hpp"

using namespace helios::sw;

namespace {

const std::filesystem::path kLeftIntrinsics =
    std::filesystem::path(HELIOS_OPENCV_SAMPLE_DATA) / "left_intrinsics.yml";

std::vector<Point2> image_grid(double w, double h, double step) {
    std::vector<Point2> g;
    for (double y = 0; y <= h; y += step)
        for (double x = 0; x <= w; x += step) g.push_back({x, y});
    return g;
}

std::vector<Point2> opencv_undistort(const BrownConrady& bc, const std::vector<Point2>& pts,
                                     cv::TermCriteria crit) {
    const cv::Matx33d K(bc.fx, 0, bc.cx, 0, bc.fy, bc.cy, 0, 0, 1);
    const cv::Vec<double, 5> D(bc.k1, bc.k2, bc.p1, bc.p2, bc.k3);
    std::vector<cv::Point2d> src, dst;
    for (const auto& p : pts) src.emplace_back(p.x, p.y);
    cv::undistortPoints(src, dst, K, D, cv::noArray(), K, crit);
    std::vector<Point2> out;
    for (const auto& p : dst) out.push_back({p.x, p.y});
    return out;
}

void write_file(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p) << text;
}

std::string load_error(const std::filesystem::path& p) {
    try {
        load_brown_conrady(p);
    } catch (const CalibrationError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(QuadraticRadial, DefaultIsIdentityAndCentreIsFixed) {
    const auto m = QuadraticRadialModel::centred(640, 480);
    for (const Point2 p : {Point2{0, 0}, Point2{639, 10}, Point2{5, 470}, Point2{320, 100}}) {
        const Point2 u = m.undistort(p);
        EXPECT_NEAR(u.x, p.x, 1e-12);
        EXPECT_NEAR(u.y, p.y, 1e-12);
    }
    const auto k = QuadraticRadialModel::centred(640, 480, 1e-3, 1.0, 3.0);
    EXPECT_EQ(k.undistort({320, 240}), (Point2{320, 240}));
}

TEST(QuadraticRadial, MovesPointsAlongTheirRayInEveryQuadrant) {
    // r' = 0.001 r^2 + r: a point at r = 100 goes to r' = 110 on the same ray, which checks the
    // sign handling of eqs 5.8/5.9 for x < 0 and the y flip of eqs 5.5/5.10.
    const auto m = QuadraticRadialModel::centred(640, 480, 1e-3, 1.0, 0.0);
    const Point2 c{320, 240};
    for (const Point2 d : {Point2{60, 80}, Point2{-60, 80}, Point2{-60, -80}, Point2{60, -80},
                           Point2{0, 100}, Point2{-100, 0}}) {
        const Point2 u = m.undistort({c.x + d.x, c.y + d.y});
        EXPECT_NEAR(u.x - c.x, 1.1 * d.x, 1e-9);
        EXPECT_NEAR(u.y - c.y, 1.1 * d.y, 1e-9);
    }
}

TEST(QuadraticRadial, FitRecoversKnownCoefficients) {
    const auto truth = QuadraticRadialModel::centred(640, 480, 2.5e-4, 0.97, 0.6);
    std::vector<Point2> d = image_grid(640, 480, 40), u;
    for (const auto& p : d) u.push_back(truth.undistort(p));
    const auto fit = fit_quadratic_radial(d, u, 320, 240);
    ASSERT_TRUE(fit);
    EXPECT_NEAR(fit->model.alpha1, truth.alpha1, 1e-12);
    EXPECT_NEAR(fit->model.alpha2, truth.alpha2, 1e-9);
    EXPECT_NEAR(fit->model.alpha3, truth.alpha3, 1e-7);
    EXPECT_LT(fit->rms_px, 1e-7);
    EXPECT_LT(fit->max_px, 1e-6);  // includes the centre point, which the model keeps fixed
}

TEST(QuadraticRadial, FitNeedsThreeRadii) {
    const std::vector<Point2> d{{330, 240}, {310, 240}}, u{{331, 240}, {309, 240}};
    EXPECT_FALSE(fit_quadratic_radial(d, u, 320, 240));
    // Many points, but all on one circle: one radius cannot fix a quadratic.
    const std::vector<Point2> d2{{330, 240}, {310, 240}, {320, 250}, {320, 230}};
    EXPECT_FALSE(fit_quadratic_radial(d2, d2, 320, 240));
}

TEST(BrownConrady, LoadsOpenCVSampleCalibration) {
    const BrownConrady bc = load_brown_conrady(kLeftIntrinsics);
    EXPECT_DOUBLE_EQ(bc.fx, 5.3591573396163199e+02);
    EXPECT_DOUBLE_EQ(bc.fy, 5.3591573396163199e+02);
    EXPECT_DOUBLE_EQ(bc.cx, 3.4228315473308373e+02);
    EXPECT_DOUBLE_EQ(bc.cy, 2.3557082909788173e+02);
    EXPECT_DOUBLE_EQ(bc.k1, -2.6637260909660682e-01);
    EXPECT_DOUBLE_EQ(bc.k2, -3.8588898922304653e-02);
    EXPECT_DOUBLE_EQ(bc.p1, 1.7831947042852964e-03);
    EXPECT_DOUBLE_EQ(bc.p2, -2.8122100441115472e-04);
    EXPECT_DOUBLE_EQ(bc.k3, 2.3839153080878486e-01);
    EXPECT_EQ(bc.image_width, 640);
    EXPECT_EQ(bc.image_height, 480);
}

TEST(BrownConrady, MatchesCvUndistortPointsOnAGrid) {
    const BrownConrady bc = load_brown_conrady(kLeftIntrinsics);
    const auto grid = image_grid(640, 480, 16);
    const auto ref = opencv_undistort(bc, grid, cv::TermCriteria(cv::TermCriteria::COUNT, 200, 0));
    double worst = 0, worst_default = 0, worst_roundtrip = 0;
    const auto ref5 =
        opencv_undistort(bc, grid, cv::TermCriteria(cv::TermCriteria::COUNT, 5, 0.01));
    for (std::size_t i = 0; i < grid.size(); ++i) {
        const Point2 u = bc.undistort(grid[i]);
        worst = std::max(worst, distance(u, ref[i]));
        worst_default = std::max(worst_default, distance(ref5[i], ref[i]));
        worst_roundtrip = std::max(worst_roundtrip, distance(bc.distort(u), grid[i]));
    }
    std::printf(
        "[ MEASURED ] Brown-Conrady vs cv::undistortPoints (200 it.): max %.3g px over %zu "
        "points; OpenCV's default 5 iterations leave up to %.3g px; distort(undistort(p)) "
        "returns within %.3g px\n",
        worst, grid.size(), worst_default, worst_roundtrip);
    EXPECT_LT(worst, 1e-6);
    EXPECT_LT(worst_roundtrip, 1e-6);
}

TEST(BrownConrady, DistortMatchesCvProjectPoints) {
    const BrownConrady bc = load_brown_conrady(kLeftIntrinsics);
    const cv::Matx33d K(bc.fx, 0, bc.cx, 0, bc.fy, bc.cy, 0, 0, 1);
    const cv::Vec<double, 5> D(bc.k1, bc.k2, bc.p1, bc.p2, bc.k3);
    for (const auto& p : image_grid(640, 480, 64)) {
        const std::vector<cv::Point3d> obj{{(p.x - bc.cx) / bc.fx, (p.y - bc.cy) / bc.fy, 1.0}};
        std::vector<cv::Point2d> img;
        cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D, img);
        const Point2 d = bc.distort(p);
        EXPECT_NEAR(d.x, img[0].x, 1e-9);
        EXPECT_NEAR(d.y, img[0].y, 1e-9);
    }
}

TEST(BrownConrady, QuadraticFitResidualOnLeftIntrinsics) {
    // The thesis's approach applied to a real calibration: distorted/undistorted pairs over the
    // whole image, undistorted by cv::undistortPoints (converged), then the three-coefficient fit.
    const BrownConrady bc = load_brown_conrady(kLeftIntrinsics);
    const auto d = image_grid(640, 480, 10);
    const auto u = opencv_undistort(bc, d, cv::TermCriteria(cv::TermCriteria::COUNT, 200, 0));
    const auto at_centre = fit_quadratic_radial(d, u, 320, 240);
    const auto at_pp = fit_quadratic_radial(d, u, bc.cx, bc.cy);
    ASSERT_TRUE(at_centre && at_pp);
    for (const auto* f : {&*at_centre, &*at_pp})
        std::printf(
            "[ MEASURED ] quadratic fit about (%.2f, %.2f): alpha = %.4g, %.6g, %.4g; "
            "radial RMS %.3f px; point RMS %.3f px, max %.3f px (%zu points)\n",
            f->model.cx, f->model.cy, f->model.alpha1, f->model.alpha2, f->model.alpha3,
            f->rms_radial_px, f->rms_px, f->max_px, f->points);
    // Regression bounds, not accuracy claims: the point RMS measured (docs/estimation.md 8.3;
    // deterministic, no random input) plus 25%.
    EXPECT_LT(at_pp->rms_px, at_centre->rms_px);
    EXPECT_LT(at_centre->rms_px, 4.75);  // measured 3.787 px
    EXPECT_LT(at_pp->rms_px, 1.75);      // measured 1.401 px
}

TEST(BrownConrady, BadFilesGiveOneLineErrors) {
    const auto dir = std::filesystem::path(::testing::TempDir()) / "helios_sw_yaml";
    std::filesystem::create_directories(dir);
    const auto missing = dir / "does_not_exist.yml";
    const auto garbage = dir / "garbage.yml";
    const auto nokey = dir / "nokey.yml";
    const auto shape = dir / "shape.yml";
    const auto rational = dir / "rational.yml";
    const auto huge = dir / "huge.yml";
    const auto sequence = dir / "sequence.yml";
    const auto directive = dir / "directive.yml";
    write_file(garbage, "%YAML:1.0\n---\ncamera_matrix: [ 1, 2\n  : : {{{\n");
    write_file(nokey, "%YAML:1.0\n---\nimage_width: 640\n");
    write_file(shape,
               "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 2\n   cols: 2\n   dt: d\n"
               "   data: [ 1., 0., 0., 1. ]\n");
    write_file(rational,
               "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
               "   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]\n"
               "distortion_coefficients: !!opencv-matrix\n   rows: 8\n   cols: 1\n   dt: d\n"
               "   data: [ 0.1, 0.01, 0., 0., 0., 0.2, 0., 0. ]\n");
    // A size OpenCV would allocate before reading the data (fuzz_calibration: 48 GB).
    write_file(huge,
               "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 1000000000\n"
               "   dt: d\n   data: [ 1. ]\n");
    // A document OpenCV parses but whose top level is not a map (fuzz_calibration).
    write_file(sequence, "%YAML:1.0\n- 1\n- 2\n");
    // A directive after the first line, on which OpenCV's parser never returns (fuzz_calibration).
    write_file(directive, "%YAML:1.0\n a: 1\n%YA-\n");
    const std::pair<std::filesystem::path, std::string> cases[] = {
        {missing, "no such file"},
        {garbage, "not valid OpenCV YAML"},
        {nokey, "missing key 'camera_matrix'"},
        {shape, "is not 3x3"},
        {rational, "rational/prism"},
        {huge, "is not an opencv-matrix of at most 16x16"},
        {sequence, "not an OpenCV calibration"},
        {directive, "a directive on line 3"},
    };
    for (const auto& [file, expect] : cases) {
        const std::string msg = load_error(file);
        EXPECT_NE(msg.find(expect), std::string::npos) << "got: " << msg;
        EXPECT_NE(msg.find(file.filename().string()), std::string::npos) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one line: " << msg;
    }
}
