// SPDX-License-Identifier: Apache-2.0
// The generated regions of docs/resources.md and docs/performance.md, from the reports' JSON.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace helios::reports {

// Region "resources" of docs/resources.md: the per-core tables of both families and the
// comparisons with the thesis and Vitis Vision.
std::string render_resources(const nlohmann::json& resources);

// Region "profile" of docs/performance.md: latency and throughput per core and for the top.
std::string render_profile(const nlohmann::json& profile);

// Region "simspeed" of docs/performance.md: simulated cycles per second (Google Benchmark's
// JSON output of bench_sim).
std::string render_simspeed(const nlohmann::json& bench);

// A report's fields that docs depend on, present and of the right kind; throws naming the first
// that is not. What `make test` checks of each report.
void check_resources(const nlohmann::json& resources);
void check_profile(const nlohmann::json& profile);
void check_simspeed(const nlohmann::json& bench);

}  // namespace helios::reports
