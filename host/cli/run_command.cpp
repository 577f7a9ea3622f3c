// SPDX-License-Identifier: Apache-2.0
// `helios run`: the main loop on every frame of the input, on one back end or two in lockstep,
// then frames.csv, summary.json, setpoints, overlays, plots and index.html (docs/run.md).
#include "run_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "helios/sw/link/packet.hpp"
#include "helios/sw/system/compare.hpp"
#include "helios/sw/system/firmware.hpp"
#include "helios/sw/tracking/brown_conrady.hpp"
#include "output_dir.hpp"
#include "run_backends.hpp"
#include "run_config.hpp"
#include "run_output.hpp"
#include "run_scenario.hpp"

namespace helios::app {

namespace fs = std::filesystem;
using nlohmann::json;
using sw::Point2;
using sw::Similarity;
using sw::system::FrameRecord;
using sw::system::Mode;

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kClockHz = 100e6;  // the system top's clock (thesis: 100 MHz)

// What the outputs need of a frame once its record is gone.
struct Row {
    uint64_t frame = 0;
    Mode mode = Mode::kHover;
    bool switched = false;
    uint32_t features = 0;
    std::size_t pairs = 0, inliers = 0;
    bool hover_ran = false;
    std::optional<Similarity> step;  // frame k-1 -> k as estimated
    Similarity cumulative;           // frame 0 -> k as accumulated
    std::optional<GroundTruth> truth;
    std::array<std::optional<Point2>, 2> measured;
    std::array<sw::DotEstimate, 2> filtered;
    sw::TargetEstimate target;
    sw::Setpoint setpoint;
    double wall_ms = 0;
    uint64_t cycles = 0;
};

std::string num(double v, int digits = 6) {
    if (!std::isfinite(v)) return "";
    if (v == 0.0) v = 0.0;  // no "-0" in the files
    char b[40];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

// The CSV convention (docs/run.md): the similarity mapping frame k's pixels onto frame k-1's,
// i.e. the inverse of the library's frame k-1 -> k estimate; theta in degrees.
void put_similarity(std::ostringstream& o, const std::optional<Similarity>& s) {
    if (!s) {
        o << ",,,,";
        return;
    }
    o << ',' << num(s->theta * kRadToDeg, 9) << ',' << num(s->scale, 9) << ',' << num(s->tx, 9)
      << ',' << num(s->ty, 9);
}

void put_point(std::ostringstream& o, const std::optional<Point2>& p) {
    if (p)
        o << ',' << num(p->x, 8) << ',' << num(p->y, 8);
    else
        o << ",,";
}

const char* status_name(const sw::DotEstimate& d) {
    if (!d.valid) return "";
    switch (d.status) {
        case sw::DotStatus::kInlier:
            return "inlier";
        case sw::DotStatus::kOutlier:
            return "outlier";
        case sw::DotStatus::kMissing:
            return "missing";
    }
    return "";
}

std::optional<Similarity> inverse(const std::optional<Similarity>& s) {
    return s ? std::optional<Similarity>(s->inverse()) : std::nullopt;
}

std::string frames_csv(const std::vector<Row>& rows) {
    std::ostringstream o;
    o << "frame,d_theta_deg,d_scale,d_tx,d_ty,features,pairs,inliers,acc_theta_deg,acc_scale,"
         "acc_tx,acc_ty,mode,switched,true_d_theta_deg,true_d_scale,true_d_tx,true_d_ty,"
         "true_acc_theta_deg,true_acc_scale,true_acc_tx,true_acc_ty,red_measured_x,"
         "red_measured_y,red_filtered_x,red_filtered_y,red_status,cyan_measured_x,"
         "cyan_measured_y,cyan_filtered_x,cyan_filtered_y,cyan_status,true_red_x,true_red_y,"
         "true_cyan_x,true_cyan_y,target_valid,target_x,target_y,target_heading_deg,"
         "target_scale,setpoint_valid,pitch_rad,roll_rad,yaw_rad,altitude_m,wall_ms,cycles\n";
    for (const Row& r : rows) {
        o << r.frame;
        put_similarity(o, inverse(r.step));
        o << ',' << r.features << ',' << r.pairs << ',' << r.inliers;
        put_similarity(o, r.cumulative.inverse());
        o << ',' << sw::system::to_string(r.mode) << ',' << (r.switched ? 1 : 0);
        if (r.truth) {
            put_similarity(o, inverse(r.truth->step));
            put_similarity(o, r.truth->cumulative.inverse());
        } else {
            o << ",,,,,,,,";
        }
        for (std::size_t d = 0; d < 2; ++d) {
            put_point(o, r.measured[d]);
            put_point(o, r.filtered[d].valid ? std::optional<Point2>(r.filtered[d].position)
                                             : std::nullopt);
            o << ',' << status_name(r.filtered[d]);
        }
        for (std::size_t d = 0; d < 2; ++d) put_point(o, r.truth ? r.truth->dots[d] : std::nullopt);
        o << ',' << (r.target.valid ? 1 : 0);
        if (r.target.valid)
            o << ',' << num(r.target.position.x, 8) << ',' << num(r.target.position.y, 8) << ','
              << num(r.target.heading * kRadToDeg, 8) << ',' << num(r.target.scale, 8);
        else
            o << ",,,,";
        o << ',' << (r.setpoint.valid ? 1 : 0) << ',' << num(r.setpoint.pitch, 8) << ','
          << num(r.setpoint.roll, 8) << ',' << num(r.setpoint.yaw, 8) << ','
          << num(r.setpoint.altitude_m, 8) << ',' << num(r.wall_ms, 5) << ',' << r.cycles << '\n';
    }
    return o.str();
}

std::string setpoints_csv(const std::vector<uint8_t>& bytes, std::size_t& decoded) {
    std::ostringstream o;
    o << "sequence,flags,valid,target_mode,coasting,saturated,pitch_rad,roll_rad,yaw_rad,"
         "altitude_m,altitude_estimate_m\n";
    sw::StreamDecoder dec;
    decoded = 0;
    for (const sw::Frame& f : dec.push(bytes)) {
        const auto p = sw::parse_setpoint_payload(f.payload);
        if (f.type != sw::kTypeSetpoint || !p) continue;
        ++decoded;
        o << p->sequence << ',' << static_cast<int>(p->flags) << ','
          << ((p->flags & sw::kFlagValid) ? 1 : 0) << ','
          << ((p->flags & sw::kFlagTargetMode) ? 1 : 0) << ','
          << ((p->flags & sw::kFlagCoasting) ? 1 : 0) << ','
          << ((p->flags & sw::kFlagSaturated) ? 1 : 0) << ',' << num(p->pitch, 6) << ','
          << num(p->roll, 6) << ',' << num(p->yaw, 6) << ',' << num(p->altitude_m, 6) << ','
          << num(p->altitude_estimate_m, 6) << '\n';
    }
    return o.str();
}

struct Stat {
    double sum = 0, min = std::numeric_limits<double>::infinity(), max = 0;
    std::size_t n = 0;
    void add(double v) {
        sum += v;
        min = std::min(min, v);
        max = std::max(max, v);
        ++n;
    }
    json to_json() const {
        if (n == 0) return json{{"mean", nullptr}, {"min", nullptr}, {"max", nullptr}};
        return json{{"mean", sum / static_cast<double>(n)}, {"min", min}, {"max", max}};
    }
};

json similarity_json(const Similarity& s) {
    return {{"theta_deg", s.theta * kRadToDeg}, {"scale", s.scale}, {"tx", s.tx}, {"ty", s.ty}};
}

std::pair<uint64_t, uint64_t> parse_trace_frames(const std::string& s) {
    const auto colon = s.find(':');
    auto parse = [&](const std::string& t) -> uint64_t {
        if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos)
            throw std::runtime_error("--trace-frames '" + s + "' must be A:B, two frame numbers");
        return std::stoull(t);
    };
    if (colon == std::string::npos)
        throw std::runtime_error("--trace-frames '" + s + "' must be A:B, two frame numbers");
    const uint64_t a = parse(s.substr(0, colon)), b = parse(s.substr(colon + 1));
    if (a > b) throw std::runtime_error("--trace-frames '" + s + "': A must not exceed B");
    return {a, b};
}

// Overlay frames: evenly over the run (the first frame has no pairs, so it is skipped).
std::set<uint64_t> overlay_frames(std::size_t n, int count) {
    std::set<uint64_t> out;
    if (count <= 0) return out;
    if (n == 0) {
        for (uint64_t k : {1, 15, 30, 60, 120}) out.insert(k);
        return out;
    }
    if (n == 1) return {0};
    for (int i = 0; i < count; ++i) {
        const double t = count == 1 ? 0.5 : static_cast<double>(i) / (count - 1);
        out.insert(1 + static_cast<uint64_t>(std::lround(t * static_cast<double>(n - 2))));
    }
    return out;
}

class Progress {
public:
    Progress(bool on, std::size_t total) : on_(on && ::isatty(::fileno(stderr))), total_(total) {}
    void update(std::size_t done, double elapsed_s) {
        if (!on_ || elapsed_s <= 0) return;
        const double fps = static_cast<double>(done) / elapsed_s;
        if (total_)
            std::fprintf(stderr, "\rhelios run: frame %zu/%zu, %.1f frames/s, %.0f s left   ", done,
                         total_, fps, static_cast<double>(total_ - std::min(done, total_)) / fps);
        else
            std::fprintf(stderr, "\rhelios run: frame %zu, %.1f frames/s   ", done, fps);
        std::fflush(stderr);
        shown_ = true;
    }
    ~Progress() {
        if (shown_) std::fprintf(stderr, "\r%80s\r", "");
    }

private:
    bool on_;
    std::size_t total_;
    bool shown_ = false;
};

std::string html_escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '<')
            o += "&lt;";
        else if (c == '>')
            o += "&gt;";
        else if (c == '&')
            o += "&amp;";
        else
            o += c;
    }
    return o;
}

