// SPDX-License-Identifier: Apache-2.0
// Scoring correlated pairs against a known motion (see match_check.hpp).
#include "helios/sw/pq/match_check.hpp"

namespace helios::sw::pq {

MatchScore& MatchScore::operator+=(const MatchScore& o) {
    listed += o.listed;
    matched += o.matched;
    correct += o.correct;
    mismatched += o.mismatched;
    return *this;
}

bool is_correct(const Feature& prev, const Feature& cur, const Similarity& motion,
                double tolerance) {
    const Point2 want = motion.apply({static_cast<double>(prev.x), static_cast<double>(prev.y)});
    return distance(want, {static_cast<double>(cur.x), static_cast<double>(cur.y)}) <= tolerance;
}

MatchScore score(const std::vector<Feature>& prev, const std::vector<Feature>& cur,
                 const std::vector<Match>& matches, const Similarity& motion, double tolerance) {
    MatchScore s;
    s.listed = prev.size();
    s.matched = matches.size();
    for (const Match& m : matches) {
        if (is_correct(prev.at(m.prev), cur.at(m.cur), motion, tolerance)) ++s.correct;
    }
    s.mismatched = s.matched - s.correct;
    return s;
}

}  // namespace helios::sw::pq
