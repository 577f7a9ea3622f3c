// SPDX-License-Identifier: Apache-2.0
// Autopilot setpoints (desired pitch, roll, yaw, altitude; thesis 2.5.3) from a vision estimate.
#pragma once

#include <optional>

#include "helios/sw/estimation/types.hpp"

namespace helios::sw {

// Conventions (docs/estimation.md, Setpoints): camera looking straight down, image top =
// vehicle forward, image right = vehicle right. Angles in radians, aerospace signs: roll > 0
// right side down (moves right), pitch > 0 nose up (moves back), yaw > 0 turn right
// (clockwise seen from above). Proportional terms only: the Kestrel closes the PID loops.
struct SetpointGains {
    double roll_per_px = 0.002;          // rad of roll per pixel of image-x error
    double pitch_per_px = 0.002;         // rad of pitch per pixel of image-y error
    double yaw_per_rad = 1.0;            // rad of yaw change per rad of scene rotation
    double altitude_gain = 1.0;          // fraction of the altitude error put into the setpoint
    double max_tilt = 0.35;              // |roll|, |pitch| limit, rad (20 degrees)
    double max_yaw_step = 0.5;           // |yaw change| limit per frame, rad
    double reference_altitude_m = 1.83;  // altitude at which scale == 1 (six feet, thesis 5.4)
    double hold_altitude_m = 1.83;       // altitude to hold
    double min_altitude_m = 0.3;
    double max_altitude_m = 4.0;
};

struct Setpoint {
    double pitch = 0.0;                // rad
    double roll = 0.0;                 // rad
    double yaw = 0.0;                  // rad, desired change of heading
    double altitude_m = 0.0;           // desired altitude
    double altitude_estimate_m = 0.0;  // from vision: the barometer is useless indoors (2.5.3)
    bool valid = false;
};

// pose maps the reference frame onto the current one. aim is the reference-frame point that
// should sit at the image centre: the centre itself in hover mode (stay over what was below),
// the target's reference midpoint in target mode (bring the target under the camera).
// No valid pose: level attitude, no yaw change, hold altitude, valid = false.
Setpoint compute_setpoint(const std::optional<Similarity>& pose, Point2 aim, Point2 image_centre,
                          const SetpointGains& gains);

}  // namespace helios::sw
