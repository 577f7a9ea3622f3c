// SPDX-License-Identifier: Apache-2.0
// The camera front end's pixel arithmetic, written from docs/camera.md sections 3, 5 and 6.
#include "helios/golden/camera.hpp"

#include "helios/formats/color.hpp"

#include <algorithm>

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace helios::golden {

namespace {

namespace hc = formats::camera;

void check_bits(int bits, const char* what) {
    if (bits < 8 || bits > 16)
        throw std::invalid_argument(std::string(what) + ": bits = " + std::to_string(bits) +
                                    " is outside 8..16");
}

// The depth a `bits`-bit image is stored in.
int depth_for(int bits) {
    return bits == 8 ? CV_8U : CV_16U;
}

void check_image(const cv::Mat& m, int channels, int bits, const char* what) {
    check_bits(bits, what);
    if (m.empty() || m.channels() != channels || m.depth() != depth_for(bits))
        throw std::invalid_argument(std::string(what) + ": expected a " +
                                    (bits == 8 ? "CV_8U" : "CV_16U") + " image with " +
                                    std::to_string(channels) + " channel(s)");
}

// Any depth: the raw value at (x, y) of a one-channel CV_8U/CV_16U image.
int raw_at(const cv::Mat& raw, int x, int y) {
    return raw.depth() == CV_8U ? raw.at<uint8_t>(y, x) : raw.at<uint16_t>(y, x);
}

void put_rgb(cv::Mat& m, int x, int y, const Rgb& p) {
    if (m.depth() == CV_8U)
        m.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uint8_t>(p.r), static_cast<uint8_t>(p.g),
                                          static_cast<uint8_t>(p.b));
    else
        m.at<cv::Vec3w>(y, x) = cv::Vec3w(p.r, p.g, p.b);
}

// Section 3.2 at an interior site.
Rgb interior(const cv::Mat& raw, BayerPattern p, int x, int y) {
    auto v = [&](int dx, int dy) {
        return raw_at(raw, x + dx, y + dy);
    };
    const int c = v(0, 0);
    const int cross = (v(0, -1) + v(0, 1) + v(-1, 0) + v(1, 0) + 2) >> 2;
    const int diag = (v(-1, -1) + v(1, -1) + v(-1, 1) + v(1, 1) + 2) >> 2;
    const int horiz = (v(-1, 0) + v(1, 0) + 1) >> 1;
    const int vert = (v(0, -1) + v(0, 1) + 1) >> 1;
    auto rgb = [](int r, int g, int b) {
        return Rgb{static_cast<uint16_t>(r), static_cast<uint16_t>(g), static_cast<uint16_t>(b)};
    };
    switch (hc::site(p, x, y)) {
        case hc::Site::kRed:
            return rgb(c, cross, diag);
        case hc::Site::kBlue:
            return rgb(diag, cross, c);
        case hc::Site::kGreenRedRow:
            return rgb(horiz, c, vert);
        case hc::Site::kGreenBlueRow:
            return rgb(vert, c, horiz);
    }
    return {};
}

}  // namespace

cv::Mat bayer_mosaic(const cv::Mat& rgb, BayerPattern p) {
    if (rgb.empty() || rgb.channels() != 3 || (rgb.depth() != CV_8U && rgb.depth() != CV_16U))
        throw std::invalid_argument("bayer_mosaic: expected a CV_8UC3 or CV_16UC3 image");
    cv::Mat raw(rgb.rows, rgb.cols, CV_MAKETYPE(rgb.depth(), 1));
    for (int y = 0; y < rgb.rows; ++y)
        for (int x = 0; x < rgb.cols; ++x) {
            const Rgb c = rgb_at(rgb, x, y);
            uint16_t v = 0;
            switch (hc::site(p, x, y)) {
                case hc::Site::kRed:
                    v = c.r;
                    break;
                case hc::Site::kBlue:
                    v = c.b;
                    break;
                case hc::Site::kGreenRedRow:
                case hc::Site::kGreenBlueRow:
                    v = c.g;
                    break;
            }
            if (raw.depth() == CV_8U)
                raw.at<uint8_t>(y, x) = static_cast<uint8_t>(v);
            else
                raw.at<uint16_t>(y, x) = v;
        }
    return raw;
}

uint16_t widen_sample(uint8_t v, int bits) {
    check_bits(bits, "widen_sample");
    const int shift = bits - 8;
    return static_cast<uint16_t>((v << shift) | (v >> (8 - shift)));
}

cv::Mat widen_raw(const cv::Mat& raw8, int bits) {
    check_image(raw8, 1, 8, "widen_raw");
    check_bits(bits, "widen_raw");
    if (bits == 8) return raw8.clone();
    cv::Mat out(raw8.rows, raw8.cols, CV_16UC1);
    for (int y = 0; y < raw8.rows; ++y)
        for (int x = 0; x < raw8.cols; ++x)
            out.at<uint16_t>(y, x) = widen_sample(raw8.at<uint8_t>(y, x), bits);
    return out;
}

