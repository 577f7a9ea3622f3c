// SPDX-License-Identifier: Apache-2.0
// Mismatch and divergence figures on frame sequences with known motion (docs/pq.md 9.1, 9.2).
//
// Test and report support, not on-board code: frames are rendered from a real image moved by
// known similarities, run through the golden Harris model and both golden queues (hardware
// semantics and the ideal reference), and the lists of consecutive frames correlated.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/sw/estimation/types.hpp"
#include "helios/sw/pq/match_check.hpp"

namespace helios::experiments {

using sw::Similarity;
using sw::pq::MatchScore;

struct MotionSpec {
    std::string name;
    std::vector<Similarity> steps;  // frame k-1 -> frame k, in the base image's coordinates
};

// The sequences of docs/pq.md 9.2 for an image of `size`, each `steps` steps (even):
// shift (a constant drift), hover (seeded random jitter of up to 2.5 px a frame), rotate
// (0.75 degrees a frame about the centre, then back), zoom (1% a frame, then back) and mixed
// (all three at once, then back). Cumulative motion stays inside a 64-pixel margin.
std::vector<MotionSpec> standard_motions(cv::Size size, std::size_t steps, uint64_t seed);

struct EvalSettings {
    uint64_t min_dist = 12;    // D of the queue and of the correlation
    bool nms = false;          // Harris non-maximum suppression (the thesis had none)
    double noise_sigma = 0.0;  // Gaussian sensor noise added to every frame, gray levels
    int margin = 64;           // frames are the image minus this border, so no edge is black
    double tolerance = 2.0;    // a pair is correct within this many pixels of the true motion
    int n = 20;                // queue depth
    uint64_t seed = 1;         // noise
};

struct SequenceResult {
    std::size_t frames = 0;
    MatchScore hw;     // correlating the hardware lists
    MatchScore ideal;  // correlating the ideal lists, for comparison
    // Hardware mismatches where the later feature's true origin is a Harris candidate of the
    // earlier frame within D of the earlier feature: two nearby features, one kept in each frame.
    std::size_t hw_swaps = 0;
    std::size_t hw_swaps_similar = 0;  // ... of which the two strengths differ by <= 25% (or 1)
    // Divergence of every frame's hardware list from its ideal list.
    std::size_t lists_differing = 0;
    std::size_t ideal_entries = 0;
    std::size_t ideal_missing = 0;  // ideal entries not in the hardware list
    SequenceResult& operator+=(const SequenceResult& o);
};

// `base` is CV_8UC1, at most 640x480 plus nothing: frames are base.size() minus the margin.
SequenceResult evaluate_sequence(const cv::Mat& base, const MotionSpec& motion,
                                 const EvalSettings& settings);

}  // namespace helios::experiments
