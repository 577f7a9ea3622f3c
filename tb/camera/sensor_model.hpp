// SPDX-License-Identifier: Apache-2.0
// A C++ model of the MT9V022's parallel bus: frames to FRAME_VALID / LINE_VALID / DOUT samples
// with the datasheet's blanking (docs/camera.md section 1), with faults, and an agent that
// drives them into a verilated core on a pixel-clock enable.
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/golden/camera_stream.hpp"
#include "helios/tb/agent.hpp"
#include "helios/tb/random.hpp"
#include "helios/tb/stall.hpp"
#include "verilated.h"

namespace helios::tb {

// Frame timing in pixel clocks, datasheet Table 4: horizontal blanking Q = R0x05 and vertical
// blanking rows R0x06; P1 = Q - 23 and P2 = 23 follow from them.
struct SensorTiming {
    int hblank = 94;       // R0x05: 43..1023
    int vblank_rows = 45;  // R0x06: 4..3000

    static constexpr int kMinHblank = 43;
    static constexpr int kMinVblankRows = 4;
    static constexpr int kFrameEndBlanking = 23;  // P2

    int frame_start_blanking() const { return hblank - kFrameEndBlanking; }  // P1
    int row_time(int width) const { return width + hblank; }                 // A + Q
    long frame_valid_time(int width, int height) const {
        return static_cast<long>(height) * row_time(width);
    }
    long vertical_blanking(int width) const {  // V
        return static_cast<long>(vblank_rows) * row_time(width) + 4;
    }
    long frame_time(int width, int height) const {  // F
        return vertical_blanking(width) + frame_valid_time(width, height);
    }
    // Throws std::invalid_argument below the datasheet's minimums.
    void check() const;
};

// The faults of docs/camera.md section 2.2, one per frame.
enum class SensorFault {
    kNone,
    kShortLine,          // line `line` has `amount` pixels too few (its blanking grows to match)
    kLongLine,           // line `line` has `amount` pixels too many
    kMissingFrameValid,  // FRAME_VALID stays low; the lines come as usual
    kCutShort,           // FRAME_VALID falls after `line` lines
    kTallFrame,          // `amount` extra lines
};
const char* to_string(SensorFault f);

struct SensorFrame {
    cv::Mat raw;  // CV_16UC1, what the sensor reads out (10-bit values)
    SensorFault fault = SensorFault::kNone;
    int line = 0;
    int amount = 1;
};

// The samples of one frame, in order: FRAME_VALID rises, P1, the lines with Q between them, P2,
// FRAME_VALID falls, then the vertical blanking V. DOUT carries random values outside
// LINE_VALID (seeded), which the core must ignore.
std::vector<golden::SensorSample> sensor_samples(const SensorFrame& f, const SensorTiming& t,
                                                 uint64_t seed);

// The pixel clock as a clock enable of clk: `num` enables in every `den` cycles, evenly spread,
// of which a StallGen with `idle` / `max_burst` removes some more (a synchronised PIXCLK of a
// clock that is not a multiple of clk's). Every cycle without an enable carries random values
// on the bus.
struct SensorClock {
    unsigned num = 1;
    unsigned den = 1;
    double idle = 0;
    unsigned max_burst = 1;
    uint64_t seed = 1;
};

// `n` samples of blanking (both valids low), e.g. to start a run from: after reset the core
// waits for FRAME_VALID low.
std::vector<golden::SensorSample> blanking_samples(int n);

// The share of cycles a StallGen with probability p and bursts up to B leaves free: a stall
// starts on a free cycle with probability p and lasts (B + 1) / 2 cycles on average, so
// (1 - p) / ((1 - p) + p (B + 1) / 2).
double free_share(double p, unsigned max_burst);

// A pixel clock the sink behind the core keeps up with at half its rate at most (at most one
// enable per two of the sink's free cycles), so that no FIFO ever fills; the source idles of
// `stall` thin the enables further.
SensorClock sensor_clock_for(const StallConfig& stall);

// The sensor-bus inputs of a verilated model: pix_ce_i, fv_i, lv_i, data_i of a camera core, or
// the same names behind a prefix on a top (HELIOS_SENSOR_PINS(dut, cam_)).
struct SensorPins {
    CData* ce;
    CData* fv;
    CData* lv;
    SData* data;
};
#define HELIOS_SENSOR_PINS(dut, prefix)                                                          \
    ::helios::tb::SensorPins {                                                                   \
        &(dut).prefix##pix_ce_i, &(dut).prefix##fv_i, &(dut).prefix##lv_i, &(dut).prefix##data_i \
    }

// Drives pix_ce_i, fv_i, lv_i and data_i of a core from queued samples; with nothing queued the
// pixel clock stops (pix_ce_i stays 0), so the core sees exactly the queued samples, which is what
// the golden model is fed.
template <class Model>
class SensorDriver : public Agent {
public:
    SensorDriver(Model& dut, SensorClock clock)
        : SensorDriver(SensorPins{&dut.pix_ce_i, &dut.fv_i, &dut.lv_i, &dut.data_i}, clock) {}
    SensorDriver(SensorPins pins, SensorClock clock)
        : pins_(pins),
          clock_(clock),
          stall_(clock.idle, clock.max_burst, clock.seed, kStream),
          junk_(make_rng(clock.seed, kStream + 1)) {
        if (clock.num == 0 || clock.num > clock.den)
            throw std::invalid_argument("SensorClock: need 0 < num <= den");
        idle_bus();
    }

