// SPDX-License-Identifier: Apache-2.0
// The libpng reader of the test vectors returns what cv::imread returns, pixel for pixel.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/tb/vectors.hpp"

namespace v = helios::tb::vectors;

namespace {

bool same(const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() &&
           cv::countNonZero(a.reshape(1) != b.reshape(1)) == 0;
}

TEST(Vectors, EveryShippedPngAsCvImreadReadsIt) {
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(HELIOS_VECTORS_DIR)) {
        if (e.path().extension() != ".png") continue;
        ++files;
        const std::string name = e.path().filename().string();
        const cv::Mat color = cv::imread(e.path().string(), cv::IMREAD_COLOR);
        EXPECT_TRUE(same(v::load(name, v::Channels::kColor), color)) << name;
        if (cv::imread(e.path().string(), cv::IMREAD_UNCHANGED).channels() == 1)
            EXPECT_TRUE(same(v::load(name), cv::imread(e.path().string(), cv::IMREAD_GRAYSCALE)))
                << name;
        else {
            cv::Mat gray;
            cv::cvtColor(color, gray, cv::COLOR_BGR2GRAY);
            EXPECT_TRUE(same(v::load(name), gray)) << name;
        }
    }
    EXPECT_GE(files, 5);
    EXPECT_THROW(v::load("no_such_vector.png"), std::runtime_error);
}

}  // namespace
