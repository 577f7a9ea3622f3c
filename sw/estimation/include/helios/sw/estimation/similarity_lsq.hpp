// SPDX-License-Identifier: Apache-2.0
// Linear least-squares similarity over many pairs (the inlier refinement, beyond the thesis).
#pragma once

#include <cstddef>
#include <optional>
#include <span>

#include "helios/sw/estimation/types.hpp"

namespace helios::sw {

// Minimises sum |(x2, y2) - S(x, y)|^2 over the pairs (all of them, or those listed in
// indices), linear in (s cos theta, s sin theta, tx, ty). No estimate for fewer than two pairs
// or when the earlier points are (numerically) all coincident.
std::optional<Similarity> fit_similarity_lsq(std::span<const PointPair> pairs);
std::optional<Similarity> fit_similarity_lsq(std::span<const PointPair> pairs,
                                             std::span<const std::size_t> indices);

}  // namespace helios::sw
