// SPDX-License-Identifier: Apache-2.0
// FST waveform dumping limited to a cycle window, opened only when the window is reached.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>

class VerilatedFstC;

namespace helios::tb {

// Trace time of the rising edge of cycle c is kTimePerCycle * c + kTimePerCycle / 2 (in ns, so
// waveforms read as a 100 MHz clock); inputs for cycle c change at kTimePerCycle * c.
inline constexpr uint64_t kTimePerCycle = 10;

struct TraceConfig {
    std::string path;
    uint64_t from = 0;                                   // first cycle dumped
    uint64_t to = std::numeric_limits<uint64_t>::max();  // last cycle dumped (inclusive)

    // HELIOS_TRACE=path.fst [HELIOS_TRACE_FROM=n] [HELIOS_TRACE_TO=m]; nullopt when HELIOS_TRACE
    // is unset. Throws std::invalid_argument on unparsable numbers or from > to.
    static std::optional<TraceConfig> from_env();
};

// Owns the VerilatedFstC. The file is created on the first dump inside the window, so a run that
// never reaches the window writes nothing, and closed as soon as the window is passed, so the file
// is complete even if the process dies later.
class LazyTrace {
public:
    // `attach` registers the model's signals with a fresh, not yet opened VerilatedFstC.
    LazyTrace(TraceConfig config, std::function<void(VerilatedFstC&)> attach);
    ~LazyTrace();
    LazyTrace(const LazyTrace&) = delete;
    LazyTrace& operator=(const LazyTrace&) = delete;

    // `cycle` is the cycle the dumped values belong to, `time` the trace timestamp.
    void dump(uint64_t cycle, uint64_t time);
    void close();

    bool is_open() const;
    const TraceConfig& config() const { return config_; }

private:
    TraceConfig config_;
    std::function<void(VerilatedFstC&)> attach_;
    std::unique_ptr<VerilatedFstC> fst_;
    bool finished_ = false;
};

}  // namespace helios::tb
