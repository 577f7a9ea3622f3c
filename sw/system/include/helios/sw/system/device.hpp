// SPDX-License-Identifier: Apache-2.0
// The vision hardware as the on-board software sees it: settings in, one camera frame, its results
// out.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "helios/formats/camera.hpp"
#include "helios/formats/feature.hpp"
#include "helios/formats/tm.hpp"
#include "helios/sw/color/streak.hpp"

namespace helios::sw::system {

// Which consumer of the Harris list reaches software (thesis 3.4: the priority queue came
// first, the template matcher replaced it for hover).
enum class FeatureSource { kTemplateMatch, kPriorityQueue };

// One colour's box in HSV, bounds inclusive; h_lo > h_hi wraps through hue 0 (docs/color.md).
struct HsvBox {
    bool enable = false;
    uint8_t h_lo = 0, h_hi = 179;
    uint8_t s_lo = 0, s_hi = 255;
    uint8_t v_lo = 0, v_hi = 255;
    friend bool operator==(const HsvBox&, const HsvBox&) = default;
};

// The thesis's two target dots: red (colour 0) and cyan (colour 1).
inline constexpr HsvBox kRedBox{true, 170, 10, 120, 255, 80, 255};
inline constexpr HsvBox kCyanBox{true, 80, 100, 120, 255, 80, 255};

// The largest frame the system top is built for (rtl/system's WIDTH and HEIGHT parameters) and
// the smallest every core takes (the template matcher's 8x8 template). Every back end refuses
// frames outside these, so that the golden models and the RTL accept the same inputs.
inline constexpr int kMaxFrameWidth = 640;
inline constexpr int kMaxFrameHeight = 480;
inline constexpr int kMinFrameWidth = 8;
inline constexpr int kMinFrameHeight = 8;

// The camera front end (docs/camera.md) for raw frames (Device::process_raw): the colour filter
// the sensor has and the colour-balance gains (U4.8, 256 = 1.0). Unity gains and RGGB by default.
struct CameraSettings {
    formats::camera::BayerPattern pattern = formats::camera::BayerPattern::kRggb;
    formats::camera::Gains gains;
    friend bool operator==(const CameraSettings&, const CameraSettings&) = default;
};

// The pixel width of the sensor words process_raw takes (the MT9V022's DOUT[9:0]).
inline constexpr int kSensorBits = 10;

// Every run-time setting of the vision hardware (docs/registers.md gives each its register).
// The defaults reproduce the thesis.
struct Settings {
    int width = 640;  // frame size, sampled by every core with a frame's first pixel
    int height = 480;
    uint16_t harris_threshold = 0;  // features need strength > threshold (0..8191)
    bool harris_nms = true;
    FeatureSource features = FeatureSource::kTemplateMatch;
    uint32_t pq_min_dist = 12;  // priority queue: minimum Manhattan distance
    int search_dx = 0;          // template matcher: search-centre offset (feature prediction)
    int search_dy = 0;
    // Template matcher: per-feature prediction, Q0.16 (docs/tm.md section 1; a feature at (x, y)
    // is searched about (x, y) + (search_dx, search_dy) + [pred_a -pred_b; pred_b pred_a] (x, y)).
    int pred_a = 0;
    int pred_b = 0;
    bool color_enable = true;  // the colour path (HSV, thresholds, streaks)
    bool color_mask = false;   // the thresholds' labels into SRAM as well (needs color_enable)
    std::array<HsvBox, 2> colors{kRedBox, kCyanBox};
    CameraSettings camera;
    friend bool operator==(const Settings&, const Settings&) = default;
};

// Throws std::invalid_argument (one line) for a setting the hardware cannot hold: a frame size
// outside kMin/kMaxFrame*, a threshold, distance or offset wider than its register, a hue above
// 179. Every back end calls it in configure(), so all refuse the same settings.
void validate(const Settings& settings);

// The template matcher's list of one frame pair.
struct PairList {
    std::vector<formats::tm::Pair> pairs;
    uint32_t dropped = 0;  // features whose template or search area left the image
    friend bool operator==(const PairList&, const PairList&) = default;
};

// One gray image as the template matcher stored it (row-major, width x height pixels).
struct GrayImage {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> pixels;
    friend bool operator==(const GrayImage&, const GrayImage&) = default;
};

// Sticky error flags and counters as software reads them after a frame.
struct Status {
    uint8_t harris_frame_err = 0;  // helios::formats::framing bits
    uint8_t tm_frame_err = 0;
    uint8_t streak_frame_err = 0;
    uint32_t tm_overflow = 0;     // features lost to the template matcher's full FIFO
    uint32_t streak_dropped = 0;  // streak words lost to a full FIFO
    uint16_t top_err = 0;         // the top's own: camera framing errors, lost lists and bytes
    uint32_t camera_err = 0;      // ERR_CAM: the camera front end's flags (raw frames)
    friend bool operator==(const Status&, const Status&) = default;
};

// Every Status field with its name, in declaration order: f(name, &Status::field). Printing,
// comparing and logging a Status go through this one list, so a new field is named here once.
template <class F>
constexpr void for_each_status_field(F&& f) {
    f("harris_frame_err", &Status::harris_frame_err);
    f("tm_frame_err", &Status::tm_frame_err);
    f("streak_frame_err", &Status::streak_frame_err);
    f("tm_overflow", &Status::tm_overflow);
    f("streak_dropped", &Status::streak_dropped);
    f("top_err", &Status::top_err);
    f("camera_err", &Status::camera_err);
}

// What the hardware delivered for camera frame `index` (0-based).
struct HardwareFrame {
    uint64_t index = 0;
    uint32_t features = 0;  // Harris features of this frame
    // Frame index-1's features matched in this frame; absent on frame 0 (no earlier features)
    // and when Settings::features selects the priority queue. The matcher sees every frame but
    // is given the features only of frames it serves, so after a priority-queue frame the list
    // is empty (and present).
    std::optional<PairList> pairs;
    // The priority queue's list of this frame; absent when the template matcher is selected.
    std::optional<std::vector<formats::Feature>> list;
    // This frame's streaks; absent when Settings::color_enable is false.
    std::optional<color::StreakFrame> streaks;
    // Its color mask, one byte a pixel (bit c: color c's box holds the pixel), row-major; present
    // when Settings::color_mask and color_enable are set.
    std::optional<GrayImage> mask;
    Status status;
    uint64_t cycles = 0;  // co-simulation: clock cycles the frame took (0 for a model)
};

// A back end: the verilated system top driven through its registers (tb/system), or the
// golden models (golden/system). The on-board main loop is written against this alone.
class Device {
public:
    virtual ~Device() = default;
    virtual std::string name() const = 0;
    // Takes effect from the next frame processed. Throws std::invalid_argument (one line) for
    // a setting the hardware cannot hold (a frame size outside kMin/kMaxFrame*, a threshold
    // wider than its register).
    virtual void configure(const Settings& settings) = 0;
    // One camera frame (RGB565, raster order, settings.width x settings.height): the hardware
    // processes it and software collects what its interrupts announced.
    virtual HardwareFrame process(std::span<const uint16_t> rgb565) = 0;
    // One raw frame as the sensor reads it out: kSensorBits-bit words in raster order,
    // settings.width x settings.height, behind the colour filter settings.camera.pattern. The
    // camera front end demosaics, balances and packs it to RGB565, and the frame goes on as in
    // process(). A back end without a front end throws std::logic_error.
    virtual HardwareFrame process_raw(std::span<const uint16_t> raw) {
        (void)raw;
        throw std::logic_error("device " + name() + ": no camera front end for raw frames");
    }
    // The template matcher's two images of the last frame pair, read from its SRAM ring the way
    // software reads them through its memory port: {the previous frame (the features' image),
    // the frame just processed (the search image)}. Both empty before the second frame. The
    // gradient refinement of the motion estimate reads its windows from them.
    virtual std::array<GrayImage, 2> matcher_images() = 0;
    // The autopilot's serial line: bytes handed to the transmitter, and what arrived at the
    // other end since the last call (a serial line may still be sending earlier bytes: the
    // main loop never waits for them).
    virtual void send_link(std::span<const uint8_t> bytes) = 0;
    virtual std::vector<uint8_t> received_link() = 0;
};

}  // namespace helios::sw::system
