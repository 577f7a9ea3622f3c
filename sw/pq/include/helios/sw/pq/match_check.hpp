// SPDX-License-Identifier: Apache-2.0
// Scoring correlated pairs against a known motion between the two frames.
#pragma once

#include <cstddef>
#include <vector>

#include "helios/sw/estimation/types.hpp"
#include "helios/sw/pq/correlate.hpp"
#include "helios/sw/pq/list.hpp"

namespace helios::sw::pq {

struct MatchScore {
    std::size_t listed = 0;   // features in the earlier list
    std::size_t matched = 0;  // pairs made
    std::size_t correct = 0;  // pairs whose later feature is where the motion puts the earlier one
    std::size_t mismatched = 0;  // matched - correct
    double mismatch_rate() const {
        return matched ? static_cast<double>(mismatched) / static_cast<double>(matched) : 0.0;
    }
    MatchScore& operator+=(const MatchScore& o);
};

// A pair is correct if motion.apply(prev feature) lies within `tolerance` pixels (Euclidean) of
// the cur feature. `motion` maps the earlier frame's pixel coordinates to the later frame's.
bool is_correct(const Feature& prev, const Feature& cur, const Similarity& motion,
                double tolerance);

MatchScore score(const std::vector<Feature>& prev, const std::vector<Feature>& cur,
                 const std::vector<Match>& matches, const Similarity& motion, double tolerance);

}  // namespace helios::sw::pq
