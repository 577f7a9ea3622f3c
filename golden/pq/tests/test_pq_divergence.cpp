// SPDX-License-Identifier: Apache-2.0
// docs/pq.md 9.1: how often and by how much the hardware list differs from the ideal full-sort
// list on the real images, through the golden Harris model, for a range of minimum distances.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "helios/golden/harris.hpp"
#include "helios/golden/pq.hpp"
#include "helios/golden/pq_divergence.hpp"
#include "helios/tb/vectors.hpp"

namespace hg = helios::golden;

namespace {

cv::Mat load_gray(const std::string& name) {
    return helios::tb::vectors::load(name);
}

std::vector<helios::formats::Feature> candidates_of(const cv::Mat& gray, bool nms) {
    const hg::HarrisFrame h = hg::harris(gray, {gray.cols, gray.rows, 0, nms});
    std::vector<helios::formats::Feature> c;
    for (uint32_t w : h.features) c.push_back(hg::PqConfig{}.layout().unpack(w));
    return c;
}

class PqDivergence : public ::testing::TestWithParam<const char*> {};

TEST_P(PqDivergence, HardwareAgainstIdealOnRealImage) {
    const cv::Mat gray = load_gray(GetParam());
    const hg::PqConfig cfg{};
    const std::vector<uint64_t> dists = {0, 2, 4, 8, 12, 16, 24, 32, 64, 2047};
    size_t cases = 0, differing = 0, missing = 0, entries = 0;
    std::printf("[ pq ] %s: nms D candidates hw ideal common only_ideal first_diff\n", GetParam());
    for (bool nms : {false, true}) {
        const std::vector<helios::formats::Feature> cand = candidates_of(gray, nms);
        ASSERT_FALSE(cand.empty());
        for (uint64_t d : dists) {
            const auto hw = hg::pq_hardware(cand, d, cfg);
            const auto ideal = hg::pq_ideal(cand, d, cfg);
            const hg::PqDivergence div = hg::pq_compare(hw, ideal);
            std::printf("[ pq ] %s: %d %4llu %6zu %2zu %2zu %2zu %2zu %3ld\n", GetParam(),
                        nms ? 1 : 0, static_cast<unsigned long long>(d), cand.size(), hw.size(),
                        ideal.size(), div.common, div.only_ideal, div.first_difference);
            // The strongest candidate heads both lists (docs/pq.md section 3), so a difference is
            // never at place 0, and D = 0 is a plain sort in both.
            EXPECT_NE(div.first_difference, 0);
            if (d == 0) {
                EXPECT_TRUE(div.identical());
            }
            ++cases;
            if (!div.identical()) ++differing;
            missing += div.only_ideal;
            entries += ideal.size();
        }
    }
    // The chained cases of docs/pq.md 3.1 do occur on real images: the comparison measures
    // something.
    EXPECT_GT(differing, 0u);
    RecordProperty("cases", static_cast<int>(cases));
    RecordProperty("differing", static_cast<int>(differing));
    RecordProperty("missing_total", static_cast<int>(missing));
    std::printf("[ pq ] %s: %zu of %zu lists differ, %zu of %zu ideal entries missing\n",
                GetParam(), differing, cases, missing, entries);
}

INSTANTIATE_TEST_SUITE_P(Vectors, PqDivergence,
                         ::testing::Values("aero1_640x480.png", "aero3_640x480.png",
                                           "fruits_160x120.png", "aero1_crop_61x23.png"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                             std::string s = info.param;
                             return s.substr(0, s.find('.'));
                         });

}  // namespace
