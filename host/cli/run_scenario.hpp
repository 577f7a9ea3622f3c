// SPDX-License-Identifier: Apache-2.0
// The built-in scenarios of `helios run`: frames generated on the host with known ground truth,
// so the command works, and is scored, with no data.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "helios/sw/tracking/brown_conrady.hpp"
#include "run_input.hpp"

namespace helios::app {

// hover: a 320x240 camera over vectors/aero1_640x480.png, drifting, turning and changing
// altitude (scale) along three smooth legs, 90 frames.
// track: a 320x240 camera over vectors/aero3_640x480.png with the thesis's red and cyan dots
// on the ground: the view circles so that the target goes round a circle in the image (thesis
// Fig. 5.6), turns and changes scale; the red dot leaves the image on the left and comes
// back, and a dark object hides the cyan dot for a few frames; the whole frame is seen through
// a barrel-distorting wide-angle lens (scenario_lens()), 120 frames.
// docs/run.md gives the numbers.
std::vector<std::string> scenario_names();
bool is_scenario(const std::string& name);
// Throws InputError for an unknown name.
std::unique_ptr<FrameSource> open_scenario(const std::string& name);

// The lens of the track scenario (fx = fy = 260 px, centre (160, 120), k1 = -0.30, k2 = 0.09):
// what the main loop undistorts with unless --calibration gives another.
sw::BrownConrady scenario_lens();

}  // namespace helios::app
