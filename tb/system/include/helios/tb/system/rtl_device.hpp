// SPDX-License-Identifier: Apache-2.0
// The verilated system top as a Device: software writes registers, waits for interrupts and reads
// results, clock by clock.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "helios/sw/system/device.hpp"
#include "helios/tb/axil_master.hpp"
#include "helios/tb/axis_signals.hpp"
#include "helios/tb/stall.hpp"
#include "sensor_model.hpp"

namespace helios::tb::system {

struct RtlDeviceOptions {
    uint64_t seed = 1;   // Verilator's initial state, and the stall patterns
    StallConfig camera;  // idle cycles between camera pixels (default: none)
    // How software's register bus presents requests and takes responses (channel order, gaps,
    // BREADY / RREADY low): the top's back-pressure on its only output to software.
    AxilTraffic bus;
    // Raw frames (process_raw): the sensor's blanking, and its pixel clock as an enable of clk,
    // by default the MT9V022's 26.67 MHz PIXCLK into the 100 MHz system clock (4 in 15).
    SensorTiming sensor_timing;
    SensorClock sensor_clock{4, 15, 0, 1, 1};
    uint64_t watchdog = 20'000'000;  // cycles a frame may take before the device gives up
    // Fill the SRAM model with junk at power-up, as real SRAM holds: for runs with broken
    // camera streams, whose cut frames read rows they never wrote (docs/framing.md section 4).
    bool sram_junk = false;
    // FST trace of frames first..last (inclusive), if a path is given.
    std::string trace_path;
    uint64_t trace_first = 0;
    uint64_t trace_last = 0;
};

// Where a soft reset cuts the hardware's work off (abort()).
enum class AbortPoint {
    kMidFrame,    // after `pixels` of the frame's pixels: the camera stops in mid-frame
    kMidSearch,   // once the frame is in (FRAME_DONE), while the matcher searches it
    kMidReadout,  // once a result is announced and software has read part of it
};

// What inject_camera() left behind, read from the registers before it cleared them.
struct FaultReport {
    uint32_t err_harris = 0, err_tm = 0, err_streak = 0, err_pq = 0, err_top = 0;
    uint32_t cam_errors = 0;  // CNT_CAM_ERRORS: beats that broke a framing rule
    uint32_t frames = 0;      // frames the beats started (tuser beats)
    bool left_open = false;   // the last of them is still open: the next frame's tuser cuts it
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
    // The frame as the sensor sends it (sensor_samples with options.sensor_timing) on the
    // top's sensor bus, CAM_CONTROL.SOURCE switched to the sensor for it. The cycles and events
    // count from FRAME_VALID's rise; camera_cycles ends with the frame's last pixel sample.
    sw::system::HardwareFrame process_raw(std::span<const uint16_t> raw) override;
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
    // The same at any point of a frame's work: a soft reset once the frame is in and the matcher
    // searches it, or while software is reading a result; for kMidFrame `pixels` go in first.
    // False if the frame had no work at that point (no result announced for kMidReadout).
    bool abort(std::span<const uint16_t> rgb565, AbortPoint point, size_t pixels = 0);

    // Camera beats that break the stream rules (docs/framing.md: tlast early or late, tuser in
    // mid-frame, pixels outside a frame), as a faulty camera sends them. The hardware takes
    // them and finishes what they started; software, seeing the error flags, throws those
    // frames' results away and clears the flags. A frame they leave open is cut by the next
    // frame's tuser, and the next process() skips the cut frame's results, which come first.
    // The list of the next frame matches a broken frame into it (followed_fault()).
    FaultReport inject_camera(const std::vector<Beat>& beats);
    // One frame whose only fault is its tlasts: the bits set in `flip` (pixel indices) have
    // their tlast inverted. tlast is checked, never used, so every result is the clean frame's;
    // only the EOL flags differ (and are cleared after the frame).
    sw::system::HardwareFrame process_with_tlast_faults(std::span<const uint16_t> rgb565,
                                                        const std::vector<size_t>& flip);
    // The last process() came after inject_camera(): its pairs join a broken frame, and if
    // that one was left open, its tuser cut it (SOF_EARLY in ERR_HARRIS, ERR_TM, ERR_STREAK and
    // ERR_TOP.CAMERA; the flags were read into the frame's status, then cleared).
    bool followed_fault() const { return followed_fault_; }
    bool cut_a_fault() const { return cut_a_fault_; }
    // Settings written in the middle of the next process()'s frame, after half its pixels:
    // the cores sample them with the first pixel of the frame after it.
    void configure_in_mid_frame(const sw::system::Settings& settings);

