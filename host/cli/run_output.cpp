// SPDX-License-Identifier: Apache-2.0
// Staged output directory, overlays in the style of the thesis's figures, gnuplot.
#include "run_output.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace helios::app {

namespace fs = std::filesystem;

StagedOutput::StagedOutput(fs::path final_dir) : final_(std::move(final_dir)) {
    if (final_.empty()) throw std::runtime_error("--out is empty");
    if (final_.filename().empty()) final_ = final_.parent_path();
    std::error_code ec;
    if (fs::exists(final_, ec)) {
        if (!fs::is_directory(final_))
            throw std::runtime_error("--out '" + final_.string() +
                                     "' exists and is not a directory");
        const bool empty = fs::is_empty(final_, ec);
        if (!empty && !fs::exists(final_ / "summary.json"))
            throw std::runtime_error("--out '" + final_.string() +
                                     "' exists and holds no earlier run (no summary.json); "
                                     "refusing to replace it");
    }
    const fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
    fs::create_directories(parent, ec);
    if (!fs::is_directory(parent))
        throw std::runtime_error("cannot create the directory '" + parent.string() + "' for --out");
    staging_ = parent / (final_.filename().string() + ".partial-" + std::to_string(::getpid()));
    fs::remove_all(staging_, ec);
    if (!fs::create_directory(staging_, ec))
        throw std::runtime_error("cannot create '" + staging_.string() + "'");
}

StagedOutput::~StagedOutput() {
    if (committed_) return;
    std::error_code ec;
    fs::remove_all(staging_, ec);
}

void StagedOutput::commit() {
    std::error_code ec;
    const fs::path old = final_.string() + ".old-" + std::to_string(::getpid());
    const bool had = fs::exists(final_, ec);
    if (had) {
        fs::rename(final_, old, ec);
        if (ec)
            throw std::runtime_error("cannot move the earlier '" + final_.string() +
                                     "' aside: " + ec.message());
    }
    fs::rename(staging_, final_, ec);
    if (ec) {
        std::error_code ec2;
        if (had) fs::rename(old, final_, ec2);
        throw std::runtime_error("cannot put '" + final_.string() + "' in place: " + ec.message());
    }
    committed_ = true;
    if (had) fs::remove_all(old, ec);
}

namespace {

cv::Point px(double x, double y) {
    return {static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))};
}

void label(cv::Mat& m, const std::string& text, cv::Point at) {
    cv::putText(m, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(m, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1,
                cv::LINE_AA);
}

}  // namespace

cv::Mat draw_pairs(const cv::Mat& bgr, const sw::system::FrameRecord& r, double gain) {
    // Enlarged 2x so that arrows and the text stay legible on small frames.
    cv::Mat out;
    cv::resize(bgr, out, {}, 2.0, 2.0, cv::INTER_NEAREST);
    const auto& h = r.hover;
    std::vector<bool> inlier(h.points.size(), false);
    for (std::size_t i : h.inliers)
        if (i < inlier.size()) inlier[i] = true;
    for (std::size_t i = 0; i < h.points.size(); ++i) {
        const auto& p = h.points[i];
        const cv::Scalar c = inlier[i] ? cv::Scalar(60, 220, 60) : cv::Scalar(40, 40, 255);
        const cv::Point a = px(2 * p.x, 2 * p.y);
        const cv::Point b = px(2 * (p.x + gain * (p.x2 - p.x)), 2 * (p.y + gain * (p.y2 - p.y)));
        cv::circle(out, a, 2, c, cv::FILLED, cv::LINE_AA);
        cv::arrowedLine(out, a, b, c, 1, cv::LINE_AA, 0, 0.25);
    }
    char text[160];
    std::snprintf(text, sizeof text, "frame %llu: %u features, %zu pairs, %zu inliers (arrows x%g)",
                  static_cast<unsigned long long>(r.frame), r.hw.features, h.points.size(),
                  h.inliers.size(), gain);
    label(out, text, {8, 16});
    return out;
}

