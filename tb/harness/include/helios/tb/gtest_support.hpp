// SPDX-License-Identifier: Apache-2.0
// GoogleTest glue for the harness; kept out of helios_tb so tools can link it without gtest.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>

#include "helios/tb/gtest_seed.hpp"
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

// Test names end in the mode ("Modes/Suite.Test/Both"), which is what the rerun hint matches.
struct StallModeName {
    std::string operator()(const ::testing::TestParamInfo<StallMode>& info) const {
        return to_string(info.param);
    }
};

// The fixture of every stall-mode sweep (declare suites with HELIOS_STALL_SWEEP): the mode, and
// the test's seed, whose rerun command is printed and attached to every failure of the test.
class StallSweep : public ::testing::TestWithParam<StallMode> {
protected:
    StallMode mode() const { return GetParam(); }

    // HELIOS_SEED, else base + the mode's index, so each mode draws its own traffic.
    uint64_t seed(uint64_t base) {
        const uint64_t s = test_seed(base + static_cast<uint64_t>(mode()));
        // The trace stack is LIFO: the old trace must go before the new one is pushed.
        trace_.reset();
        trace_ = std::make_unique<::testing::ScopedTrace>(
            __FILE__, __LINE__, rerun_hint(s, mode(), current_test_name()));
        return s;
    }

    // The mode's stall pattern drawn from `seed`.
    StallConfig stall(uint64_t seed) const { return make_stall(mode(), seed); }

    void TearDown() override { trace_.reset(); }

private:
    std::unique_ptr<::testing::ScopedTrace> trace_;
};

}  // namespace helios::tb::gtest

// HELIOS_STALL_SWEEP(MyCoreStall); TEST_P(MyCoreStall, Name) { ... } runs Name in every stall
// mode as "Modes/MyCoreStall.Name/<mode>". Register the executable with gtest_discover_tests(...
// NO_PRETTY_VALUES ...) so the ctest name is the gtest name.
#define HELIOS_STALL_SWEEP(Suite)                                                                \
    class Suite : public ::helios::tb::gtest::StallSweep {};                                     \
    INSTANTIATE_TEST_SUITE_P(Modes, Suite, ::testing::ValuesIn(::helios::tb::all_stall_modes()), \
                             ::helios::tb::gtest::StallModeName{})

// Fails (non-fatally / fatally) unless nothing mismatched AND nothing is still pending, with the
// scoreboard's own message.
#define HELIOS_EXPECT_SCOREBOARD(sb) EXPECT_TRUE((sb).passed()) << (sb).summary()
#define HELIOS_ASSERT_SCOREBOARD(sb) ASSERT_TRUE((sb).passed()) << (sb).summary()

// A bench's verdict: every scoreboard, every AXI monitor and every bench-specific check.
#define HELIOS_EXPECT_BENCH(b) EXPECT_TRUE((b).passed()) << (b).summary()
#define HELIOS_ASSERT_BENCH(b) ASSERT_TRUE((b).passed()) << (b).summary()

// Attaches the seed (and the stall mode) with the rerun command to every failure in the current
// scope, for tests outside a StallSweep.
#define HELIOS_SCOPED_SEED(seed, mode) \
    SCOPED_TRACE(::helios::tb::rerun_hint((seed), (mode), ::helios::tb::gtest::current_test_name()))
#define HELIOS_SCOPED_SEED_ONLY(seed) \
    SCOPED_TRACE(::helios::tb::rerun_hint((seed), ::helios::tb::gtest::current_test_name()))
