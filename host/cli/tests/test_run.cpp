// SPDX-License-Identifier: Apache-2.0
// `helios run` as a user runs it: every input kind, both modes, the golden back end alone and
// two in lockstep, every bad input of docs/run.md, the atomic output, and the CSV convention on
// a photograph warped by a known similarity.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Result {
    int rc = -1;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

std::string quote(const std::string& s) {
    std::string q(1, '\'');
    for (char c : s) {
        if (c == '\'')
            q.append("'\\''");
        else
            q.push_back(c);
    }
    q.push_back('\'');
    return q;
}

class HeliosRun : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        tmp_ = fs::temp_directory_path() /
               ("helios_run_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
        fs::remove_all(tmp_);
        fs::create_directories(tmp_);
    }
    void TearDown() override { fs::remove_all(tmp_); }

    Result helios(const std::vector<std::string>& args) const {
        std::string cmd = quote(HELIOS_BINARY) + " run";
        for (const std::string& a : args) cmd.append(" ").append(quote(a));
        cmd.append(" >").append(quote((tmp_ / "stdout").string()));
        cmd.append(" 2>").append(quote((tmp_ / "stderr").string()));
        const int status = std::system(cmd.c_str());
        Result r;
        r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.out = slurp(tmp_ / "stdout");
        r.err = slurp(tmp_ / "stderr");
        return r;
    }
    json summary(const fs::path& out) const { return json::parse(slurp(out / "summary.json")); }

    // Bad input: exit code 2, one line on stderr that names `what`, and no output left behind.
    void expect_bad(const std::vector<std::string>& args, const std::string& what) const {
        const fs::path out = tmp_ / "bad_out";
        std::vector<std::string> a = args;
        a.insert(a.end(), {"--out", out.string()});
        const Result r = helios(a);
        EXPECT_EQ(r.rc, 2) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_EQ(r.err.rfind("helios: error: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(what), std::string::npos) << "'" << what << "' not in: " << r.err;
        EXPECT_FALSE(fs::exists(out)) << "a failed run left " << out;
        for (const auto& e : fs::directory_iterator(tmp_))
            EXPECT_EQ(e.path().filename().string().find("bad_out."), std::string::npos)
                << "left " << e.path();
    }

    const fs::path& tmp() const { return tmp_; }

private:
    fs::path tmp_;
};

cv::Mat aero(const char* name = "aero1_640x480.png") {
    cv::Mat m = cv::imread(std::string(HELIOS_VECTORS_DIR) + "/" + name, cv::IMREAD_COLOR);
    if (m.empty()) throw std::runtime_error(std::string("cannot read ") + name);
    return m;
}

// n frames of a 320x240 window of aero3 moving 2 px right and 1 px down per frame.
std::vector<cv::Mat> drifting_frames(int n) {
    const cv::Mat a = aero("aero3_640x480.png");
    std::vector<cv::Mat> f;
    for (int k = 0; k < n; ++k) f.push_back(a(cv::Rect(160 - 2 * k, 120 - k, 320, 240)).clone());
    return f;
}

void write_dir(const fs::path& dir, const std::vector<cv::Mat>& frames) {
    fs::create_directories(dir);
    for (std::size_t k = 0; k < frames.size(); ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%03zu.png", k);
        ASSERT_TRUE(cv::imwrite((dir / name).string(), frames[k]));
    }
}

std::vector<std::string> csv_header(const fs::path& p) {
    std::ifstream f(p);
    std::string line;
    std::getline(f, line);
    std::vector<std::string> cols;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cols.push_back(c);
    return cols;
}

// Row k of frames.csv as column name -> text.
std::map<std::string, std::string> csv_row(const fs::path& p, std::size_t k) {
    const std::vector<std::string> cols = csv_header(p);
    std::ifstream f(p);
    std::string line;
    for (std::size_t i = 0; i <= k + 1; ++i) std::getline(f, line);
    std::map<std::string, std::string> row;
    std::stringstream s(line);
    std::size_t i = 0;
    for (std::string c; i < cols.size(); ++i) {
        if (!std::getline(s, c, ',')) c.clear();
        row[cols[i]] = c;
    }
    return row;
}

TEST_F(HeliosRun, BuiltInHoverScenarioWritesEveryOutput) {
    const fs::path out = tmp() / "hover";
    const Result r = helios({"--out", out.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    for (const char* f : {"frames.csv", "summary.json", "setpoints.bin", "setpoints.csv",
                          "index.html", "motion.png", "features_0001.png"})
        EXPECT_GT(fs::file_size(out / f), 0u) << f;
    EXPECT_FALSE(fs::exists(out / "dots.png")) << "no target in the hover scenario";
    const json s = summary(out);
    EXPECT_EQ(s["frames"], 90);
    EXPECT_EQ(s["mode"], "hover");
    EXPECT_EQ(s["backend"], "golden");
    EXPECT_EQ(s["bit_exact"], false) << "one back end compares nothing";
    EXPECT_EQ(s["mismatches"], 0);
    EXPECT_EQ(s["modes"]["track_frames"], 0);
    for (const char* k : {"accumulated", "error", "per_frame", "cycles_per_frame",
                          "frames_per_second_at_100mhz", "wall_ms_per_frame", "link"})
        EXPECT_TRUE(s.contains(k)) << k;
    EXPECT_TRUE(s["cycles_per_frame"].is_null()) << "a model takes no cycles";
    EXPECT_EQ(s["error"]["per_frame"]["frames_without_estimate"], 0);
    // Measured on this scenario (docs/run.md): 0.0007 deg and 0.0009 px of accumulated error
    // after 89 steps (keyframes), 0.0020 deg and 0.0061 px per step (mean); bounds 1.25 times
    // the measured figure plus 0.001.
    EXPECT_LT(std::abs(s["error"]["rotation_deg"].get<double>()), 0.0020);
    EXPECT_LT(s["error"]["centre_px"].get<double>(), 0.0021);
    EXPECT_LT(s["error"]["per_frame"]["theta_deg"]["mean"].get<double>(), 0.0035);
    EXPECT_LT(s["error"]["per_frame"]["centre_px"]["mean"].get<double>(), 0.0086);
    EXPECT_GT(s["per_frame"]["pairs"]["min"].get<double>(), 100);
    // One 19-byte packet per frame, as sent and looped back.
    EXPECT_EQ(fs::file_size(out / "setpoints.bin"), 90u * 19u);
    EXPECT_EQ(s["link"]["received_matches_sent"], true);
    EXPECT_EQ(s["link"]["bytes_received"], 90u * 19u) << "a loopback has nothing in flight";
    EXPECT_EQ(s["link"]["packets_decoded"], 90);
    EXPECT_NE(slurp(out / "index.html").find("motion.png"), std::string::npos);
    EXPECT_EQ(slurp(out / "index.html").find("http"), std::string::npos) << "external resource";
    // frames.csv: the columns of the convention first; frame 0 has no estimate.
    const auto cols = csv_header(out / "frames.csv");
    ASSERT_GE(cols.size(), 5u);
    EXPECT_EQ(std::vector<std::string>(cols.begin(), cols.begin() + 5),
              (std::vector<std::string>{"frame", "d_theta_deg", "d_scale", "d_tx", "d_ty"}));
    const auto row0 = csv_row(out / "frames.csv", 0);
    EXPECT_EQ(row0.at("frame"), "0");
    EXPECT_EQ(row0.at("d_theta_deg"), "");
    EXPECT_EQ(row0.at("d_scale"), "");
    EXPECT_NE(csv_row(out / "frames.csv", 1).at("d_scale"), "");
    EXPECT_NE(r.out.find("index.html"), std::string::npos) << "the summary says where";
    EXPECT_EQ(r.err, "") << "no progress output when stderr is not a terminal";
}

TEST_F(HeliosRun, BuiltInTrackScenarioFollowsTheDotsThroughLossAndOcclusion) {
    const fs::path out = tmp() / "track";
    const Result r = helios({"--scenario", "track", "--out", out.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    const json s = summary(out);
    EXPECT_EQ(s["frames"], 120);
    EXPECT_EQ(s["mode"], "track");
    EXPECT_EQ(s["modes"]["track_frames"], 120);
    EXPECT_TRUE(fs::exists(out / "dots.png"));
    EXPECT_TRUE(fs::exists(out / "dots_0060.png"));
    const json& d = s["error"]["dots"];
    // The red dot is out of the image for 27 frames, the cyan one hidden for 8 (generated).
    EXPECT_EQ(d["red"]["frames_not_measured"], 27);
    EXPECT_EQ(d["cyan"]["frames_not_measured"], 8);
    // Measured (docs/run.md): Kalman mean error 2.3 px red (its 27 frames predicted from the
    // cyan dot's velocity), 1.0 px cyan; worst 14.3 px during the loss.
    EXPECT_LT(d["red"]["kalman_px"]["mean"].get<double>(), 3.5);
    EXPECT_LT(d["cyan"]["kalman_px"]["mean"].get<double>(), 1.5);
    EXPECT_LT(d["red"]["kalman_px"]["max"].get<double>(), 20.0);
    EXPECT_LT(d["cyan"]["measured_px"]["max"].get<double>(), 1.0) << "undistortion";
    // Every packet in target mode.
    const auto row = csv_row(out / "frames.csv", 60);
    EXPECT_EQ(row.at("mode"), "track");
    EXPECT_EQ(row.at("red_measured_x"), "") << "out of view";
    EXPECT_NE(row.at("red_filtered_x"), "");
    EXPECT_NE(slurp(out / "setpoints.csv").find("\n60,"), std::string::npos);
}

TEST_F(HeliosRun, HoverModeSwitchesToTheTargetWhenItIsSeen) {
    const fs::path out = tmp() / "switch";
    const Result r =
        helios({"--scenario", "track", "--mode", "hover", "--frames", "12", "--out", out.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    const json s = summary(out);
    EXPECT_EQ(s["mode"], "hover");
    ASSERT_EQ(s["modes"]["switches"].size(), 1u);
    // Both dots on frames 0, 1, 2 (acquire_frames = 3): track from frame 2.
    EXPECT_EQ(s["modes"]["switches"][0]["frame"], 2);
    EXPECT_EQ(s["modes"]["switches"][0]["to"], "track");
    EXPECT_EQ(s["modes"]["hover_frames"], 2);
}

TEST_F(HeliosRun, DirectoryOfImagesInBothModes) {
    write_dir(tmp() / "in", drifting_frames(6));
    for (const char* mode : {"hover", "track"}) {
        const fs::path out = tmp() / mode;
        const Result r = helios({(tmp() / "in").string(), "--mode", mode, "--out", out.string()});
        ASSERT_EQ(r.rc, 0) << r.err;
        const json s = summary(out);
        EXPECT_EQ(s["frames"], 6);
        EXPECT_EQ(s["input_kind"], "directory");
        EXPECT_EQ(s["mode"], mode);
        EXPECT_EQ(s["frame_size"], "320x240");
        EXPECT_TRUE(s["error"].is_null()) << "no ground truth for a directory";
        // The picture moves (2, 1) px per frame: frame k onto frame k-1 is (-2, -1).
        for (std::size_t k = 1; k < 6; ++k) {
            const auto row = csv_row(out / "frames.csv", k);
            EXPECT_NEAR(std::stod(row.at("d_tx")), -2.0, 0.05) << mode << " frame " << k;
            EXPECT_NEAR(std::stod(row.at("d_ty")), -1.0, 0.05) << mode << " frame " << k;
            EXPECT_NEAR(std::stod(row.at("d_scale")), 1.0, 1e-3);
        }
    }
    // --frames limits the run.
    const Result r =
        helios({(tmp() / "in").string(), "--frames", "3", "--out", (tmp() / "three").string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(summary(tmp() / "three")["frames"], 3);
}

// The plots of a run with one frame, and of a target with only one of its dots, still draw.
TEST_F(HeliosRun, OneFrameAndOneDotStillPlot) {
    std::vector<cv::Mat> frames = drifting_frames(2);
    for (cv::Mat& f : frames) cv::circle(f, {100, 100}, 8, cv::Scalar(40, 40, 220), cv::FILLED);
    write_dir(tmp() / "one", {frames[0]});
    write_dir(tmp() / "red", frames);
    const Result a = helios({(tmp() / "one").string(), "--out", (tmp() / "a").string()});
    ASSERT_EQ(a.rc, 0) << a.err;
    EXPECT_EQ(summary(tmp() / "a")["frames"], 1);
    EXPECT_GT(fs::file_size(tmp() / "a" / "motion.png"), 0u);
    const Result b =
        helios({(tmp() / "red").string(), "--mode", "track", "--out", (tmp() / "b").string()});
    ASSERT_EQ(b.rc, 0) << b.err;
    EXPECT_GT(fs::file_size(tmp() / "b" / "dots.png"), 0u);
    EXPECT_EQ(csv_row(tmp() / "b" / "frames.csv", 1).at("cyan_measured_x"), "");
    EXPECT_NE(csv_row(tmp() / "b" / "frames.csv", 1).at("red_measured_x"), "");
}

TEST_F(HeliosRun, PriorityQueueSettingsFromTheConfigFile) {
    write_dir(tmp() / "in", drifting_frames(4));
    {
        std::ofstream(tmp() / "pq.json")
            << R"({"features": "pq", "pq": {"min_dist": 9}, "harris": {"threshold": 1}})";
    }
    const fs::path out = tmp() / "pq";
    const Result r = helios(
        {(tmp() / "in").string(), "--config", (tmp() / "pq.json").string(), "--out", out.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    const json s = summary(out);
    EXPECT_EQ(s["settings"]["features"], "pq");
    EXPECT_EQ(s["settings"]["pq"]["min_dist"], 9);
    EXPECT_EQ(s["settings"]["harris"]["threshold"], 1);
    // The 20 strongest features of each frame, correlated with the previous list (thesis
    // 3.4.1): a frame without any correct pair would have no estimate.
    EXPECT_LE(s["per_frame"]["pairs"]["max"].get<double>(), 20.0);
    EXPECT_EQ(csv_row(out / "frames.csv", 0).at("d_tx"), "");
    for (std::size_t k = 1; k < 4; ++k)
        EXPECT_NE(csv_row(out / "frames.csv", k).at("d_tx"), "") << k;
}

TEST_F(HeliosRun, CalibrationFileUndistortsTheDots) {
    // The track scenario's own lens written as OpenCV writes a calibration: the run is the
    // same as with the built-in lens.
    {
        std::ofstream(tmp() / "lens.yml")
            << "%YAML:1.0\n---\nimage_width: 320\nimage_height: 240\n"
               "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
               "   data: [ 260., 0., 160., 0., 260., 120., 0., 0., 1. ]\n"
               "distortion_coefficients: !!opencv-matrix\n   rows: 5\n   cols: 1\n   dt: d\n"
               "   data: [ -0.30, 0.09, 0., 0., 0. ]\n";
    }
    const fs::path a = tmp() / "builtin", b = tmp() / "file";
    ASSERT_EQ(helios({"--scenario", "track", "--frames", "20", "--out", a.string()}).rc, 0);
    const Result r = helios({"--scenario", "track", "--frames", "20", "--calibration",
                             (tmp() / "lens.yml").string(), "--out", b.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(summary(b)["calibration"], (tmp() / "lens.yml").string());
    EXPECT_EQ(slurp(a / "setpoints.bin"), slurp(b / "setpoints.bin"));
    EXPECT_EQ(summary(a)["error"]["dots"], summary(b)["error"]["dots"]);
    // A calibration made for other frames is refused.
    const std::string other =
        std::string(HELIOS_OPENCV_SAMPLE_DATA) + "/left_intrinsics.yml";  // 640x480
    expect_bad({"--scenario", "track", "--calibration", other}, "is for 640x480 frames");
}

TEST_F(HeliosRun, VideoFileWrittenByVideoWriter) {
    const fs::path video = tmp() / "drift.avi";
    {
        cv::VideoWriter w(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30,
                          {320, 240});
        ASSERT_TRUE(w.isOpened());
        for (const cv::Mat& f : drifting_frames(8)) w.write(f);
    }
    const fs::path out = tmp() / "video";
    const Result r = helios({video.string(), "--out", out.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    const json s = summary(out);
    EXPECT_EQ(s["frames"], 8);
    EXPECT_EQ(s["input_kind"], "video");
    // MJPEG blurs the picture a little; the motion is still found.
    const auto row = csv_row(out / "frames.csv", 4);
    EXPECT_NEAR(std::stod(row.at("d_tx")), -2.0, 0.2);
    EXPECT_NEAR(std::stod(row.at("d_ty")), -1.0, 0.2);
}

TEST_F(HeliosRun, TwoGoldenBackEndsInLockstepAreBitExact) {
    const fs::path out = tmp() / "both";
    const Result r = helios({"--scenario", "track", "--frames", "30", "--backend", "golden,golden",
                             "--out", out.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    const json s = summary(out);
    EXPECT_EQ(s["bit_exact"], true);
    EXPECT_EQ(s["mismatches"], 0);
    EXPECT_EQ(s["backends"], (json{"golden", "golden"}));
    EXPECT_NE(r.out.find("bit-exact"), std::string::npos);
}

// --raw: the hover scenario's frames mosaiced (RGGB) and sent as 10-bit sensor data through the
// camera front end. Demosaicing smooths the image (docs/camera.md section 8.4: about 3 gray
// levels on average), so Harris finds fewer features, but the accumulated motion agrees with the
// RGB run's. Bounds are the measured differences (0.0028 deg, 8.3e-5, 0.061 / 0.089 px) with a
// margin of about 2x; the raw run's per-frame centre error (0.0092 px) stays below the RGB run's
// (0.0177 px) plus a margin.
TEST_F(HeliosRun, RawSensorFramesGiveTheRgbRunsEstimates) {
    const fs::path rgb_out = tmp() / "rgb", raw_out = tmp() / "raw";
    Result r = helios({"--scenario", "hover", "--frames", "30", "--out", rgb_out.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    r = helios({"--scenario", "hover", "--frames", "30", "--raw", "--out", raw_out.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    const json a = summary(rgb_out), b = summary(raw_out);
    EXPECT_EQ(a["raw"], false);
    EXPECT_EQ(b["raw"], true);
    EXPECT_EQ(b["settings"]["camera"]["pattern"], "RGGB");
    EXPECT_EQ(b["error"]["per_frame"]["frames_without_estimate"], 0);
    const json& x = a["accumulated"];
    const json& y = b["accumulated"];
    EXPECT_NEAR(y["rotation_deg"].get<double>(), x["rotation_deg"].get<double>(), 0.006);
    EXPECT_NEAR(y["scale"].get<double>(), x["scale"].get<double>(), 2e-4);
    EXPECT_NEAR(y["tx"].get<double>(), x["tx"].get<double>(), 0.15);
    EXPECT_NEAR(y["ty"].get<double>(), x["ty"].get<double>(), 0.2);
    EXPECT_LT(b["error"]["per_frame"]["centre_px"]["max"].get<double>(), 0.03);
    EXPECT_LT(b["per_frame"]["features"]["mean"].get<double>(),
              a["per_frame"]["features"]["mean"].get<double>())
        << "demosaicing smooths the image";
}

// The camera section of the config file: the pattern the frames are mosaiced with and the gains;
// a pattern or gain the hardware cannot take is bad input.
TEST_F(HeliosRun, CameraSettingsFromTheConfigFile) {
    write_dir(tmp() / "in", drifting_frames(3));
    {
        std::ofstream(tmp() / "cam.json")
            << R"({"camera": {"pattern": "BGGR", "gains": [300, 256, 280]}})";
        std::ofstream(tmp() / "bad_pattern.json") << R"({"camera": {"pattern": "RGBG"}})";
        std::ofstream(tmp() / "bad_gain.json") << R"({"camera": {"gains": [256, 4096, 256]}})";
    }
    const fs::path out = tmp() / "cam";
    const Result r = helios({(tmp() / "in").string(), "--raw", "--config",
                             (tmp() / "cam.json").string(), "--out", out.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    const json s = summary(out);
    EXPECT_EQ(s["settings"]["camera"]["pattern"], "BGGR");
    EXPECT_EQ(s["settings"]["camera"]["gains"], (json{300, 256, 280}));
    EXPECT_EQ(s["frames"], 3);
    expect_bad(
        {(tmp() / "in").string(), "--raw", "--config", (tmp() / "bad_pattern.json").string()},
        "camera.pattern");
    expect_bad({(tmp() / "in").string(), "--raw", "--config", (tmp() / "bad_gain.json").string()},
               "camera.gains");
}

// The convention of frames.csv: a photograph warped by a similarity A that maps frame 1's
// pixels onto frame 0's, A = [s cos t, -s sin t, tx; s sin t, s cos t, ty] with (x, y) from the
// top-left pixel, x right, y down; row 1 must read t (degrees), s, tx, ty.
TEST_F(HeliosRun, CsvConventionOnAPhotographWarpedByAKnownSimilarity) {
    const cv::Mat src = aero();
    const cv::Point2d o(120, 90);  // frame 0 = the 400x300 window of the photograph at o
    const double t = 1.5 * std::numbers::pi / 180.0, sc = 1.02, tx = 4.0, ty = -3.0;
    const cv::Matx23d A(sc * std::cos(t), -sc * std::sin(t), tx, sc * std::sin(t), sc * std::cos(t),
                        ty);
    // frame1(p) = frame0(A p) = src(A p + o); warpAffine with WARP_INVERSE_MAP samples src at
    // M p for every output pixel p.
    const cv::Matx23d M(A(0, 0), A(0, 1), A(0, 2) + o.x, A(1, 0), A(1, 1), A(1, 2) + o.y);
    cv::Mat f0 = src(cv::Rect(static_cast<int>(o.x), static_cast<int>(o.y), 400, 300)).clone(), f1;
    cv::warpAffine(src, f1, M, {400, 300}, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP);
    write_dir(tmp() / "warp", {f0, f1});
    const fs::path out = tmp() / "warp_out";
    const Result r = helios({(tmp() / "warp").string(), "--out", out.string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto row = csv_row(out / "frames.csv", 1);
    const double et = std::stod(row.at("d_theta_deg")), es = std::stod(row.at("d_scale"));
    const double etx = std::stod(row.at("d_tx")), ety = std::stod(row.at("d_ty"));
    // docs/estimation.md section 8.2 (real SSD surfaces, sub-pixel + least squares): mean
    // errors 0.007 deg, 0.007 % and 0.032 px; asserted with the margin docs/run.md states:
    // 0.05 deg, 0.05 %, 0.25 px at the frame centre.
    EXPECT_NEAR(et, 1.5, 0.05);
    EXPECT_NEAR(es, sc, sc * 5e-4);
    const double cx = 200, cy = 150;
    const double ex = es * std::cos(et * std::numbers::pi / 180) * cx -
                      es * std::sin(et * std::numbers::pi / 180) * cy + etx;
    const double ey = es * std::sin(et * std::numbers::pi / 180) * cx +
                      es * std::cos(et * std::numbers::pi / 180) * cy + ety;
    const double gx = A(0, 0) * cx + A(0, 1) * cy + A(0, 2),
                 gy = A(1, 0) * cx + A(1, 1) * cy + A(1, 2);
    EXPECT_LT(std::hypot(ex - gx, ey - gy), 0.25);
    EXPECT_NEAR(etx, tx, 0.5);
    EXPECT_NEAR(ety, ty, 0.5);
    std::printf(
        "[ MEASURED ] warp: theta %.5f deg (1.5), scale %.6f (1.02), t (%.4f, %.4f) (4, -3),"
        " centre error %.4f px\n",
        et, es, etx, ety, std::hypot(ex - gx, ey - gy));
}

TEST_F(HeliosRun, BadInputIsOneLineAndLeavesNothing) {
    // A missing path; a file that is neither an image directory nor a video.
    expect_bad({(tmp() / "nothing_here").string()}, "nothing_here' does not exist");
    { std::ofstream(tmp() / "notes.txt") << "not a video\n"; }
    expect_bad({(tmp() / "notes.txt").string()}, "notes.txt' is neither");
    // An empty directory.
    fs::create_directories(tmp() / "empty");
    expect_bad({(tmp() / "empty").string()}, "empty' is an empty directory");
    // A truncated image in the middle of a folder, and a file that is no image at all.
    auto frames = drifting_frames(3);
    write_dir(tmp() / "cut", frames);
    {
        const std::string png = slurp(tmp() / "cut" / "frame_001.png");
        std::ofstream(tmp() / "cut" / "frame_001.png", std::ios::binary)
            << png.substr(0, png.size() / 2);
    }
    expect_bad({(tmp() / "cut").string()}, "frame_001.png' is a truncated PNG");
    write_dir(tmp() / "junk", frames);
    { std::ofstream(tmp() / "junk" / "frame_001.png", std::ios::binary) << "garbage"; }
    expect_bad({(tmp() / "junk").string()},
               "frame_001.png' is not an image in a format helios reads");
    // A file with DICOM's magic where DICOM has it, 128 bytes in, and junk around it: OpenCV
    // would hand it to GDCM, which abort()s on it (fuzz_image_input).
    write_dir(tmp() / "dicm", frames);
    {
        std::string b(132, 'x');
        b.replace(128, 4, "DICM");
        std::ofstream(tmp() / "dicm" / "frame_001.png", std::ios::binary) << b << "\x0f\x8bM";
    }
    expect_bad({(tmp() / "dicm").string()},
               "frame_001.png' is not an image in a format helios reads");
    // Frames of differing sizes, and frames larger than the system top's 640x480.
    frames[2] = frames[2](cv::Rect(0, 0, 300, 240)).clone();
    write_dir(tmp() / "sizes", frames);
    expect_bad({(tmp() / "sizes").string()}, "frame_002.png' is 300x240");
    write_dir(tmp() / "big", {cv::Mat(480, 641, CV_8UC3, cv::Scalar(90, 90, 90))});
    expect_bad({(tmp() / "big").string()}, "frame_000.png' is 641x480, larger than");
    // A calibration file with a bad field, a missing one.
    {
        std::ofstream(tmp() / "cal.yml")
            << "%YAML:1.0\ncamera_matrix: !!opencv-matrix\n   rows: 2\n   cols: 2\n   dt: d\n"
               "   data: [ 1., 0., 0., 1. ]\ndistortion_coefficients: !!opencv-matrix\n"
               "   rows: 5\n   cols: 1\n   dt: d\n   data: [ 0., 0., 0., 0., 0. ]\n";
    }
    expect_bad({"--calibration", (tmp() / "cal.yml").string()},
               "cal.yml': 'camera_matrix' is not 3x3");
    expect_bad({"--calibration", (tmp() / "none.yml").string()}, "none.yml': no such file");
    // Config files: a value out of range, an unknown key, not JSON, a number no double holds.
    {
        std::ofstream(tmp() / "thr.json") << R"({"harris": {"threshold": 9000}})";
        std::ofstream(tmp() / "key.json") << R"({"harris": {"treshold": 3}})";
        std::ofstream(tmp() / "bad.json") << "{ harris: ";
        // A number too large for a double (fuzz_config: nlohmann's out_of_range, not a
        // parse_error).
        std::ofstream(tmp() / "huge.json") << R"({"harris": {"threshold": 1e999}})";
        std::ofstream(tmp() / "box.json") << R"({"color": {"red": {"s": [200, 100]}}})";
    }
    expect_bad({"--config", (tmp() / "thr.json").string()},
               "thr.json': key 'harris.threshold' must be in 0..8191 (got 9000)");
    expect_bad({"--config", (tmp() / "key.json").string()},
               "key.json': key 'harris.treshold' is not a known key");
    expect_bad({"--config", (tmp() / "bad.json").string()}, "bad.json': not valid JSON");
    expect_bad({"--config", (tmp() / "huge.json").string()}, "huge.json': not valid JSON");
    expect_bad({"--config", (tmp() / "box.json").string()}, "key 'color.red.s' must have low");
    // Options: trace, back end, mode.
    expect_bad({"--trace", (tmp() / "t.vcd").string()}, "must name an .fst file");
    expect_bad({"--trace-frames", "3:5"}, "--trace-frames needs --trace");
    expect_bad({"--trace", (tmp() / "t.fst").string(), "--trace-frames", "5:3"},
               "A must not exceed B");
    expect_bad({"--backend", "nosuch"}, "back end 'nosuch' is not in this build");
    expect_bad({"--mode", "orbit"}, "--mode must be hover or track");
}

TEST_F(HeliosRun, OutputIsReplacedWholeOrNotAtAll) {
    const fs::path out = tmp() / "out";
    write_dir(tmp() / "in", drifting_frames(3));
    ASSERT_EQ(helios({(tmp() / "in").string(), "--out", out.string()}).rc, 0);
    const std::string before = slurp(out / "summary.json");
    // A run that fails half-way (the third frame is cut off) leaves the earlier run as it was.
    write_dir(tmp() / "half", drifting_frames(3));
    {
        const std::string png = slurp(tmp() / "half" / "frame_002.png");
        std::ofstream(tmp() / "half" / "frame_002.png", std::ios::binary)
            << png.substr(0, png.size() - 20);
    }
    const Result bad = helios({(tmp() / "half").string(), "--out", out.string()});
    EXPECT_EQ(bad.rc, 2) << bad.err;
    EXPECT_EQ(slurp(out / "summary.json"), before);
    EXPECT_EQ(summary(out)["frames"], 3);
    for (const auto& e : fs::directory_iterator(tmp()))
        EXPECT_EQ(e.path().filename().string().find("out."), std::string::npos) << e.path();
    // A good run replaces it whole: no file of the earlier run survives.
    { std::ofstream(out / "stale.txt") << "from before"; }
    ASSERT_EQ(helios({(tmp() / "in").string(), "--frames", "2", "--out", out.string()}).rc, 0);
    EXPECT_EQ(summary(out)["frames"], 2);
    EXPECT_FALSE(fs::exists(out / "stale.txt"));
    // A directory that is not a run's output is never replaced.
    fs::create_directories(tmp() / "mine");
    { std::ofstream(tmp() / "mine" / "thesis.tex") << "precious"; }
    const Result refused = helios({(tmp() / "in").string(), "--out", (tmp() / "mine").string()});
    EXPECT_EQ(refused.rc, 2);
    EXPECT_NE(refused.err.find("refusing to replace it"), std::string::npos) << refused.err;
    EXPECT_EQ(slurp(tmp() / "mine" / "thesis.tex"), "precious");
}

}  // namespace
