// SPDX-License-Identifier: Apache-2.0
// The sequence generator: rendered frames move as the ground truth says.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "helios/experiments/synthetic_sequence.hpp"

using namespace helios::sw;
using namespace helios::experiments;

namespace {

// A smooth blob whose intensity centroid is a sub-pixel-exact position measurement.
cv::Mat blob(int w, int h, Point2 at, double sigma) {
    cv::Mat m(h, w, CV_32F);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            m.at<float>(y, x) = static_cast<float>(std::exp(
                -((x - at.x) * (x - at.x) + (y - at.y) * (y - at.y)) / (2 * sigma * sigma)));
    return m;
}

Point2 centroid(const cv::Mat& m) {
    const cv::Moments mo = cv::moments(m);
    return {mo.m10 / mo.m00, mo.m01 / mo.m00};
}

}  // namespace

TEST(SyntheticSequence, FramesMoveAsTheGroundTruthSays) {
    const Point2 start{200.3, 150.7};
    const cv::Mat base = blob(400, 300, start, 6.0);
    const auto steps = uniform_steps({200, 150}, 12, std::numbers::pi / 3, 1.2, 30, -12);
    const SyntheticSequence seq(base, steps);
    ASSERT_EQ(seq.size(), 13u);
    for (std::size_t k = 0; k < seq.size(); ++k) {
        const Point2 expect = seq.cumulative(k).apply(start);
        const Point2 got = centroid(seq.frame(k));
        EXPECT_NEAR(got.x, expect.x, 0.02) << "frame " << k;
        EXPECT_NEAR(got.y, expect.y, 0.02) << "frame " << k;
    }
}

TEST(SyntheticSequence, CumulativeIsTheChainOfSteps) {
    const auto steps = uniform_steps({320, 240}, 10, 1.0, 2.0, 50, 5);
    const SyntheticSequence seq(cv::Mat::zeros(480, 640, CV_8U), steps);
    Similarity c;
    for (std::size_t k = 1; k < seq.size(); ++k) {
        c = seq.step(k).compose(c);
        EXPECT_NEAR(seq.cumulative(k).theta, c.theta, 1e-12);
        EXPECT_NEAR(seq.cumulative(k).tx, c.tx, 1e-9);
    }
    // The totals asked for.
    const Similarity& end = seq.cumulative(10);
    EXPECT_NEAR(end.theta, 1.0, 1e-12);
    EXPECT_NEAR(end.scale, 2.0, 1e-12);
    // Steps turn about the (moving) centre, so the centre just travels by the shift.
    const Point2 c_end = end.apply({320, 240});
    EXPECT_NEAR(c_end.x, 370, 1e-9);
    EXPECT_NEAR(c_end.y, 245, 1e-9);
}

TEST(SyntheticSequence, FrameZeroIsTheBaseAndBadInputIsRefused) {
    const cv::Mat base = blob(64, 48, {30, 20}, 3.0);
    const SyntheticSequence seq(base, {});
    EXPECT_EQ(seq.size(), 1u);
    EXPECT_EQ(cv::norm(seq.frame(0), base, cv::NORM_INF), 0.0);
    EXPECT_THROW(SyntheticSequence(cv::Mat(), {}), std::invalid_argument);
    EXPECT_THROW(SyntheticSequence(base, {Similarity{0, 0, 0, 0}}), std::invalid_argument);
    EXPECT_THROW(seq.frame(1), std::out_of_range);
}
