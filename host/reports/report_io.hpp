// SPDX-License-Identifier: Apache-2.0
// Reading report inputs and writing report outputs, each failure one line naming the file.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace helios::reports {

std::string read_text(const std::filesystem::path& file);
nlohmann::json read_json(const std::filesystem::path& file);
// Written under a temporary name and renamed over the destination once complete, so a failed
// run leaves the previous file.
void write_text(const std::filesystem::path& file, const std::string& text);

// Replaces the text between "<!-- BEGIN GENERATED: id -->" and "<!-- END GENERATED: id -->" of a
// Markdown page with `body`; everything outside the markers is the page's hand-written part and
// stays as it is. Throws if the page lacks the pair.
std::string replace_region(const std::string& page, const std::string& id, const std::string& body);

}  // namespace helios::reports
