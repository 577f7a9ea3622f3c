// SPDX-License-Identifier: Apache-2.0
// Atomic (write, then rename) output files for the helios command.
#include "output_dir.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>

#include <opencv2/imgcodecs.hpp>

namespace helios::app {

namespace fs = std::filesystem;

OutputDir::OutputDir(fs::path dir) : dir_(std::move(dir)) {
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (ec || !fs::is_directory(dir_))
        throw std::runtime_error("cannot create output directory '" + dir_.string() + "'");
}

void OutputDir::commit(const std::string& name,
                       const std::function<bool(const fs::path&)>& write) const {
    const fs::path final_path = dir_ / name;
    // Keep the real extension last: OpenCV picks the image format from it.
    const fs::path tmp = dir_ / (".tmp-" + name);
    if (!write(tmp)) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw std::runtime_error("cannot write '" + final_path.string() + "'");
    }
    std::error_code ec;
    fs::rename(tmp, final_path, ec);
    if (ec)
        throw std::runtime_error("cannot replace '" + final_path.string() + "': " + ec.message());
}

void OutputDir::write_text(const std::string& name, const std::string& text) const {
    commit(name, [&](const fs::path& p) {
        std::ofstream f(p, std::ios::binary | std::ios::trunc);
        f << text;
        f.close();
        return static_cast<bool>(f);
    });
}

void OutputDir::write_image(const std::string& name, const cv::Mat& image) const {
    commit(name, [&](const fs::path& p) {
        try {
            // The strongest PNG compression: pictures are written once and kept.
            return cv::imwrite(p.string(), image, {cv::IMWRITE_PNG_COMPRESSION, 9});
        } catch (const cv::Exception&) {
            return false;
        }
    });
}

}  // namespace helios::app