    void push(const std::vector<golden::SensorSample>& samples) {
        queue_.insert(queue_.end(), samples.begin(), samples.end());
    }
    bool idle() const { return next_ >= queue_.size(); }
    const std::vector<golden::SensorSample>& queue() const { return queue_; }
    const std::vector<golden::SensorSample>& driven() const { return driven_; }
    // Called in the cycle sample i of driven() is put on the bus, before it is (for inputs that
    // change with the samples, like the settings of a frame).
    std::function<void(size_t index)> on_sample;
    // Cycles of the samples driven so far (driven_cycles()[i] is the edge that samples
    // driven()[i]).
    const std::vector<uint64_t>& driven_cycles() const { return cycles_; }

    void sample(uint64_t) override {}
    bool samples() const override { return false; }

    void drive(uint64_t cycle) override {
        acc_ += clock_.num;
        bool ce = acc_ >= clock_.den;
        if (ce) acc_ -= clock_.den;
        if (ce && stall_.stall()) ce = false;
        if (!ce || next_ >= queue_.size()) {
            *pins_.ce = 0;
            poison();
            return;
        }
        const golden::SensorSample s = queue_[next_++];
        if (on_sample) on_sample(driven_.size());
        *pins_.ce = 1;
        *pins_.fv = s.fv;
        *pins_.lv = s.lv;
        *pins_.data = s.data;
        driven_.push_back(s);
        cycles_.push_back(cycle);
    }

    void on_reset() override { idle_bus(); }

private:
    static constexpr uint64_t kStream = 0x53454e534f52;  // "SENSOR"

    void idle_bus() {
        *pins_.ce = 0;
        *pins_.fv = 0;
        *pins_.lv = 0;
        *pins_.data = 0;
    }
    void poison() {
        const uint64_t j = junk_();
        *pins_.fv = (j >> 20) & 1;
        *pins_.lv = (j >> 21) & 1;
        *pins_.data = j & 0x3ff;
    }

    SensorPins pins_;
    SensorClock clock_;
    StallGen stall_;
    std::mt19937_64 junk_;
    unsigned acc_ = 0;
    std::vector<golden::SensorSample> queue_;
    size_t next_ = 0;
    std::vector<golden::SensorSample> driven_;
    std::vector<uint64_t> cycles_;
};

}  // namespace helios::tb
