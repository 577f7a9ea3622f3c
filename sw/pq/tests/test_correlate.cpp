// SPDX-License-Identifier: Apache-2.0
// The list decoder and the minimum-distance correlation against cases worked out by hand.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "helios/formats/harris.hpp"
#include "helios/sw/pq/correlate.hpp"
#include "helios/sw/pq/list.hpp"
#include "helios/sw/pq/match_check.hpp"

namespace {

using namespace helios::sw::pq;
using helios::sw::Similarity;

uint32_t encode(const Feature& f) {
    return helios::formats::harris::pack(f);
}

TEST(PqList, DecodeListsChecksTheCount) {
    const std::vector<uint32_t> words = {
        encode({9, 1, 1}), encode({4, 50, 1}), 2, 0, encode({3, 7, 7}), 1, encode({2, 2, 2})};
    const auto lists = decode_lists(words);
    ASSERT_EQ(lists.size(), 3u);  // the trailing entry has no marker yet
    EXPECT_EQ(lists[0], (std::vector<Feature>{{9, 1, 1}, {4, 50, 1}}));
    EXPECT_TRUE(lists[1].empty());
    EXPECT_EQ(lists[2], (std::vector<Feature>{{3, 7, 7}}));
    EXPECT_THROW(decode_lists({encode({9, 1, 1}), 2}), std::runtime_error);
}

TEST(PqCorrelate, NearestWithinDistanceOneToOne) {
    const std::vector<Feature> prev = {{9, 100, 100}, {7, 200, 100}, {5, 300, 300}};
    const std::vector<Feature> cur = {{8, 203, 101}, {9, 102, 99}, {1, 104, 100}, {5, 320, 300}};
    const auto m = correlate(prev, cur, 10);
    // 100,100 -> 102,99 (d 3) rather than 104,100 (d 4); 200,100 -> 203,101; 300,300 has none
    // within 10 (320 is 20 away).
    EXPECT_EQ(m, (std::vector<Match>{{0, 1, 3}, {1, 0, 4}}));
    // d < D: exactly D apart is not a match.
    EXPECT_TRUE(correlate({{1, 0, 0}}, {{1, 5, 0}}, 5).empty());
    EXPECT_EQ(correlate({{1, 0, 0}}, {{1, 5, 0}}, 6).size(), 1u);
    // One-to-one, strongest first: both earlier features are near the single later one; the
    // first (stronger) gets it.
    EXPECT_EQ(correlate({{9, 0, 0}, {8, 6, 0}}, {{3, 3, 0}}, 8), (std::vector<Match>{{0, 0, 3}}));
    // Equal distance: the earlier (stronger) later feature.
    EXPECT_EQ(correlate({{9, 10, 10}}, {{5, 12, 10}, {6, 8, 10}}, 8),
              (std::vector<Match>{{0, 0, 2}}));
}

TEST(PqCorrelate, ScoreAgainstKnownMotion) {
    const Similarity shift{0.0, 1.0, 3.0, -1.0};
    const std::vector<Feature> prev = {{9, 100, 100}, {7, 200, 100}};
    const std::vector<Feature> cur = {{9, 103, 99}, {7, 199, 100}};  // second: wrong partner
    const auto m = correlate(prev, cur, 10);
    ASSERT_EQ(m.size(), 2u);
    const MatchScore s = score(prev, cur, m, shift, 1.5);
    EXPECT_EQ(s.listed, 2u);
    EXPECT_EQ(s.matched, 2u);
    EXPECT_EQ(s.correct, 1u);
    EXPECT_EQ(s.mismatched, 1u);
    EXPECT_DOUBLE_EQ(s.mismatch_rate(), 0.5);
    EXPECT_TRUE(is_correct({1, 10, 10}, {1, 13, 9}, shift, 0.0));
    EXPECT_FALSE(is_correct({1, 10, 10}, {1, 14, 9}, shift, 0.5));
}

}  // namespace
