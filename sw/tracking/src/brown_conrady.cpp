// SPDX-License-Identifier: Apache-2.0
// Brown-Conrady forward/inverse mapping and its cv::FileStorage loader.
#include "helios/sw/tracking/brown_conrady.hpp"

#include <cmath>
#include <fstream>

#include <opencv2/core.hpp>

namespace helios::sw {

Point2 BrownConrady::distort(Point2 u) const {
    const double x = (u.x - cx) / fx, y = (u.y - cy) / fy;
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
    const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
    return {fx * xd + cx, fy * yd + cy};
}

Point2 BrownConrady::undistort(Point2 d, int max_iterations) const {
    const double x0 = (d.x - cx) / fx, y0 = (d.y - cy) / fy;
    double x = x0, y = y0;
    for (int i = 0; i < max_iterations; ++i) {
        const double r2 = x * x + y * y;
        const double icdist = 1.0 / (1.0 + r2 * (k1 + r2 * (k2 + r2 * k3)));
        // OpenCV gives up the same way: a negative factor means the point is beyond the fold of
        // the polynomial, where the model has no inverse.
        if (icdist < 0.0) return {x0 * fx + cx, y0 * fy + cy};
        const double dx = 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
        const double dy = p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
        const double nx = (x0 - dx) * icdist, ny = (y0 - dy) * icdist;
        const bool settled = std::abs(nx - x) <= 1e-16 && std::abs(ny - y) <= 1e-16;
        x = nx;
        y = ny;
        if (settled) break;
    }
    return {fx * x + cx, fy * y + cy};
}

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
    throw CalibrationError("calibration file '" + file.string() + "': " + what);
}

cv::Mat read_matrix(const cv::FileStorage& fs, const std::filesystem::path& file,
                    const std::string& key) {
    const cv::FileNode node = fs[key];
    if (node.empty() || node.isNone()) fail(file, "missing key '" + key + "'");
    // OpenCV allocates rows x cols before it reads the data: a corrupt size would be tens of
    // gigabytes (fuzz_calibration found one), so the size is checked first. A calibration's
    // matrices are 3x3 and at most 1x14.
    constexpr int kMaxSide = 16;
    const auto side = [&](const char* name) {
        const cv::FileNode n = node.isMap() ? node[name] : cv::FileNode();
        const int v = n.isInt() ? static_cast<int>(n) : 0;
        if (v < 1 || v > kMaxSide)
            fail(file, "key '" + key + "' is not an opencv-matrix of at most " +
                           std::to_string(kMaxSide) + "x" + std::to_string(kMaxSide));
    };
    side("rows");
    side("cols");
    cv::Mat m;
    try {
        node >> m;
    } catch (const cv::Exception&) {
        fail(file, "key '" + key + "' is not an opencv-matrix");
    }
    if (m.empty()) fail(file, "key '" + key + "' is not an opencv-matrix");
    cv::Mat d;
    m.convertTo(d, CV_64F);
    return d;
}

// OpenCV fails on a bad file in several ways: its parser and its readers assert
// (cv::Exception, whose what() spans several lines: file, line, function; fuzz_calibration found
// one on a top level that is not a map), and its parser can throw a standard exception too
// (fuzz_calibration: std::length_error from a corrupt scalar). Each is this file's fault, in one
// line: `what` and the line of the exception that says what is wrong.
template <class F>
auto file_faults(const std::filesystem::path& file, const char* what, F&& f) {
    try {
        return f();
    } catch (const CalibrationError&) {
        throw;
    } catch (const cv::Exception& e) {
        std::string msg = e.err.empty() ? std::string("unreadable") : e.err;
        for (char& c : msg)
            if (c == '\n' || c == '\r') c = ' ';
        fail(file, std::string(what) + " (" + msg + ")");
    } catch (const std::exception& e) {
        fail(file, std::string(what) + " (" + e.what() + ")");
    }
}

