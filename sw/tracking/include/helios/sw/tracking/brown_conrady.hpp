// SPDX-License-Identifier: Apache-2.0
// Brown-Conrady lens model (k1, k2, p1, p2, k3) as OpenCV calibrates it, loaded from its YAML.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "helios/sw/estimation/types.hpp"

namespace helios::sw {

// Thrown for any unusable calibration file; what() is one line naming the file and the fault.
class CalibrationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct BrownConrady {
    double fx = 1.0, fy = 1.0, cx = 0.0, cy = 0.0;
    double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;
    int image_width = 0;  // 0 when the file does not say
    int image_height = 0;

    // Undistorted pixel -> distorted pixel (the forward model, closed form).
    Point2 distort(Point2 undistorted) const;

    // Distorted pixel -> undistorted pixel with the same camera matrix, i.e.
    // cv::undistortPoints(..., K, D, noArray(), K). There is no closed form (Heikkila & Silven):
    // this is OpenCV's fixed-point iteration, run to convergence instead of OpenCV's default of
    // five steps, which leaves tenths of a pixel at the corners of a wide-angle image.
    Point2 undistort(Point2 distorted, int max_iterations = 100) const;
};

// Key names in the file. The defaults are what OpenCV's calibration sample writes
// (e.g. opencv-doc's left_intrinsics.yml); stereo files use M1/D1 or M2/D2.
struct CalibrationKeys {
    std::string camera_matrix = "camera_matrix";
    std::string distortion = "distortion_coefficients";
    std::string width = "image_width";    // optional
    std::string height = "image_height";  // optional
};

// Accepts 4 or 5 distortion coefficients (k3 = 0 when 4), or more when all beyond the fifth are
// zero; rejects a non-zero skew, which OpenCV's point functions ignore.
BrownConrady load_brown_conrady(const std::filesystem::path& file,
                                const CalibrationKeys& keys = {});

}  // namespace helios::sw
