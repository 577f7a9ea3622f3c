// SPDX-License-Identifier: Apache-2.0
// What the on-board main loop did with one camera frame: the hardware's results, the estimates,
// the mode and the setpoint packet, as one record the comparison and the outputs read.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "helios/sw/color/components.hpp"
#include "helios/sw/estimation/hover.hpp"
#include "helios/sw/estimation/ransac.hpp"
#include "helios/sw/link/packet.hpp"
#include "helios/sw/link/setpoints.hpp"
#include "helios/sw/system/device.hpp"
#include "helios/sw/tracking/target_tracker.hpp"

namespace helios::sw::system {

// Hover: hold over the scene (thesis chapter 4). Track: follow the two-dot target (chapter 5).
enum class Mode { kHover, kTrack };
const char* to_string(Mode m);

// The scene's motion from the matched features (RANSAC, then the hover accumulator). Runs on
// every frame that delivered pairs (or a priority-queue list), whatever the mode, so the
// accumulated pose never has a gap when the mode changes.
struct HoverRecord {
    bool ran = false;  // the hardware delivered pairs or a list this frame
    // The correspondences RANSAC saw: the template matcher's records refined to sub-pixel
    // positions (RansacConfig::subpixel), or the priority queue's correlated list entries.
    std::vector<PointPair> points;
    RansacStatus status = RansacStatus::kTooFewPairs;
    std::optional<Similarity> estimate;  // frame index-1 -> frame index (sw/estimation)
    std::vector<std::size_t> inliers;    // indices into points
    HoverSample sample;                  // the accumulated curves after this frame
    // The pose the vehicle holds: maps the frame where hover mode was last entered onto this
    // one (what the hover setpoint steers back to zero).
    Similarity hold_pose;
};

// The target from the streaks: connected components, the heaviest component of each dot's
// colour, distortion correction, SORT + Kalman, the two-point pose. Runs on every frame that
// delivered streaks, whatever the mode, so the filters are warm when the mode changes.
struct TrackRecord {
    bool ran = false;                          // the hardware delivered streaks this frame
    std::vector<color::Component> components;  // all of them, connected_components' order
    std::array<std::optional<color::Component>, 2> dots;  // heaviest per colour (red, cyan)
    std::array<std::optional<Point2>, 2> measured;        // the dots' centres, undistorted
    TargetEstimate target;                                // filtered dots and the target's pose
};

struct FrameRecord {
    uint64_t frame = 0;        // 0-based camera frame index
    Settings settings;         // the settings this frame was processed with
    HardwareFrame hw;          // what the device delivered
    Mode mode = Mode::kHover;  // the mode whose estimate drove this frame's setpoint
    bool switched = false;     // the mode changed on this frame
    HoverRecord hover;
    TrackRecord track;
    Setpoint setpoint;
    SetpointPacket packet;
    std::vector<uint8_t> packet_bytes;   // the frame handed to the link (encode_setpoint)
    std::vector<uint8_t> link_received;  // what the far end of the link had received by then
};

}  // namespace helios::sw::system
