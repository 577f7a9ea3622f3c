// SPDX-License-Identifier: Apache-2.0
// Seeds for the software's randomised tests: the harness's one HELIOS_SEED reader.
#pragma once

#include <cstdint>

#include "helios/tb/gtest_seed.hpp"

namespace helios_sw_test {

// helios::tb::gtest::test_seed: HELIOS_SEED (decimal or 0x-hex; anything else fails the test)
// or the test's own default, printed with the command that reruns the test.
inline uint64_t seed(uint64_t default_seed) {
    return helios::tb::gtest::test_seed(default_seed);
}

}  // namespace helios_sw_test
