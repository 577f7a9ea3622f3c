// SPDX-License-Identifier: Apache-2.0
// One frame through the golden models, as the system top would process it.
#include "helios/golden/system_device.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "helios/formats/harris.hpp"
#include "helios/golden/camera.hpp"
#include "helios/golden/harris.hpp"
#include "helios/golden/hsv.hpp"
#include "helios/golden/hsv_threshold.hpp"
#include "helios/golden/pq.hpp"
#include "helios/golden/rgb565.hpp"
#include "helios/golden/streak.hpp"
#include "helios/golden/tm.hpp"

namespace helios::golden {

namespace {

constexpr size_t kWords = 1u << 16;

HsvBounds bounds_of(const sw::system::HsvBox& b) {
    return HsvBounds{b.h_lo, b.h_hi, b.s_lo, b.s_hi, b.v_lo, b.v_hi, b.enable};
}

}  // namespace

GoldenDevice::GoldenDevice() : gray_lut_(kWords), label_lut_(kWords, 0) {
    for (size_t w = 0; w < kWords; ++w) gray_lut_[w] = rgb565_to_gray(static_cast<uint16_t>(w));
}

void GoldenDevice::configure(const sw::system::Settings& settings) {
    sw::system::validate(settings);
    settings_ = settings;
    configured_ = true;
    if (settings_.colors != label_boxes_ || frame_ == 0) rebuild_labels();
}

void GoldenDevice::rebuild_labels() {
    label_boxes_ = settings_.colors;
    const std::array<HsvBounds, 2> b{bounds_of(label_boxes_[0]), bounds_of(label_boxes_[1])};
    for (size_t w = 0; w < kWords; ++w)
        label_lut_[w] = hsv_label(rgb565_to_hsv(static_cast<uint16_t>(w)), b);
}

sw::system::HardwareFrame GoldenDevice::process_raw(std::span<const uint16_t> raw) {
    if (!configured_) throw std::logic_error("golden device: process_raw() before configure()");
    const int W = settings_.width, H = settings_.height;
    if (raw.size() != static_cast<size_t>(W) * static_cast<size_t>(H))
        throw std::invalid_argument("golden device: raw frame of " + std::to_string(raw.size()) +
                                    " pixels for a " + std::to_string(W) + "x" + std::to_string(H) +
                                    " setting");
    cv::Mat m(H, W, CV_16UC1);
    std::copy(raw.begin(), raw.end(), m.ptr<uint16_t>(0));
    const std::vector<uint16_t> rgb565 =
        camera_front(m, settings_.camera.pattern, settings_.camera.gains, sw::system::kSensorBits);
    return process(rgb565);
}

sw::system::HardwareFrame GoldenDevice::process(std::span<const uint16_t> rgb565) {
    using namespace sw::system;
    if (!configured_) throw std::logic_error("golden device: process() before configure()");
    const int W = settings_.width, H = settings_.height;
    const size_t n = static_cast<size_t>(W) * static_cast<size_t>(H);
    if (rgb565.size() != n)
        throw std::invalid_argument("golden device: " + std::to_string(rgb565.size()) +
                                    " pixels for a " + std::to_string(W) + "x" + std::to_string(H) +
                                    " frame");
    HardwareFrame out;
    out.index = frame_++;

    cv::Mat gray(H, W, CV_8UC1);
    uint8_t* g = gray.ptr<uint8_t>(0);
    for (size_t i = 0; i < n; ++i) g[i] = gray_lut_[rgb565[i]];

    const HarrisFrame h = harris(gray, {W, H, settings_.harris_threshold, settings_.harris_nms});
    std::vector<formats::Feature> features;
    features.reserve(h.features.size());
    for (uint32_t w : h.features) features.push_back(formats::harris::unpack(w));
    out.features = static_cast<uint32_t>(features.size());

    if (settings_.features == FeatureSource::kTemplateMatch) {
        // The matcher pairs the previous frame's features with this frame; frame 0 has none.
        if (!prev_gray_.empty()) {
            std::vector<TmFeature> f;
            f.reserve(prev_features_.size());
            for (const formats::Feature& p : prev_features_)
                f.push_back({static_cast<int>(p.x), static_cast<int>(p.y)});
            TmFrame m = tm_match(
                prev_gray_, gray, f,
                {settings_.search_dx, settings_.search_dy, settings_.pred_a, settings_.pred_b});
            out.pairs = PairList{std::move(m.pairs), m.dropped};
        }
    } else {
        out.list = pq_hardware(features, settings_.pq_min_dist, PqConfig{});
    }

    if (settings_.color_enable) {
        std::vector<uint8_t> labels(n);
        for (size_t i = 0; i < n; ++i) labels[i] = label_lut_[rgb565[i]];
        sw::color::StreakFrame s;
        s.streaks = find_streaks(labels, W, H, 2);
        s.count = static_cast<uint32_t>(s.streaks.size());
        out.streaks = std::move(s);
        // The mask is the thresholds' labels themselves (docs/system.md, the color mask).
        if (settings_.color_mask) out.mask = GrayImage{W, H, std::move(labels)};
    }

    before_prev_gray_ = prev_gray_;
    prev_gray_ = gray;
    // The matcher gets every frame but only the features of frames it serves (docs/system.md):
    // after a priority-queue frame it matches an empty list.
    if (settings_.features == FeatureSource::kTemplateMatch)
        prev_features_ = std::move(features);
    else
        prev_features_.clear();
    return out;
}

std::array<sw::system::GrayImage, 2> GoldenDevice::matcher_images() {
    std::array<sw::system::GrayImage, 2> out;
    if (before_prev_gray_.empty()) return out;
    const cv::Mat* src[2] = {&before_prev_gray_, &prev_gray_};
    for (int i = 0; i < 2; ++i) {
        out[i].width = src[i]->cols;
        out[i].height = src[i]->rows;
        out[i].pixels.assign(src[i]->datastart, src[i]->dataend);
    }
    return out;
}

void GoldenDevice::send_link(std::span<const uint8_t> bytes) {
    link_.insert(link_.end(), bytes.begin(), bytes.end());
}

std::vector<uint8_t> GoldenDevice::received_link() {
    std::vector<uint8_t> out;
    out.swap(link_);
    return out;
}

}  // namespace helios::golden
