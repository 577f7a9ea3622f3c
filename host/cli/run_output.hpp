// SPDX-License-Identifier: Apache-2.0
// The output directory of `helios run`, written in a staging directory beside it and put in
// place by one rename, and the pictures and plots in it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/sw/system/record.hpp"
#include "run_input.hpp"

namespace helios::app {

// A failed run (an exception, a mismatch, a kill) leaves at most a `<out>.partial-<pid>`
// directory, never an `<out>` that looks finished; a previous run's `<out>` stays as it was
// until the new one replaces it whole. An existing `<out>` is replaced only if it is empty or
// holds a previous run (its summary.json).
class StagedOutput {
public:
    explicit StagedOutput(std::filesystem::path final_dir);
    ~StagedOutput();
    StagedOutput(const StagedOutput&) = delete;
    StagedOutput& operator=(const StagedOutput&) = delete;

    const std::filesystem::path& dir() const { return staging_; }
    const std::filesystem::path& final_dir() const { return final_; }
    void commit();

private:
    std::filesystem::path final_, staging_;
    bool committed_ = false;
};

// Thesis Fig. 3.4: the frame, its template-matcher pairs as arrows from the feature in frame
// k-1 to its match in frame k (RANSAC inliers green, outliers red), drawn `gain` times as
// long as they are so that a pixel of motion shows.
cv::Mat draw_pairs(const cv::Mat& bgr, const sw::system::FrameRecord& r, double gain);

// Thesis Fig. 5.4: the frame with each dot's component (box, centre) and Kalman estimate, beside
// the colour mask the streaks describe (red and cyan on black).
cv::Mat draw_dots(const cv::Mat& bgr, const sw::system::FrameRecord& r);

// Runs gnuplot (gnuplot-nox, pngcairo terminal) on `script` in `dir`; throws std::runtime_error
// with gnuplot's first error line if it fails.
void run_gnuplot(const std::filesystem::path& dir, const std::string& script);
// Throws std::runtime_error unless a gnuplot with the pngcairo terminal is on PATH.
void check_gnuplot();

}  // namespace helios::app
