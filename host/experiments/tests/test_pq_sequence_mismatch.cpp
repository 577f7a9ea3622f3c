// SPDX-License-Identifier: Apache-2.0
// docs/pq.md 9.2: the minimum-distance correlation of hardware lists on aero1 sequences with known
// motion.
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "helios/experiments/pq_sequence_eval.hpp"

namespace {

using namespace helios::experiments;
using namespace helios::sw::pq;

cv::Mat load_gray(const std::string& name) {
    const std::string path = std::string(HELIOS_VECTORS_DIR) + "/" + name;
    cv::Mat m = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (m.empty()) throw std::runtime_error("cannot read test vector " + path);
    return m;
}

// No motion, no noise: every frame is the same, so every list is the same and every feature
// is matched to itself. Checks the machinery (rendering, coordinates, scoring).
TEST(PqSequence, StillSceneMatchesEverything) {
    const cv::Mat base = load_gray("aero1_640x480.png");
    const MotionSpec still{"still", std::vector<helios::sw::Similarity>(3)};
    const SequenceResult r = evaluate_sequence(base, still, EvalSettings{});
    EXPECT_EQ(r.frames, 4u);
    EXPECT_EQ(r.hw.listed, 60u);
    EXPECT_EQ(r.hw.matched, 60u);
    EXPECT_EQ(r.hw.correct, 60u);
    EXPECT_EQ(r.ideal.correct, 60u);
}

// The five motions of standard_motions, 12 steps each, D = 16, no NMS (the thesis), with and
// without sensor noise. The thesis saw 5-15% mismatched pairs, mostly two nearby features of
// similar strength trading places; the bounds below are wide on purpose (a regression floor
// and ceiling around the figures in docs/pq.md, which come from tools/pq_report).
TEST(PqSequence, MismatchRateOnKnownMotion) {
    const cv::Mat base = load_gray("aero1_640x480.png");
    for (double noise : {0.0, 2.0}) {
        SCOPED_TRACE("noise sigma " + std::to_string(noise));
        SequenceResult all;
        EvalSettings s;
        s.min_dist = 16;
        s.noise_sigma = noise;
        for (const MotionSpec& m : standard_motions(base.size(), 12, 7)) {
            const SequenceResult r = evaluate_sequence(base, m, s);
            std::printf(
                "[ pq ] aero1 %-6s noise %.0f: %zu/%zu matched, %.1f%% mismatched (%zu swaps), "
                "ideal lists %.1f%%\n",
                m.name.c_str(), noise, r.hw.matched, r.hw.listed, 100.0 * r.hw.mismatch_rate(),
                r.hw_swaps, 100.0 * r.ideal.mismatch_rate());
            all += r;
        }
        const double rate = all.hw.mismatch_rate();
        std::printf(
            "[ pq ] aero1 all noise %.0f: %zu pairs, %.1f%% mismatched, %zu of %zu mismatches "
            "are swaps (%zu similar strength)\n",
            noise, all.hw.matched, 100.0 * rate, all.hw_swaps, all.hw.mismatched,
            all.hw_swaps_similar);
        RecordProperty(noise > 0 ? "mismatch_permille_noise2" : "mismatch_permille",
                       static_cast<int>(1000 * rate));
        EXPECT_GT(rate, 0.01);
        EXPECT_LT(rate, 0.20);
        // Most lists are matched, and most mismatches are the thesis's swaps.
        EXPECT_GT(all.hw.matched, all.hw.listed / 2);
        EXPECT_GT(2 * all.hw_swaps, all.hw.mismatched);
    }
}

}  // namespace
