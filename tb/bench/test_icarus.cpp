// SPDX-License-Identifier: Apache-2.0
// The same RTL under Icarus Verilog 11 and under Verilator gives the same results: every output
// beat (hashed) and every handshake count of tb/icarus's benches.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "Vcolor_path.h"
#include "Vharris_core.h"
#include "Vrgb565_to_gray.h"
#include "icarus_run.hpp"

namespace {

using namespace helios::bench;

std::string vvp(const std::string& core) {
    return std::string(HELIOS_ICARUS_DIR) + "/" + core + "_tb.vvp";
}

// The count printed after `key=` in a bench line: each run must produce output, or equal lines
// would prove nothing.
uint64_t field(const std::string& line, const std::string& key) {
    const size_t at = line.find(" " + key + "=");
    if (at == std::string::npos) return 0;
    return std::stoull(line.substr(at + key.size() + 2));
}

// Cycles: three 64x48 frames and their drain for Harris (Icarus runs it at some 10 kcycles/s),
// more for the cheaper colour cores.
TEST(IcarusVerilator, HarrisCoreSameFeaturesAndStrengths) {
    const std::string iv = icarus_line(vvp("harris_core"), 10'000);
    EXPECT_EQ(iv, (verilator_line<Vharris_core, HarrisStim>(10'000)));
    EXPECT_GT(field(iv, "features"), 0u) << iv;
    EXPECT_GT(field(iv, "strengths"), 2u * kFrameW * kFrameH) << iv;
}

TEST(IcarusVerilator, Rgb565ToGraySameOutputs) {
    const std::string iv = icarus_line(vvp("rgb565_to_gray"), 20'000);
    EXPECT_EQ(iv, (verilator_line<Vrgb565_to_gray, GrayStim>(20'000)));
    EXPECT_GT(field(iv, "outputs"), 19'000u) << iv;
}

TEST(IcarusVerilator, ColorPathSameRecords) {
    const std::string iv = icarus_line(vvp("color_path"), 15'000);
    EXPECT_EQ(iv, (verilator_line<Vcolor_path, ColorStim>(15'000)));
    EXPECT_GT(field(iv, "records"), 0u) << iv;
}

}  // namespace
