// SPDX-License-Identifier: Apache-2.0
// Golden model of one pq_core frame, from docs/pq.md sections 1, 3 and 4 (see pq.hpp).
#include "helios/golden/pq.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace helios::golden {
namespace {

void check_candidates(const std::vector<formats::Feature>& candidates, const PqConfig& cfg,
                      const char* what) {
    cfg.validate();
    for (const formats::Feature& f : candidates) {
        (void)cfg.layout().pack(f);  // throws std::out_of_range if a field does not fit
        if (f.strength == 0) {
            throw std::invalid_argument(std::string("helios::golden::") + what +
                                        ": a candidate has strength 0 (docs/pq.md section 1)");
        }
    }
}

}  // namespace

void PqConfig::validate() const {
    const bool ok = n >= 1 && n <= 64 && s_bits >= 1 && s_bits <= 32 && x_bits >= 1 &&
                    x_bits <= 16 && y_bits >= 1 && y_bits <= 16 && word_bits() <= 64 &&
                    static_cast<uint64_t>(n) <= layout().count().max();
    if (!ok) {
        throw std::invalid_argument(
            "helios::golden::PqConfig: N=" + std::to_string(n) + " S_W=" + std::to_string(s_bits) +
            " X_W=" + std::to_string(x_bits) + " Y_W=" + std::to_string(y_bits) +
            " is outside docs/pq.md section 5");
    }
}

std::vector<formats::Feature> pq_hardware(const std::vector<formats::Feature>& candidates,
                                          uint64_t min_dist, const PqConfig& cfg) {
    check_candidates(candidates, cfg, "pq_hardware");
    std::vector<formats::Feature> list;  // sorted, strongest first, ties in arrival order
    for (const formats::Feature& f : candidates) {
        // Distance pass: each queued feature within min_dist either blocks f (at least as strong:
        // the earlier feature wins a tie) or is removed (weaker), independently of the others.
        bool blocked = false;
        std::vector<formats::Feature> kept;
        kept.reserve(list.size() + 1);
        for (const formats::Feature& q : list) {
            const bool near = manhattan(q, f) < min_dist;
            if (near && q.strength >= f.strength) blocked = true;
            if (!near || q.strength >= f.strength) kept.push_back(q);
        }
        list = std::move(kept);
        if (blocked) continue;
        // Strength pass: after every entry at least as strong, then drop what falls off the end.
        const auto pos = std::find_if(list.begin(), list.end(), [&](const formats::Feature& q) {
            return q.strength < f.strength;
        });
        list.insert(pos, f);
        if (list.size() > static_cast<size_t>(cfg.n)) list.pop_back();
    }
    return list;
}

std::vector<formats::Feature> pq_ideal(const std::vector<formats::Feature>& candidates,
                                       uint64_t min_dist, const PqConfig& cfg) {
    check_candidates(candidates, cfg, "pq_ideal");
    std::vector<formats::Feature> sorted = candidates;
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const formats::Feature& a, const formats::Feature& b) {
                         return a.strength > b.strength;
                     });
    std::vector<formats::Feature> taken;
    for (const formats::Feature& f : sorted) {
        if (taken.size() == static_cast<size_t>(cfg.n)) break;
        const bool near_taken =
            std::any_of(taken.begin(), taken.end(),
                        [&](const formats::Feature& q) { return manhattan(q, f) < min_dist; });
        if (!near_taken) taken.push_back(f);
    }
    return taken;
}

}  // namespace helios::golden
