// SPDX-License-Identifier: Apache-2.0
// Writes a command's result files so that a failure never leaves a half-written or clobbered file.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include <opencv2/core.hpp>

namespace helios::app {

// Each file is written next to its destination under a temporary name and renamed over it
// only once complete, so a run that dies or fails part-way leaves what was there before.
class OutputDir {
public:
    explicit OutputDir(std::filesystem::path dir);
    const std::filesystem::path& path() const { return dir_; }
    // Throws std::runtime_error with a one-line message on any failure.
    void write_text(const std::string& name, const std::string& text) const;
    void write_image(const std::string& name, const cv::Mat& image) const;

private:
    void commit(const std::string& name,
                const std::function<bool(const std::filesystem::path&)>& write) const;
    std::filesystem::path dir_;
};

}  // namespace helios::app
