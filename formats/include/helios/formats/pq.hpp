// SPDX-License-Identifier: Apache-2.0
// The priority queue's word: {strength, x, y} at the widths of the pq_core parameters, and its list
// marker.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "helios/formats/feature.hpp"
#include "helios/formats/field.hpp"
#include "helios/formats/harris.hpp"

namespace helios::formats::pq {

// pq_core's S_W, X_W and Y_W (docs/pq.md section 5): [W-1 : X_W+Y_W] strength,
// [X_W+Y_W-1 : Y_W] x, [Y_W-1 : 0] y. The same layout goes in (candidates) and out (the list);
// the list's marker (tlast = 1) is {S_W'd0, count[X_W+Y_W-1:0]}.
struct Layout {
    unsigned s_bits = harris::FeatStrength::width;
    unsigned x_bits = harris::FeatX::width;
    unsigned y_bits = harris::FeatY::width;

    constexpr unsigned word_bits() const { return s_bits + x_bits + y_bits; }
    constexpr DynField strength() const { return {x_bits + y_bits, s_bits}; }
    constexpr DynField x() const { return {y_bits, x_bits}; }
    constexpr DynField y() const { return {0, y_bits}; }
    constexpr DynField count() const { return {0, x_bits + y_bits}; }
    // min_dist_i: max(X_W, Y_W) + 1 bits, which hold every Manhattan distance.
    constexpr unsigned dist_bits() const { return (x_bits > y_bits ? x_bits : y_bits) + 1; }

    constexpr Feature unpack(uint64_t word) const {
        return Feature{static_cast<uint32_t>(strength().get(word)),
                       static_cast<uint32_t>(x().get(word)), static_cast<uint32_t>(y().get(word))};
    }
    // Throws std::out_of_range if a field does not fit.
    uint64_t pack(const Feature& f) const {
        if (!strength().fits(f.strength) || !x().fits(f.x) || !y().fits(f.y))
            throw std::out_of_range("helios::formats::pq: (strength " + std::to_string(f.strength) +
                                    ", x " + std::to_string(f.x) + ", y " + std::to_string(f.y) +
                                    ") does not fit " + std::to_string(s_bits) + "/" +
                                    std::to_string(x_bits) + "/" + std::to_string(y_bits) +
                                    " bits");
        return strength().put(f.strength) | x().put(f.x) | y().put(f.y);
    }
    constexpr uint64_t marker(uint64_t count_value) const { return count().put(count_value); }
    // A list word is a marker iff its strength is 0 (every kept feature has strength > 0).
    constexpr bool is_marker(uint64_t word) const { return strength().get(word) == 0; }
};

// The thesis's configuration: the queue holds Harris words.
inline constexpr Layout kHarrisLayout{};
static_assert(kHarrisLayout.word_bits() == harris::kWordBits);

}  // namespace helios::formats::pq