std::string index_html(const json& summary, const std::vector<std::string>& plots,
                       const std::vector<std::string>& overlays) {
    std::ostringstream o;
    o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      << "<title>helios run: " << html_escape(summary["input"].get<std::string>()) << "</title>\n"
      << "<style>body{font-family:sans-serif;margin:1.5em;max-width:1400px}"
         "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:2px 8px;"
         "text-align:left}img{max-width:100%;border:1px solid #ccc;margin:4px 0}"
         "pre{background:#f4f4f4;padding:8px;overflow:auto}</style></head><body>\n"
      << "<h1>helios run</h1>\n<table>\n";
    for (const char* key : {"input", "backend", "mode", "frames", "frame_size", "bit_exact"}) {
        o << "<tr><th>" << key << "</th><td>"
          << html_escape(summary[key].is_string() ? summary[key].get<std::string>()
                                                  : summary[key].dump())
          << "</td></tr>\n";
    }
    o << "</table>\n<h2>Plots</h2>\n";
    for (const std::string& p : plots)
        o << "<p><img src=\"" << p << "\" alt=\"" << p << "\"></p>\n";
    o << "<h2>Overlays</h2>\n";
    for (const std::string& p : overlays)
        o << "<p>" << p << "<br><img src=\"" << p << "\" alt=\"" << p << "\"></p>\n";
    o << "<h2>Summary</h2>\n<pre>" << html_escape(summary.dump(2)) << "</pre>\n"
      << "<p>Per frame: <a href=\"frames.csv\">frames.csv</a>; setpoints: "
         "<a href=\"setpoints.csv\">setpoints.csv</a>, <a href=\"setpoints.bin\">setpoints.bin</a>."
         "</p>\n</body></html>\n";
    return o.str();
}

