// SPDX-License-Identifier: Apache-2.0
// Directory and video sources for `helios run`, with the checks every frame must pass.
#include "run_input.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "helios/golden/rgb565.hpp"
#include "helios/sw/system/device.hpp"

namespace helios::app {

namespace fs = std::filesystem;

namespace {

std::string size_str(int w, int h) {
    return std::to_string(w) + "x" + std::to_string(h);
}

// Frames must all have the first one's size and fit the system top.
class SizeCheck {
public:
    void check(const InputFrame& f) {
        using namespace sw::system;
        if (f.width > kMaxFrameWidth || f.height > kMaxFrameHeight)
            throw InputError("'" + f.name + "' is " + size_str(f.width, f.height) +
                             ", larger than the system top's " +
                             size_str(kMaxFrameWidth, kMaxFrameHeight));
        if (f.width < kMinFrameWidth || f.height < kMinFrameHeight)
            throw InputError("'" + f.name + "' is " + size_str(f.width, f.height) +
                             ", smaller than the " + size_str(kMinFrameWidth, kMinFrameHeight) +
                             " every core needs");
        if (!first_) {
            first_ = cv::Size(f.width, f.height);
            first_name_ = f.name;
        } else if (*first_ != cv::Size(f.width, f.height)) {
            throw InputError("'" + f.name + "' is " + size_str(f.width, f.height) + ", but '" +
                             first_name_ + "' was " + size_str(first_->width, first_->height) +
                             ": every frame must have one size");
        }
    }

private:
    std::optional<cv::Size> first_;
    std::string first_name_;
};

std::vector<uint8_t> read_bytes(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    if (!f) throw InputError("'" + p.string() + "' cannot be read");
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// PNG and JPEG decoders fill in what a truncated file lacks (JPEG with gray) or only warn, so
// a cut-off file is recognised by its missing end: PNG's IEND chunk, JPEG's EOI marker.
// `format` is image_format(b).
void check_complete(const fs::path& p, const std::vector<uint8_t>& b, const std::string& format) {
    static constexpr uint8_t kIend[8] = {'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    if (format == "PNG") {
        if (b.size() < 20 || !std::equal(kIend, kIend + 8, b.end() - 8))
            throw InputError("'" + p.string() + "' is a truncated PNG (no IEND chunk at its end)");
    } else if (format == "JPEG") {
        // Trailing padding after EOI is legal; look for it near the end.
        const auto tail = b.size() > 64 ? b.end() - 64 : b.begin();
        bool eoi = false;
        for (auto it = tail; it + 1 < b.end(); ++it)
            if (it[0] == 0xFF && it[1] == 0xD9) eoi = true;
        if (!eoi)
            throw InputError("'" + p.string() + "' is a truncated JPEG (no end-of-image marker)");
    }
}

std::string not_a_format(const std::string& path) {
    return "'" + path + "' is not an image in a format helios reads (" + kImageFormats + ")";
}

class DirectorySource : public FrameSource {
public:
    DirectorySource(fs::path dir, std::vector<fs::path> files)
        : dir_(std::move(dir)), files_(std::move(files)) {}
    std::string describe() const override {
        return "directory '" + dir_.string() + "' (" + std::to_string(files_.size()) + " files)";
    }
    std::string kind() const override { return "directory"; }
    std::size_t size_hint() const override { return files_.size(); }
    std::optional<InputFrame> next() override {
        if (i_ >= files_.size()) return std::nullopt;
        const fs::path& p = files_[i_++];
        const std::vector<uint8_t> bytes = read_bytes(p);
        if (bytes.empty()) throw InputError("'" + p.string() + "' is empty");
        const std::string format = image_format(bytes);
        if (format.empty()) throw InputError(not_a_format(p.string()));
        check_complete(p, bytes, format);
        cv::Mat m;
        try {
            m = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
        } catch (const cv::Exception&) {
            m.release();
        }
        if (m.empty()) throw InputError("'" + p.string() + "' is not an image OpenCV can read");
        InputFrame f = to_camera_frame(m, p.string());
        sizes_.check(f);
        return f;
    }

private:
    fs::path dir_;
    std::vector<fs::path> files_;
    std::size_t i_ = 0;
    SizeCheck sizes_;
};

class VideoSource : public FrameSource {
public:
    VideoSource(std::string path, cv::VideoCapture cap) : path_(std::move(path)), cap_(cap) {
        const double n = cap_.get(cv::CAP_PROP_FRAME_COUNT);
        frames_ = n > 0 ? static_cast<std::size_t>(n) : 0;
    }
    std::string describe() const override { return "video '" + path_ + "'"; }
    std::string kind() const override { return "video"; }
    std::size_t size_hint() const override { return frames_; }
    std::optional<InputFrame> next() override {
        cv::Mat m;
        if (!cap_.read(m) || m.empty()) {
            if (k_ == 0) throw InputError("'" + path_ + "' opens as a video but has no frame");
            return std::nullopt;
        }
        InputFrame f = to_camera_frame(m, path_ + " frame " + std::to_string(k_++));
        sizes_.check(f);
        return f;
    }

private:
    std::string path_;
    cv::VideoCapture cap_;
    std::size_t frames_ = 0, k_ = 0;
    SizeCheck sizes_;
};

}  // namespace

std::string image_format(std::span<const uint8_t> h) {
    const auto starts = [&](std::initializer_list<uint8_t> m, size_t at = 0) {
        return h.size() >= at + m.size() && std::equal(m.begin(), m.end(), h.begin() + at);
    };
    if (starts({0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'})) return "PNG";
    if (starts({0xFF, 0xD8, 0xFF})) return "JPEG";
    if (starts({'B', 'M'})) return "BMP";
    if (starts({'I', 'I', '*', 0}) || starts({'M', 'M', 0, '*'})) return "TIFF";
    if (h.size() >= 3 && h[0] == 'P' && h[1] >= '1' && h[1] <= '6' && std::isspace(h[2]))
        return "PNM";
    if (starts({'R', 'I', 'F', 'F'}) && starts({'W', 'E', 'B', 'P'}, 8)) return "WebP";
    return "";
}

void check_image_format(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw InputError("'" + path + "' cannot be read");
    std::array<char, 16> head{};
    f.read(head.data(), head.size());
    const auto n = static_cast<size_t>(f.gcount());
    if (image_format({reinterpret_cast<const uint8_t*>(head.data()), n}).empty())
        throw InputError(not_a_format(path));
}

InputFrame to_camera_frame(const cv::Mat& image, const std::string& name) {
    if (image.depth() != CV_8U)
        throw InputError("'" + name + "' has " + std::to_string(8 * image.elemSize1()) +
                         "-bit samples; the camera path is 8-bit");
    InputFrame f;
    f.name = name;
    f.width = image.cols;
    f.height = image.rows;
    switch (image.channels()) {
        case 1:
            cv::cvtColor(image, f.bgr, cv::COLOR_GRAY2BGR);
            break;
        case 3:
            f.bgr = image.clone();
            break;
        case 4:
            cv::cvtColor(image, f.bgr, cv::COLOR_BGRA2BGR);
            break;
        default:
            throw InputError("'" + name + "' has " + std::to_string(image.channels()) +
                             " channels; need gray, BGR or BGRA");
    }
    cv::Mat rgb;
    cv::cvtColor(f.bgr, rgb, cv::COLOR_BGR2RGB);
    f.rgb565 = golden::rgb888_to_rgb565(rgb);
    return f;
}

std::unique_ptr<FrameSource> open_input(const std::string& path) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) throw InputError("'" + path + "' does not exist");
    if (fs::is_directory(st)) {
        std::vector<fs::path> files;
        for (const fs::directory_entry& e : fs::directory_iterator(path, ec)) {
            const std::string name = e.path().filename().string();
            if (name.empty() || name[0] == '.') continue;
            if (!e.is_regular_file()) continue;
            files.push_back(e.path());
        }
        if (ec) throw InputError("'" + path + "' cannot be listed: " + ec.message());
        if (files.empty()) throw InputError("'" + path + "' is an empty directory (no images)");
        std::sort(files.begin(), files.end());
        return std::make_unique<DirectorySource>(path, std::move(files));
    }
    if (!fs::is_regular_file(st)) throw InputError("'" + path + "' is not a file or directory");
    // Files only, through the backends that read them: with CAP_ANY, OpenCV 4.6 goes on from a
    // file it cannot read to probing USB cameras through gPhoto2, which takes seconds and leaks
    // in libgphoto2 (make sanitize, docs/robustness.md section 6).
    cv::VideoCapture cap;
    for (const int backend : {cv::CAP_FFMPEG, cv::CAP_OPENCV_MJPEG}) {
        try {
            if (cap.open(path, backend)) break;
        } catch (const cv::Exception&) {
            cap.release();
        }
    }
    if (!cap.isOpened())
        throw InputError("'" + path + "' is neither a directory of images nor a video OpenCV " +
                         "can open");
    return std::make_unique<VideoSource>(path, cap);
}

}  // namespace helios::app
