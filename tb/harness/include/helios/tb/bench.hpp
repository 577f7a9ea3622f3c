// SPDX-License-Identifier: Apache-2.0
// The skeleton every core's bench shares: one Sim, its streams with monitors and scoreboards, run,
// passed, summary.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "helios/tb/agent.hpp"
#include "helios/tb/axis_monitor.hpp"
#include "helios/tb/axis_sink.hpp"
#include "helios/tb/axis_source.hpp"
#include "helios/tb/cycles.hpp"
#include "helios/tb/frame_settings.hpp"
#include "helios/tb/scoreboard.hpp"
#include "helios/tb/sim.hpp"
#include "helios/tb/stall.hpp"

namespace helios::tb {

// What a Bench asks of each of its streams, whatever the port type.
class BenchStream {
public:
    virtual ~BenchStream() = default;
    virtual const std::string& name() const = 0;
    // No AXI4-Stream rule broken and no mismatch so far.
    virtual bool ok() const = 0;
    // Nothing left to do: a source has sent all it was given, an output has produced every
    // predicted word.
    virtual bool done() const = 0;
    virtual uint64_t handshakes() const = 0;
    virtual std::string summary() const = 0;
    // The DUT is reset in mid-run: predictions of outputs not yet produced are void.
    virtual void on_dut_reset() {}
};

// A slave port of the DUT: the source that feeds it and a monitor of the AXI rule on it.
template <class T>
class Input final : public BenchStream {
public:
    Input(std::string name, AxisSignals<T> sig, StallConfig stall)
        : name_(std::move(name)), source_(sig, stall), monitor_(sig, name_) {}
    Input(const Input&) = delete;
    Input& operator=(const Input&) = delete;

    // Through these, the stream's frame starts (tuser beats) are recorded for FrameSettings.
    void push(const Beat& b) {
        if (b.user) frame_starts_.push_back(source_.pushed());
        source_.push(b);
    }
    void push_frame(const std::vector<uint64_t>& pixels, int width, int height) {
        const uint64_t first = source_.pushed();
        source_.push_frame(pixels, width, height);
        frame_starts_.push_back(first);
    }

    AxisSource<T>& source() { return source_; }
    const AxisSource<T>& source() const { return source_; }
    const AxisMonitor<T>& monitor() const { return monitor_; }
    // Index in the stream of every tuser beat pushed.
    const std::vector<uint64_t>& frame_starts() const { return frame_starts_; }

    const std::string& name() const override { return name_; }
    bool ok() const override { return monitor_.ok(); }
    bool done() const override { return source_.idle(); }
    uint64_t handshakes() const override { return source_.sent(); }
    std::string summary() const override {
        return name_ + ": " +
               (monitor_.ok() ? std::to_string(source_.sent()) + " beat(s) sent, " +
                                    std::to_string(source_.queued()) + " queued"
                              : monitor_.error());
    }

    // What Bench registers with the Sim, in this order.
    std::vector<Agent*> agents() { return {&source_, &monitor_}; }

private:
    std::string name_;
    AxisSource<T> source_;
    AxisMonitor<T> monitor_;
    std::vector<uint64_t> frame_starts_;

public:
    // Called for every handshake with the cycle it happened at: a bench's own bookkeeping. It is
    // the monitor's own callback, so a stream nobody listens to costs no call per beat.
    std::function<void(const Beat&, uint64_t cycle)>& on_beat = monitor_.on_beat;
};

// A master port of the DUT: the sink, a monitor of the AXI rule, and the scoreboard of the
// golden model's predictions, checked on every handshake.
template <class T>
class Output final : public BenchStream {
public:
    Output(std::string name, AxisSignals<T> sig, StallConfig stall, bool keep)
        : name_(std::move(name)), sink_(sig, stall, keep), monitor_(sig, name_), sb_(name_) {
        sink_.check_with(&sb_);
    }
    Output(const Output&) = delete;
    Output& operator=(const Output&) = delete;

    void expect(const Expected& e) { sb_.expect(e); }
    // Off for runs that lose words on purpose (an overflowing FIFO): the stream is compared as a
    // whole afterwards instead of word by word, and run() does not wait for the predictions.
    void set_checked(bool on) {
        checked_ = on;
        sink_.check_with(on ? &sb_ : nullptr);
    }

    AxisSink<T>& sink() { return sink_; }
    const AxisSink<T>& sink() const { return sink_; }
    const AxisMonitor<T>& monitor() const { return monitor_; }
    Scoreboard& scoreboard() { return sb_; }
    const Scoreboard& scoreboard() const { return sb_; }

