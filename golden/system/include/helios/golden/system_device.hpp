// SPDX-License-Identifier: Apache-2.0
// The golden back end: the vision hardware of one frame computed by the golden models alone.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/formats/feature.hpp"
#include "helios/sw/system/device.hpp"

namespace helios::golden {

// What the system top computes for a frame, from docs/ through the golden models: RGB565 to
// gray (docs/rgb565_to_gray.md), Harris (docs/harris.md), then the template matcher (frame
// k-1's features in frame k, docs/tm.md) or the priority queue (docs/pq.md), and in parallel
// RGB565 to HSV, the colour boxes and the streak finder (docs/color.md). The models describe a
// clean stream, so the status is all zero and the frame takes no cycles. The link is a
// loopback: what is sent is what arrives.
class GoldenDevice : public sw::system::Device {
public:
    GoldenDevice();

    std::string name() const override { return "golden"; }
    void configure(const sw::system::Settings& settings) override;
    sw::system::HardwareFrame process(std::span<const uint16_t> rgb565) override;
    std::array<sw::system::GrayImage, 2> matcher_images() override;
    void send_link(std::span<const uint8_t> bytes) override;
    std::vector<uint8_t> received_link() override;

private:
    void rebuild_labels();

    sw::system::Settings settings_;
    bool configured_ = false;
    uint64_t frame_ = 0;
    // Every RGB565 word's gray value and colour label: each model applied once per possible
    // input, so a frame costs one table look-up per pixel.
    std::vector<uint8_t> gray_lut_;
    std::vector<uint8_t> label_lut_;
    std::array<sw::system::HsvBox, 2> label_boxes_{};
    // The template matcher's memory: the previous frame and its features.
    cv::Mat prev_gray_;
    cv::Mat before_prev_gray_;  // the frame before prev_gray_ (matcher_images' earlier image)
    std::vector<formats::Feature> prev_features_;
    std::vector<uint8_t> link_;
};

}  // namespace helios::golden
