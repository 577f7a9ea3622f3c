// SPDX-License-Identifier: Apache-2.0
// Reading pq_core's output lists (docs/pq.md section 5) as the processor finds them in memory.
#pragma once

#include <cstdint>
#include <vector>

#include "helios/formats/feature.hpp"
#include "helios/formats/pq.hpp"

namespace helios::sw::pq {

// One list entry: the feature record (helios/formats/feature.hpp).
using formats::Feature;
using formats::manhattan;

// Splits a stream of output words (laid out as `layout`, the Harris word by default) into
// lists. A word with strength 0 is a list's marker (its count is checked against the entries
// before it: std::runtime_error if they disagree). Words after the last marker (an unfinished
// list) are ignored.
std::vector<std::vector<Feature>> decode_lists(
    const std::vector<uint32_t>& words,
    const formats::pq::Layout& layout = formats::pq::kHarrisLayout);

}  // namespace helios::sw::pq
