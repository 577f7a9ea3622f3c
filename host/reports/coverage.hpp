// SPDX-License-Identifier: Apache-2.0
// Per-module line and toggle coverage from a merged Verilator coverage file.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace helios::reports {

struct CoverageReport {
    std::string text;                // coverage.txt
    nlohmann::json json;             // coverage.json
    std::vector<std::string> below;  // modules under the line-coverage floor
};

// Points of files under rtl_root only, grouped by module (one module per file). `waivers`
// (optional) lists lines no test can reach, one "rtl/<file>:<line> <reason>" a line ('#'
// comments): their line points leave the figures and are listed with the reason; a waiver
// that matches no point is an error, so none outlives its line.
CoverageReport summarize_coverage(const std::filesystem::path& dat,
                                  const std::filesystem::path& rtl_root, double min_line,
                                  const std::filesystem::path& waivers = {});
void check_coverage(const nlohmann::json& coverage);
// The per-module table of docs/performance.md's generated region "coverage".
std::string render_coverage(const nlohmann::json& coverage);

}  // namespace helios::reports
