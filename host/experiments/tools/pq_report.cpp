// SPDX-License-Identifier: Apache-2.0
// Prints the figures of docs/pq.md section 9: divergence of the hardware list from the ideal one,
// and correlation mismatch on sequences with known motion.
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "helios/experiments/pq_sequence_eval.hpp"

namespace {

using namespace helios::experiments;
using namespace helios::sw::pq;

cv::Mat load_gray(const std::string& name) {
    const std::string path = std::string(HELIOS_VECTORS_DIR) + "/" + name;
    cv::Mat m = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (m.empty()) throw std::runtime_error("cannot read " + path);
    return m;
}

double pct(std::size_t a, std::size_t b) {
    return b ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
    const std::size_t steps = argc > 1 ? std::stoul(argv[1]) : 30;
    std::printf(
        "image motion D nms noise | frames lists_diff%% ideal_missing%% | hw: matched/listed "
        "mismatch%% swaps(similar) | ideal: matched/listed mismatch%%\n");
    for (const char* image : {"aero1_640x480.png", "aero3_640x480.png"}) {
        const cv::Mat base = load_gray(image);
        for (bool nms : {false, true}) {
            for (double noise : {0.0, 2.0}) {
                for (uint64_t d : {8u, 12u, 16u, 24u}) {
                    SequenceResult all;
                    for (const MotionSpec& m : standard_motions(base.size(), steps, 7)) {
                        EvalSettings s;
                        s.min_dist = d;
                        s.nms = nms;
                        s.noise_sigma = noise;
                        const SequenceResult r = evaluate_sequence(base, m, s);
                        all += r;
                        std::printf(
                            "%s %-6s %2llu %d %.0f | %3zu %5.1f %5.1f | %4zu/%4zu %5.1f %3zu(%3zu) "
                            "| %4zu/%4zu %5.1f\n",
                            image, m.name.c_str(), static_cast<unsigned long long>(d), nms ? 1 : 0,
                            noise, r.frames, pct(r.lists_differing, r.frames),
                            pct(r.ideal_missing, r.ideal_entries), r.hw.matched, r.hw.listed,
                            100.0 * r.hw.mismatch_rate(), r.hw_swaps, r.hw_swaps_similar,
                            r.ideal.matched, r.ideal.listed, 100.0 * r.ideal.mismatch_rate());
                    }
                    std::printf(
                        "%s %-6s %2llu %d %.0f | %3zu %5.1f %5.1f | %4zu/%4zu %5.1f %3zu(%3zu) | "
                        "%4zu/%4zu %5.1f\n",
                        image, "ALL", static_cast<unsigned long long>(d), nms ? 1 : 0, noise,
                        all.frames, pct(all.lists_differing, all.frames),
                        pct(all.ideal_missing, all.ideal_entries), all.hw.matched, all.hw.listed,
                        100.0 * all.hw.mismatch_rate(), all.hw_swaps, all.hw_swaps_similar,
                        all.ideal.matched, all.ideal.listed, 100.0 * all.ideal.mismatch_rate());
                }
            }
        }
    }
    return 0;
}