// Fig. 4.1: the accumulated motion (frame k onto frame 0) against the ground truth.
std::string motion_plot(const std::vector<Row>& rows, bool truth, const fs::path& dir) {
    {
        std::ofstream d(dir / ".motion.dat");
        for (const Row& r : rows) {
            const Similarity a = r.cumulative.inverse();
            d << r.frame << ' ' << a.theta * kRadToDeg << ' ' << a.scale << ' ' << a.tx << ' '
              << a.ty;
            if (r.truth) {
                const Similarity t = r.truth->cumulative.inverse();
                d << ' ' << t.theta * kRadToDeg << ' ' << t.scale << ' ' << t.tx << ' ' << t.ty;
            } else {
                d << " NaN NaN NaN NaN";
            }
            d << '\n';
        }
    }
    std::ostringstream g;
    g << "set terminal pngcairo size 900,900 font 'sans,10'\nset output 'motion.png'\n"
         "set datafile missing 'NaN'\nset multiplot layout 3,1 title 'Accumulated motion, frame k "
         "onto frame 0 (thesis Fig. 4.1)'\nset grid\nset key top left\nset xlabel 'frame'\n"
      // An explicit range: a one-frame run would leave gnuplot an empty one.
      << "set xrange [0:" << std::max<uint64_t>(1, rows.back().frame) << "]\n"
      << "set ylabel 'rotation (deg)'\nplot '.motion.dat' u 1:2 w l lw 2 t 'estimated'"
      << (truth ? ", '' u 1:6 w l dt 2 lw 2 t 'ground truth'" : "") << "\n"
      << "set ylabel 'scale'\nplot '.motion.dat' u 1:3 w l lw 2 t 'estimated'"
      << (truth ? ", '' u 1:7 w l dt 2 lw 2 t 'ground truth'" : "") << "\n"
      << "set ylabel 'translation (px)'\nplot '.motion.dat' u 1:4 w l lw 2 lc rgb '#1f5fb4' t 'tx "
         "estimated', '' u 1:5 w l lw 2 lc rgb '#e07010' t 'ty estimated'"
      << (truth ? ", '' u 1:8 w l dt 2 lw 2 lc rgb '#1f5fb4' t 'tx ground truth', '' u 1:9 w l "
                  "dt 2 lw 2 lc rgb '#e07010' t 'ty ground truth'"
                : "")
      << "\nunset multiplot\n";
    return g.str();
}