    const std::string& name() const override { return name_; }
    bool ok() const override { return monitor_.ok() && (!checked_ || sb_.ok()); }
    bool done() const override { return !checked_ || sb_.done(); }
    uint64_t handshakes() const override { return sink_.received(); }
    std::string summary() const override {
        if (!monitor_.ok()) return monitor_.error();
        return checked_ ? sb_.summary()
                        : name_ + ": " + std::to_string(sink_.received()) +
                              " word(s), not checked word by word";
    }

    void on_dut_reset() override { sb_.drop_pending(); }

    std::vector<Agent*> agents() { return {&sink_, &monitor_}; }

private:
    std::string name_;
    AxisSink<T> sink_;
    AxisMonitor<T> monitor_;
    Scoreboard sb_;
    bool checked_ = true;

public:
    // Called after the scoreboard for every handshake: a bench's own bookkeeping (the sink's own
    // callback, so an output nobody listens to costs no call per beat).
    std::function<void(const Beat&, uint64_t cycle)>& on_beat = sink_.on_beat;
};

// A stream between two models of one DUT (a chain of cores in one Sim): nothing of the bench
// drives it, a monitor checks the AXI rule and a scoreboard every handshake.
template <class T>
class Tap final : public BenchStream {
public:
    Tap(std::string name, AxisSignals<T> sig)
        : name_(std::move(name)), monitor_(sig, name_), sb_(name_) {
        monitor_.check_with(&sb_);
    }
    Tap(const Tap&) = delete;
    Tap& operator=(const Tap&) = delete;

    void expect(const Expected& e) { sb_.expect(e); }
    const AxisMonitor<T>& monitor() const { return monitor_; }
    Scoreboard& scoreboard() { return sb_; }
    const Scoreboard& scoreboard() const { return sb_; }

    const std::string& name() const override { return name_; }
    bool ok() const override { return monitor_.ok() && sb_.ok(); }
    bool done() const override { return sb_.done(); }
    uint64_t handshakes() const override { return monitor_.handshakes(); }
    std::string summary() const override {
        return monitor_.ok() ? sb_.summary() : monitor_.error();
    }

    void on_dut_reset() override { sb_.drop_pending(); }

    std::vector<Agent*> agents() { return {&monitor_}; }

private:
    std::string name_;
    AxisMonitor<T> monitor_;
    Scoreboard sb_;

public:
    // Called after the scoreboard for every handshake (the monitor's own callback).
    std::function<void(const Beat&, uint64_t cycle)>& on_beat = monitor_.on_beat;
};

// The base of every core's bench. A bench adds its streams and agents in its constructor, then
// calls start(); what it adds on top is what is specific to its core: how a frame is pushed, how
// the golden model's predictions are queued, which settings ports its frames drive.
template <ClockedModel Model>
class Bench {
public:
    Bench(const Bench&) = delete;
    Bench& operator=(const Bench&) = delete;

    Sim<Model>& sim() { return sim_; }
    Model& dut() { return sim_.dut(); }
    const Model& dut() const { return sim_.dut(); }

    // Clocks until every source has sent everything, every checked output has produced every
    // predicted word and every bench-specific job is done, or until something fails. False only
    // on a hang: nothing may take longer than `max_cycles`.
    bool run(uint64_t max_cycles) {
        return sim_.run_until([this] { return !ok() || finished(); }, max_cycles);
    }

    // For runs with unchecked outputs: until every source has sent everything and no output has
    // moved for `quiet` cycles (or something fails). False on a hang.
    bool run_quiet(uint64_t quiet, uint64_t max_cycles) {
        uint64_t last = output_handshakes(), since = 0;
        return sim_.run_until(
            [&] {
                if (!ok()) return true;
                const uint64_t now = output_handshakes();
                if (now != last) {
                    last = now;
                    since = 0;
                }
                return sources_done() && ++since > quiet;
            },
            max_cycles);
    }

    // Every stream's monitor and scoreboard, and every bench-specific check.
    bool ok() const {
        for (const auto& s : streams_)
            if (!s->ok()) return false;
        for (const auto& c : checks_)
            if (!c().empty()) return false;
        return true;
    }
    bool finished() const {
        for (const auto& s : streams_)
            if (!s->done()) return false;
        for (const auto& p : pending_)
            if (p()) return false;
        return true;
    }
    bool passed() const { return ok() && finished(); }

