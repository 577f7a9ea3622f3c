// SPDX-License-Identifier: Apache-2.0
// Reproduces the test images of vectors/ from Debian's opencv-doc package (OpenCV's
// samples/data). See vectors/README.md.
//
//   golden_make_vectors [OPENCV_DATA_DIR [OUT_DIR]]
//
// OPENCV_DATA_DIR defaults to /usr/share/doc/opencv-doc/examples/data, OUT_DIR to the
// source tree's vectors/. Not run by any test.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace {

cv::Mat load(const std::string& path, int flags) {
    cv::Mat m = cv::imread(path, flags);
    if (m.empty()) throw std::runtime_error("cannot read " + path);
    return m;
}

void save(const std::string& dir, const std::string& name, const cv::Mat& m) {
    const std::string path = dir + "/" + name;
    if (!cv::imwrite(path, m, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
        throw std::runtime_error("cannot write " + path);
    }
    std::printf("%-24s %4dx%-4d %d channel(s) %8ju bytes\n", name.c_str(), m.cols, m.rows,
                m.channels(), static_cast<uintmax_t>(std::filesystem::file_size(path)));
}

}  // namespace

int main(int argc, char** argv) {
    const std::string src = argc > 1 ? argv[1] : "/usr/share/doc/opencv-doc/examples/data";
    const std::string out = argc > 2 ? argv[2] : HELIOS_VECTORS_DIR;
    try {
        // Grayscale as decoded by OpenCV (libjpeg's own grayscale output for IMREAD_GRAYSCALE).
        const cv::Mat aero1 = load(src + "/aero1.jpg", cv::IMREAD_GRAYSCALE);
        const cv::Mat aero3 = load(src + "/aero3.jpg", cv::IMREAD_GRAYSCALE);
        save(out, "aero1_640x480.png", aero1);
        save(out, "aero3_640x480.png", aero3);
        // Odd-sized crops of aero1: the windows of these sizes with the most Harris features
        // (golden model, NMS on), found once by an exhaustive search over all positions.
        save(out, "aero1_crop_61x23.png", aero1(cv::Rect(17, 352, 61, 23)));
        save(out, "aero1_crop_17x9.png", aero1(cv::Rect(13, 252, 17, 9)));
        // Color vector for the RGB565 path: 512x480 -> 160x120 (aspect not kept), INTER_AREA.
        const cv::Mat fruits = load(src + "/fruits.jpg", cv::IMREAD_COLOR);
        cv::Mat small;
        cv::resize(fruits, small, cv::Size(160, 120), 0, 0, cv::INTER_AREA);
        save(out, "fruits_160x120.png", small);  // imwrite stores BGR Mats as RGB PNG
    } catch (const std::exception& e) {
        std::fprintf(stderr, "golden_make_vectors: %s\n", e.what());
        return 1;
    }
    return 0;
}
