// SPDX-License-Identifier: Apache-2.0
// The golden queue against lists worked out by hand from docs/pq.md section 3 (ties, equal
// coordinates, the distance boundary, capacity, both chained cases), the ideal reference of
// section 4, and properties that must hold for any stream.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "helios/golden/pq.hpp"
#include "helios/golden/pq_divergence.hpp"

namespace hg = helios::golden;

namespace {

using List = std::vector<helios::formats::Feature>;

helios::formats::Feature F(uint32_t s, uint32_t x, uint32_t y) {
    return {s, x, y};
}

const hg::PqConfig kDefault{};

TEST(PqGolden, PackUnpackAndMarker) {
    const helios::formats::Feature f = F(8191, 1023, 511);
    EXPECT_EQ(kDefault.layout().pack(f), 0xFFFFFFFFull);
    EXPECT_EQ(kDefault.layout().pack(F(5, 3, 2)), (5u << 19) | (3u << 9) | 2u);
    EXPECT_EQ(kDefault.layout().unpack((5u << 19) | (3u << 9) | 2u), F(5, 3, 2));
    EXPECT_EQ(kDefault.layout().marker(20), 20u);
    EXPECT_THROW(kDefault.layout().pack(F(8192, 0, 0)), std::out_of_range);
    EXPECT_THROW(kDefault.layout().pack(F(1, 1024, 0)), std::out_of_range);
    const hg::PqConfig small{4, 5, 6, 5};
    EXPECT_EQ(small.word_bits(), 16);
    EXPECT_EQ(small.dist_bits(), 7);
    EXPECT_EQ(small.max_dist(), 127u);
    EXPECT_EQ(small.layout().pack(F(31, 63, 31)), 0xFFFFu);
    EXPECT_EQ(kDefault.dist_bits(), 11);
}

TEST(PqGolden, ConfigLimits) {
    EXPECT_NO_THROW((hg::PqConfig{1, 13, 10, 9}.validate()));
    EXPECT_NO_THROW((hg::PqConfig{64, 32, 16, 16}.validate()));
    EXPECT_THROW((hg::PqConfig{0, 13, 10, 9}.validate()), std::invalid_argument);
    EXPECT_THROW((hg::PqConfig{65, 13, 10, 9}.validate()), std::invalid_argument);
    EXPECT_THROW((hg::PqConfig{20, 13, 17, 9}.validate()), std::invalid_argument);
    EXPECT_THROW((hg::PqConfig{20, 13, 2, 2}.validate()), std::invalid_argument);  // 20 > 15
    EXPECT_THROW(hg::pq_hardware({F(0, 1, 1)}, 5, kDefault), std::invalid_argument);
}

TEST(PqGolden, Manhattan) {
    EXPECT_EQ(hg::manhattan(F(1, 10, 20), F(1, 13, 16)), 7u);
    EXPECT_EQ(hg::manhattan(F(1, 0, 0), F(1, 1023, 511)), 1534u);
}

// D = 0: nothing is within distance, the queue is a plain top-N with ties in arrival order.
TEST(PqGolden, DistanceZeroIsStableTopN) {
    const hg::PqConfig cfg{3, 13, 10, 9};
    const List in = {F(2, 0, 0), F(5, 1, 0), F(2, 2, 0), F(5, 3, 0), F(7, 4, 0), F(2, 5, 0)};
    EXPECT_EQ(hg::pq_hardware(in, 0, cfg), (List{F(7, 4, 0), F(5, 1, 0), F(5, 3, 0)}));
    EXPECT_EQ(hg::pq_ideal(in, 0, cfg), (List{F(7, 4, 0), F(5, 1, 0), F(5, 3, 0)}));
    // Same coordinates twice: both kept, in arrival order.
    const List dup = {F(4, 9, 9), F(4, 9, 9)};
    EXPECT_EQ(hg::pq_hardware(dup, 0, cfg), dup);
}

// d < D is "within": exactly D apart is not.
TEST(PqGolden, DistanceBoundary) {
    const List in = {F(9, 10, 10), F(3, 13, 12)};  // d = 5
    EXPECT_EQ(hg::pq_hardware(in, 5, kDefault), in);
    EXPECT_EQ(hg::pq_hardware(in, 6, kDefault), (List{F(9, 10, 10)}));
    // Weaker first, stronger second: the stronger one removes it.
    const List rev = {F(3, 13, 12), F(9, 10, 10)};
    EXPECT_EQ(hg::pq_hardware(rev, 6, kDefault), (List{F(9, 10, 10)}));
    EXPECT_EQ(hg::pq_hardware(rev, 5, kDefault), (List{F(9, 10, 10), F(3, 13, 12)}));
}

// Equal strength within D: the feature already queued wins, the new one is dropped.
TEST(PqGolden, TieWithinDistanceFirstWins) {
    const List in = {F(6, 100, 50), F(6, 102, 50), F(6, 99, 51)};
    EXPECT_EQ(hg::pq_hardware(in, 4, kDefault), (List{F(6, 100, 50)}));
    EXPECT_EQ(hg::pq_ideal(in, 4, kDefault), (List{F(6, 100, 50)}));
    // Equal coordinates with D >= 1: the second is always near; equal -> dropped, stronger ->
    // replaces.
    EXPECT_EQ(hg::pq_hardware({F(6, 7, 7), F(6, 7, 7)}, 1, kDefault), (List{F(6, 7, 7)}));
    EXPECT_EQ(hg::pq_hardware({F(6, 7, 7), F(8, 7, 7)}, 1, kDefault), (List{F(8, 7, 7)}));
    EXPECT_EQ(hg::pq_hardware({F(8, 7, 7), F(6, 7, 7)}, 1, kDefault), (List{F(8, 7, 7)}));
}

// Equal strength far apart: both kept, in arrival order, and a new equal one goes behind them.
TEST(PqGolden, TiesFarApartKeepArrivalOrder) {
    const List in = {F(6, 0, 0), F(9, 500, 0), F(6, 100, 0), F(6, 200, 0), F(7, 300, 0)};
    EXPECT_EQ(hg::pq_hardware(in, 10, kDefault),
              (List{F(9, 500, 0), F(7, 300, 0), F(6, 0, 0), F(6, 100, 0), F(6, 200, 0)}));
    // N = 3: the last of the equal ones falls off.
    const hg::PqConfig n3{3, 13, 10, 9};
    EXPECT_EQ(hg::pq_hardware(in, 10, n3), (List{F(9, 500, 0), F(7, 300, 0), F(6, 0, 0)}));
}

// docs/pq.md 3.1: 1 < 2 < 3 in strength, 1-2 and 2-3 within D, 1-3 not.
TEST(PqGolden, ChainedCaseHardwareLosesFirst) {
    const List in = {F(3, 100, 100), F(5, 106, 100), F(8, 112, 100)};  // D = 8: 6, 6, 12
    EXPECT_EQ(hg::pq_hardware(in, 8, kDefault), (List{F(8, 112, 100)}));
    EXPECT_EQ(hg::pq_ideal(in, 8, kDefault), (List{F(8, 112, 100), F(3, 100, 100)}));
    const hg::PqDivergence d =
        hg::pq_compare(hg::pq_hardware(in, 8, kDefault), hg::pq_ideal(in, 8, kDefault));
    EXPECT_EQ(d.common, 1u);
    EXPECT_EQ(d.only_ideal, 1u);
    EXPECT_EQ(d.only_hw, 0u);
    EXPECT_EQ(d.first_difference, 1);
}

// The second form: a blocked candidate still removes a weaker queued feature near it.
TEST(PqGolden, ChainedCaseBlockedCandidateStillRemoves) {
    const List in = {F(9, 100, 100), F(2, 112, 100), F(5, 106, 100)};  // a, b, f
    EXPECT_EQ(hg::pq_hardware(in, 8, kDefault), (List{F(9, 100, 100)}));
    EXPECT_EQ(hg::pq_ideal(in, 8, kDefault), (List{F(9, 100, 100), F(2, 112, 100)}));
}

// Maximum distance (min_dist_i all ones): every pair is near, one feature survives: the
// strongest, the first of equal strongest.
TEST(PqGolden, MaximumDistanceKeepsOne) {
    const List in = {F(3, 0, 0), F(7, 1023, 511), F(7, 0, 511), F(2, 1023, 0), F(7, 5, 5)};
    const uint64_t dmax = kDefault.max_dist();
    EXPECT_EQ(dmax, 2047u);
    EXPECT_EQ(hg::pq_hardware(in, dmax, kDefault), (List{F(7, 1023, 511)}));
    EXPECT_EQ(hg::pq_ideal(in, dmax, kDefault), (List{F(7, 1023, 511)}));
    // 1534 is the largest possible distance: D = 1535 also makes every pair near, 1534 not.
    EXPECT_EQ(hg::pq_hardware({F(3, 0, 0), F(3, 1023, 511)}, 1535, kDefault).size(), 1u);
    EXPECT_EQ(hg::pq_hardware({F(3, 0, 0), F(3, 1023, 511)}, 1534, kDefault).size(), 2u);
}

// A removal frees its place: the queue holds N survivors whatever was removed before.
TEST(PqGolden, RemovalFreesRoom) {
    const hg::PqConfig n3{3, 13, 10, 9};
    // Three far-apart features fill the queue; a stronger one removes two of them (it is near
    // both, and they are 10 apart: D = 8 does not make them near each other); then a weak far
    // one fits.
    const List in = {F(4, 100, 0), F(4, 110, 0), F(4, 300, 0), F(6, 105, 0), F(1, 600, 0)};
    EXPECT_EQ(hg::pq_hardware(in, 8, n3), (List{F(6, 105, 0), F(4, 300, 0), F(1, 600, 0)}));
    // A feature that fell off the end is forgotten: it no longer blocks a weaker neighbour.
    // 7@5 is blocked by 9@0 but removes 6@10; with N = 2, 5@300 has already fallen off, so
    // 4@302 now gets the free place; with N = 3, 5@300 is still queued and blocks it.
    const List fall = {F(9, 0, 0), F(6, 10, 0), F(5, 300, 0), F(7, 5, 0), F(4, 302, 0)};
    EXPECT_EQ(hg::pq_hardware(fall, 8, hg::PqConfig{2, 13, 10, 9}),
              (List{F(9, 0, 0), F(4, 302, 0)}));
    EXPECT_EQ(hg::pq_hardware(fall, 8, n3), (List{F(9, 0, 0), F(5, 300, 0)}));
    EXPECT_EQ(hg::pq_ideal(fall, 8, hg::PqConfig{2, 13, 10, 9}), (List{F(9, 0, 0), F(6, 10, 0)}));
}

TEST(PqGolden, FewerThanNAndEmpty) {
    EXPECT_TRUE(hg::pq_hardware({}, 10, kDefault).empty());
    EXPECT_TRUE(hg::pq_ideal({}, 10, kDefault).empty());
    const List in = {F(1, 5, 5), F(2, 50, 5)};
    EXPECT_EQ(hg::pq_hardware(in, 10, kDefault), (List{F(2, 50, 5), F(1, 5, 5)}));
}

// Random streams: the hardware list is sorted (ties in arrival order), D-separated, at most N,
// a subsequence of the stable-sorted candidates; it equals the ideal list when the candidates
// are all at least D apart, and when D = 0.
TEST(PqGolden, PropertiesOnRandomStreams) {
    // HELIOS_SEED reruns another set of streams (the RTL tests read it the same way).
    const char* env = std::getenv("HELIOS_SEED");
    const uint64_t seed = env ? std::stoull(env, nullptr, 0) : 7;
    SCOPED_TRACE("seed=" + std::to_string(seed) + "; rerun: HELIOS_SEED=" + std::to_string(seed) +
                 " ctest -R PqGolden.PropertiesOnRandomStreams");
    std::mt19937_64 rng(seed);
    size_t differing = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const hg::PqConfig cfg{1 + static_cast<int>(rng() % 24), 13, 10, 9};
        const uint64_t d = rng() % 4 == 0 ? 0 : rng() % 60;
        const int count = static_cast<int>(rng() % 200);
        const uint32_t smax = 1 + static_cast<uint32_t>(rng() % 40);
        List in;
        for (int i = 0; i < count; ++i) {
            in.push_back(F(1 + static_cast<uint32_t>(rng() % smax),
                           static_cast<uint32_t>(rng() % 128), static_cast<uint32_t>(rng() % 96)));
        }
        const List hw = hg::pq_hardware(in, d, cfg);
        const List ideal = hg::pq_ideal(in, d, cfg);
        ASSERT_LE(hw.size(), static_cast<size_t>(cfg.n));
        ASSERT_LE(ideal.size(), static_cast<size_t>(cfg.n));
        for (size_t i = 0; i + 1 < hw.size(); ++i) ASSERT_GE(hw[i].strength, hw[i + 1].strength);
        for (size_t i = 0; i < hw.size(); ++i)
            for (size_t j = i + 1; j < hw.size(); ++j) ASSERT_GE(hg::manhattan(hw[i], hw[j]), d);
        // Arrival order among equal strengths: positions in the input increase.
        std::vector<size_t> pos;
        for (const auto& f : hw) {
            pos.push_back(static_cast<size_t>(std::find(in.begin(), in.end(), f) - in.begin()));
        }
        for (size_t i = 0; i + 1 < hw.size(); ++i) {
            if (hw[i].strength == hw[i + 1].strength) {
                ASSERT_LT(pos[i], pos[i + 1]);
            }
        }
        if (d == 0) {
            ASSERT_EQ(hw, ideal);
        }
        if (!hg::pq_compare(hw, ideal).identical()) ++differing;
        // The ideal list's first entry is always the strongest candidate, and so is the hardware's.
        if (!in.empty()) {
            ASSERT_EQ(hw.front(), ideal.front());
        }
    }
    EXPECT_GT(differing, 20u) << "the random streams should exercise the chained cases";

    // All candidates pairwise at least D apart: suppression never fires, both are the top N.
    for (int trial = 0; trial < 50; ++trial) {
        List in;
        for (uint32_t i = 0; i < 60; ++i) {
            in.push_back(F(1 + static_cast<uint32_t>(rng() % 9), (i % 10) * 20, (i / 10) * 20));
        }
        std::shuffle(in.begin(), in.end(), rng);
        ASSERT_EQ(hg::pq_hardware(in, 20, kDefault), hg::pq_ideal(in, 20, kDefault));
    }
}

}  // namespace
