// SPDX-License-Identifier: Apache-2.0
// Passive 8N1 UART receiver: decodes a DUT's serial line back into bytes, as the autopilot would.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "helios/tb/agent.hpp"
#include "verilated.h"

namespace helios::tb {

// Samples the line every cycle. A byte starts on a falling edge of an idle (high) line; each
// bit is read in its middle, `div` cycles apart, LSB first; a stop bit that reads 0 is a
// framing error (counted, the byte is dropped). A glitch shorter than half a bit is ignored.
class UartMonitor : public Agent {
public:
    UartMonitor(const CData* line, unsigned div) : line_(line), div_(div) {}

    void set_div(unsigned div) { div_ = div; }
    const std::vector<uint8_t>& bytes() const { return bytes_; }
    std::vector<uint8_t> take() {
        std::vector<uint8_t> out;
        out.swap(bytes_);
        return out;
    }
    uint64_t framing_errors() const { return framing_errors_; }
    bool receiving() const { return state_ != State::kIdle; }

    void sample(uint64_t /*cycle*/) override {
        const bool level = *line_ != 0;
        switch (state_) {
            case State::kIdle:
                if (prev_ && !level) {
                    state_ = State::kStart;
                    count_ = div_ / 2;
                }
                break;
            case State::kStart:
                if (count_ > 0) {
                    --count_;
                    if (count_ == 0 && level) state_ = State::kIdle;  // a glitch, not a start bit
                    if (count_ == 0 && !level) {
                        state_ = State::kData;
                        count_ = div_;
                        bit_ = 0;
                        shift_ = 0;
                    }
                }
                break;
            case State::kData:
                if (--count_ == 0) {
                    shift_ |= static_cast<uint8_t>((level ? 1u : 0u) << bit_);
                    count_ = div_;
                    if (++bit_ == 8) state_ = State::kStop;
                }
                break;
            case State::kStop:
                if (--count_ == 0) {
                    if (level)
                        bytes_.push_back(shift_);
                    else
                        ++framing_errors_;
                    state_ = State::kIdle;
                }
                break;
        }
        prev_ = level;
    }

    void drive(uint64_t /*cycle*/) override {}
    void on_reset() override {
        state_ = State::kIdle;
        prev_ = true;
    }

private:
    enum class State { kIdle, kStart, kData, kStop };
    const CData* line_;
    unsigned div_;
    State state_ = State::kIdle;
    bool prev_ = true;
    unsigned count_ = 0;
    unsigned bit_ = 0;
    uint8_t shift_ = 0;
    std::vector<uint8_t> bytes_;
    uint64_t framing_errors_ = 0;
};

}  // namespace helios::tb
