// SPDX-License-Identifier: Apache-2.0
// Golden model of pq_core's streams (docs/pq.md sections 1, 2 and 5): frames, markers, errors.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "helios/golden/pq.hpp"

namespace helios::golden {

// One AXI4-Stream word on either side of the core.
struct PqWord {
    uint64_t data = 0;
    bool last = false;  // input: end-of-frame marker; output: the list's marker
    bool user = false;  // first word of a frame / of a list
    friend bool operator==(const PqWord&, const PqWord&) = default;
};

// Bits of frame_err_o (docs/pq.md section 5).
inline constexpr uint8_t kPqErrZeroStrength = 1u << 0;  // a non-marker word with strength 0
inline constexpr uint8_t kPqErrCut = 1u << 1;           // tuser on a word that is not a first word
inline constexpr uint8_t kPqErrNoUser = 1u << 2;        // a frame's first word without tuser

// Section 2: first[i] says whether input word i is the first word of a frame (the word at which
// min_dist_i is sampled). Frame k is the one that starts at the k-th true entry.
std::vector<bool> pq_first_words(const std::vector<PqWord>& in);

struct PqStreamResult {
    std::vector<PqWord> out;  // every output word, in order
    std::vector<std::vector<formats::Feature>>
        lists;  // each complete frame's list (what out carries)
    std::vector<std::vector<formats::Feature>> candidates;  // each complete frame's candidates
    uint8_t errors = 0;                                     // frame_err_o after the whole stream
    size_t open_words = 0;  // words of a last frame that has not ended yet
};

// The whole core on a word stream from reset: frames as in section 2, each frame's list by
// pq_hardware with min_dist_of_frame(k) for frame k, the output words of section 5. A frame
// that has not ended by the end of `in` produces nothing.
PqStreamResult pq_stream(const std::vector<PqWord>& in,
                         const std::function<uint64_t(size_t)>& min_dist_of_frame,
                         const PqConfig& cfg);

}  // namespace helios::golden
