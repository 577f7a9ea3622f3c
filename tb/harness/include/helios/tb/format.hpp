// SPDX-License-Identifier: Apache-2.0
// Text formatting shared by the harness's failure messages.
#pragma once

#include <cstdint>
#include <string>

namespace helios::tb {

// "0x" followed by at least `digits` lowercase hex digits (more if v needs them).
std::string hex(uint64_t v, int digits = 1);

}  // namespace helios::tb
