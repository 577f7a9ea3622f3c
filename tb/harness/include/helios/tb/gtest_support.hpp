// SPDX-License-Identifier: Apache-2.0
// GoogleTest glue for the harness; kept out of helios_tb so tools can link it without gtest.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <ostream>
#include <string>

#include "helios/tb/rerun.hpp"
#include "helios/tb/scoreboard.hpp"
#include "helios/tb/stall.hpp"

namespace helios::tb {

// So gtest prints "Both" instead of "4-byte object <03-00 00-00>" for a StallMode parameter.
inline void PrintTo(StallMode mode, std::ostream* os) {
    *os << to_string(mode);
}

}  // namespace helios::tb

namespace helios::tb::gtest {

// "Suite.Test" or "Prefix/Suite.Test/Param", the form gtest_discover_tests gives ctest.
inline std::string current_test_name() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return info ? std::string(info->test_suite_name()) + "." + info->name() : std::string("?");
}

// INSTANTIATE_TEST_SUITE_P(Modes, MyTest, ::testing::ValuesIn(all_stall_modes()),
//                          helios::tb::gtest::StallModeName{});
// Register such tests with gtest_discover_tests(... NO_PRETTY_VALUES ...) so the ctest name is
// the gtest name.
struct StallModeName {
    std::string operator()(const ::testing::TestParamInfo<StallMode>& info) const {
        return to_string(info.param);
    }
};

}  // namespace helios::tb::gtest

// Fails (non-fatally / fatally) unless nothing mismatched AND nothing is still pending, with the
// scoreboard's own message.
#define HELIOS_EXPECT_SCOREBOARD(sb) EXPECT_TRUE((sb).passed()) << (sb).summary()
#define HELIOS_ASSERT_SCOREBOARD(sb) ASSERT_TRUE((sb).passed()) << (sb).summary()

// Attaches the seed, the stall mode and the rerun command to every failure in the current scope.
#define HELIOS_SCOPED_SEED(seed, mode) \
    SCOPED_TRACE(::helios::tb::rerun_hint((seed), (mode), ::helios::tb::gtest::current_test_name()))
#define HELIOS_SCOPED_SEED_ONLY(seed) \
    SCOPED_TRACE(::helios::tb::rerun_hint((seed), ::helios::tb::gtest::current_test_name()))
