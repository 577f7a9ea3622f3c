// SPDX-License-Identifier: Apache-2.0
// helios_experiments: the full controlled-motion experiments, printed as docs/estimation.md's
// tables.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>

#include "helios/experiments/motion.hpp"
#include "helios/experiments/report.hpp"
#include "helios/experiments/runner.hpp"

int main(int argc, char** argv) {
    using namespace helios::experiments;
    CLI::App app{
        "Thesis section 4.4.1: rotation, scale and translation tests on a warped photograph"};
    std::string source = std::string(HELIOS_OPENCV_SAMPLE_DATA) + "/aloeL.jpg";
    std::string only = "all";
    std::string csv_dir;
    bool shortened = false;
    int threshold = 0;
    double ransac_threshold = RunConfig{}.inlier_threshold;
    app.add_option("--source", source, "photograph (read as 8-bit gray)");
    app.add_option("--experiment", only, "rotation, scale, translation or all")
        ->check(CLI::IsMember({"rotation", "scale", "translation", "all"}));
    app.add_flag("--short", shortened, "the shortened versions ctest runs");
    app.add_option("--threshold", threshold, "Harris strength threshold (strength > threshold)")
        ->check(CLI::Range(0, 8191));
    app.add_option("--ransac-threshold", ransac_threshold,
                   "inlier threshold in pixels, ours and OpenCV's alike")
        ->check(CLI::PositiveNumber);
    app.add_option("--csv", csv_dir, "write each experiment's curves to DIR/<name>.csv");
    CLI11_PARSE(app, argc, argv);

    const cv::Mat src = cv::imread(source, cv::IMREAD_GRAYSCALE);
    if (src.empty()) {
        std::cerr << "cannot read " << source << '\n';
        return 1;
    }
    std::vector<Experiment> exps;
    if (only == "all" || only == "rotation")
        exps.push_back(shortened ? short_rotation() : thesis_rotation());
    if (only == "all" || only == "scale")
        exps.push_back(shortened ? short_scale() : thesis_scale());
    if (only == "all" || only == "translation")
        exps.push_back(shortened ? short_translation() : thesis_translation());

    RunConfig cfg;
    cfg.front.harris_threshold = static_cast<uint16_t>(threshold);
    cfg.inlier_threshold = ransac_threshold;
    std::cout << "source " << source << " (" << src.cols << "x" << src.rows
              << "), Harris threshold " << threshold << ", NMS on, RANSAC threshold "
              << cfg.inlier_threshold << " px (ours and OpenCV)\n\n";
    std::vector<ExperimentResult> results;
    for (const Experiment& e : exps) {
        const auto t0 = std::chrono::steady_clock::now();
        results.push_back(run_experiment(e, src, cfg, [&](std::size_t k, std::size_t n) {
            if (k % 50 == 0 || k == n) std::fprintf(stderr, "%s: %zu/%zu\r", e.name.c_str(), k, n);
        }));
        std::fprintf(stderr, "\n");
        print_result_table(std::cout, results.back());
        std::cout << "Experiment wall-clock: "
                  << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
                  << " s\n\n";
        if (!csv_dir.empty()) {
            std::ofstream f(csv_dir + "/" + e.name + ".csv");
            write_curves_csv(f, results.back());
        }
    }
    std::cout << "Accumulated error of the total (lower is better):\n\n";
    print_summary_table(std::cout, results);
    return 0;
}
