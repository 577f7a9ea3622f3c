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
// similar strength trading places. The run is deterministic (seeded motions and noise); the
// bounds are the figures it measures (docs/pq.md 9.2) with a margin of 25% either way, so a
// change of the queue, the correlation or the scoring that moves them fails.
struct MeasuredRun {
    double noise;
    size_t matched;     // of 1,200 listed features
    size_t mismatched;  // pairs
    size_t swaps;       // of the mismatched pairs
};
constexpr MeasuredRun kMeasured[] = {{0.0, 843, 62, 61}, {2.0, 828, 73, 73}};
constexpr double kMargin = 0.25;

TEST(PqSequence, MismatchRateOnKnownMotion) {
    const cv::Mat base = load_gray("aero1_640x480.png");
    for (const MeasuredRun& want : kMeasured) {
        SCOPED_TRACE("noise sigma " + std::to_string(want.noise));
        SequenceResult all;
        EvalSettings s;
        s.min_dist = 16;
        s.noise_sigma = want.noise;
        for (const MotionSpec& m : standard_motions(base.size(), 12, 7)) {
            const SequenceResult r = evaluate_sequence(base, m, s);
            std::printf(
                "[ pq ] aero1 %-6s noise %.0f: %zu/%zu matched, %.1f%% mismatched (%zu swaps), "
                "ideal lists %.1f%%\n",
                m.name.c_str(), want.noise, r.hw.matched, r.hw.listed, 100.0 * r.hw.mismatch_rate(),
                r.hw_swaps, 100.0 * r.ideal.mismatch_rate());
            all += r;
        }
        const double rate = all.hw.mismatch_rate();
        std::printf(
            "[ pq ] aero1 all noise %.0f: %zu pairs, %.1f%% mismatched, %zu of %zu mismatches "
            "are swaps (%zu similar strength)\n",
            want.noise, all.hw.matched, 100.0 * rate, all.hw_swaps, all.hw.mismatched,
            all.hw_swaps_similar);
        RecordProperty(want.noise > 0 ? "mismatch_permille_noise2" : "mismatch_permille",
                       static_cast<int>(1000 * rate));
        EXPECT_EQ(all.hw.listed, 1200u);
        // Mismatch rate: measured 7.4% (noise 0) and 8.8% (noise 2), bounds +-25% of that.
        const double measured_rate =
            static_cast<double>(want.mismatched) / static_cast<double>(want.matched);
        EXPECT_GT(rate, (1 - kMargin) * measured_rate);
        EXPECT_LT(rate, (1 + kMargin) * measured_rate);
        // Features paired: measured 843 and 828 of 1,200, bounds +-25%.
        EXPECT_GT(static_cast<double>(all.hw.matched), (1 - kMargin) * want.matched);
        EXPECT_LT(static_cast<double>(all.hw.matched), (1 + kMargin) * want.matched);
        // The thesis's swaps: measured 61 of 62 and 73 of 73 mismatches, bound 25% below.
        EXPECT_GT(
            static_cast<double>(all.hw_swaps) / static_cast<double>(all.hw.mismatched),
            (1 - kMargin) * static_cast<double>(want.swaps) / static_cast<double>(want.mismatched));
    }
}

}  // namespace
