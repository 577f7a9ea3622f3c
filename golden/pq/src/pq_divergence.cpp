// SPDX-License-Identifier: Apache-2.0
// Comparison of a hardware list with the ideal list of the same frame (see pq_divergence.hpp).
#include "helios/golden/pq_divergence.hpp"

#include <algorithm>

namespace helios::golden {

PqDivergence pq_compare(const std::vector<formats::Feature>& hw,
                        const std::vector<formats::Feature>& ideal) {
    PqDivergence d;
    d.hw_size = hw.size();
    d.ideal_size = ideal.size();
    // Lists hold at most 64 entries: quadratic membership tests are the clearest.
    for (const formats::Feature& f : hw) {
        if (std::find(ideal.begin(), ideal.end(), f) != ideal.end()) ++d.common;
    }
    d.only_hw = hw.size() - d.common;
    d.only_ideal = ideal.size() - d.common;
    const size_t n = std::min(hw.size(), ideal.size());
    for (size_t i = 0; i < n && d.first_difference < 0; ++i) {
        if (!(hw[i] == ideal[i])) d.first_difference = static_cast<long>(i);
    }
    if (d.first_difference < 0 && hw.size() != ideal.size()) {
        d.first_difference = static_cast<long>(n);
    }
    return d;
}

}  // namespace helios::golden
