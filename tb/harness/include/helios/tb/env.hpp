// SPDX-License-Identifier: Apache-2.0
// Reading the HELIOS_* environment variables that steer a test run.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace helios::tb {

// Unset and empty are the same: CI scripts often export a variable as empty to "turn it off".
std::optional<std::string> env_string(const char* name);

// Decimal or 0x-hex. Throws std::invalid_argument naming the variable on garbage: a typo in a
// rerun command must not silently fall back to the default seed or window.
std::optional<uint64_t> env_u64(const char* name);

}  // namespace helios::tb