cv::Mat bayer_demosaic(const cv::Mat& raw, BayerPattern p) {
    if (raw.empty() || raw.channels() != 1 || (raw.depth() != CV_8U && raw.depth() != CV_16U))
        throw std::invalid_argument("bayer_demosaic: expected a CV_8UC1 or CV_16UC1 image");
    const int w = raw.cols, h = raw.rows;
    if (w < 3 || h < 3)
        throw std::invalid_argument("bayer_demosaic: a " + std::to_string(w) + "x" +
                                    std::to_string(h) + " frame is smaller than 3x3");
    cv::Mat out(h, w, CV_MAKETYPE(raw.depth(), 3));
    // Section 3.3: a border pixel is the nearest interior pixel.
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            put_rgb(out, x, y, interior(raw, p, std::clamp(x, 1, w - 2), std::clamp(y, 1, h - 2)));
    return out;
}

uint16_t balance_channel(uint16_t v, uint16_t gain, int bits) {
    check_bits(bits, "balance_channel");
    if (gain > hc::kGainMax)
        throw std::invalid_argument("balance_channel: gain " + std::to_string(gain) +
                                    " does not fit " + std::to_string(hc::kGainBits) + " bits");
    const uint64_t full = (uint64_t{1} << bits) - 1;
    const uint64_t half = uint64_t{1} << (hc::kGainFracBits - 1);
    const uint64_t scaled = (uint64_t{v} * gain + half) >> hc::kGainFracBits;
    return static_cast<uint16_t>(std::min(scaled, full));
}

cv::Mat color_balance(const cv::Mat& rgb, const Gains& gains, int bits) {
    check_image(rgb, 3, bits, "color_balance");
    cv::Mat out(rgb.size(), rgb.type());
    for (int y = 0; y < rgb.rows; ++y)
        for (int x = 0; x < rgb.cols; ++x) {
            const Rgb c = rgb_at(rgb, x, y);
            put_rgb(out, x, y,
                    {balance_channel(c.r, gains.r, bits), balance_channel(c.g, gains.g, bits),
                     balance_channel(c.b, gains.b, bits)});
        }
    return out;
}

uint16_t to_rgb565(const Rgb& p, int bits) {
    check_bits(bits, "to_rgb565");
    return formats::color::pack_rgb565({static_cast<uint8_t>(p.r >> (bits - 5)),
                                        static_cast<uint8_t>(p.g >> (bits - 6)),
                                        static_cast<uint8_t>(p.b >> (bits - 5))});
}

std::vector<uint16_t> rgb_to_rgb565(const cv::Mat& rgb, int bits) {
    check_image(rgb, 3, bits, "rgb_to_rgb565");
    std::vector<uint16_t> out;
    out.reserve(rgb.total());
    for (int y = 0; y < rgb.rows; ++y)
        for (int x = 0; x < rgb.cols; ++x) out.push_back(to_rgb565(rgb_at(rgb, x, y), bits));
    return out;
}

std::vector<uint16_t> camera_front(const cv::Mat& raw, BayerPattern p, const Gains& gains,
                                   int bits) {
    check_image(raw, 1, bits, "camera_front");
    return rgb_to_rgb565(color_balance(bayer_demosaic(raw, p), gains, bits), bits);
}

int opencv_bayer_code(BayerPattern p) {
    switch (p) {
        case BayerPattern::kRggb:
            return cv::COLOR_BayerRGGB2RGB;
        case BayerPattern::kGrbg:
            return cv::COLOR_BayerGRBG2RGB;
        case BayerPattern::kGbrg:
            return cv::COLOR_BayerGBRG2RGB;
        case BayerPattern::kBggr:
            return cv::COLOR_BayerBGGR2RGB;
    }
    throw std::invalid_argument("opencv_bayer_code: not a pattern");
}

std::vector<uint64_t> rgb_words(const cv::Mat& rgb, int bits) {
    check_image(rgb, 3, bits, "rgb_words");
    std::vector<uint64_t> out;
    out.reserve(rgb.total());
    for (int y = 0; y < rgb.rows; ++y)
        for (int x = 0; x < rgb.cols; ++x) out.push_back(hc::pack_rgb(rgb_at(rgb, x, y), bits));
    return out;
}

Rgb rgb_at(const cv::Mat& rgb, int x, int y) {
    if (rgb.depth() == CV_8U) {
        const cv::Vec3b v = rgb.at<cv::Vec3b>(y, x);
        return {v[0], v[1], v[2]};
    }
    const cv::Vec3w v = rgb.at<cv::Vec3w>(y, x);
    return {v[0], v[1], v[2]};
}

}  // namespace helios::golden