// OpenCV 4.6's YAML parser never returns on some files with a directive line ('%' first) after
// the first line (fuzz_calibration: "%YAML:1.0\n a: 1\n%YA-\n" loops for ever). YAML allows
// directives only before the document, and OpenCV writes its one on the first line, so a later
// one is this file's fault, found before the parser sees it.
void reject_late_directives(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) fail(file, "not readable");
    std::string line;
    for (size_t n = 1; std::getline(in, line); ++n)
        if (n > 1 && !line.empty() && line[0] == '%')
            fail(file, "not valid OpenCV YAML (a directive on line " + std::to_string(n) +
                           ", after the document's start)");
}

BrownConrady read_calibration(const cv::FileStorage& fs, const std::filesystem::path& file,
                              const CalibrationKeys& keys);

}  // namespace

BrownConrady load_brown_conrady(const std::filesystem::path& file, const CalibrationKeys& keys) {
    if (!std::filesystem::is_regular_file(file)) fail(file, "no such file");
    reject_late_directives(file);
    cv::FileStorage fs;
    file_faults(file, "not valid OpenCV YAML", [&] {
        if (!fs.open(file.string(), cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML))
            fail(file, "not readable as OpenCV YAML");
    });
    return file_faults(file, "not an OpenCV calibration",
                       [&] { return read_calibration(fs, file, keys); });
}

namespace {

BrownConrady read_calibration(const cv::FileStorage& fs, const std::filesystem::path& file,
                              const CalibrationKeys& keys) {
    const cv::Mat K = read_matrix(fs, file, keys.camera_matrix);
    if (K.rows != 3 || K.cols != 3) fail(file, "'" + keys.camera_matrix + "' is not 3x3");
    const cv::Mat D = read_matrix(fs, file, keys.distortion);
    if (D.rows != 1 && D.cols != 1) fail(file, "'" + keys.distortion + "' is not a vector");
    const int nd = static_cast<int>(D.total());
    if (nd < 4) fail(file, "'" + keys.distortion + "' has fewer than 4 coefficients");
    const auto* dc = D.ptr<double>();
    for (int i = 5; i < nd; ++i)
        if (dc[i] != 0.0)
            fail(file, "'" + keys.distortion + "' uses the rational/prism model (coefficient " +
                           std::to_string(i) + " is non-zero), which is not supported");

    BrownConrady bc;
    bc.fx = K.at<double>(0, 0);
    bc.fy = K.at<double>(1, 1);
    bc.cx = K.at<double>(0, 2);
    bc.cy = K.at<double>(1, 2);
    if (!(bc.fx > 0.0) || !(bc.fy > 0.0) || !std::isfinite(bc.cx) || !std::isfinite(bc.cy))
        fail(file, "'" + keys.camera_matrix + "' has no positive focal lengths");
    if (K.at<double>(0, 1) != 0.0)
        fail(file, "'" + keys.camera_matrix + "' has a skew, not supported");
    if (K.at<double>(1, 0) != 0.0 || K.at<double>(2, 0) != 0.0 || K.at<double>(2, 1) != 0.0 ||
        K.at<double>(2, 2) != 1.0)
        fail(file, "'" + keys.camera_matrix + "' is not a camera matrix (last row must be 0 0 1)");
    bc.k1 = dc[0];
    bc.k2 = dc[1];
    bc.p1 = dc[2];
    bc.p2 = dc[3];
    bc.k3 = nd >= 5 ? dc[4] : 0.0;
    for (double v : {bc.k1, bc.k2, bc.p1, bc.p2, bc.k3})
        if (!std::isfinite(v)) fail(file, "'" + keys.distortion + "' has a non-finite coefficient");

    const auto read_int = [&](const std::string& key) {
        const cv::FileNode n = fs[key];
        return (n.empty() || !n.isInt()) ? 0 : static_cast<int>(n);
    };
    bc.image_width = read_int(keys.width);
    bc.image_height = read_int(keys.height);
    return bc;
}

}  // namespace

}  // namespace helios::sw
