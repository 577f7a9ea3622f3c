// SPDX-License-Identifier: Apache-2.0
// pq_core RTL against the golden model on synthetic feature streams: the edge cases, random frames,
// bad streams, all stall modes; exact cycle counts.
#include <cstdint>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "Vpq_core.h"
#include "Vpq_core_n4.h"
#include "helios/golden/pq.hpp"
#include "helios/golden/pq_stream.hpp"
#include "helios/tb/clear_race.hpp"
#include "helios/tb/gtest_support.hpp"
#include "pq_bench.hpp"
#include "pq_streams.hpp"

namespace {

namespace hg = helios::golden;
using helios::tb::clear_on_the_raising_edge;
using helios::tb::PqBench;
using helios::tb::PqCase;
using helios::tb::PqTiming;
using List = std::vector<helios::formats::Feature>;

const hg::PqConfig kCfg{};              // Vpq_core: N = 20 on the Harris word
const hg::PqConfig kCfgN4{4, 5, 6, 5};  // Vpq_core_n4

using Bench = PqBench<Vpq_core, IData>;
using BenchN4 = PqBench<Vpq_core_n4, SData>;

// Generous: the slowest stall mode stays well below ten cycles per word.
uint64_t cycle_budget(uint64_t words) {
    return 10 * words + 10000;
}

template <class B>
size_t push_cases(B& bench, const std::vector<PqCase>& cases) {
    size_t words = 0;
    for (const PqCase& c : cases) {
        bench.push_frame(c.feats, c.min_dist);
        words += c.feats.size() + 1;
    }
    return words;
}

// Every list must be checked against something non-trivial: count the suppressions that fired.
size_t total_entries(const hg::PqStreamResult& r) {
    size_t n = 0;
    for (const auto& l : r.lists) n += l.size();
    return n;
}

HELIOS_STALL_SWEEP(PqStall);

// docs/pq.md section 7's statement of when s_axis_tready is low, edge by edge, and the input
// monitor's stall count (the low edges at which the source presented a word) with it.
template <class B>
void expect_ready_as_stated(B& bench) {
    EXPECT_EQ(bench.ready_mismatch(), "");
    EXPECT_EQ(bench.input_monitor().stall_cycles(), bench.ready_stalls());
    std::cout << "[ ready ] s_axis_tready low at " << bench.observed_ready_low().size()
              << " edges, " << bench.input_monitor().stall_cycles() << " of them stalls\n";
}

// The edge cases, back to back (so the short frames arrive during the previous
// readout), through the N = 20 build.
TEST_P(PqStall, EdgeCasesBitExact) {
    const uint64_t seed = this->seed(100);
    Bench bench(kCfg, stall(seed), seed);
    const auto cases = helios::tb::pq_edge_cases(kCfg, seed);
    const size_t words = push_cases(bench, cases);
    const hg::PqStreamResult& g = bench.expected();
    ASSERT_EQ(g.lists.size(), cases.size());
    ASSERT_TRUE(bench.run(cycle_budget(words))) << "hang: " << bench.summary();
    EXPECT_TRUE(bench.passed()) << bench.summary();
    EXPECT_TRUE(bench.quiet_after(50));
    EXPECT_EQ(bench.dut().frame_err_o, 0);
    EXPECT_EQ(g.errors, 0);
    expect_ready_as_stated(bench);
    // The cases are what they claim to be (checked on the golden lists).
    for (size_t i = 0; i < cases.size(); ++i) {
        SCOPED_TRACE(cases[i].name);
        EXPECT_LE(g.lists[i].size(), static_cast<size_t>(kCfg.n));
        if (cases[i].name == "chained case") {
            EXPECT_EQ(g.lists[i].size(), 1u);
        }
        if (cases[i].name == "more than N") {
            EXPECT_EQ(g.lists[i].size(), static_cast<size_t>(kCfg.n));
        }
        if (cases[i].name == "maximum distance") {
            EXPECT_EQ(g.lists[i].size(), 1u);
        }
        if (cases[i].name == "N + 1 far apart" || cases[i].name == "exactly N") {
            EXPECT_EQ(g.lists[i].size(), static_cast<size_t>(kCfg.n));
        }
    }
}

// The same cases through the small build: N = 4, 16-bit words, 6-bit x, 5-bit y, 5-bit
// strengths (the maximum distance is 127, beyond the largest possible 63 + 31).
TEST_P(PqStall, EdgeCasesN4BitExact) {
    const uint64_t seed = this->seed(200);
    BenchN4 bench(kCfgN4, stall(seed), seed);
    const size_t words = push_cases(bench, helios::tb::pq_edge_cases(kCfgN4, seed));
    ASSERT_TRUE(bench.run(cycle_budget(words))) << "hang: " << bench.summary();
    EXPECT_TRUE(bench.passed()) << bench.summary();
    EXPECT_EQ(bench.dut().frame_err_o, 0);
    expect_ready_as_stated(bench);
}

// Seeded random frames: sizes 0..4N, clustered positions, small strengths (ties), a random D
// per frame including 0 and the maximum; both builds.
template <class B>
void random_frames(B& bench, const hg::PqConfig& cfg, uint64_t seed, int frames) {
    std::mt19937_64 rng(seed);
    const uint32_t xm = (1u << cfg.x_bits) - 1, ym = (1u << cfg.y_bits) - 1;
    size_t words = 0;
    for (int f = 0; f < frames; ++f) {
        const size_t count = rng() % (4 * static_cast<size_t>(cfg.n) + 1);
        const uint32_t w = 1 + static_cast<uint32_t>(rng() % std::min<uint32_t>(xm + 1, 80));
        const uint32_t h = 1 + static_cast<uint32_t>(rng() % std::min<uint32_t>(ym + 1, 60));
        const uint32_t x0 = static_cast<uint32_t>(rng() % (xm + 1)),
                       y0 = static_cast<uint32_t>(rng() % (ym + 1));
        const uint32_t smax = 1 + static_cast<uint32_t>(rng() % 12);
        uint64_t d = rng() % 24;
        if (rng() % 10 == 0) d = 0;
        if (rng() % 10 == 0) d = cfg.max_dist();
        bench.push_frame(helios::tb::pq_random_feats(rng, cfg, count, smax, x0, y0, w, h), d);
        words += count + 1;
    }
    const hg::PqStreamResult& g = bench.expected();
    ASSERT_TRUE(bench.run(cycle_budget(words))) << "hang: " << bench.summary();
    EXPECT_TRUE(bench.passed()) << bench.summary();
    EXPECT_EQ(bench.dut().frame_err_o, 0);
    EXPECT_GT(total_entries(g), static_cast<size_t>(frames));
    expect_ready_as_stated(bench);
}

TEST_P(PqStall, RandomFramesBitExact) {
    const uint64_t seed = this->seed(300);
    Bench bench(kCfg, stall(seed), seed);
    random_frames(bench, kCfg, seed, 300);
}

TEST_P(PqStall, RandomFramesN4BitExact) {
    const uint64_t seed = this->seed(400);
    BenchN4 bench(kCfgN4, stall(seed), seed);
    random_frames(bench, kCfgN4, seed, 600);
}

// Broken streams: zero-strength words, tuser in mid-frame (also on a marker), frames without
// tuser, random sideband. The core never hangs, its lists match the golden stream model, and
// its error flags are the model's.
TEST_P(PqStall, BadStreamNeverHangsAndMatchesGolden) {
    const uint64_t seed = this->seed(500);
    Bench bench(kCfg, stall(seed), seed);
    std::mt19937_64 rng(seed);
    std::vector<hg::PqWord> words;
    for (int i = 0; i < 4000; ++i) {
        hg::PqWord w;
        const uint32_t s = rng() % 5 == 0 ? 0 : 1 + static_cast<uint32_t>(rng() % 9);
        w.data = kCfg.layout().pack(
                     {s, static_cast<uint32_t>(rng() % 40), static_cast<uint32_t>(rng() % 30)}) |
                 (s == 0 ? rng() % 512 : 0);
        w.last = rng() % 23 == 0;
        w.user = rng() % 17 == 0;
        words.push_back(w);
    }
    words.push_back({0, true, false});  // end the last frame
    // Then a clean frame: the core has resynchronised.
    const auto clean = helios::tb::pq_frame_words({{5, 1, 1}, {6, 2, 1}, {4, 30, 20}}, kCfg);
    words.insert(words.end(), clean.begin(), clean.end());

    const std::vector<bool> first = hg::pq_first_words(words);
    std::vector<uint64_t> dists;
    for (bool f : first)
        if (f) dists.push_back(rng() % 10);
    dists.back() = 3;  // the clean frame's
    bench.push_words(words, dists);
    const hg::PqStreamResult& g = bench.expected();
    ASSERT_EQ(g.errors, hg::kPqErrZeroStrength | hg::kPqErrCut | hg::kPqErrNoUser);
    ASSERT_GT(g.lists.size(), 100u);
    ASSERT_TRUE(bench.run(cycle_budget(words.size()))) << "hang: " << bench.summary();
    EXPECT_TRUE(bench.passed()) << bench.summary();
    EXPECT_EQ(bench.dut().frame_err_o, g.errors);
    expect_ready_as_stated(bench);
    // The clean frame's list came out last, as a well-formed frame.
    EXPECT_EQ(g.lists.back(), (List{{6, 2, 1}, {4, 30, 20}}));
}

// docs/pq.md 3.1, written out by hand rather than taken from the golden model.
TEST(PqByHand, ChainedCaseLosesTheFirstFeature) {
    Bench bench(kCfg);
    const uint64_t d = 8;
    // 1 < 2 < 3, 1-2 and 2-3 six apart, 1-3 twelve apart.
    bench.push_frame({{3, 100, 100}, {5, 106, 100}, {8, 112, 100}}, d);
    // A blocked candidate still removes: a (strong), b (weak), f (middle) between them.
    bench.push_frame({{9, 100, 100}, {2, 112, 100}, {5, 106, 100}}, d);
    // Ties near each other: the first stays; ties far apart: arrival order.
    bench.push_frame({{4, 50, 50}, {4, 52, 50}, {4, 300, 50}, {4, 51, 57}}, d);
    ASSERT_TRUE(bench.run(1000)) << bench.summary();
    const std::vector<uint64_t> want = {
        kCfg.layout().pack({8, 112, 100}), 1,
        kCfg.layout().pack({9, 100, 100}), 1,
        kCfg.layout().pack({4, 50, 50}),   kCfg.layout().pack({4, 300, 50}),
        kCfg.layout().pack({4, 51, 57}),   3};
    EXPECT_EQ(bench.sink().data(), want);
    const auto& beats = bench.sink().beats();
    ASSERT_EQ(beats.size(), want.size());
    EXPECT_TRUE(beats[0].user && !beats[0].last);
    EXPECT_TRUE(beats[1].last && !beats[1].user);
    EXPECT_TRUE(beats[7].last);
    EXPECT_TRUE(bench.passed()) << bench.summary();
}

// Worst case of the Harris stream, every pixel a feature: 20,000 candidates back to back are
// all taken at one per clock, s_axis_tready never drops, and the list comes out 3 clocks
// after the marker, one word per clock.
TEST(PqCycles, FullRateNoBackpressure) {
    Bench bench(kCfg);
    std::mt19937_64 rng(5);
    const size_t n = 20000;
    bench.push_frame(helios::tb::pq_random_feats(rng, kCfg, n, 4000, 0, 0, 640, 480), 12);
    ASSERT_TRUE(bench.run(cycle_budget(n))) << bench.summary();
    ASSERT_TRUE(bench.passed()) << bench.summary();
    const auto c = helios::tb::measure_cycles(bench.source(), bench.sink());
    EXPECT_EQ(c.last_in - c.first_in + 1, n + 1);         // one word per clock, marker included
    EXPECT_EQ(bench.input_monitor().stall_cycles(), 0u);  // never any backpressure
    EXPECT_EQ(bench.input_monitor().bubble_cycles(), 0u);
    const uint64_t k = bench.sink().received() - 1;
    EXPECT_EQ(k, static_cast<uint64_t>(kCfg.n));
    EXPECT_EQ(c.first_out - c.last_in, PqTiming::kMarkerToFirstOut);
    EXPECT_EQ(c.last_out - c.first_out, k);  // k entries and the marker, back to back
    EXPECT_EQ(bench.ready_mismatch(), "");
    std::cout << "[ cycles ] " << n << " candidates: " << c.to_string() << "\n";
}

// A frame that starts while the previous list is read out: its candidates go into the cleared
// queue at full rate; its marker is taken without a stall if the frame has at least k + 2
// words (k = the previous list's length), and waits exactly one clock with k + 1.
TEST(PqCycles, NextFrameDuringReadout) {
    std::mt19937_64 rng(9);
    const List first = helios::tb::pq_random_feats(rng, kCfg, 500, 100, 0, 0, 640, 480);
    const size_t k = hg::pq_hardware(first, 10, kCfg).size();
    ASSERT_EQ(k, 20u);
    // 40 apart with D = 10: every candidate of the later frames is kept.
    auto spread = [](size_t count) {
        List l;
        for (size_t i = 0; i < count; ++i)
            l.push_back({1 + static_cast<uint32_t>(i % 5), static_cast<uint32_t>(40 * (i % 25)),
                         static_cast<uint32_t>(7 + 40 * (i / 25))});
        return l;
    };
    for (uint64_t extra : {0u, 1u}) {
        SCOPED_TRACE("second frame: k + 1 + " + std::to_string(extra) + " words");
        Bench bench(kCfg);
        bench.push_frame(first, 10);
        bench.push_frame(spread(k + extra), 10);
        // Long enough not to stall on its own marker; its first word sees the second marker wait.
        bench.push_frame(spread(30), 10);
        ASSERT_TRUE(bench.run(5000)) << bench.summary();
        EXPECT_TRUE(bench.passed()) << bench.summary();
        // Section 7's formula: a frame of w words waits min_frame_words(k) - w clocks.
        EXPECT_EQ(bench.input_monitor().stall_cycles(),
                  PqTiming::min_frame_words(k) - (k + 1 + extra));
        EXPECT_EQ(bench.input_monitor().stall_cycles(), extra == 0 ? 1u : 0u);
        // The second frame's candidates were taken back to back during the first readout.
        EXPECT_EQ(bench.input_monitor().bubble_cycles(), 0u);
        EXPECT_EQ(bench.ready_mismatch(), "");
    }
}

// The fewest input words after a marker for which the next marker executes at once, measured on
// the RTL: a list of k entries (far-apart candidates, D = 0), then a frame of w words (w - 1
// candidates and its marker) straight behind it, for every w from 1 up, then a frame long
// enough never to wait itself. The marker of the w-word frame is taken into the input register;
// while it waits there for the readout, s_axis_tready is low and the next frame's first word is
// held back: the only stalls of the run. The smallest w without one is section 7's
// min_frame_words(k), and a shorter frame holds the next word back exactly the difference.
template <class B>
uint64_t measured_min_frame_words(const hg::PqConfig& cfg, size_t k) {
    const uint32_t xm = (1u << cfg.x_bits) - 1, ym = (1u << cfg.y_bits) - 1;
    List first;
    for (size_t i = 0; i < k; ++i)
        first.push_back({1 + static_cast<uint32_t>(i % 3), static_cast<uint32_t>((7 * i) % xm),
                         static_cast<uint32_t>((3 * i) % ym)});
    const List after(static_cast<size_t>(cfg.n) + 2, {1, 0, 0});
    for (uint64_t w = 1; w <= k + 4; ++w) {
        B bench(cfg);
        bench.push_frame(first, 0);
        bench.push_frame(List(w - 1, {1, 0, 0}), 0);
        bench.push_frame(after, 0);
        EXPECT_TRUE(bench.run(1000)) << bench.summary();
        EXPECT_TRUE(bench.passed()) << bench.summary();
        EXPECT_EQ(bench.expected().lists.at(0).size(), k);
        EXPECT_EQ(bench.ready_mismatch(), "");
        const uint64_t stalls = bench.input_monitor().stall_cycles();
        if (stalls == 0) return w;
        EXPECT_EQ(stalls, PqTiming::min_frame_words(k) - w) << "k = " << k << ", w = " << w;
    }
    ADD_FAILURE() << "every frame up to k + 4 words stalled, k = " << k;
    return 0;
}

TEST(PqCycles, MinFrameWordsMeasured) {
    for (size_t k : {0u, 1u, 2u, 7u, 19u, 20u}) {
        SCOPED_TRACE("N = 20, previous list of " + std::to_string(k));
        EXPECT_EQ(measured_min_frame_words<Bench>(kCfg, k), PqTiming::min_frame_words(k));
    }
    for (size_t k : {0u, 3u, 4u}) {
        SCOPED_TRACE("N = 4, previous list of " + std::to_string(k));
        EXPECT_EQ(measured_min_frame_words<BenchN4>(kCfgN4, k), PqTiming::min_frame_words(k));
    }
}

// Empty frames back to back: one marker every two clocks, each a one-word list.
TEST(PqCycles, EmptyFramesEveryTwoClocks) {
    Bench bench(kCfg);
    for (int i = 0; i < 10; ++i) bench.push_frame({}, 1);
    ASSERT_TRUE(bench.run(1000)) << bench.summary();
    ASSERT_TRUE(bench.passed()) << bench.summary();
    const auto& cyc = bench.sink().beat_cycles();
    ASSERT_EQ(cyc.size(), 10u);
    for (size_t i = 1; i < cyc.size(); ++i) EXPECT_EQ(cyc[i] - cyc[i - 1], 2u) << i;
    const auto c = helios::tb::measure_cycles(bench.source(), bench.sink());
    EXPECT_EQ(c.first_out - c.first_in, PqTiming::kMarkerToFirstOut);
    EXPECT_EQ(bench.ready_mismatch(), "");
}

// Each error flag on its own, and err_clear_i.
TEST(PqErrors, EachFlagAndClear) {
    struct Case {
        const char* name;
        std::vector<hg::PqWord> words;
        uint8_t flag;
    };
    const uint64_t a = kCfg.layout().pack({5, 1, 1});
    const std::vector<Case> cases = {
        {"zero strength",
         {{a, false, true}, {7, false, false}, {1, true, false}},
         hg::kPqErrZeroStrength},
        {"cut", {{a, false, true}, {a + 1, false, true}, {1, true, false}}, hg::kPqErrCut},
        {"no tuser", {{a, false, false}, {1, true, false}}, hg::kPqErrNoUser},
        {"clean", {{a, false, true}, {1, true, false}}, 0}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        Bench bench(kCfg);
        std::vector<uint64_t> dists(4, 3);
        bench.push_words(c.words, dists);
        EXPECT_EQ(bench.expected().errors, c.flag);
        ASSERT_TRUE(bench.run(1000)) << bench.summary();
        EXPECT_TRUE(bench.passed()) << bench.summary();
        EXPECT_EQ(bench.dut().frame_err_o, c.flag);
        bench.dut().err_clear_i = 1;
        bench.sim().tick();
        bench.dut().err_clear_i = 0;
        bench.sim().tick();
        EXPECT_EQ(bench.dut().frame_err_o, 0);
    }
}

// A clear at the edge that raises a flag leaves it set (docs/framing.md section 2): a list with
// no tuser, cleared exactly when its error is raised.
TEST(PqErrors, ClearInTheCycleOfANewErrorKeepsTheNewOne) {
    const uint64_t a = kCfg.layout().pack({5, 1, 1});
    const auto race = clear_on_the_raising_edge(
        [&] {
            auto b = std::make_unique<Bench>(kCfg);
            b->push_words({{a, false, false}, {1, true, false}}, std::vector<uint64_t>(4, 3));
            return b;
        },
        [](Bench& b) { return uint64_t{b.dut().frame_err_o}; }, 1000);
    ASSERT_TRUE(race.has_value());
    EXPECT_EQ(race->raised, hg::kPqErrNoUser);
    EXPECT_EQ(race->after_clear, race->raised) << "edge " << race->edge;
}

// Different random power-up states give the same, correct output: reset covers every piece
// of control state.
TEST(PqReset, RandomInitialStateIrrelevant) {
    for (uint64_t x_seed : {11u, 12345u, 987654321u}) {
        HELIOS_SCOPED_SEED_ONLY(x_seed);
        Bench bench(kCfg, {}, x_seed);
        push_cases(bench, helios::tb::pq_edge_cases(kCfg, 1));
        ASSERT_TRUE(bench.run(100000)) << bench.summary();
        EXPECT_TRUE(bench.passed()) << bench.summary();
    }
}

}  // namespace
