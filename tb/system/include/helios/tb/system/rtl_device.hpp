// SPDX-License-Identifier: Apache-2.0
// The verilated system top as a Device: software writes registers, waits for interrupts and reads
// results, clock by clock.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "helios/sw/system/device.hpp"
#include "helios/tb/stall.hpp"

namespace helios::tb::system {

struct RtlDeviceOptions {
    uint64_t seed = 1;               // Verilator's initial state, and the stall patterns
    StallConfig camera;              // idle cycles between camera pixels (default: none)
    uint64_t watchdog = 20'000'000;  // cycles a frame may take before the device gives up
    // FST trace of frames first..last (inclusive), if a path is given.
    std::string trace_path;
    uint64_t trace_first = 0;
    uint64_t trace_last = 0;
};

// One thing that happened during a frame, at a cycle counted from the frame's first pixel.
struct RtlEvent {
    uint64_t cycle = 0;
    std::string what;  // "last pixel", "irq FRAME_DONE", ...
};

// What one process() call cost, for profiling, and when each interrupt came.
struct RtlFrameStats {
    uint64_t cycles = 0;           // first pixel taken to the last interrupt handled
    uint64_t camera_cycles = 0;    // first to last pixel taken
    uint64_t register_reads = 0;   // bus reads software made for the frame
    std::vector<RtlEvent> events;  // the interrupts software took, and the camera's last pixel
};

class RtlDevice : public sw::system::Device {
public:
    explicit RtlDevice(RtlDeviceOptions options = {});
    ~RtlDevice() override;
    RtlDevice(const RtlDevice&) = delete;
    RtlDevice& operator=(const RtlDevice&) = delete;

    std::string name() const override { return "rtl"; }
    void configure(const sw::system::Settings& settings) override;
    sw::system::HardwareFrame process(std::span<const uint16_t> rgb565) override;
    // Read from the SRAM model's image ring (docs/tm.md section 4), as software would through its
    // memory port.
    std::array<sw::system::GrayImage, 2> matcher_images() override;
    void send_link(std::span<const uint8_t> bytes) override;
    std::vector<uint8_t> received_link() override;

    // A frame cut short by a soft reset: the first pixels of `rgb565` go in, CONTROL.SOFT_RESET
    // is written while the camera is in mid-frame, the rest of the frame is dropped (the
    // camera's next frame starts with its tuser), and the error flags, interrupts and counters
    // the cut left are cleared. The hardware then starts afresh: the next process() is its
    // frame 0 (no pairs), as for a golden back end built anew.
    void abort_frame(std::span<const uint16_t> rgb565, size_t pixels);

    const RtlFrameStats& last_stats() const { return stats_; }
    uint64_t cycle() const;

    // Register access as firmware does it, for tests and tools: blocking, with the bus
    // response checked (std::runtime_error on SLVERR or a hang).
    uint32_t read_reg(uint32_t addr);
    void write_reg(uint32_t addr, uint32_t value);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    RtlFrameStats stats_;
};

}  // namespace helios::tb::system
