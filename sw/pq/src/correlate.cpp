// SPDX-License-Identifier: Apache-2.0
// Minimum-distance correlation (see correlate.hpp, docs/pq.md section 8).
#include "helios/sw/pq/correlate.hpp"

namespace helios::sw::pq {

std::vector<Match> correlate(const std::vector<Feature>& prev, const std::vector<Feature>& cur,
                             uint32_t min_dist) {
    std::vector<Match> matches;
    std::vector<bool> taken(cur.size(), false);
    // Twenty entries a list: the plain double loop is what the PowerPC ran.
    for (std::size_t i = 0; i < prev.size(); ++i) {
        std::size_t best = cur.size();
        uint32_t best_d = 0;
        for (std::size_t j = 0; j < cur.size(); ++j) {
            if (taken[j]) continue;
            const auto d = static_cast<uint32_t>(manhattan(prev[i], cur[j]));
            if (d < min_dist && (best == cur.size() || d < best_d)) {
                best = j;
                best_d = d;
            }
        }
        if (best == cur.size()) continue;
        taken[best] = true;
        matches.push_back({i, best, best_d});
    }
    return matches;
}

}  // namespace helios::sw::pq
