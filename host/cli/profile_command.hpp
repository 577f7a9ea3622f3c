// SPDX-License-Identifier: Apache-2.0
// `helios profile`: deterministic cycle figures of each core, and wall-clock simulation speed
// beside the golden model's.
#pragma once

#include <string>

namespace helios::app {

struct ProfileOptions {
    std::string image;  // a 640x480 grayscale-readable photograph
    std::string out = "out/profile";
    int repeats = 3;
    // CI's check of the report (scripts/check-reports): the camera-overlap runs on 400 features
    // and P = 4 only; every other figure is the full run's.
    bool quick = false;
};

int run_profile(const ProfileOptions& opt);

}  // namespace helios::app
