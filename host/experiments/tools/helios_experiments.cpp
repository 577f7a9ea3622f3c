// SPDX-License-Identifier: Apache-2.0
// helios_experiments: the full controlled-motion experiments, printed as docs/estimation.md's
// tables.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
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
        "Thesis section 4.4.1 and beyond: controlled motions of warped photographs, our chain "
        "against OpenCV's"};
    std::string data = HELIOS_OPENCV_SAMPLE_DATA;
    std::string source;
    std::string only = "all";
    std::string csv_dir;
    bool shortened = false;
    int threshold = 0;
    double ransac_threshold = RunConfig{}.inlier_threshold;
    app.add_option("--data", data, "folder of the photographs (opencv-doc's sample data)");
    app.add_option("--source", source, "photograph for aloeL's experiments (read as 8-bit gray)");
    app.add_option("--experiment", only,
                   "thesis (rotation, scale, translation), new (sub-pixel translation, fast "
                   "rotation, zoom, wander), photos (the new four on other photographs), one of "
                   "rotation, scale, translation, subpixel, fast-rotation, zoom, wander, or all")
        ->check(CLI::IsMember({"thesis", "new", "photos", "rotation", "scale", "translation",
                               "subpixel", "fast-rotation", "zoom", "wander", "all"}));
    app.add_flag("--short", shortened, "the shortened versions ctest runs");
    app.add_option("--threshold", threshold, "Harris strength threshold (strength > threshold)")
        ->check(CLI::Range(0, 8191));
    app.add_option("--ransac-threshold", ransac_threshold,
                   "inlier threshold in pixels, ours and OpenCV's alike")
        ->check(CLI::PositiveNumber);
    app.add_option("--csv", csv_dir, "write each experiment's curves to DIR/<name>.csv");
    std::string photo;
    app.add_option("--photo", photo, "with photos: only this one of them (e.g. graf1.png)");
    helios::sw::KeyframeConfig key;
    app.add_option("--keyframe-fraction", key.renew_fraction,
                   "the default chain's keyframe: renewed below this fraction of its features")
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--keyframe-rotation", key.max_rotation,
                   "the default chain's keyframe: renewed past this turn (rad)")
        ->check(CLI::PositiveNumber);
    app.add_option("--keyframe-scale", key.max_log_scale,
                   "the default chain's keyframe: renewed past this |ln scale|")
        ->check(CLI::PositiveNumber);
    CLI11_PARSE(app, argc, argv);

    const auto want = [&](const char* group, const char* one) {
        return only == "all" || only == group || only == one;
    };
    std::vector<Experiment> exps;
    if (want("thesis", "rotation"))
        exps.push_back(shortened ? short_rotation() : thesis_rotation());
    if (want("thesis", "scale")) exps.push_back(shortened ? short_scale() : thesis_scale());
    if (want("thesis", "translation"))
        exps.push_back(shortened ? short_translation() : thesis_translation());
    if (want("new", "subpixel")) exps.push_back(subpixel_translation(shortened));
    if (want("new", "fast-rotation")) exps.push_back(fast_rotation(shortened));
    if (want("new", "zoom")) exps.push_back(zoom(shortened));
    if (want("new", "wander")) exps.push_back(wander(shortened));
    if (only == "all" || only == "photos")
        for (const std::string& p : extra_photographs())
            if (photo.empty() || p == photo)
                for (Experiment& e : photo_experiments(p, shortened)) exps.push_back(std::move(e));
    if (!source.empty())
        for (Experiment& e : exps)
            if (e.source == "aloeL.jpg") e.source = source;

    RunConfig cfg;
    cfg.front.harris_threshold = static_cast<uint16_t>(threshold);
    cfg.inlier_threshold = ransac_threshold;
    cfg.keyframe = key;
    std::cout << "Harris threshold " << threshold << ", NMS on, RANSAC threshold "
              << cfg.inlier_threshold << " px (ours and OpenCV)\n\n";
    std::map<std::string, cv::Mat> images;
    std::vector<ExperimentResult> results;
    for (const Experiment& e : exps) {
        const std::string path =
            e.source.find('/') == std::string::npos ? data + "/" + e.source : e.source;
        cv::Mat& src = images[path];
        if (src.empty()) src = cv::imread(path, cv::IMREAD_GRAYSCALE);
        if (src.empty()) {
            std::cerr << "helios_experiments: cannot read " << path << '\n';
            return 1;
        }
        const auto t0 = std::chrono::steady_clock::now();
        results.push_back(run_experiment(e, src, cfg, [&](std::size_t k, std::size_t n) {
            if (k % 10 == 0 || k == n) std::fprintf(stderr, "%s: %zu/%zu\r", e.name.c_str(), k, n);
        }));
        std::fprintf(stderr, "\n");
        print_result_table(std::cout, results.back());
        std::cout << "Experiment wall-clock: "
                  << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
                  << " s\n\n";
        if (!csv_dir.empty()) {
            std::string file = e.name;
            for (char& c : file)
                if (c == '/' || c == ' ') c = '_';
            std::ofstream f(csv_dir + "/" + file + ".csv");
            write_curves_csv(f, results.back());
        }
    }
    std::cout << "Accumulated error of the total (lower is better):\n\n";
    print_summary_table(std::cout, results);
    std::cout << "Per-frame RMS error of the step (lower is better):\n\n";
    print_rms_table(std::cout, results);
    return 0;
}
