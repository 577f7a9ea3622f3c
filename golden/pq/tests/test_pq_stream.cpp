// SPDX-License-Identifier: Apache-2.0
// The golden stream model against docs/pq.md sections 1, 2 and 5 worked by hand: markers,
// empty frames, zero-strength words, a tuser in mid-frame, a first word without tuser.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "helios/golden/pq.hpp"
#include "helios/golden/pq_stream.hpp"

namespace hg = helios::golden;

namespace {

const hg::PqConfig kCfg{};

uint64_t W(uint32_t s, uint32_t x, uint32_t y) {
    return kCfg.layout().pack({s, x, y});
}

auto constant(uint64_t d) {
    return [d](size_t) {
        return d;
    };
}

TEST(PqStream, OneFrameSortedThenMarker) {
    const std::vector<hg::PqWord> in = {
        {W(2, 10, 10), false, true},
        {W(5, 100, 10), false, false},
        {W(3, 12, 11), false, false},
        {3, true, false}};  // the Harris marker's count is not looked at
    const hg::PqStreamResult r = hg::pq_stream(in, constant(5), kCfg);
    // 3@(12,11) is within 3 of 2@(10,10) and stronger: it replaces it.
    const std::vector<hg::PqWord> want = {
        {W(5, 100, 10), false, true}, {W(3, 12, 11), false, false}, {2, true, false}};
    EXPECT_EQ(r.out, want);
    EXPECT_EQ(r.errors, 0);
    EXPECT_EQ(r.open_words, 0u);
    ASSERT_EQ(r.lists.size(), 1u);
    EXPECT_EQ(r.candidates[0].size(), 3u);
}

TEST(PqStream, EmptyFramesGiveMarkerWithUser) {
    const std::vector<hg::PqWord> in = {
        {0, true, true}, {0, true, true}, {W(1, 1, 1), false, true}, {1, true, false}};
    const hg::PqStreamResult r = hg::pq_stream(in, constant(5), kCfg);
    const std::vector<hg::PqWord> want = {
        {0, true, true}, {0, true, true}, {W(1, 1, 1), false, true}, {1, true, false}};
    EXPECT_EQ(r.out, want);
    EXPECT_EQ(r.errors, 0);
}

TEST(PqStream, ZeroStrengthWordDropped) {
    const std::vector<hg::PqWord> in = {
        {W(4, 1, 1), false, true}, {W(0, 0, 0) | 77, false, false}, {0, true, false}};
    const hg::PqStreamResult r = hg::pq_stream(in, constant(5), kCfg);
    const std::vector<hg::PqWord> want = {{W(4, 1, 1), false, true}, {1, true, false}};
    EXPECT_EQ(r.out, want);
    EXPECT_EQ(r.errors, hg::kPqErrZeroStrength);
}

// A tuser in mid-frame ends the frame before it; the tuser word starts the next frame, which
// samples its own distance.
TEST(PqStream, TuserInMidFrameCutsTheFrame) {
    const std::vector<hg::PqWord> in = {{W(4, 1, 1), false, true},
                                        {W(6, 3, 1), false, false},
                                        {W(5, 2, 1), false, true},
                                        {W(7, 2, 2), false, false},
                                        {0, true, false}};
    // Frame 0 with D = 10: 6@(3,1) replaces 4@(1,1). Frame 1 with D = 0: both kept.
    const hg::PqStreamResult r = hg::pq_stream(
        in, [](size_t k) { return k == 0 ? 10u : 0u; }, kCfg);
    const std::vector<hg::PqWord> want = {{W(6, 3, 1), false, true},
                                          {1, true, false},
                                          {W(7, 2, 2), false, true},
                                          {W(5, 2, 1), false, false},
                                          {2, true, false}};
    EXPECT_EQ(r.out, want);
    EXPECT_EQ(r.errors, hg::kPqErrCut);
    // A tuser on a marker in mid-frame: two lists, the second empty.
    const std::vector<hg::PqWord> in2 = {{W(4, 1, 1), false, true}, {0, true, true}};
    const std::vector<hg::PqWord> want2 = {
        {W(4, 1, 1), false, true}, {1, true, false}, {0, true, true}};
    EXPECT_EQ(hg::pq_stream(in2, constant(3), kCfg).out, want2);
}

TEST(PqStream, FirstWordWithoutTuserFlaggedAndProcessed) {
    const std::vector<hg::PqWord> in = {
        {W(4, 1, 1), false, false}, {0, true, false}, {0, true, false}};
    const hg::PqStreamResult r = hg::pq_stream(in, constant(3), kCfg);
    const std::vector<hg::PqWord> want = {
        {W(4, 1, 1), false, true}, {1, true, false}, {0, true, true}};
    EXPECT_EQ(r.out, want);
    EXPECT_EQ(r.errors, hg::kPqErrNoUser);
}

TEST(PqStream, UnfinishedFrameProducesNothing) {
    const std::vector<hg::PqWord> in = {{W(4, 1, 1), false, true}, {W(3, 9, 9), false, false}};
    const hg::PqStreamResult r = hg::pq_stream(in, constant(3), kCfg);
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(r.open_words, 2u);
}

TEST(PqStream, FirstWordsAndFrameIndex) {
    const std::vector<hg::PqWord> in = {{1, false, true},  {2, false, false}, {0, true, false},
                                        {3, false, false}, {4, false, true},  {0, true, false}};
    EXPECT_EQ(hg::pq_first_words(in), (std::vector<bool>{true, false, false, true, true, false}));
    std::vector<size_t> asked;
    (void)hg::pq_stream(
        in,
        [&](size_t k) {
            asked.push_back(k);
            return uint64_t{1};
        },
        kCfg);
    EXPECT_EQ(asked, (std::vector<size_t>{0, 1, 2}));
}

}  // namespace
