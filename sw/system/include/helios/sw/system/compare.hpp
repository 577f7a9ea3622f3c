// SPDX-License-Identifier: Apache-2.0
// Lockstep comparison of two back ends: the first difference between two frame records.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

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
// code give the same doubles), the mode, the setpoint and every byte handed to the link. Not
// compared: HardwareFrame::cycles, which only a co-simulation has, and the bytes received
// (LinkComparison).
std::optional<Mismatch> compare_records(const FrameRecord& expected, const FrameRecord& actual);

// The bytes that arrived at the far end of each back end's link, as streams: a serial line
// delivers a packet while later frames are processed, so one back end may be some bytes
// behind the other (the golden loopback is never behind). Every byte both have received must
// agree; a difference is reported at the frame whose record brought the later of the two.
class LinkComparison {
public:
    std::optional<Mismatch> push(const FrameRecord& expected, const FrameRecord& actual);

private:
    std::vector<uint8_t> expected_, actual_;
    std::size_t checked_ = 0;
};

}  // namespace helios::sw::system
