// SPDX-License-Identifier: Apache-2.0
// A GoogleTest's seed: read once (seed.hpp), printed with the command that reruns the test.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>
#include <string>

#include "helios/tb/seed.hpp"

namespace helios::tb::gtest {

// "Suite.Test" or "Prefix/Suite.Test/Param", the form gtest_discover_tests gives ctest.
inline std::string current_test_name() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return info ? std::string(info->test_suite_name()) + "." + info->name() : std::string("?");
}

// The seed of a randomized test, for the RTL benches and the software's tests alike:
// HELIOS_SEED if set, else `fallback` (the test's own default, so runs are reproducible).
// Prints the seed with the rerun command and records it in the XML report, so a failure seen
// in CI can be replayed from its log alone.
inline uint64_t test_seed(uint64_t fallback) {
    const uint64_t s = seed_from_env(fallback);
    std::cout << "[  SEED    ] " << rerun_hint(s, current_test_name()) << "\n";
    ::testing::Test::RecordProperty("helios_seed", std::to_string(s));
    return s;
}

}  // namespace helios::tb::gtest
