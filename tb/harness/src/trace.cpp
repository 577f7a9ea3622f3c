// SPDX-License-Identifier: Apache-2.0
// FST waveform dumping limited to a cycle window, opened only when the window is reached.
#include "helios/tb/trace.hpp"

#include <stdexcept>
#include <utility>

#include "helios/tb/env.hpp"
#include "verilated_fst_c.h"

namespace helios::tb {

std::optional<TraceConfig> TraceConfig::from_env() {
    auto path = env_string("HELIOS_TRACE");
    if (!path) return std::nullopt;
    TraceConfig c;
    c.path = std::move(*path);
    if (auto from = env_u64("HELIOS_TRACE_FROM")) c.from = *from;
    if (auto to = env_u64("HELIOS_TRACE_TO")) c.to = *to;
    if (c.from > c.to)
        throw std::invalid_argument("HELIOS_TRACE_FROM=" + std::to_string(c.from) +
                                    " is after HELIOS_TRACE_TO=" + std::to_string(c.to));
    return c;
}

LazyTrace::LazyTrace(TraceConfig config, std::function<void(VerilatedFstC&)> attach)
    : config_(std::move(config)), attach_(std::move(attach)) {
    if (config_.path.empty()) throw std::invalid_argument("LazyTrace: empty trace path");
    if (config_.from > config_.to) throw std::invalid_argument("LazyTrace: from > to");
}

LazyTrace::~LazyTrace() {
    close();
}

void LazyTrace::dump(uint64_t cycle, uint64_t time) {
    if (finished_ || cycle < config_.from) return;
    if (cycle > config_.to) {
        close();
        return;
    }
    if (!fst_) {
        fst_ = std::make_unique<VerilatedFstC>();
        attach_(*fst_);
        fst_->open(config_.path.c_str());
        if (!fst_->isOpen())
            throw std::runtime_error("cannot open trace file '" + config_.path + "'");
    }
    fst_->dump(time);
}

void LazyTrace::close() {
    // Once closed the window is over: reopening would truncate the file just written.
    finished_ = true;
    if (!fst_) return;
    fst_->flush();
    fst_->close();
    fst_.reset();
}

bool LazyTrace::is_open() const {
    return fst_ != nullptr;
}

}  // namespace helios::tb
