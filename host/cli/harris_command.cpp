// SPDX-License-Identifier: Apache-2.0
// `helios harris`: decode, (RTL) RGB565-to-gray, (RTL) Harris, check both against golden, write
// results.
#include "harris_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "Vharris_core.h"
#include "gray_bench.hpp"
#include "harris_bench.hpp"
#include "helios/golden/harris.hpp"
#include "helios/golden/rgb565.hpp"
#include "output_dir.hpp"
#include "run_input.hpp"

namespace helios::app {

namespace {

// The build's maxima (rtl/CMakeLists.txt: Vharris_core has the default parameters).
constexpr int kMaxWidth = 640;
constexpr int kMaxHeight = 480;

struct Input {
    cv::Mat display;               // BGR, for the overlay
    std::vector<uint16_t> rgb565;  // empty for a grayscale file
    int width = 0;
    int height = 0;
};

Input load(const std::string& path) {
    if (!std::filesystem::is_regular_file(path))
        throw std::runtime_error("'" + path + "' does not exist or is not a file");
    check_image_format(path);
    cv::Mat m;
    try {
        m = cv::imread(path, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
        m.release();
    }
    if (m.empty()) throw std::runtime_error("'" + path + "' is not an image OpenCV can read");
    if (m.depth() != CV_8U)
        throw std::runtime_error("'" + path + "' has " + std::to_string(8 * m.elemSize1()) +
                                 "-bit samples; the camera path is 8-bit");
    if (m.cols > kMaxWidth || m.rows > kMaxHeight || m.cols < golden::kHarrisMinWidth ||
        m.rows < golden::kHarrisMinHeight)
        throw std::runtime_error("'" + path + "' is " + std::to_string(m.cols) + "x" +
                                 std::to_string(m.rows) + "; the Harris core takes 5x5 to " +
                                 std::to_string(kMaxWidth) + "x" + std::to_string(kMaxHeight));
    Input in;
    in.width = m.cols;
    in.height = m.rows;
    if (m.channels() == 1) {
        cv::cvtColor(m, in.display, cv::COLOR_GRAY2BGR);
        return in;
    }
    if (m.channels() == 4) cv::cvtColor(m, m, cv::COLOR_BGRA2BGR);
    in.display = m;
    cv::Mat rgb;
    cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB);
    in.rgb565 = golden::rgb888_to_rgb565(rgb);
    return in;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int run_harris(const HarrisOptions& opt) {
    if (opt.threshold < 0 || opt.threshold > golden::kHarrisMaxThreshold)
        throw std::runtime_error("--threshold must be 0..8191");
    const Input in = load(opt.image);
    OutputDir out(opt.out);  // fail on an unusable directory before minutes of simulation
    nlohmann::json summary;
    summary["image"] = opt.image;
    summary["width"] = in.width;
    summary["height"] = in.height;

    // The camera delivers RGB565; a color file goes through the converter core first.
    cv::Mat gray;
    if (!in.rgb565.empty()) {
        tb::GrayBench gb({}, 1, true);
        gb.push(in.rgb565, in.width, in.height);
        if (!gb.run(4ull * in.width * in.height + 1000) || !gb.scoreboard().passed()) {
            std::fprintf(stderr, "helios: rgb565_to_gray RTL disagrees with the golden model: %s\n",
                         gb.scoreboard().summary().c_str());
            return 1;
        }
        const auto px = gb.sink().data();
        gray = cv::Mat(in.height, in.width, CV_8UC1);
        std::transform(px.begin(), px.end(), gray.begin<uint8_t>(),
                       [](uint64_t v) { return static_cast<uint8_t>(v); });
        const auto c = gb.cycles();
        summary["rgb565_to_gray"] = {
            {"bit_exact", true}, {"cycles", c.frame_cycles()}, {"latency", c.latency()}};
        std::printf(
            "rgb565_to_gray: %d pixels bit-exact with the golden model, %llu cycles, latency "
            "%lld\n",
            in.width * in.height, static_cast<unsigned long long>(c.frame_cycles()),
            static_cast<long long>(c.latency()));
    } else {
        cv::cvtColor(in.display, gray, cv::COLOR_BGR2GRAY);
    }

    tb::HarrisBench<Vharris_core> bench({}, 1, true);
    if (!opt.trace.empty()) bench.sim().open_trace(opt.trace, opt.trace_from, opt.trace_to);
    const tb::HarrisSettings settings{in.width, in.height, static_cast<uint16_t>(opt.threshold),
                                      opt.nms};
    bench.push_frame(gray, settings);

    const auto t0 = std::chrono::steady_clock::now();
    const bool finished =
        bench.run(8ull * tb::HarrisTiming::frame_cycles(in.width, in.height) + 1000);
    const double sim_s = seconds_since(t0);
    bench.sim().close_trace();
    if (!finished || !bench.passed()) {
        std::fprintf(stderr, "helios: harris_core RTL disagrees with the golden model: %s\n",
                     bench.summary().c_str());
        return 1;
    }

    // Everything below comes from what the RTL produced (the golden model agreed with it).
    std::vector<formats::Feature> feats;
    for (const tb::Beat& b : bench.features().beats())
        if (!b.last) feats.push_back(formats::harris::unpack(static_cast<uint32_t>(b.data)));
    cv::Mat strength(in.height, in.width, CV_16UC1);
    const auto sv = bench.strength().data();
    std::transform(sv.begin(), sv.end(), strength.begin<uint16_t>(),
                   [](uint64_t v) { return static_cast<uint16_t>(v); });

    std::ostringstream csv;
    csv << "strength,x,y\n";
    for (const auto& f : feats) csv << f.strength << ',' << f.x << ',' << f.y << '\n';

    double max_strength = 0;
    cv::minMaxLoc(strength, nullptr, &max_strength);
    // For viewing only (strength16.png has the raw values): real photographs use a few tens
    // of the 8191 codes, so a square-root scale to the frame's maximum shows the weak corners.
    cv::Mat strength_f, strength8;
    strength.convertTo(strength_f, CV_32F, max_strength > 0 ? 1.0 / max_strength : 0.0);
    cv::sqrt(strength_f, strength_f);
    strength_f.convertTo(strength8, CV_8U, 255.0);

    // The strongest features (ties in raster order, as the core emits them) on the image.
    std::vector<formats::Feature> top = feats;
    std::stable_sort(top.begin(), top.end(),
                     [](const formats::Feature& a, const formats::Feature& b) {
                         return a.strength > b.strength;
                     });
    if (top.size() > static_cast<size_t>(std::max(0, opt.top)))
        top.resize(static_cast<size_t>(std::max(0, opt.top)));
    cv::Mat overlay = in.display.clone();
    for (const auto& f : top)
        cv::rectangle(overlay, cv::Rect(f.x - 4, f.y - 4, 9, 9), cv::Scalar(0, 255, 0), 1);

    const auto c = bench.strength_cycles();
    const double mcps = static_cast<double>(bench.sim().cycle()) / sim_s / 1e6;
    summary["harris"] = {
        {"features", feats.size()},
        {"bit_exact", true},
        {"feature_words", bench.features().received()},
        {"strength_words", bench.strength().received()},
        {"max_strength", static_cast<int>(max_strength)},
        {"threshold", opt.threshold},
        {"nms", opt.nms},
        {"cycles_per_frame", c.frame_cycles()},
        {"latency_cycles", c.latency()},
        {"pixels_per_clock", c.pixels_per_clock()},
        {"simulated_seconds", sim_s},
        {"simulated_mcycles_per_second", mcps},
    };
    out.write_text("features.csv", csv.str());
    out.write_image("strength.png", strength8);
    out.write_image("strength16.png", strength);
    out.write_image("overlay.png", overlay);
    out.write_text("summary.json", summary.dump(2) + "\n");

    std::printf(
        "harris: %dx%d, %zu features (max strength %d), every word of both streams bit-exact with "
        "the golden model\n",
        in.width, in.height, feats.size(), static_cast<int>(max_strength));
    std::printf(
        "harris: %llu cycles per frame, latency %lld cycles (first pixel in to strength (0,0) "
        "out), %.4f pixels/clock\n",
        static_cast<unsigned long long>(c.frame_cycles()), static_cast<long long>(c.latency()),
        c.pixels_per_clock());
    std::printf(
        "harris: simulated %llu cycles in %.2f s (%.2f Mcycles/s); wrote "
        "%s/{features.csv,strength.png,strength16.png,overlay.png,summary.json}\n",
        static_cast<unsigned long long>(bench.sim().cycle()), sim_s, mcps, out.path().c_str());
    if (!opt.trace.empty()) std::printf("harris: trace in %s\n", opt.trace.c_str());
    return 0;
}

}  // namespace helios::app