cv::Mat draw_dots(const cv::Mat& bgr, const sw::system::FrameRecord& r) {
    cv::Mat left;
    cv::resize(bgr, left, {}, 2.0, 2.0, cv::INTER_NEAREST);
    cv::Mat mask(left.size(), CV_8UC3, cv::Scalar(0, 0, 0));
    static const cv::Scalar kColour[2] = {cv::Scalar(40, 40, 255), cv::Scalar(255, 255, 0)};
    if (r.hw.streaks)
        for (const auto& s : r.hw.streaks->streaks)
            cv::rectangle(mask, cv::Point(2 * s.x_start, 2 * s.y),
                          cv::Point(2 * s.x_end + 1, 2 * s.y + 1), kColour[s.color & 1],
                          cv::FILLED);
    for (const auto& c : r.track.components) {
        const cv::Rect box(2 * c.x_min, 2 * c.y_min, 2 * (c.x_max - c.x_min + 1),
                           2 * (c.y_max - c.y_min + 1));
        cv::rectangle(mask, box, cv::Scalar(255, 255, 255), 1);
        cv::rectangle(left, box, kColour[c.color & 1], 1);
    }
    for (std::size_t d = 0; d < 2; ++d) {
        if (const auto& c = r.track.dots[d])
            cv::drawMarker(left, px(2 * c->box_x, 2 * c->box_y), kColour[d], cv::MARKER_TRIANGLE_UP,
                           12, 1, cv::LINE_AA);
        const auto& e = r.track.target.dots[d];
        if (e.valid)
            cv::drawMarker(left, px(2 * e.position.x, 2 * e.position.y), cv::Scalar(60, 220, 60),
                           cv::MARKER_CROSS, 14, 2, cv::LINE_AA);
    }
    char text[160];
    std::snprintf(text, sizeof text, "frame %llu, %s mode: %zu components",
                  static_cast<unsigned long long>(r.frame), sw::system::to_string(r.mode),
                  r.track.components.size());
    label(left, text, {8, 16});
    label(left, "triangle: measured (distorted)  cross: Kalman (undistorted)", {8, left.rows - 8});
    label(mask, "colour mask from the streaks", {8, 16});
    cv::Mat out;
    cv::hconcat(left, mask, out);
    return out;
}

namespace {

// Runs argv with stdout and stderr to `log`; returns the exit status (-1 if it could not run).
int run_process(const std::vector<std::string>& argv, const fs::path& cwd, const fs::path& log) {
    const pid_t pid = ::fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        if (::chdir(cwd.c_str()) != 0) ::_exit(127);
        std::FILE* f = std::fopen(log.c_str(), "w");
        if (f) {
            ::dup2(::fileno(f), 1);
            ::dup2(::fileno(f), 2);
        }
        std::vector<char*> args;
        for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        ::execvp(args[0], args.data());
        ::_exit(127);
    }
    int status = 0;
    if (::waitpid(pid, &status, 0) < 0) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string first_line(const fs::path& p) {
    std::ifstream f(p);
    std::string line, out;
    while (std::getline(f, line))
        if (!line.empty() && line.find_first_not_of(" ^") != std::string::npos) {
            out = line;
            if (line.find("rror") != std::string::npos) break;
        }
    return out;
}

}  // namespace

void check_gnuplot() {
    const fs::path tmp =
        fs::temp_directory_path() / ("helios-gnuplot-" + std::to_string(::getpid()));
    std::error_code ec;
    fs::create_directories(tmp, ec);
    {
        std::ofstream s(tmp / "t.gp");
        s << "set terminal pngcairo size 64,64\nset output 't.png'\nplot x\n";
    }
    const int rc = run_process({"gnuplot", "t.gp"}, tmp, tmp / "t.log");
    const bool ok = rc == 0 && fs::exists(tmp / "t.png");
    fs::remove_all(tmp, ec);
    if (!ok)
        throw std::runtime_error(
            "the plots need gnuplot with the pngcairo terminal (package gnuplot-nox, "
            "scripts/install-deps installs it)");
}

void run_gnuplot(const fs::path& dir, const std::string& script) {
    const fs::path gp = dir / ".plot.gp", log = dir / ".plot.log";
    {
        std::ofstream s(gp);
        s << script;
    }
    const int rc = run_process({"gnuplot", gp.filename().string()}, dir, log);
    std::error_code ec;
    if (rc != 0) {
        const std::string why = first_line(log);
        fs::remove(gp, ec);
        fs::remove(log, ec);
        throw std::runtime_error("gnuplot failed (" +
                                 (rc < 0 ? std::string("not run") : "exit " + std::to_string(rc)) +
                                 "): " + why);
    }
    fs::remove(gp, ec);
    fs::remove(log, ec);
}

}  // namespace helios::app
