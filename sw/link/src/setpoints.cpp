// SPDX-License-Identifier: Apache-2.0
// Proportional setpoints with saturation.
#include "helios/sw/link/setpoints.hpp"

#include <algorithm>
#include <cmath>

namespace helios::sw {

Setpoint compute_setpoint(const std::optional<Similarity>& pose, Point2 aim, Point2 centre,
                          const SetpointGains& g) {
    Setpoint sp;
    sp.altitude_m = g.hold_altitude_m;
    sp.altitude_estimate_m = g.hold_altitude_m;
    if (!pose || !(pose->scale > 0.0) || !std::isfinite(pose->scale)) return sp;

    // Where the aim point appears now, relative to the centre. A scene point right of centre
    // means the vehicle drifted left of it: roll right. Below centre (image y down = backwards)
    // means it drifted forward: pitch up.
    const Point2 now = pose->apply(aim);
    const double ex = now.x - centre.x, ey = now.y - centre.y;
    sp.roll = std::clamp(g.roll_per_px * ex, -g.max_tilt, g.max_tilt);
    sp.pitch = std::clamp(g.pitch_per_px * ey, -g.max_tilt, g.max_tilt);
    // With y down, theta > 0 turns the picture clockwise, which a left (counter-clockwise) yaw
    // drift of the vehicle produces: turning right by theta undoes it.
    sp.yaw = std::clamp(g.yaw_per_rad * pose->theta, -g.max_yaw_step, g.max_yaw_step);
    // Pinhole camera: apparent size goes as 1 / altitude.
    sp.altitude_estimate_m = g.reference_altitude_m / pose->scale;
    sp.altitude_m = std::clamp(
        sp.altitude_estimate_m + g.altitude_gain * (g.hold_altitude_m - sp.altitude_estimate_m),
        g.min_altitude_m, g.max_altitude_m);
    sp.valid = true;
    return sp;
}

}  // namespace helios::sw
