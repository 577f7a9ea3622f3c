// SPDX-License-Identifier: Apache-2.0
// Lockstep comparison of two back ends: the first difference between two frame records.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "helios/sw/system/record.hpp"

namespace helios::sw::system {

// One difference, in words: block is the result it lies in (features, pairs, list, streaks,
// status, hover, track, mode, setpoint, packet, link), item the entry and field inside it.
struct Mismatch {
    uint64_t frame = 0;
    std::string block;
    std::string item;
    std::string expected;
    std::string actual;
    uint64_t cycles = 0;  // HardwareFrame::cycles of the frame on the side that has them

    // "frame 12, block pairs, item 37.x2: golden 301, rtl 302 (frame took 4123456 cycles)"
    std::string describe(const std::string& expected_name, const std::string& actual_name) const;
};

// Every field that one back end could make differently from the other: the hardware's results
// item by item (feature count, every pair and its SSDs, every list entry, every streak, the
// error flags and counters), every estimate (bit for bit: the same inputs through the same
// code give the same doubles), the mode and every byte handed to and received from the link.
// Not compared: HardwareFrame::cycles, which only a co-simulation has.
std::optional<Mismatch> compare_records(const FrameRecord& expected, const FrameRecord& actual);

}  // namespace helios::sw::system
