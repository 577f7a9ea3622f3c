// SPDX-License-Identifier: Apache-2.0
// Test benches of the camera cores: one for the AXI4-Stream cores (demosaicer, balance, packer),
// one for the cores with the sensor bus in front (sensor interface, whole front end).
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "helios/tb/agent.hpp"
#include "helios/tb/axis_monitor.hpp"
#include "helios/tb/axis_sink.hpp"
#include "helios/tb/axis_source.hpp"
#include "helios/tb/cycles.hpp"
#include "helios/tb/scoreboard.hpp"
#include "helios/tb/sim.hpp"
#include "helios/tb/stall.hpp"
#include "sensor_model.hpp"

namespace helios::tb {

// Cycles a stream of `beats` may take under `stall` before a test calls it a hang: one beat per
// clock thinned by both sides' stalls, with a margin of 2 and 100,000 cycles for the pipelines.
inline uint64_t cycle_budget(const StallConfig& stall, uint64_t beats) {
    const double share =
        free_share(stall.idle, stall.max_burst) * free_share(stall.backpressure, stall.max_burst);
    return static_cast<uint64_t>(2.0 * static_cast<double>(beats) / share) + 100000;
}

// One cycle of err_clear_i, then one to see its effect.
template <class Model>
void pulse_err_clear(Sim<Model>& sim) {
    sim.dut().err_clear_i = 1;
    sim.tick();
    sim.dut().err_clear_i = 0;
    sim.tick();
}

template <class Model>
using InData = std::remove_reference_t<decltype(std::declval<Model&>().s_axis_tdata)>;
template <class Model>
using OutData = std::remove_reference_t<decltype(std::declval<Model&>().m_axis_tdata)>;

// Settings a core samples with each frame's first beat, presented on every cycle for the frame
// whose tuser beat is next to be taken (the last one stays).
template <class Model, class Settings>
class FrameSettingsAgent : public Agent {
public:
    using Apply = std::function<void(Model&, const Settings&)>;
    FrameSettingsAgent(Model& dut, const AxisSource<InData<Model>>& src, Apply apply)
        : dut_(dut), src_(src), apply_(std::move(apply)) {}
    void add(const Settings& s) { frames_.push_back(s); }
    void sample(uint64_t) override {}
    bool samples() const override { return false; }
    void drive(uint64_t) override {
        if (frames_.empty()) return;
        apply_(dut_, frames_[std::min(src_.user_cycles().size(), frames_.size() - 1)]);
    }

private:
    Model& dut_;
    const AxisSource<InData<Model>>& src_;
    Apply apply_;
    std::vector<Settings> frames_;
};

// An AXI4-Stream core with per-frame settings: a source, a sink, monitors on both ports and a
// scoreboard filled by the test from its golden model.
template <class Model, class Settings>
class StreamBench {
public:
    using Apply = typename FrameSettingsAgent<Model, Settings>::Apply;

    StreamBench(unsigned in_bits, StallConfig stall, uint64_t x_seed, Apply apply,
                const std::string& name)
        : sim_(x_seed),
          src_(with_bits(HELIOS_AXIS_SLAVE(sim_.dut(), s_axis), in_bits), stall),
          sink_(HELIOS_AXIS_MASTER(sim_.dut(), m_axis), stall),
          in_mon_(HELIOS_AXIS_SLAVE(sim_.dut(), s_axis), name + ".s_axis"),
          out_mon_(HELIOS_AXIS_MASTER(sim_.dut(), m_axis), name + ".m_axis"),
          settings_(sim_.dut(), src_, std::move(apply)),
          sb_(name) {
        sink_.on_beat = sb_.checker();
        sim_.add(src_);
        sim_.add(sink_);
        sim_.add(in_mon_);
        sim_.add(out_mon_);
        sim_.add(settings_);
        sim_.reset();
    }

    void add_settings(const Settings& s) { settings_.add(s); }
    void push_beat(const Beat& b) { src_.push(b); }
    void expect(const Expected& e) { sb_.expect(e); }

    // Clocks until every beat is sent and every expected word has come out (or a mismatch).
    bool run(uint64_t max_cycles) {
        return sim_.run_until([this] { return !sb_.ok() || (src_.idle() && sb_.done()); },
                              max_cycles);
    }
    // Then a few more cycles, in which nothing more may come out.
    bool settle(unsigned cycles = 64) {
        const uint64_t before = sink_.received();
        for (unsigned i = 0; i < cycles; ++i) sim_.tick();
        return sink_.received() == before;
    }
    bool protocol_ok() const { return in_mon_.ok() && out_mon_.ok(); }
    std::string protocol_error() const { return in_mon_.error() + out_mon_.error(); }

