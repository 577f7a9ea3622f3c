// SPDX-License-Identifier: Apache-2.0
// The --config file of `helios run`: the register settings and the mode rule, as JSON
// (docs/run.md, Config file).
#pragma once

#include <filesystem>
#include <string>

#include "helios/sw/system/firmware.hpp"

namespace helios::app {

// Applies the file's keys to `config` (keys that are absent keep their value, so the defaults
// are the thesis's). Throws InputError naming the file and the first bad key: not JSON, an
// unknown key, a value of the wrong type or outside its register's range.
void apply_config_file(const std::filesystem::path& file, sw::system::FirmwareConfig& config);

// The defaults as a config file, every key present: what docs/run.md shows.
std::string default_config_json();

}  // namespace helios::app
