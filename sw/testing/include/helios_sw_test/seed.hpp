// SPDX-License-Identifier: Apache-2.0
// Seeds for randomised tests: printed on every use, overridable with HELIOS_SEED.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

namespace helios_sw_test {

// The test's own default keeps runs reproducible; HELIOS_SEED (decimal or 0x-hex) replaces
// it to explore, and the printed value lets a failure be replayed.
inline uint64_t seed(uint64_t default_seed) {
    uint64_t s = default_seed;
    if (const char* env = std::getenv("HELIOS_SEED"); env != nullptr && *env != '\0')
        s = std::stoull(env, nullptr, 0);
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::cout << "[  SEED    ] HELIOS_SEED=" << s;
    if (info != nullptr) std::cout << " (" << info->test_suite_name() << "." << info->name() << ")";
    std::cout << "\n";
    ::testing::Test::RecordProperty("helios_seed", std::to_string(s));
    return s;
}

}  // namespace helios_sw_test
