// SPDX-License-Identifier: Apache-2.0
// AXI4-Lite master agent: queued reads and writes with chosen channel orders and stalls, and the
// slave's protocol checked.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include "helios/tb/agent.hpp"
#include "helios/tb/format.hpp"
#include "helios/tb/random.hpp"
#include "verilated.h"

namespace helios::tb {

// Pointers to the slave's ports (Verilator types: CData up to 8 bits, SData up to 16, IData 32).
struct AxilSignals {
    SData* awaddr;
    CData* awprot;
    CData* awvalid;
    CData* awready;
    IData* wdata;
    CData* wstrb;
    CData* wvalid;
    CData* wready;
    CData* bresp;
    CData* bvalid;
    CData* bready;
    SData* araddr;
    CData* arprot;
    CData* arvalid;
    CData* arready;
    IData* rdata;
    CData* rresp;
    CData* rvalid;
    CData* rready;
};

#define HELIOS_AXIL_SIGNALS(dut, p)                                                      \
    ::helios::tb::AxilSignals {                                                          \
        &(dut).p##_awaddr, &(dut).p##_awprot, &(dut).p##_awvalid, &(dut).p##_awready,    \
            &(dut).p##_wdata, &(dut).p##_wstrb, &(dut).p##_wvalid, &(dut).p##_wready,    \
            &(dut).p##_bresp, &(dut).p##_bvalid, &(dut).p##_bready, &(dut).p##_araddr,   \
            &(dut).p##_arprot, &(dut).p##_arvalid, &(dut).p##_arready, &(dut).p##_rdata, \
            &(dut).p##_rresp, &(dut).p##_rvalid, &(dut).p##_rready                       \
    }

inline constexpr uint8_t kAxiOkay = 0;
inline constexpr uint8_t kAxiSlverr = 2;

// How the master presents a write's two halves, and how it takes responses.
struct AxilTraffic {
    enum class Order { kTogether, kAddressFirst, kDataFirst, kRandom };
    Order order = Order::kTogether;
    unsigned gap = 0;           // cycles between the first half and the second (not kTogether)
    double bready_stall = 0.0;  // chance per cycle that BREADY is low
    double rready_stall = 0.0;  // chance per cycle that RREADY is low
    bool pipelined = true;      // present the next request before the previous response
    uint64_t seed = 1;
};

struct AxilResult {
    bool done = false;
    uint32_t data = 0;  // reads
    uint8_t resp = 0;
    uint64_t issued = 0;    // cycle the request was queued
    uint64_t finished = 0;  // cycle of its response handshake
};

class AxilMaster : public Agent {
public:
    explicit AxilMaster(AxilSignals sig, AxilTraffic traffic = {})
        : sig_(sig), traffic_(traffic), rng_(make_rng(traffic.seed, kStream)) {
        idle_bus();
    }

    // Queue a transaction; the id names its result.
    uint64_t write(uint32_t addr, uint32_t data, uint8_t strb = 0xF) {
        const uint64_t id = next_id_++;
        Write w{id, addr, data, strb, false, false, 0};
        w.first_addr = choose_address_first();
        writes_.push_back(w);
        results_[id].issued = cycle_;
        return id;
    }
    uint64_t read(uint32_t addr) {
        const uint64_t id = next_id_++;
        reads_.push_back({id, addr});
        results_[id].issued = cycle_;
        return id;
    }

    // Changes take effect from the next cycle (e.g. a master that starts listening again).
    void set_traffic(const AxilTraffic& t) { traffic_ = t; }

    bool done(uint64_t id) const { return results_.at(id).done; }
    const AxilResult& result(uint64_t id) const { return results_.at(id); }
    void forget(uint64_t id) { results_.erase(id); }
    bool idle() const {
        return writes_.empty() && reads_.empty() && b_wait_.empty() && r_wait_.empty();
    }

    // The first protocol violation of the slave, if any.
    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }

