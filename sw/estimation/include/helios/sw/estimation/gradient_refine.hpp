// SPDX-License-Identifier: Apache-2.0
// Sub-pixel match positions by iterative gradient refinement on the two images (beyond the thesis).
#pragma once

#include <optional>

#include "helios/sw/estimation/image.hpp"
#include "helios/sw/estimation/types.hpp"

namespace helios::sw {

struct GradientRefineConfig {
    bool enable = true;  // with images: refine the inliers on the pixels (docs/estimation.md 2.3)
    // The window: offsets -radius .. radius about the feature in both axes ((2r+1)^2 pixels).
    // 4 gives 9x9, the template matcher's 8x8 template and the row and column beyond its far side.
    int radius = 4;
    int max_iterations = 10;
    double tolerance = 0.005;  // pixels: stop once an update moves the match less than this
    // Refine the inliers, refit, re-select, this many times (each with the refit's rotation and
    // scale as the window's warp).
    int rounds = 2;
    // A refinement that ends farther than this from where it started is a different minimum
    // (or none), not a sub-pixel correction: the pair keeps its starting position.
    double max_shift = 1.5;
};

// Where the window of `earlier` around the feature p (integer pixel) lies in `later`: the
// translation q that minimises sum_w [later(q + L w) - earlier(p + w)]^2 over the window's
// offsets w, where L is the linear part (scale and rotation) of `warp`, so that a turning or
// zooming scene does not bias it. Inverse-compositional Gauss-Newton (Baker & Matthews 2004)
// with the template's central-difference gradient and bilinear samples of `later`, started at
// q0. Nothing if the window or its warped image leaves either image, the window is flat (no
// gradient to follow), or the result moved more than max_shift from q0.
std::optional<Point2> refine_match(const ImagePair& images, Point2 p, Point2 q0,
                                   const Similarity& warp, const GradientRefineConfig& cfg = {});

}  // namespace helios::sw