    // A well-formed frame streamed in and Harris done with it, with interrupts acknowledged
    // but no result read: software that has stopped reading, so the FIFOs fill.
    void stream_unread(std::span<const uint16_t> rgb565);
    // The oldest whole list in LIST_DATA (empty if there is none).
    std::vector<formats::Feature> read_list();
    // The oldest frame end in STREAK_END with its records from STREAK_DATA (none if no end
    // waits).
    std::optional<sw::color::StreakFrame> read_streaks();
    // Every result still waiting (lists, streaks, interrupts) read and dropped.
    void drain_results();

    // Bytes straight into UART_TX without looking at UART_STATUS.FULL, as buggy firmware would.
    void push_link_unchecked(std::span<const uint8_t> bytes);
    // Clocks the hardware on without doing anything (the UART drains, results wait).
    void idle(uint64_t cycles);

    // The bound on every wait for the hardware from now on (options.watchdog at first): a
    // test that knows a frame's size and features sets one derived from them.
    void set_watchdog(uint64_t cycles);

    const RtlFrameStats& last_stats() const { return stats_; }
    uint64_t cycle() const;

    // Register access as firmware does it, for tests and tools: blocking, with the bus
    // response checked (std::runtime_error on SLVERR or a hang).
    uint32_t read_reg(uint32_t addr);
    void write_reg(uint32_t addr, uint32_t value);

private:
    struct Impl;
    // CAM_CONTROL.SOURCE switched to the stream the next pixels come from (the sensor or the
    // RGB565 input), if it is not that already: every call that feeds the camera starts here.
    void use_source(bool sensor);
    struct FrameStart {
        uint64_t k;   // process() calls before this one
        uint64_t hk;  // frames since the hardware's last (soft) reset
    };
    // The frame's size checked, the camera source switched to the sensor or the RGB565 stream,
    // the frame counted, the fault flags taken and the trace opened if it starts here.
    FrameStart begin_frame(size_t pixels, bool sensor, const char* what);
    // An RGB565 frame, its tlast flipped at the beats `flip` names (none when null).
    sw::system::HardwareFrame run_frame(std::span<const uint16_t> rgb565,
                                        const std::vector<size_t>* flip);
    // What process() and process_raw() share once the frame is on its way: the interrupts
    // handled until every result of the frame (settings `s`) is in, and the status read.
    sw::system::HardwareFrame collect(uint64_t k, uint64_t hk, const sw::system::Settings& s,
                                      std::vector<RtlEvent>& events);
    void finish_stats(uint64_t k, uint64_t start, uint64_t last_pixel,
                      std::vector<RtlEvent> events);
    std::unique_ptr<Impl> impl_;
    RtlFrameStats stats_;
    bool followed_fault_ = false;
    bool cut_a_fault_ = false;
};

}  // namespace helios::tb::system

namespace helios::sw::system {

// GoogleTest's printer for a failed status comparison: each register by name, not the struct's
// bytes (in which a streak drop count once passed for a matcher overflow).
inline void PrintTo(const Status& s, std::ostream* os) {
    const char* sep = "{";
    for_each_status_field([&](const char* name, auto field) {
        *os << sep << name << " " << uint64_t{s.*field};
        sep = ", ";
    });
    *os << "}";
}

}  // namespace helios::sw::system