    void sample(uint64_t cycle) override {
        cycle_ = cycle;
        // Response channels first: a response is checked against what it answers.
        check_stable(*sig_.bvalid, b_pending_, b_held_, {*sig_.bresp, 0}, "B");
        check_stable(*sig_.rvalid, r_pending_, r_held_, {*sig_.rresp, *sig_.rdata}, "R");
        if (*sig_.bvalid && *sig_.bready) {
            if (b_wait_.empty()) {
                fail("BVALID with no write outstanding");
            } else {
                AxilResult& r = results_[b_wait_.front()];
                r.done = true;
                r.resp = *sig_.bresp;
                r.finished = cycle;
                b_wait_.pop_front();
            }
        }
        if (*sig_.rvalid && *sig_.rready) {
            if (r_wait_.empty()) {
                fail("RVALID with no read outstanding");
            } else {
                AxilResult& r = results_[r_wait_.front()];
                r.done = true;
                r.resp = *sig_.rresp;
                r.data = *sig_.rdata;
                r.finished = cycle;
                r_wait_.pop_front();
            }
        }
        // Request channels.
        if (!writes_.empty()) {
            Write& w = writes_.front();
            if (*sig_.awvalid && *sig_.awready) {
                w.aw_done = true;
                w.since_first = 0;
            }
            if (*sig_.wvalid && *sig_.wready) {
                w.w_done = true;
                w.since_first = 0;
            }
            if (w.aw_done && w.w_done) {
                b_wait_.push_back(w.id);
                writes_.pop_front();
            } else if (w.aw_done || w.w_done) {
                ++w.since_first;
            }
        }
        if (!reads_.empty() && *sig_.arvalid && *sig_.arready) {
            r_wait_.push_back(reads_.front().id);
            reads_.pop_front();
        }
    }

    void drive(uint64_t /*cycle*/) override {
        idle_bus();
        if (!writes_.empty() && (traffic_.pipelined || b_wait_.empty())) {
            const Write& w = writes_.front();
            const bool second_ok = (w.aw_done || w.w_done) && w.since_first >= traffic_.gap;
            const bool aw_now = !w.aw_done && (together() || w.first_addr || second_ok);
            const bool w_now = !w.w_done && (together() || !w.first_addr || second_ok);
            if (aw_now) {
                *sig_.awvalid = 1;
                *sig_.awaddr = static_cast<SData>(w.addr);
            }
            if (w_now) {
                *sig_.wvalid = 1;
                *sig_.wdata = w.data;
                *sig_.wstrb = w.strb;
            }
        }
        if (!reads_.empty() && (traffic_.pipelined || r_wait_.empty())) {
            *sig_.arvalid = 1;
            *sig_.araddr = static_cast<SData>(reads_.front().addr);
        }
        *sig_.bready = chance(traffic_.bready_stall) ? 0 : 1;
        *sig_.rready = chance(traffic_.rready_stall) ? 0 : 1;
    }

    void on_reset() override {
        idle_bus();
        b_pending_ = r_pending_ = false;
    }

private:
    static constexpr uint64_t kStream = 0x4158494c;  // "AXIL"
    struct Write {
        uint64_t id;
        uint32_t addr;
        uint32_t data;
        uint8_t strb;
        bool aw_done;
        bool w_done;
        unsigned since_first;
        bool first_addr = true;
    };
    struct Read {
        uint64_t id;
        uint32_t addr;
    };
    struct Held {
        uint32_t resp;
        uint32_t data;
        bool operator==(const Held&) const = default;
    };

    bool together() const { return traffic_.order == AxilTraffic::Order::kTogether; }
    bool choose_address_first() {
        switch (traffic_.order) {
            case AxilTraffic::Order::kDataFirst:
                return false;
            case AxilTraffic::Order::kRandom:
                return (rng_() & 1) != 0;
            default:
                return true;
        }
    }
    bool chance(double p) {
        return p > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p;
    }

    void idle_bus() {
        *sig_.awvalid = 0;
        *sig_.awaddr = 0;
        *sig_.awprot = 0;
        *sig_.wvalid = 0;
        *sig_.wdata = 0;
        *sig_.wstrb = 0;
        *sig_.arvalid = 0;
        *sig_.araddr = 0;
        *sig_.arprot = 0;
    }

    // AXI: once VALID is high it stays high, with its payload unchanged, until READY.
    void check_stable(bool valid, bool& pending, Held& held, Held now, const char* ch) {
        if (pending && (!valid || !(now == held)))
            fail(std::string(ch) + (valid ? " payload changed" : "VALID dropped") +
                 " before its handshake");
        const bool ready = ch[0] == 'B' ? *sig_.bready : *sig_.rready;
        pending = valid && !ready;
        held = now;
    }

    void fail(const std::string& what) {
        if (error_.empty())
            error_ = "axil: AXI4-Lite rule broken at cycle " + std::to_string(cycle_) + ": " + what;
    }

    AxilSignals sig_;
    AxilTraffic traffic_;
    std::mt19937_64 rng_;
    std::deque<Write> writes_;
    std::deque<Read> reads_;
    std::deque<uint64_t> b_wait_;
    std::deque<uint64_t> r_wait_;
    std::map<uint64_t, AxilResult> results_;
    uint64_t next_id_ = 1;
    uint64_t cycle_ = 0;
    bool b_pending_ = false;
    bool r_pending_ = false;
    Held b_held_{};
    Held r_held_{};
    std::string error_;
};

}  // namespace helios::tb
