// SPDX-License-Identifier: Apache-2.0
// The shipped PNG test vectors read through libpng's simplified API.
#include "helios/tb/vectors.hpp"

#include <png.h>

#include <opencv2/imgproc.hpp>

#include <memory>
#include <stdexcept>
#include <vector>

namespace helios::tb::vectors {

cv::Mat load_png(const std::string& path, Channels channels) {
    png_image img{};
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, path.c_str()))
        throw std::runtime_error("cannot read test vector " + path + ": " + img.message);
    // Frees libpng's state on every path out, the throws included.
    const std::unique_ptr<png_image, void (*)(png_image*)> guard(&img, png_image_free);
    const bool color = (img.format & PNG_FORMAT_FLAG_COLOR) != 0;
    const bool alpha = (img.format & PNG_FORMAT_FLAG_ALPHA) != 0;
    // A colour file read as gray goes through cv::cvtColor (libpng's own colour-to-gray formula
    // is not OpenCV's); gray read as colour is the gray replicated, as cv::imread does it.
    if (alpha) throw std::runtime_error("test vector " + path + " is not 8-bit RGB or grayscale");
    img.format = color ? PNG_FORMAT_BGR : PNG_FORMAT_GRAY;
    cv::Mat m(static_cast<int>(img.height), static_cast<int>(img.width), color ? CV_8UC3 : CV_8UC1);
    if (!png_image_finish_read(&img, nullptr, m.data, static_cast<png_int_32>(m.step[0]), nullptr))
        throw std::runtime_error("cannot decode test vector " + path + ": " + img.message);
    if (color && channels == Channels::kGray) {
        cv::Mat gray;
        cv::cvtColor(m, gray, cv::COLOR_BGR2GRAY);
        return gray;
    }
    if (color || channels == Channels::kGray) return m;
    cv::Mat bgr;
    cv::merge(std::vector<cv::Mat>{m, m, m}, bgr);
    return bgr;
}

cv::Mat load(const std::string& name, Channels channels) {
    return load_png(std::string(HELIOS_VECTORS_DIR) + "/" + name, channels);
}

}  // namespace helios::tb::vectors