// Fig. 5.6: measured dot positions against the Kalman estimates, in the image.
std::string dots_plot(const std::vector<Row>& rows, bool truth, cv::Size frame,
                      const fs::path& dir) {
    // Explicit ranges per dot, its points or the frame where it has none: a dot never seen
    // leaves its panel without data, which gnuplot cannot autoscale.
    std::array<cv::Rect2d, 2> range;
    for (std::size_t k = 0; k < 2; ++k) {
        double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
        const auto extend = [&](const std::optional<Point2>& q) {
            if (!q) return;
            x0 = std::min(x0, q->x);
            x1 = std::max(x1, q->x);
            y0 = std::min(y0, q->y);
            y1 = std::max(y1, q->y);
        };
        for (const Row& r : rows) {
            extend(r.measured[k]);
            if (r.filtered[k].valid) extend(r.filtered[k].position);
            if (r.truth) extend(r.truth->dots[k]);
        }
        range[k] = x0 <= x1 ? cv::Rect2d(x0 - 10, y0 - 10, x1 - x0 + 20, y1 - y0 + 20)
                            : cv::Rect2d(0, 0, frame.width, frame.height);
    }
    {
        std::ofstream d(dir / ".dots.dat");
        auto p = [&](const std::optional<Point2>& q) {
            if (q)
                d << ' ' << q->x << ' ' << q->y;
            else
                d << " NaN NaN";
        };
        for (const Row& r : rows) {
            d << r.frame;
            for (std::size_t k = 0; k < 2; ++k) {
                p(r.measured[k]);
                p(r.filtered[k].valid ? std::optional<Point2>(r.filtered[k].position)
                                      : std::nullopt);
                p(r.truth ? r.truth->dots[k] : std::nullopt);
            }
            d << '\n';
        }
    }
    std::ostringstream g;
    g << "set terminal pngcairo size 1000,520 font 'sans,10'\nset output 'dots.png'\n"
         "set datafile missing 'NaN'\nset multiplot layout 1,2 title 'Measured dots against the "
         "Kalman estimates, undistorted pixels (thesis Fig. 5.6)'\nset grid\n"
      << "set size ratio -1\nset xlabel 'x (px)'\nset ylabel 'y (px)'\nset key outside "
         "bottom center horizontal\n";
    const char* names[2] = {"red", "cyan"};
    for (int k = 0; k < 2; ++k) {
        const int c = 2 + 6 * k;
        const cv::Rect2d& b = range[static_cast<std::size_t>(k)];
        g << "set xrange [" << std::floor(b.x) << ":" << std::ceil(b.x + b.width) << "]\n"
          << "set yrange [" << std::ceil(b.y + b.height) << ":" << std::floor(b.y) << "]\n";
        g << "set title '" << names[k] << " dot'\nplot '.dots.dat' u " << c << ':' << c + 1
          << " w p pt 9 ps 0.8 lc rgb '#d02020' t 'measured', '' u " << c + 2 << ':' << c + 3
          << " w p pt 2 ps 0.8 lc rgb '#20a020' t 'Kalman'";
        if (truth) g << ", '' u " << c + 4 << ':' << c + 5 << " w l lc rgb '#404040' t 'true'";
        g << '\n';
    }
    g << "unset multiplot\n";
    return g.str();
}

}  // namespace

