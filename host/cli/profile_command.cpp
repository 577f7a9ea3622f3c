// SPDX-License-Identifier: Apache-2.0
// `helios profile`: latency and throughput of every core and of the system top in cycles
// (deterministic), then at 100 MHz; and the wall-clock speed of each run through the harness.
#include "profile_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "Vharris_core.h"
#include "Vpq_core.h"
#include "Vtm_core.h"
#include "Vtm_core_p1.h"
#include "Vtm_core_p2.h"
#include "color_path_bench.hpp"
#include "gray_bench.hpp"
#include "harris_bench.hpp"
#include "helios/golden/harris.hpp"
#include "helios/golden/rgb565.hpp"
#include "helios/golden/system_device.hpp"
#include "helios/golden/tm.hpp"
#include "helios/tb/system/rtl_device.hpp"
#include "output_dir.hpp"
#include "pq_bench.hpp"
#include "run_input.hpp"
#include "tm_bench.hpp"

namespace helios::app {

namespace {

using nlohmann::json;

constexpr double kClockHz = 100e6;
constexpr uint64_t kFramePeriod = 3'333'333;  // cycles per frame at 30 fps and 100 MHz

// Wall-clock seconds of one call.
template <class F>
double seconds(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The figures every streaming core reports: its cycles, then at 100 MHz, then the speed of the
// co-simulation that measured them (harness, golden predictions and scoreboards included).
json stream_entry(const std::string& name, const std::string& stimulus, const tb::FrameCycles& c,
                  uint64_t sim_cycles, double sim_s) {
    const double frame_us = static_cast<double>(c.frame_cycles()) / (kClockHz / 1e6);
    return json{{"name", name},
                {"stimulus", stimulus},
                {"input_beats", c.pixels},
                {"first_in_to_first_out", c.latency()},
                {"last_in_to_last_out", c.drain()},
                {"cycles_per_frame", c.frame_cycles()},
                {"pixels_per_clock", c.pixels_per_clock()},
                {"frame_us_at_100mhz", frame_us},
                {"fps_at_100mhz", 1e6 / frame_us},
                {"harness_sim_cycles", sim_cycles},
                {"harness_sim_seconds", sim_s},
                {"harness_mcycles_per_second", static_cast<double>(sim_cycles) / sim_s / 1e6}};
}

void check(bool ok, const std::string& what, const std::string& summary) {
    if (!ok) throw std::runtime_error(what + " RTL run failed: " + summary);
}

cv::Mat moved(const cv::Mat& m, double angle, double dx, double dy) {
    cv::Mat t = cv::getRotationMatrix2D(cv::Point2f(m.cols / 2.0f, m.rows / 2.0f), angle, 1.0);
    t.at<double>(0, 2) += dx;
    t.at<double>(1, 2) += dy;
    cv::Mat out;
    cv::warpAffine(m, out, t, m.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    return out;
}

// A grid of n feature positions over the image, in raster order: every x mod 4 alike, so the
// mix of 16- and 24-word template reads is the average one.
std::vector<golden::TmFeature> feature_grid(int n, int w, int h) {
    const int cols = 64;
    const int rows = (n + cols - 1) / cols;
    std::vector<golden::TmFeature> f;
    for (int i = 0; i < n; ++i)
        f.push_back({8 + (i % cols) * (w - 16) / cols, 8 + (i / cols) * (h - 16) / rows});
    return f;
}

// Matching alone (both images already in SRAM, no stall): the steady period of P features,
// measured between the records of features i and i + P, and the first result's latency.
template <class Model>
json tm_alone(unsigned p, unsigned latency, const cv::Mat& a, const cv::Mat& b) {
    tb::TmBench<Model> bench(tb::StallConfig{}, 9, latency, tb::FeatureRelease::AfterImages);
    const std::vector<golden::TmFeature> f = feature_grid(16 * static_cast<int>(p), a.cols, a.rows);
    bench.push_image(a);
    bench.push_image(b);
    bench.push_features(f);
    bench.expect(golden::tm_match(a, b, f));
    const double s = seconds([&] { check(bench.run(20'000'000), "tm_core", bench.summary()); });
    check(bench.passed(), "tm_core", bench.summary());
    const auto& r = bench.record_cycles();
    // The first P records come out of an array filled at once; the rest are steady.
    const uint64_t span = r.back() - r.at(p);
    const double per_feature = static_cast<double>(span) / static_cast<double>(r.size() - 1 - p);
    return json{{"p", p},
                {"sram_latency", latency},
                {"features", f.size()},
                {"cycles_per_feature", per_feature},
                {"first_in_to_first_out", r.at(0) - bench.features().first_cycle()},
                {"harness_sim_cycles", bench.sim().cycle()},
                {"harness_sim_seconds", s}};
}

// As the system runs it: image k + 1 arriving from the camera at one pixel per clock while the
// features of image k are matched against it (they are released when image k + 1 starts).
// Counts the records out within one frame period of that start.
template <class Model>
json tm_with_camera(unsigned p, unsigned latency, const cv::Mat& a, const cv::Mat& b, int n) {
    tb::TmBench<Model> bench(tb::StallConfig{}, 11, latency, tb::FeatureRelease::WithSearch);
    const std::vector<golden::TmFeature> f = feature_grid(n, a.cols, a.rows);
    bench.push_image(a);
    bench.push_image(b);
    bench.push_features(f);
    bench.expect(golden::tm_match(a, b, f));
    const double s = seconds([&] { check(bench.run(40'000'000), "tm_core", bench.summary()); });
    check(bench.passed(), "tm_core", bench.summary());
    const uint64_t start = bench.pixels().user_cycles().at(1);
    const auto& r = bench.record_cycles();
    const auto in_period = static_cast<uint64_t>(
        std::count_if(r.begin(), r.end(), [&](uint64_t c) { return c - start < kFramePeriod; }));
    const uint64_t first = r.front() - start;
    const double per_feature =
        static_cast<double>(r.back() - r.front()) / static_cast<double>(r.size() - 1);
    return json{
        {"p", p},
        {"sram_latency", latency},
        {"features_offered", n},
        {"matched", r.size()},
        {"matched_within_frame_period", in_period},
        {"camera_start_to_first_result", first},
        {"camera_start_to_last_result", r.back() - start},
        {"cycles_per_feature", per_feature},
        // Computed: the frame period less the first result's latency, over the measured rate.
        {"features_per_frame_computed",
         static_cast<uint64_t>(static_cast<double>(kFramePeriod - first) / per_feature)},
        {"harness_sim_cycles", bench.sim().cycle()},
        {"harness_sim_seconds", s}};
}

}  // namespace

int run_profile(const ProfileOptions& opt) {
    check_image_format(opt.image);
    const cv::Mat gray = cv::imread(opt.image, cv::IMREAD_GRAYSCALE);
    if (gray.empty())
        throw std::runtime_error("'" + opt.image + "' is not an image OpenCV can read");
    if (gray.cols != 640 || gray.rows != 480)
        throw std::runtime_error("profile needs a 640x480 image");
    OutputDir out(opt.out);
    json cores = json::array();

    // Harris: one frame, neither side stalling; the strength stream is the per-pixel result.
    {
        tb::HarrisBench<Vharris_core> b;
        const double s = seconds([&] {
            b.push_frame(gray, {640, 480, 0, true});
            check(b.run(10'000'000) && b.passed(), "harris_core", b.summary());
        });
        json e = stream_entry("harris_core", "aero1 640x480, threshold 0, NMS", b.strength_cycles(),
                              b.sim().cycle(), s);
        const tb::FrameCycles fc = b.feature_cycles();
        e["features"] = fc.frame_cycles() ? b.features().received() - 1 : 0;
        e["feature_stream"] = {{"first_in_to_first_out", fc.latency()},
                               {"last_in_to_last_out", fc.drain()}};
        double golden_s = 1e30;
        for (int i = 0; i < std::max(1, opt.repeats); ++i)
            golden_s = std::min(golden_s, seconds([&] {
                                    (void)golden::harris(gray, {640, 480, 0, true});
                                }));
        e["golden_seconds"] = golden_s;
        cores.push_back(e);
    }

    // The colour image the colour cores see: the fruit photograph scaled to 640x480.
    cv::Mat fruits = cv::imread(std::string(HELIOS_VECTORS_DIR) + "/fruits_160x120.png");
    if (fruits.empty()) throw std::runtime_error("cannot read fruits_160x120.png");
    cv::Mat rgb;
    cv::resize(fruits, rgb, {640, 480}, 0, 0, cv::INTER_NEAREST);
    cv::cvtColor(rgb, rgb, cv::COLOR_BGR2RGB);
    const std::vector<uint16_t> rgb565 = golden::rgb888_to_rgb565(rgb);

    {
        tb::GrayBench b;
        const double s = seconds([&] {
            b.push(rgb565, 640, 480);
            check(b.run(1'000'000) && b.scoreboard().passed(), "rgb565_to_gray", "mismatch");
        });
        cores.push_back(stream_entry("rgb565_to_gray", "fruits scaled to 640x480, RGB565",
                                     b.cycles(), b.sim().cycle(), s));
    }
    {
        tb::color::ColorPathBench b({}, 4);
        const double s = seconds([&] {
            b.push_frame({rgb565, 640, 480}, color_scenes::thesis_bounds());
            check(b.run(2'000'000) && b.passed(), "color_path", b.summary());
        });
        json e = stream_entry("color_path", "fruits scaled to 640x480, the thesis's two colours",
                              tb::measure_cycles(b.source(), b.sink()), b.sim().cycle(), s);
        e["records"] = b.sink().received();
        cores.push_back(e);
    }

    // The priority queue on the Harris features of the photograph (thesis: the 20 strongest).
    {
        const golden::HarrisFrame h = golden::harris(gray, {640, 480, 0, true});
        std::vector<formats::Feature> feats;
        for (uint32_t w : h.features) feats.push_back(formats::harris::unpack(w));
        tb::PqBench<Vpq_core, IData> b(golden::PqConfig{});
        const double s = seconds([&] {
            b.push_frame(feats, 8);
            check(b.run(2'000'000) && b.passed(), "pq_core", b.summary());
        });
        json e = stream_entry("pq_core", "the photograph's Harris features, D = 8",
                              tb::measure_cycles(b.source(), b.sink()), b.sim().cycle(), s);
        e["list_words"] = b.sink().received();
        e["pixel_stream"] = false;
        cores.push_back(e);
    }

    // Template matching: cycles per feature against the number of PEs, then with the camera
    // writing the next image (4,000 features, more than a frame of the photograph's; the default
    // build's feature FIFO holds 8,192 words).
    const cv::Mat next = moved(gray, 0.5, 2, -1);
    json sweep = json::array();
    sweep.push_back(tm_alone<Vtm_core_p1>(1, 1, gray, next));
    sweep.push_back(tm_alone<Vtm_core_p2>(2, 3, gray, next));
    sweep.push_back(tm_alone<Vtm_core>(3, 3, gray, next));
    json camera = json::array();
    const int offered = opt.quick ? 400 : 4000;
    camera.push_back(tm_with_camera<Vtm_core>(3, 3, gray, next, offered));

    // The system top: two 640x480 frames through the on-board software's RTL back end; the
    // second also matches the first frame's features.
    json sys_frames = json::array();
    double sys_s = 0;
    uint64_t sys_cycles = 0;
    {
        cv::Mat bgr;
        cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
        tb::system::RtlDevice rtl;
        sw::system::Settings st;  // the thesis's: 640x480, threshold 0, NMS, the matcher
        rtl.configure(st);
        for (int k = 0; k < 2; ++k) {
            cv::Mat f = k == 0 ? gray : moved(gray, 0.5, 2, -1), fb, frgb;
            cv::cvtColor(f, fb, cv::COLOR_GRAY2RGB);
            const std::vector<uint16_t> px = golden::rgb888_to_rgb565(fb);
            const uint64_t c0 = rtl.cycle();
            sw::system::HardwareFrame hf;
            sys_s += seconds([&] { hf = rtl.process(px); });
            sys_cycles += rtl.cycle() - c0;
            const auto& st2 = rtl.last_stats();
            const double us = static_cast<double>(st2.cycles) / (kClockHz / 1e6);
            sys_frames.push_back({{"frame", k},
                                  {"cycles", st2.cycles},
                                  {"camera_cycles", st2.camera_cycles},
                                  {"features", hf.features},
                                  {"pairs", hf.pairs ? hf.pairs->pairs.size() : 0},
                                  {"frame_us_at_100mhz", us},
                                  {"fps_at_100mhz", 1e6 / us}});
        }
    }

    json j = {
        {"schema", "helios-profile/1"},
        {"clock_hz", kClockHz},
        {"frame_period_cycles_30fps", kFramePeriod},
        {"cores", cores},
        {"tm", {{"pe_sweep", sweep}, {"with_camera", camera}}},
        {"system",
         {{"stimulus", "aero1 640x480 then the same turned 0.5 deg and shifted by (2, -1)"},
          {"frames", sys_frames},
          {"harness_sim_cycles", sys_cycles},
          {"harness_sim_seconds", sys_s},
          {"harness_mcycles_per_second", static_cast<double>(sys_cycles) / sys_s / 1e6}}},
        {"thesis",
         {{"fps", 30},
          {"features_per_frame", 2636},
          {"cycles_per_feature", 3000},
          {"source",
           "thesis section 3.4: 2636 features per frame at 30 fps; a search in about "
           "3000 clock cycles or 30 us"}}},
        {"limits",
         {{"one_pixel_per_clock_fps_640x480", kClockHz / (640.0 * 480.0)},
          {"note",
           "the SRAM bound of matching is the P = 8 row of tm.pe_sweep: one port read "
           "per clock"}}},
    };
    out.write_text("profile.json", j.dump(2) + "\n");

    std::printf("%-16s %12s %10s %10s %8s %10s %12s\n", "core", "cycles", "first", "last", "px/clk",
                "fps@100M", "Mcycles/s");
    for (const json& c : cores)
        std::printf(
            "%-16s %12llu %10lld %10lld %8.4f %10.1f %12.2f\n",
            c["name"].get<std::string>().c_str(), c["cycles_per_frame"].get<unsigned long long>(),
            c["first_in_to_first_out"].get<long long>(), c["last_in_to_last_out"].get<long long>(),
            c["pixels_per_clock"].get<double>(), c["fps_at_100mhz"].get<double>(),
            c["harness_mcycles_per_second"].get<double>());
    for (const json& t : sweep)
        std::printf("tm_core P=%u: %.1f cycles per feature, first result after %llu cycles\n",
                    t["p"].get<unsigned>(), t["cycles_per_feature"].get<double>(),
                    t["first_in_to_first_out"].get<unsigned long long>());
    for (const json& t : camera)
        std::printf(
            "tm_core P=%u with the camera writing: %.1f cycles per feature, %llu of %d "
            "matched within a frame period\n",
            t["p"].get<unsigned>(), t["cycles_per_feature"].get<double>(),
            t["matched_within_frame_period"].get<unsigned long long>(),
            t["features_offered"].get<int>());
    for (const json& f : sys_frames)
        std::printf("helios_top frame %d: %llu cycles, %.0f fps at 100 MHz\n",
                    f["frame"].get<int>(), f["cycles"].get<unsigned long long>(),
                    f["fps_at_100mhz"].get<double>());
    std::printf("profile: wrote %s/profile.json (cycles exact; wall-clock figures of this run)\n",
                out.path().c_str());
    return 0;
}

}  // namespace helios::app
