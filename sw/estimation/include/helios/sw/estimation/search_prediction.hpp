// SPDX-License-Identifier: Apache-2.0
// Where the template matcher should search next frame: a predicted motion as its offset registers.
#pragma once

#include "helios/sw/estimation/types.hpp"

namespace helios::sw {

// The matcher's per-feature search offset (docs/tm.md section 1): a feature at p is searched
// about p + (dx, dy) + [a -b; b a] p / 2^16, rounded. Zero = no prediction.
struct SearchPrediction {
    int dx = 0;  // search_dx_i / TM_SEARCH_DX, pixels
    int dy = 0;  // search_dy_i / TM_SEARCH_DY
    int a = 0;   // pred_a_i / TM_PRED_A, Q0.16
    int b = 0;   // pred_b_i / TM_PRED_B, Q0.16
    friend bool operator==(const SearchPrediction&, const SearchPrediction&) = default;
};

// The registers that place every feature's search area where `step` (frame f -> f+1, the
// library's direction) moves it: S(p) - p = (M - I) p + t with M - I = [a -b; b a]. Each field
// is rounded to its register and saturated to its range (formats::tm::kPred*, kSearchD*), so a
// wild estimate cannot wrap around into a plausible-looking one.
SearchPrediction search_prediction(const Similarity& step);

}  // namespace helios::sw
