// SPDX-License-Identifier: Apache-2.0
// The on-board main loop: one camera frame through the device, the estimators, the mode logic
// and the autopilot link, written against the Device interface alone.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "helios/sw/color/components.hpp"
#include "helios/sw/estimation/hover.hpp"
#include "helios/sw/estimation/ransac.hpp"
#include "helios/sw/estimation/search_prediction.hpp"
#include "helios/sw/link/setpoints.hpp"
#include "helios/sw/system/device.hpp"
#include "helios/sw/system/record.hpp"
#include "helios/sw/tracking/target_tracker.hpp"

namespace helios::sw::system {

// When the loop changes mode (docs/system.md, Mode switching). Hover -> track once both dots
// have been segmented on `acquire_frames` consecutive frames (one frame of a red or cyan blob
// is not a target); track -> hover once neither dot has been seen for `lose_frames`
// consecutive frames (the Kalman filters predict a lost dot from the other one, eq. 5.15, but
// with both gone there is nothing left to follow, so the vehicle holds over the scene again).
struct ModeSwitching {
    bool enabled = true;
    int acquire_frames = 3;
    int lose_frames = 30;  // one second at the thesis's 30 frames per second
};

struct FirmwareConfig {
    // The register settings; width and height are set from each frame by step().
    Settings settings;
    Mode start_mode = Mode::kHover;
    ModeSwitching switching;
    RansacConfig ransac;  // sw/estimation defaults
    // Hover steps measured against a kept keyframe (docs/estimation.md 2.6); the firmware keeps
    // a copy of the keyframe's image, read from the matcher's ring like the pair's two images.
    KeyframeConfig keyframe;
    // Place every feature's search area where the last estimate predicts it (docs/estimation.md
    // 2.5): hover mode from the last frame pair's step, target mode from the Kalman filters'
    // dots. When on, it sets the template matcher's offset and prediction registers and
    // settings.search_dx / search_dy / pred_a / pred_b are not used.
    bool predict_search = true;
    color::ComponentOptions components;  // 8-connectivity, every component kept
    TargetConfig target;                 // SORT, Kalman, undistortion, dot minimum mass
    SetpointGains gains;                 // sw/link defaults
};

class Firmware {
public:
    // The device outlives the firmware; nothing is sent to it before the first step().
    Firmware(Device& device, FirmwareConfig config);

    // One camera frame, RGB565 in raster order, width x height. Configures the device when the
    // settings differ from what it last got (the frame size included), lets it process the
    // frame, runs the estimators on what it delivered, decides the mode, and sends the
    // setpoint packet over the link. Throws what the device throws for a frame it refuses.
    FrameRecord step(std::span<const uint16_t> rgb565, int width, int height);
    // The same for a raw sensor frame (Device::process_raw: kSensorBits-bit words behind the
    // colour filter of config().settings.camera).
    FrameRecord step_raw(std::span<const uint16_t> raw, int width, int height);

    Mode mode() const { return mode_; }
    uint64_t frames() const { return frame_; }
    const FirmwareConfig& config() const { return cfg_; }

private:
    FrameRecord step_frame(std::span<const uint16_t> pixels, int width, int height, bool raw);
    void run_hover(const HardwareFrame& hw, FrameRecord& rec);
    void run_track(const HardwareFrame& hw, FrameRecord& rec);
    void decide_mode(FrameRecord& rec);
    void send_setpoint(FrameRecord& rec);
    SearchPrediction predicted_search(const FrameRecord& rec) const;

    Device& device_;
    FirmwareConfig cfg_;
    std::optional<Settings> configured_;
    uint64_t frame_ = 0;
    Mode mode_;
    HoverEstimator hover_;
    Similarity hold_origin_;        // cumulative pose (frame 0 -> frame) where hover was entered
    SearchPrediction next_search_;  // the matcher's prediction registers for the next frame
    std::optional<std::vector<formats::Feature>> prev_list_;  // priority queue: frame k-1's list
    TargetTracker target_;
    int seen_both_run_ = 0;  // consecutive frames with both dots segmented
    int unseen_run_ = 0;     // consecutive frames with neither dot segmented
};

}  // namespace helios::sw::system
