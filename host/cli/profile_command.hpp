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
};

int run_profile(const ProfileOptions& opt);

}  // namespace helios::app
