// SPDX-License-Identifier: Apache-2.0
// Test inputs of the color cores and their golden models: colors, photographs, targets, masks.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/golden/hsv_threshold.hpp"
#include "helios/golden/rgb565.hpp"
#include "helios/tb/vectors.hpp"

namespace helios::color_scenes {

struct Rgb565Frame {
    std::vector<uint16_t> pixels;
    int width = 0;
    int height = 0;
};

// All 65,536 words in one 256x256 frame, word = y * 256 + x.
inline Rgb565Frame every_color() {
    Rgb565Frame f{std::vector<uint16_t>(65536), 256, 256};
    for (uint32_t i = 0; i < 65536; ++i) f.pixels[i] = static_cast<uint16_t>(i);
    return f;
}

// A photograph from vectors/, truncated to RGB565 as a camera would deliver it.
inline Rgb565Frame photograph(const std::string& vectors_dir, const std::string& name) {
    cv::Mat bgr = helios::tb::vectors::load_png(vectors_dir + "/" + name,
                                                helios::tb::vectors::Channels::kColor);
    if (bgr.empty()) throw std::runtime_error("cannot read " + vectors_dir + "/" + name);
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return Rgb565Frame{golden::rgb888_to_rgb565(rgb), rgb.cols, rgb.rows};
}

// The thesis's settings for its target (Figure 5.4): red wraps through hue 0, then cyan.
inline std::vector<golden::HsvBounds> thesis_bounds() {
    return {{170, 10, 120, 255, 80, 255, true}, {80, 100, 120, 255, 80, 255, true}};
}

// Settings that find something in the photographs: orange-red (wrapping) and yellow-green.
inline std::vector<golden::HsvBounds> photo_bounds() {
    return {{165, 12, 60, 255, 50, 255, true}, {20, 45, 60, 255, 50, 255, true}};
}

struct TwoDotTarget {
    Rgb565Frame frame;
    cv::Point2d red_centre, cyan_centre;
    double radius = 0;
};

// A Figure 5.4 kind of scene: a red and a cyan disc on a textured grey-brown floor with
// sensor noise, at sub-pixel centres drawn from `seed`.
inline TwoDotTarget two_dot_target(int width, int height, uint64_t seed) {
    std::mt19937_64 rng(seed);
    auto uni = [&rng](double lo, double hi) {
        return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
    };
    TwoDotTarget t;
    t.radius = uni(8.0, 20.0);
    t.red_centre = {uni(t.radius + 2, width / 2.0 - t.radius),
                    uni(t.radius + 2, height - t.radius - 3)};
    t.cyan_centre = {uni(width / 2.0 + t.radius, width - t.radius - 3),
                     uni(t.radius + 2, height - t.radius - 3)};
    cv::Mat rgb(height, width, CV_8UC3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            // Floor: low-saturation brown with a slow gradient and noise.
            const int base = 110 + static_cast<int>(30 * std::sin(x * 0.05) * std::cos(y * 0.03));
            const int n = static_cast<int>(rng() % 21) - 10;
            cv::Vec3b p(cv::saturate_cast<uint8_t>(base + 12 + n),
                        cv::saturate_cast<uint8_t>(base + n),
                        cv::saturate_cast<uint8_t>(base - 10 + n));
            const double dr = std::hypot(x - t.red_centre.x, y - t.red_centre.y);
            const double dc = std::hypot(x - t.cyan_centre.x, y - t.cyan_centre.y);
            if (dr <= t.radius)
                p = cv::Vec3b(cv::saturate_cast<uint8_t>(220 + n),
                              cv::saturate_cast<uint8_t>(30 + n),
                              cv::saturate_cast<uint8_t>(40 + n));
            if (dc <= t.radius)
                p = cv::Vec3b(cv::saturate_cast<uint8_t>(20 + n),
                              cv::saturate_cast<uint8_t>(200 + n),
                              cv::saturate_cast<uint8_t>(210 + n));
            rgb.at<cv::Vec3b>(y, x) = p;
        }
    t.frame = Rgb565Frame{golden::rgb888_to_rgb565(rgb), width, height};
    return t;
}

// One-pixel vertical stripes alternating red, cyan: with thesis_bounds() every pixel ends a
// run, the densest record stream two colors can make.
inline Rgb565Frame red_cyan_stripes(int width, int height) {
    Rgb565Frame f{std::vector<uint16_t>(static_cast<size_t>(width) * static_cast<size_t>(height)),
                  width, height};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            f.pixels[static_cast<size_t>(y * width + x)] = ((x + y) & 1) ? 0x07FF : 0xF800;
    return f;
}

struct LabelFrame {
    std::vector<uint8_t> labels;
    int width = 0;
    int height = 0;
};

// Discs of random colors (overlapping colors allowed) plus runs touching both row ends and
// one-pixel runs: sparse enough that no stall pattern overflows a 16-entry FIFO.
inline LabelFrame blob_labels(int width, int height, int colors, uint64_t seed) {
    std::mt19937_64 rng(seed);
    LabelFrame f{std::vector<uint8_t>(static_cast<size_t>(width) * static_cast<size_t>(height), 0),
                 width, height};
    auto at = [&f](int x, int y) -> uint8_t& {
        return f.labels[static_cast<size_t>(y * f.width + x)];
    };
    for (int b = 0; b < 12; ++b) {
        const int c = static_cast<int>(rng() % static_cast<uint64_t>(colors));
        const int r = 1 + static_cast<int>(rng() % 9);
        const int cx = static_cast<int>(rng() % static_cast<uint64_t>(width));
        const int cy = static_cast<int>(rng() % static_cast<uint64_t>(height));
        for (int y = std::max(0, cy - r); y <= std::min(height - 1, cy + r); ++y)
            for (int x = std::max(0, cx - r); x <= std::min(width - 1, cx + r); ++x)
                if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r)
                    at(x, y) |= static_cast<uint8_t>(1u << c);
    }
    for (int y = 0; y < height; y += 5) {
        at(0, y) |= 1;                                                 // run starting at x = 0
        at(width - 1, y) |= static_cast<uint8_t>(1u << (colors - 1));  // run ending at the row end
    }
    return f;
}

// Every pixel of every color alternates: (C/2) records per pixel on average, more than the
// one word per clock the output can carry once C > 2.
inline LabelFrame checker_labels(int width, int height, int colors) {
    LabelFrame f{std::vector<uint8_t>(static_cast<size_t>(width) * static_cast<size_t>(height), 0),
                 width, height};
    const uint8_t all = static_cast<uint8_t>((1u << colors) - 1);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            f.labels[static_cast<size_t>(y * width + x)] = ((x + y) & 1) ? all : 0;
    return f;
}

}  // namespace helios::color_scenes
