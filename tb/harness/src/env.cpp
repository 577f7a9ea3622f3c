// SPDX-License-Identifier: Apache-2.0
// Reading the HELIOS_* environment variables that steer a test run.
#include "helios/tb/env.hpp"

#include <cerrno>
#include <cstdlib>
#include <stdexcept>

namespace helios::tb {

std::optional<std::string> env_string(const char* name) {
    const char* v = std::getenv(name);
    if (!v || !*v) return std::nullopt;
    return std::string(v);
}

std::optional<uint64_t> env_u64(const char* name) {
    const auto s = env_string(name);
    if (!s) return std::nullopt;
    errno = 0;
    char* end = nullptr;
    // strtoull accepts a leading '-' and wraps it; a negative seed or cycle is a typo.
    const bool negative = s->find('-') != std::string::npos;
    const unsigned long long v = std::strtoull(s->c_str(), &end, 0);
    if (negative || errno != 0 || end == s->c_str() || *end != '\0')
        throw std::invalid_argument(std::string(name) + "='" + *s +
                                    "' is not an unsigned integer (decimal or 0x-hex)");
    return static_cast<uint64_t>(v);
}

}  // namespace helios::tb