    // Resets the DUT in the middle of a run (a frame, a search, a readout half done): every
    // prediction not yet matched is dropped, so an output word of the work the reset cut off
    // that still comes out is an unexpected (stale) item. Sources keep what they still hold;
    // a bench that wants no more of a cut frame pushes only its first part.
    void reset_dut(unsigned cycles = 4) {
        sim_.reset(cycles);
        for (const auto& s : streams_) s->on_dut_reset();
    }

    // One line per stream and check; the failures first, so a long summary starts with them.
    std::string summary() const {
        std::string bad, good;
        for (const auto& s : streams_) (s->ok() ? good : bad) += s->summary() + "; ";
        for (const auto& c : checks_)
            if (const std::string e = c(); !e.empty()) bad += e + "; ";
        std::string all = bad + good;
        if (all.size() >= 2) all.resize(all.size() - 2);
        return all;
    }

protected:
    explicit Bench(uint64_t x_seed) : sim_(x_seed) {}

    template <class T>
    Input<T>& add_input(std::string name, AxisSignals<T> sig, StallConfig stall) {
        return own(std::make_unique<Input<T>>(std::move(name), sig, stall), inputs_);
    }

    // keep: the sink also stores every beat, for tests and tools that read the output back.
    template <class T>
    Output<T>& add_output(std::string name, AxisSignals<T> sig, StallConfig stall,
                          bool keep = false) {
        return own(std::make_unique<Output<T>>(std::move(name), sig, stall, keep), outputs_);
    }

    template <class T>
    Tap<T>& add_tap(std::string name, AxisSignals<T> sig) {
        return own(std::make_unique<Tap<T>>(std::move(name), sig), outputs_);
    }

    // Per-frame settings of a tuser-framed input: frame k of `in` gets the k-th settings added,
    // sampled by the core `delay` edges after the handshake of the frame's first beat.
    template <class Settings, class T>
    FrameSettings<Settings>& add_frame_settings(const Input<T>& in,
                                                typename FrameSettings<Settings>::Apply apply,
                                                uint64_t delay = 0) {
        return add_frame_settings<Settings>(
            in.frame_starts(), [&in] { return in.source().sent(); }, std::move(apply), delay);
    }
    template <class Settings>
    FrameSettings<Settings>& add_frame_settings(const std::vector<uint64_t>& starts,
                                                std::function<uint64_t()> taken,
                                                typename FrameSettings<Settings>::Apply apply,
                                                uint64_t delay = 0) {
        auto agent = std::make_unique<FrameSettings<Settings>>(starts, std::move(taken),
                                                               std::move(apply), delay);
        FrameSettings<Settings>& ref = *agent;
        add_agent(ref);
        owned_.push_back(std::move(agent));
        return ref;
    }

    // A bench's own agent (an SRAM model, a feeder); it must outlive the bench's last tick.
    void add_agent(Agent& agent) { sim_.add(agent); }
    // A model of the bench's own that reports errors (empty string: none so far).
    void add_check(std::function<std::string()> error) { checks_.push_back(std::move(error)); }
    // Work run() also waits for (true while it is not done).
    void add_pending(std::function<bool()> busy) { pending_.push_back(std::move(busy)); }

    // Resets the DUT once everything is registered; agents then drive the first edge.
    void start(unsigned reset_cycles = 4) { sim_.reset(reset_cycles); }

    // Latency and throughput of one input stream against one output stream.
    template <class TI, class TO>
    static FrameCycles cycles(const Input<TI>& in, const Output<TO>& out) {
        return measure_cycles(in.source(), out.sink());
    }

private:
    template <class S>
    S& own(std::unique_ptr<S> stream, std::vector<const BenchStream*>& side) {
        S& ref = *stream;
        for (Agent* a : ref.agents()) sim_.add(*a);
        side.push_back(&ref);
        streams_.push_back(std::move(stream));
        return ref;
    }

    bool sources_done() const {
        for (const BenchStream* s : inputs_)
            if (!s->done()) return false;
        return true;
    }
    uint64_t output_handshakes() const {
        uint64_t n = 0;
        for (const BenchStream* s : outputs_) n += s->handshakes();
        return n;
    }

    Sim<Model> sim_;
    std::vector<std::unique_ptr<BenchStream>> streams_;
    std::vector<const BenchStream*> inputs_;   // sources, in streams_
    std::vector<const BenchStream*> outputs_;  // sinks and taps, in streams_
    std::vector<std::unique_ptr<Agent>> owned_;
    std::vector<std::function<std::string()>> checks_;
    std::vector<std::function<bool()>> pending_;
};

}  // namespace helios::tb
