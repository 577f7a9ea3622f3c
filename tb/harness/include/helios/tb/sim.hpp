// SPDX-License-Identifier: Apache-2.0
// Owns one verilated model and its context, and clocks it together with its agents.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "helios/tb/agent.hpp"
#include "helios/tb/random.hpp"
#include "helios/tb/trace.hpp"
#include "verilated.h"
#include "verilated_fst_c.h"
#ifdef HELIOS_COVERAGE
#include "verilated_cov.h"
#endif

namespace helios::tb {

// A verilated model (or a hand-written stand-in with the same surface) with a clock and an
// active-high synchronous reset.
template <class M>
concept ClockedModel = requires(M m, VerilatedFstC* fst) {
    m.clk = 0;
    m.rst = 0;
    m.eval();
    m.final();
    m.trace(fst, 99);
};

// Makes ctx the calling thread's Verilator context (RTL $finish/$stop report to it; with several
// Sims alive in one thread it must be the one being clocked). Out of line on purpose: inlined
// into a large test body, GCC 12's UBSan null check on the address of the runtime's extern
// thread_local (Verilated::t_s) fires on a valid address at -O2 (docs/robustness.md, section 6).
void make_current(VerilatedContext& ctx);

#ifdef HELIOS_COVERAGE
// A coverage build (HELIOS_COVERAGE=ON) writes each model's counts to a file of its own in
// $HELIOS_COVERAGE_DIR (default: the working directory), merged by scripts/coverage.
void write_coverage(VerilatedContext& ctx);
#endif

template <ClockedModel Model>
class Sim {
public:
    // `x_seed` seeds Verilator's random initial state (models are built with --x-initial
    // unique); defaulting to HELIOS_SEED makes a rerun with that seed bit-identical.
    explicit Sim(uint64_t x_seed = seed_from_env(1)) : ctx_(std::make_unique<VerilatedContext>()) {
        // All three must precede model construction: the constructor draws the initial state and
        // decides whether tracing hooks exist.
        ctx_->randReset(2);
        ctx_->randSeed(verilator_seed(x_seed));
        ctx_->traceEverOn(true);
        model_ = std::make_unique<Model>(ctx_.get(), "top");
        // rst starts low on purpose: a test that forgets reset() runs on random state and fails,
        // instead of sitting in a reset that happened to come up as 1.
        model_->clk = 0;
        model_->rst = 0;
        model_->eval();
        if (auto cfg = TraceConfig::from_env()) open_trace(*cfg);
    }

    ~Sim() {
        make_current(*ctx_);
        // Close first: an ASSERT_* that returns early must still leave a complete FST file.
        close_trace();
        model_->final();
#ifdef HELIOS_COVERAGE
        write_coverage(*ctx_);
#endif
    }

    Sim(const Sim&) = delete;
    Sim& operator=(const Sim&) = delete;

    Model& dut() {
        return *model_;
    }
    const Model& dut() const {
        return *model_;
    }
    Model* operator->() {
        return model_.get();
    }
    VerilatedContext& context() {
        return *ctx_;
    }

    // Non-owning: the agent must outlive every later tick(). Agents are frozen (neither sampled
    // nor driven) while rst is 1, so nothing handshakes during reset.
    void add(Agent& agent) {
        agents_.push_back(&agent);
        // Per-cycle calls only for the phases an agent uses: a passive monitor drives nothing.
        if (agent.samples()) samplers_.push_back(&agent);
        if (agent.drives()) drivers_.push_back(&agent);
        // Set the agent's inputs for the coming edge now, or that edge would see stale values.
        if (!model_->rst) agent.drive(cycle_);
    }

    void tick() {
        make_current(*ctx_);
        model_->eval();  // inputs may have been poked since the last eval
        cycle_edges();
    }

    void reset(unsigned cycles = 4) {
        model_->rst = 1;
        for (Agent* a : agents_) a->on_reset();
        for (unsigned i = 0; i < cycles; ++i) tick();
        model_->rst = 0;
        for (Agent* a : agents_) a->drive(cycle_);
        model_->eval();
    }

    uint64_t cycle() const {
        return cycle_;
    }

    // Ticks until done() holds, at most max_cycles times. False on timeout (or if the RTL
    // executed $finish), which is how tests turn a hang into a failure. The same cycles as that
    // many tick() calls, one eval fewer per cycle: only done() runs between two of them, and it
    // reads, so the first tick's eval of what was poked before the call is the only one needed.
    template <class Done>
    bool run_until(Done&& done, uint64_t max_cycles) {
        for (uint64_t i = 0; i < max_cycles; ++i) {
            if (done()) return true;
            if (ctx_->gotFinish()) return false;
            make_current(*ctx_);
            if (i == 0) model_->eval();
            cycle_edges();
        }
        return done();
    }

    void open_trace(const std::string& path, uint64_t from = 0,
                    uint64_t to = std::numeric_limits<uint64_t>::max()) {
        open_trace(TraceConfig{path, from, to});
    }

    void open_trace(const TraceConfig& cfg) {
        close_trace();
        trace_.emplace(cfg, [this](VerilatedFstC& fst) {
            model_->trace(&fst, 99);
            fst.set_time_resolution("1ns");
        });
    }

    void close_trace() {
        trace_.reset();
    }
    bool tracing() const {
        return trace_ && trace_->is_open();
    }

private:
    static int verilator_seed(uint64_t seed) {
        // Verilator takes an int and treats 0 as "seed from the OS", which would be unrepeatable.
        const auto folded = static_cast<int>((seed ^ (seed >> 32)) & 0x7fffffffu);
        return folded == 0 ? 1 : folded;
    }

    // One clock cycle from settled inputs: agents sample, the rising edge, agents drive the next
    // edge's inputs, the falling edge settles them (so the model reads consistently between
    // cycles).
    void cycle_edges() {
        const bool active = !model_->rst;
        if (active)
            for (Agent* a : samplers_) a->sample(cycle_);
        model_->clk = 1;
        model_->eval();
        dump(cycle_, kTimePerCycle * cycle_ + kTimePerCycle / 2);
        ++cycle_;
        if (active && !model_->rst)
            for (Agent* a : drivers_) a->drive(cycle_);
        model_->clk = 0;
        model_->eval();
        dump(cycle_, kTimePerCycle * cycle_);
    }

    void dump(uint64_t cycle, uint64_t time) {
        if (trace_) trace_->dump(cycle, time);
    }

    // Declaration order is destruction order in reverse: the trace goes before the model, and
    // the model before the context it points to.
    std::unique_ptr<VerilatedContext> ctx_;
    std::unique_ptr<Model> model_;
    std::optional<LazyTrace> trace_;
    std::vector<Agent*> agents_;
    std::vector<Agent*> samplers_;  // the agents of agents_ that sample, in the same order
    std::vector<Agent*> drivers_;   // and those that drive
    uint64_t cycle_ = 0;
};

}  // namespace helios::tb
