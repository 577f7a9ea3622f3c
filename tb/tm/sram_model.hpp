// SPDX-License-Identifier: Apache-2.0
// Behavioural 32-bit SRAM with a configurable read latency that serves tm_core's SRAM port and
// checks its protocol.
#pragma once

#include <cstdint>
#include <deque>
#include <stdexcept>
#include <string>
#include <vector>

#include "helios/tb/agent.hpp"
#include "helios/tb/random.hpp"

namespace helios::tb {

// The port (docs/tm.md section 4): sram_rd_o / sram_wr_o / sram_addr_o / sram_wdata_o are
// sampled at each rising edge; a read sampled at edge c drives its word on sram_rdata_i for
// edge c + latency (latency 1 is a plain synchronous SRAM). The model checks what a real
// single-port SRAM would silently get wrong: a read and a write in one cycle, an address
// beyond the device, and a read of a word never written (which in hardware returns whatever
// the last frame left there). Only the first violation is kept. Outside a read's data cycle
// sram_rdata_i carries random junk, so a DUT that samples it at the wrong edge fails.
template <class Model>
class SramModel : public Agent {
public:
    // Default: 4 MiB (1 Mi words), latency 3, as on the Helios board.
    explicit SramModel(Model& dut, unsigned latency = 3, size_t words = size_t{1} << 20,
                       uint64_t seed = 1)
        : dut_(dut),
          latency_(latency),
          mem_(words, 0),
          written_(words, false),
          rng_(make_rng(seed, kStream)) {
        if (latency < 1) throw std::invalid_argument("SramModel: latency must be at least 1");
        dut_.sram_rdata_i = 0;
    }

    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }
    uint64_t reads() const { return reads_; }
    uint64_t writes() const { return writes_; }
    // The port between the first read and the last one (inclusive): its length in cycles and
    // the writes within it, so a test can tell how often the port sat idle while reads waited.
    uint64_t read_span() const { return reads_ == 0 ? 0 : last_read_ - first_read_ + 1; }
    uint64_t writes_in_read_span() const {
        return reads_ == 0 ? 0 : writes_at_last_read_ - writes_before_first_read_;
    }
    unsigned latency() const { return latency_; }
    // Every word holds junk, as a real SRAM does at power-up, and counts as written: for runs
    // with broken pixel streams, where a cut frame's list reads the rows its image never got
    // (docs/framing.md section 4) and the never-written check would flag what the spec allows.
    void power_up_junk() {
        for (size_t a = 0; a < mem_.size(); ++a) {
            mem_[a] = static_cast<uint32_t>(rng_());
            written_[a] = true;
        }
    }

    // For tests that check what landed where.
    bool written(uint32_t addr) const { return addr < written_.size() && written_[addr]; }
    uint32_t word(uint32_t addr) const { return mem_.at(addr); }

    void sample(uint64_t cycle) override {
        const bool rd = dut_.sram_rd_o != 0;
        const bool wr = dut_.sram_wr_o != 0;
        if (!rd && !wr) return;
        const uint32_t addr = dut_.sram_addr_o;
        if (rd && wr) return fail(cycle, "read and write requested in the same cycle");
        if (addr >= mem_.size())
            return fail(cycle, "address " + std::to_string(addr) + " beyond the device");
        if (wr) {
            mem_[addr] = dut_.sram_wdata_o;
            written_[addr] = true;
            ++writes_;
        } else {
            if (!written_[addr])
                fail(cycle, "read of word " + std::to_string(addr) + " that was never written");
            pending_.push_back({cycle + latency_, mem_[addr]});
            if (reads_ == 0) {
                first_read_ = cycle;
                writes_before_first_read_ = writes_;
            }
            last_read_ = cycle;
            writes_at_last_read_ = writes_;
            ++reads_;
        }
    }

    void drive(uint64_t cycle) override {
        if (!pending_.empty() && pending_.front().due == cycle) {
            dut_.sram_rdata_i = pending_.front().data;
            pending_.pop_front();
        } else {
            dut_.sram_rdata_i = static_cast<uint32_t>(rng_());
        }
    }

    // Reads in flight die with the reset; the stored words survive it, as in an SRAM.
    void on_reset() override { pending_.clear(); }

private:
    static constexpr uint64_t kStream = 0x5352414d;  // "SRAM"
    struct Pending {
        uint64_t due;
        uint32_t data;
    };

    void fail(uint64_t cycle, const std::string& what) {
        if (error_.empty()) error_ = "sram: cycle " + std::to_string(cycle) + ": " + what;
    }

    Model& dut_;
    unsigned latency_;
    std::vector<uint32_t> mem_;
    std::vector<bool> written_;
    std::mt19937_64 rng_;
    std::deque<Pending> pending_;
    std::string error_;
    uint64_t reads_ = 0;
    uint64_t writes_ = 0;
    uint64_t first_read_ = 0, last_read_ = 0;
    uint64_t writes_before_first_read_ = 0, writes_at_last_read_ = 0;
};

}  // namespace helios::tb
