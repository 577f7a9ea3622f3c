// SPDX-License-Identifier: Apache-2.0
// Resource figures of every synthesized core from Yosys's outputs, and the published figures they
// are set beside.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace helios::reports {

// Reads build/synth/<family>/<name>.{json,mul.json,ltp,log} for every line "name|top|params" of
// the manifest the synth targets write, and returns resources.json (docs/resources.md says
// what each field is). Throws std::runtime_error naming the file on anything missing or unknown.
// `families`, when not empty, replaces the manifest's list (lint synthesizes xc7 only).
nlohmann::json collect_resources(const std::filesystem::path& synth_dir,
                                 const std::filesystem::path& manifest,
                                 const std::vector<std::string>& families = {});

// The cell types of one family's mapped netlist sorted into what they occupy; throws on a type
// it does not know, so a new primitive cannot be left out of the LUT count silently.
nlohmann::json classify_cells(const nlohmann::json& cells_by_type, const std::string& family);

// The figures of the thesis and of Vitis Vision that docs/resources.md compares against.
nlohmann::json resource_anchors();

}  // namespace helios::reports
