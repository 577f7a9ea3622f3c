// SPDX-License-Identifier: Apache-2.0
// Connected components from streaks (thesis 5.3.4, with merging): bounding box, centres and mass
// per component.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "helios/sw/color/streak.hpp"

namespace helios::sw::color {

enum class Connectivity { Four, Eight };

struct ComponentOptions {
    Connectivity connectivity = Connectivity::Eight;
    int64_t min_mass = 1;  // components with fewer pixels are dropped as noise
};

struct Component {
    int color = 0;
    int x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // inclusive bounding box
    int64_t mass = 0;                                // pixel count
    double box_x = 0, box_y = 0;                     // thesis equation 5.4: bounding-box centre
    double centroid_x = 0, centroid_y = 0;           // mass-weighted centre
    int streaks = 0;
};

// Streaks of any colors, any order, no two of one color overlapping. Components never span
// colors. Result order: by color, then by the raster position of the component's first pixel.
std::vector<Component> connected_components(std::span<const Streak> streaks,
                                            const ComponentOptions& options = {});

}  // namespace helios::sw::color