int run_run(const RunOptions& opt) {
    // Every option first, so that a mistake costs nothing.
    if (!opt.mode.empty() && opt.mode != "hover" && opt.mode != "track")
        throw std::runtime_error("--mode must be hover or track, not '" + opt.mode + "'");
    if (!opt.input.empty() && !opt.scenario.empty())
        throw std::runtime_error("give INPUT or --scenario, not both");
    const std::string scenario = !opt.input.empty()      ? ""
                                 : !opt.scenario.empty() ? opt.scenario
                                 : opt.mode.empty()      ? "hover"
                                                         : opt.mode;
    if (!scenario.empty() && !is_scenario(scenario))
        throw std::runtime_error("--scenario must be hover or track, not '" + scenario + "'");
    BackendOptions bopt;
    if (!opt.trace.empty()) {
        const fs::path t(opt.trace);
        if (t.extension() != ".fst")
            throw std::runtime_error("--trace '" + opt.trace + "' must name an .fst file");
        const fs::path parent = t.has_parent_path() ? t.parent_path() : fs::path(".");
        if (!fs::is_directory(parent))
            throw std::runtime_error("--trace '" + opt.trace + "': directory '" + parent.string() +
                                     "' does not exist");
        bopt.trace = opt.trace;
    }
    if (!opt.trace_frames.empty()) {
        if (opt.trace.empty()) throw std::runtime_error("--trace-frames needs --trace FILE.fst");
        bopt.trace_frames = parse_trace_frames(opt.trace_frames);
    }
    if (opt.overlays < 0 || opt.overlays > 50) throw std::runtime_error("--overlays must be 0..50");
    const BackendRegistry registry = default_backends();
    const std::vector<std::string> names = backend_names(opt.backend);
    for (const std::string& n : names)
        if (!registry.has(n)) registry.make(n, bopt);  // throws the one-line "not in this build"

    sw::system::FirmwareConfig cfg;
    cfg.start_mode = (opt.mode == "track" || (opt.mode.empty() && scenario == "track"))
                         ? Mode::kTrack
                         : Mode::kHover;
    if (!opt.config.empty()) apply_config_file(opt.config, cfg);
    std::optional<sw::BrownConrady> lens;
    if (!opt.calibration.empty())
        lens = sw::load_brown_conrady(opt.calibration);
    else if (scenario == "track")
        lens = scenario_lens();
    if (lens) {
        const sw::BrownConrady bc = *lens;
        cfg.target.undistort = [bc](Point2 p) {
            return bc.undistort(p);
        };
    }
    check_gnuplot();

    std::unique_ptr<FrameSource> source =
        scenario.empty() ? open_input(opt.input) : open_scenario(scenario);
    StagedOutput staged(opt.out);

    std::vector<std::unique_ptr<sw::system::Device>> devices;
    std::vector<sw::system::Firmware> firmware;
    devices.reserve(names.size());
    firmware.reserve(names.size());
    for (const std::string& n : names) {
        devices.push_back(registry.make(n, bopt));
        firmware.emplace_back(*devices.back(), cfg);
    }

    const std::size_t planned =
        opt.frames ? (source->size_hint() ? std::min<std::size_t>(source->size_hint(), opt.frames)
                                          : opt.frames)
                   : source->size_hint();
    const std::set<uint64_t> overlay_at = overlay_frames(planned, opt.overlays);
    std::vector<Row> rows;
    std::vector<std::pair<FrameRecord, cv::Mat>> kept;  // overlay frames
    std::vector<uint8_t> sent, received;
    Stat features, pairs, inliers, wall, cycles;
    std::optional<sw::system::Mismatch> mismatch;
    sw::system::LinkComparison link_check;
    cv::Size size;
    Progress progress(opt.progress, planned);
    const auto t0 = std::chrono::steady_clock::now();

    while (!opt.frames || rows.size() < opt.frames) {
        std::optional<InputFrame> in = source->next();
        if (!in) break;
        if (rows.empty()) {
            size = {in->width, in->height};
            if (lens && !opt.calibration.empty() && lens->image_width > 0 &&
                (lens->image_width != in->width || lens->image_height != in->height))
                throw InputError("calibration file '" + opt.calibration + "' is for " +
                                 std::to_string(lens->image_width) + "x" +
                                 std::to_string(lens->image_height) + " frames, the input's are " +
                                 std::to_string(in->width) + "x" + std::to_string(in->height));
        }
        std::vector<FrameRecord> recs;
        const auto f0 = std::chrono::steady_clock::now();
        for (sw::system::Firmware& fw : firmware)
            recs.push_back(fw.step(in->rgb565, in->width, in->height));
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f0)
                .count() /
            static_cast<double>(firmware.size());
        if (recs.size() == 2) {
            mismatch = sw::system::compare_records(recs[0], recs[1]);
            if (!mismatch) mismatch = link_check.push(recs[0], recs[1]);
            if (mismatch) break;
        }
        const FrameRecord& r = recs.back();  // the device under test's record
        Row row;
        row.frame = r.frame;
        row.mode = r.mode;
        row.switched = r.switched;
        row.features = r.hw.features;
        row.pairs = r.hover.points.size();
        row.inliers = r.hover.estimate ? r.hover.inliers.size() : 0;
        row.hover_ran = r.hover.ran;
        row.step = r.hover.estimate;
        row.cumulative = r.hover.sample.cumulative;
        row.truth = source->truth(r.frame);
        row.measured = r.track.measured;
        row.filtered = r.track.target.dots;
        row.target = r.track.target;
        row.setpoint = r.setpoint;
        row.wall_ms = ms;
        row.cycles = r.hw.cycles;
        features.add(r.hw.features);
        if (r.hover.ran) {
            pairs.add(static_cast<double>(row.pairs));
            inliers.add(static_cast<double>(row.inliers));
        }
        wall.add(ms);
        if (r.hw.cycles) cycles.add(static_cast<double>(r.hw.cycles));
        sent.insert(sent.end(), r.packet_bytes.begin(), r.packet_bytes.end());
        received.insert(received.end(), r.link_received.begin(), r.link_received.end());
        if (overlay_at.count(r.frame)) kept.emplace_back(r, in->bgr);
        rows.push_back(std::move(row));
        progress.update(
            rows.size(),
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (mismatch) {
        std::fprintf(stderr, "helios: error: back ends differ: %s\n",
                     mismatch->describe(names[0], names[1]).c_str());
        return 1;
    }
    if (rows.empty()) throw InputError(source->describe() + " gave no frame");

    // The outputs, in the staging directory.
    const OutputDir out(staged.dir());
    const bool has_truth = rows.front().truth.has_value();
    std::vector<std::string> files{"frames.csv", "summary.json", "setpoints.bin", "setpoints.csv",
                                   "index.html"};
    out.write_text("frames.csv", frames_csv(rows));
    out.write_text("setpoints.bin", std::string(sent.begin(), sent.end()));
    std::size_t decoded = 0;
    out.write_text("setpoints.csv", setpoints_csv(sent, decoded));

    std::vector<std::string> plots{"motion.png"};
    run_gnuplot(staged.dir(), motion_plot(rows, has_truth, staged.dir()));
    const bool any_dots = std::any_of(rows.begin(), rows.end(), [](const Row& r) {
        return r.measured[0] || r.measured[1] || r.filtered[0].valid || r.filtered[1].valid;
    });
    if (any_dots) {
        run_gnuplot(staged.dir(), dots_plot(rows, has_truth, size, staged.dir()));
        plots.push_back("dots.png");
    }
    std::error_code ec;
    fs::remove(staged.dir() / ".motion.dat", ec);
    fs::remove(staged.dir() / ".dots.dat", ec);

    std::vector<std::string> overlays;
    for (const auto& [rec, bgr] : kept) {
        char name[64];
        if (!rec.hover.points.empty()) {
            std::snprintf(name, sizeof name, "features_%04llu.png",
                          static_cast<unsigned long long>(rec.frame));
            out.write_image(name, draw_pairs(bgr, rec, 4.0));
            overlays.emplace_back(name);
        }
        if (!rec.track.components.empty()) {
            std::snprintf(name, sizeof name, "dots_%04llu.png",
                          static_cast<unsigned long long>(rec.frame));
            out.write_image(name, draw_dots(bgr, rec));
            overlays.emplace_back(name);
        }
    }

    // The summary.
    json s;
    s["input"] = source->describe();
    s["input_kind"] = source->kind();
    s["frames"] = rows.size();
    s["frame_size"] = std::to_string(size.width) + "x" + std::to_string(size.height);
    s["mode"] = sw::system::to_string(cfg.start_mode);
    s["backend"] = opt.backend;
    s["backends"] = names;
    s["bit_exact"] = names.size() == 2;  // compared every frame and found no difference
    s["mismatches"] = 0;
    {
        json sw_;
        std::size_t hover_frames = 0;
        json switches = json::array();
        for (const Row& r : rows) {
            hover_frames += r.mode == Mode::kHover;
            if (r.switched)
                switches.push_back({{"frame", r.frame}, {"to", sw::system::to_string(r.mode)}});
        }
        s["modes"] = {{"hover_frames", hover_frames},
                      {"track_frames", rows.size() - hover_frames},
                      {"switches", switches}};
    }
    const Similarity acc = rows.back().cumulative.inverse();
    const double path_rot = [&] {
        double p = 0;
        for (const Row& r : rows)
            if (r.step) p += std::abs(r.step->theta);
        return p * kRadToDeg;
    }();
    s["accumulated"] = {{"convention", "frame k onto frame 0, as frames.csv's acc_* columns"},
                        {"rotation_deg", acc.theta * kRadToDeg},
                        {"scale", acc.scale},
                        {"tx", acc.tx},
                        {"ty", acc.ty},
                        {"path_rotation_deg", path_rot}};
    json err = nullptr;
    if (has_truth) {
        const Similarity t = rows.back().truth->cumulative.inverse();
        const Point2 c{size.width / 2.0, size.height / 2.0};
        Stat dtheta, dscale, dcentre;
        std::size_t unmeasured = 0;
        for (const Row& r : rows) {
            if (!r.truth || !r.truth->step) continue;
            if (!r.step) {
                ++unmeasured;
                continue;
            }
            const Similarity e = r.step->inverse(), g = r.truth->step->inverse();
            dtheta.add(std::abs(e.theta - g.theta) * kRadToDeg);
            dscale.add(std::abs(e.scale - g.scale));
            const Point2 pe = e.apply(c), pg = g.apply(c);
            dcentre.add(std::hypot(pe.x - pg.x, pe.y - pg.y));
        }
        const Point2 ae = acc.apply(c), at = t.apply(c);
        err = {{"true_accumulated", similarity_json(t)},
               {"rotation_deg", (acc.theta - t.theta) * kRadToDeg},
               {"scale", acc.scale - t.scale},
               {"centre_px", std::hypot(ae.x - at.x, ae.y - at.y)},
               {"per_frame",
                {{"theta_deg", dtheta.to_json()},
                 {"scale", dscale.to_json()},
                 {"centre_px", dcentre.to_json()},
                 {"frames_without_estimate", unmeasured}}}};
        if (std::any_of(rows.begin(), rows.end(),
                        [](const Row& r) { return r.truth && r.truth->dots[0]; })) {
            json dots = json::object();
            const char* dn[2] = {"red", "cyan"};
            for (std::size_t d = 0; d < 2; ++d) {
                Stat filt, meas;
                std::size_t missing = 0;
                for (const Row& r : rows) {
                    if (!r.truth || !r.truth->dots[d]) continue;
                    const Point2 g = *r.truth->dots[d];
                    if (r.filtered[d].valid)
                        filt.add(std::hypot(r.filtered[d].position.x - g.x,
                                            r.filtered[d].position.y - g.y));
                    if (r.measured[d])
                        meas.add(std::hypot(r.measured[d]->x - g.x, r.measured[d]->y - g.y));
                    else
                        ++missing;
                }
                dots[dn[d]] = {{"kalman_px", filt.to_json()},
                               {"measured_px", meas.to_json()},
                               {"frames_not_measured", missing}};
            }
            err["dots"] = dots;
        }
    }
    s["error"] = err;
    s["per_frame"] = {{"features", features.to_json()},
                      {"pairs", pairs.to_json()},
                      {"inliers", inliers.to_json()}};
    if (cycles.n) {
        const double mean = cycles.sum / static_cast<double>(cycles.n);
        s["cycles_per_frame"] = mean;
        s["frames_per_second_at_100mhz"] = kClockHz / mean;
        s["simulated_cycles_per_second"] = cycles.sum / elapsed;
    } else {
        s["cycles_per_frame"] = nullptr;
        s["frames_per_second_at_100mhz"] = nullptr;
        s["simulated_cycles_per_second"] = nullptr;
    }
    s["wall_ms_per_frame"] = wall.to_json();
    s["wall_seconds"] = elapsed;
    s["link"] = {
        {"bytes_sent", sent.size()},
        {"bytes_received", received.size()},
        // What arrived is what was sent, up to the bytes still on the line.
        {"received_matches_sent", received.size() <= sent.size() &&
                                      std::equal(received.begin(), received.end(), sent.begin())},
        {"packets_decoded", decoded}};
    s["settings"] = json::parse(default_config_json());  // shape of the config file
    {
        const auto& st = cfg.settings;
        auto& j = s["settings"];
        j["harris"] = {{"threshold", st.harris_threshold}, {"nms", st.harris_nms}};
        j["features"] = st.features == sw::system::FeatureSource::kTemplateMatch ? "tm" : "pq";
        j["pq"] = {{"min_dist", st.pq_min_dist}};
        j["tm"] = {{"search_dx", st.search_dx},
                   {"search_dy", st.search_dy},
                   {"pred_a", st.pred_a},
                   {"pred_b", st.pred_b}};
        const auto box = [](const sw::system::HsvBox& b) {
            return json{{"enable", b.enable},
                        {"h", {b.h_lo, b.h_hi}},
                        {"s", {b.s_lo, b.s_hi}},
                        {"v", {b.v_lo, b.v_hi}}};
        };
        j["color"] = {
            {"enable", st.color_enable}, {"red", box(st.colors[0])}, {"cyan", box(st.colors[1])}};
        j["mode_switching"] = {{"enabled", cfg.switching.enabled},
                               {"acquire_frames", cfg.switching.acquire_frames},
                               {"lose_frames", cfg.switching.lose_frames}};
        j["target"] = {{"min_mass", cfg.target.min_mass}};
    }
    s["calibration"] = opt.calibration.empty()
                           ? (scenario == "track" ? json("built-in lens") : json(nullptr))
                           : json(opt.calibration);
    s["trace"] = opt.trace.empty() ? json(nullptr) : json(opt.trace);
    for (const std::string& p : plots) files.push_back(p);
    for (const std::string& p : overlays) files.push_back(p);
    s["outputs"] = files;
    out.write_text("index.html", index_html(s, plots, overlays));
    // Last, so that a staging directory with a summary holds everything else.
    out.write_text("summary.json", s.dump(2) + "\n");
    staged.commit();

    // The human summary.
    std::printf("helios run: %s, back end %s: %zu frames in %.2f s (%.1f ms per frame)\n",
                source->describe().c_str(), opt.backend.c_str(), rows.size(), elapsed,
                wall.sum / static_cast<double>(wall.n));
    std::printf(
        "  hover: %.0f features, %.0f pairs, %.0f inliers per frame; accumulated "
        "rotation %.3f deg, scale %.4f, translation (%.2f, %.2f) px\n",
        features.sum / std::max<double>(1, features.n), pairs.n ? pairs.sum / pairs.n : 0.0,
        inliers.n ? inliers.sum / inliers.n : 0.0, acc.theta * kRadToDeg, acc.scale, acc.tx,
        acc.ty);
    if (has_truth) {
        const Similarity t = rows.back().truth->cumulative.inverse();
        std::printf(
            "  ground truth: rotation %.3f deg, scale %.4f, translation (%.2f, %.2f) px; "
            "frame-centre error %.2f px\n",
            t.theta * kRadToDeg, t.scale, t.tx, t.ty, err["centre_px"].get<double>());
        if (err.contains("dots"))
            std::printf("  dots: Kalman error (mean) red %.2f px, cyan %.2f px\n",
                        err["dots"]["red"]["kalman_px"]["mean"].is_null()
                            ? 0.0
                            : err["dots"]["red"]["kalman_px"]["mean"].get<double>(),
                        err["dots"]["cyan"]["kalman_px"]["mean"].is_null()
                            ? 0.0
                            : err["dots"]["cyan"]["kalman_px"]["mean"].get<double>());
    }
    std::printf("  modes: %zu hover, %zu track frames, %zu switches\n",
                s["modes"]["hover_frames"].get<std::size_t>(),
                s["modes"]["track_frames"].get<std::size_t>(), s["modes"]["switches"].size());
    if (names.size() == 2)
        std::printf("  bit-exact: %s and %s agree on every frame, every result and packet byte\n",
                    names[0].c_str(), names[1].c_str());
    if (!opt.trace.empty() &&
        std::all_of(names.begin(), names.end(), [](const std::string& n) { return n == "golden"; }))
        std::printf("  trace: none written, the golden models have no waveform\n");
    std::printf("  wrote %s: pictures in %s\n", staged.final_dir().c_str(),
                (staged.final_dir() / "index.html").c_str());
    return 0;
}

}  // namespace helios::app