    Sim<Model>& sim() { return sim_; }
    Model& dut() { return sim_.dut(); }
    AxisSource<InData<Model>>& source() { return src_; }
    AxisSink<OutData<Model>>& sink() { return sink_; }
    Scoreboard& scoreboard() { return sb_; }
    FrameCycles cycles() const { return measure_cycles(src_, sink_); }

private:
    static AxisSignals<InData<Model>> with_bits(AxisSignals<InData<Model>> s, unsigned bits) {
        s.data_bits = bits;
        return s;
    }

    Sim<Model> sim_;
    AxisSource<InData<Model>> src_;
    AxisSink<OutData<Model>> sink_;
    AxisMonitor<InData<Model>> in_mon_;
    AxisMonitor<OutData<Model>> out_mon_;
    FrameSettingsAgent<Model, Settings> settings_;
    Scoreboard sb_;
};

// A core with the sensor bus in front and an AXI4-Stream out (camera_sensor_if, camera_front).
// Frames are queued as sensor samples with the settings of their frame, which the bench
// presents from the frame's first sample (its FRAME_VALID rise) on; samples() gives each driven
// sample with the settings it saw, for the golden models.
template <class Model, class Settings>
class SensorBench {
public:
    using Apply = std::function<void(Model&, const Settings&)>;

    struct Driven {
        golden::SensorSample sample;
        Settings settings;
    };

    // check = false leaves the scoreboard out: the sink keeps every beat for the test to judge.
    SensorBench(SensorClock clock, StallConfig sink_stall, uint64_t x_seed, Settings initial,
                Apply apply, bool check = true)
        : sim_(x_seed),
          driver_(sim_.dut(), clock),
          sink_(HELIOS_AXIS_MASTER(sim_.dut(), m_axis), sink_stall),
          out_mon_(HELIOS_AXIS_MASTER(sim_.dut(), m_axis), "m_axis"),
          check_(check),
          apply_(std::move(apply)),
          sb_("camera") {
        settings_.push_back(initial);
        starts_.push_back(0);
        apply_(sim_.dut(), initial);
        driver_.on_sample = [this](size_t i) {
            while (frame_ + 1 < starts_.size() && i >= starts_[frame_ + 1]) ++frame_;
            apply_(sim_.dut(), settings_[frame_]);
        };
        if (check_) sink_.on_beat = sb_.checker();
        sim_.add(driver_);
        sim_.add(sink_);
        sim_.add(out_mon_);
        sim_.reset();
    }

    // An agent registered after the bench's own (e.g. one that overrides tready).
    void add(Agent& a) { sim_.add(a); }

    // Samples with the settings they are driven with (a frame's samples, or plain blanking).
    void push(const std::vector<golden::SensorSample>& samples, const Settings& s) {
        starts_.push_back(queued_);
        settings_.push_back(s);
        driver_.push(samples);
        queued_ += samples.size();
    }
    void expect(const Expected& e) { sb_.expect(e); }

    // Every queued sample with its settings, for the golden models (what the core will see).
    std::vector<Driven> queued() const {
        std::vector<Driven> out;
        const std::vector<golden::SensorSample>& q = driver_.queue();
        size_t f = 0;
        for (size_t i = 0; i < q.size(); ++i) {
            while (f + 1 < starts_.size() && i >= starts_[f + 1]) ++f;
            out.push_back({q[i], settings_[f]});
        }
        return out;
    }

    // Until every queued sample is driven and every expected word has come out, then `tail`
    // cycles of blanking in which the core may finish (and must not send anything unexpected).
    bool run(uint64_t max_cycles, uint64_t tail = 2000) {
        const bool done = sim_.run_until(
            [this] { return !sb_.ok() || (driver_.idle() && (!check_ || sb_.done())); },
            max_cycles);
        for (uint64_t i = 0; i < tail && sb_.ok(); ++i) sim_.tick();
        return done;
    }

    Sim<Model>& sim() { return sim_; }
    Model& dut() { return sim_.dut(); }
    SensorDriver<Model>& driver() { return driver_; }
    AxisSink<OutData<Model>>& sink() { return sink_; }
    Scoreboard& scoreboard() { return sb_; }
    bool protocol_ok() const { return out_mon_.ok(); }
    const std::string& protocol_error() const { return out_mon_.error(); }

private:
    Sim<Model> sim_;
    SensorDriver<Model> driver_;
    AxisSink<OutData<Model>> sink_;
    AxisMonitor<OutData<Model>> out_mon_;
    bool check_;
    Apply apply_;
    Scoreboard sb_;
    std::vector<Settings> settings_;
    std::vector<size_t> starts_;  // index of each settings' first sample
    size_t queued_ = 0;
    size_t frame_ = 0;
};

}  // namespace helios::tb
