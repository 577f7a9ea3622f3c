// SPDX-License-Identifier: Apache-2.0
// The system top's register bus: every register of the map's table, interrupts, the UART, and
// AXI4-Lite corner cases.
#include <gtest/gtest.h>

#include <algorithm>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "Vhelios_top.h"
#include "helios/formats/registers.hpp"
#include "helios/tb/axil_master.hpp"
#include "helios/tb/axis_source.hpp"
#include "helios/tb/gtest_support.hpp"
#include "helios/tb/random.hpp"
#include "helios/tb/sim.hpp"
#include "helios/tb/uart_monitor.hpp"
#include "sram_model.hpp"

namespace hr = helios::formats::regs;
using helios::tb::AxilMaster;
using helios::tb::AxilTraffic;
using helios::tb::kAxiOkay;
using helios::tb::kAxiSlverr;

namespace {

// The build registered in rtl/system/CMakeLists.txt (helios_top's defaults).
constexpr hr::BuildParams kBuild{};  // the default build, Vhelios_top

// The top with its bus master, SRAM, camera and serial line, for register-level tests.
struct Bench {
    explicit Bench(AxilTraffic traffic = {}, uint64_t seed = 1)
        : sim(seed),
          bus(HELIOS_AXIL_SIGNALS(sim.dut(), s_axil), traffic),
          sram(sim.dut(), kBuild.sram_lat, size_t{1} << 20, seed),
          camera(HELIOS_AXIS_SLAVE(sim.dut(), s_axis_cam)),
          uart(&sim.dut().uart_tx_o, hr::kUartDivDefault) {
        sim.add(bus);
        sim.add(sram);
        sim.add(camera);
        sim.add(uart);
        sim.reset();
    }

    // Runs the queued transactions to completion; false on a hang or a protocol error.
    bool drain(uint64_t max_cycles = 200'000) {
        return sim.run_until([&] { return (bus.idle() || !bus.ok()); }, max_cycles) && bus.ok();
    }
    helios::tb::AxilResult read(uint32_t addr) {
        const uint64_t id = bus.read(addr);
        EXPECT_TRUE(drain()) << bus.error();
        return bus.result(id);
    }
    uint8_t write(uint32_t addr, uint32_t v, uint8_t strb = 0xF) {
        const uint64_t id = bus.write(addr, v, strb);
        EXPECT_TRUE(drain()) << bus.error();
        return bus.result(id).resp;
    }
    uint32_t rd(uint32_t addr) {
        const auto r = read(addr);
        EXPECT_EQ(r.resp, kAxiOkay) << "read of " << helios::tb::hex(addr);
        return r.data;
    }

    helios::tb::Sim<Vhelios_top> sim;
    AxilMaster bus;
    helios::tb::SramModel<Vhelios_top> sram;
    helios::tb::AxisSource<SData> camera;
    helios::tb::UartMonitor uart;
};

std::string reg_name(const hr::RegDesc& r) {
    return std::string(r.name);
}

// Bits of a RW register that software may set (SOFT_RESET is a pulse: it reads 0).
uint32_t writable(const hr::RegDesc& r) {
    uint32_t m = hr::implemented_mask(r);
    if (r.offset == hr::kControl) m &= ~static_cast<uint32_t>(hr::ControlSoftReset::put(1));
    return m;
}

TEST(SystemRegisters, EveryRegisterHasItsResetValue) {
    Bench b;
    for (const hr::RegDesc& r : hr::kRegisters) {
        SCOPED_TRACE(reg_name(r));
        const auto res = b.read(r.offset);
        if (!hr::mapped(r, kBuild.colors)) {
            EXPECT_EQ(res.resp, kAxiSlverr);
            continue;
        }
        if (r.access == hr::Access::kRPop) {
            EXPECT_EQ(res.resp, kAxiSlverr) << "an empty FIFO answers SLVERR";
            continue;
        }
        ASSERT_EQ(res.resp, kAxiOkay);
        const uint32_t want = r.access == hr::Access::kWO ? 0u : hr::reset_value(r, kBuild);
        EXPECT_EQ(res.data, want) << helios::tb::hex(res.data) << " != " << helios::tb::hex(want);
    }
}

TEST(SystemRegisters, ReadWriteWidthsReservedBitsAndStrobes) {
    Bench b;
    for (const hr::RegDesc& r : hr::kRegisters) {
        if (!hr::mapped(r, kBuild.colors) || r.access != hr::Access::kRW) continue;
        SCOPED_TRACE(reg_name(r));
        const uint32_t m = writable(r);
        const uint32_t all =
            0xFFFFFFFFu &
            ~static_cast<uint32_t>(r.offset == hr::kControl ? hr::ControlSoftReset::put(1) : 0);
        EXPECT_EQ(b.write(r.offset, all), kAxiOkay);
        EXPECT_EQ(b.rd(r.offset), m) << "reserved bits read 0, implemented bits take the write";
        EXPECT_EQ(b.write(r.offset, 0), kAxiOkay);
        EXPECT_EQ(b.rd(r.offset), 0u);
        // One byte lane at a time: only that byte changes.
        for (unsigned lane = 0; lane < 4; ++lane) {
            EXPECT_EQ(b.write(r.offset, 0xFFFFFFFFu, static_cast<uint8_t>(1u << lane)), kAxiOkay);
            EXPECT_EQ(b.rd(r.offset), m & (0xFFu << (8 * lane))) << "lane " << lane;
            EXPECT_EQ(b.write(r.offset, 0), kAxiOkay);
        }
        EXPECT_EQ(b.write(r.offset, hr::reset_value(r, kBuild)), kAxiOkay);
    }
}

TEST(SystemRegisters, ReadOnlyIgnoresWritesAndUnmappedIsSlverr) {
    Bench b;
    for (const hr::RegDesc& r : hr::kRegisters) {
        if (!hr::mapped(r, kBuild.colors) || r.access != hr::Access::kRO) continue;
        SCOPED_TRACE(reg_name(r));
        const uint32_t before = b.rd(r.offset);
        EXPECT_EQ(b.write(r.offset, ~before), kAxiOkay);
        EXPECT_EQ(b.rd(r.offset), before);
    }
    // Every word of the window the map does not give this build: holes, the colors the build
    // does not have, the end of the window (taken from the map, so a new register is no hole).
    unsigned holes = 0;
    for (uint32_t a = 0; a < (1u << hr::kAddrBits); a += 4) {
        const bool is_reg = std::any_of(
            hr::kRegisters.begin(), hr::kRegisters.end(),
            [&](const hr::RegDesc& r) { return r.offset == a && hr::mapped(r, kBuild.colors); });
        if (is_reg) continue;
        SCOPED_TRACE(helios::tb::hex(a));
        EXPECT_EQ(b.read(a).resp, kAxiSlverr);
        EXPECT_EQ(b.write(a, 0x12345678), kAxiSlverr);
        ++holes;
    }
    EXPECT_GT(holes, 900u);
}

// Every order of the write channels, back-to-back requests, and a master that holds BREADY /
// RREADY low most of the time: nothing is lost, reordered or duplicated, and nothing hangs.
// The bench's master checks the slave's channel rules (VALID held, payload stable) throughout.
TEST(SystemRegisters, AxiLiteCornerCases) {
    const uint64_t seed = helios::tb::seed_from_env(7);
    HELIOS_SCOPED_SEED_ONLY(seed);
    using Order = AxilTraffic::Order;
    for (Order order : {Order::kTogether, Order::kAddressFirst, Order::kDataFirst, Order::kRandom})
        for (unsigned gap : {0u, 3u})
            for (double stall : {0.0, 0.6, 0.95})
                for (bool pipelined : {true, false}) {
                    SCOPED_TRACE(::testing::Message()
                                 << "order " << static_cast<int>(order) << " gap " << gap
                                 << " stall " << stall << " pipelined " << pipelined);
                    Bench b({order, gap, stall, stall, pipelined, seed}, seed);
                    std::mt19937_64 rng(seed);
                    std::vector<uint64_t> ids;
                    std::vector<uint32_t> values;
                    // Writes then reads of the threshold and four color boxes' registers,
                    // queued all at once.
                    const std::vector<uint32_t> regs{hr::kHarrisThreshold, hr::color_h(0),
                                                     hr::color_s(0), hr::color_v(1), hr::kUartDiv};
                    for (uint32_t a : regs) {
                        values.push_back(static_cast<uint32_t>(rng()));
                        ids.push_back(b.bus.write(a, values.back()));
                    }
                    ids.push_back(b.bus.write(0x02C, 1));  // an error among them
                    // AXI orders writes among themselves and reads among themselves, not a
                    // read after a write: the reads go once the writes are answered.
                    ASSERT_TRUE(b.drain(500'000)) << b.bus.error();
                    std::vector<uint64_t> rids;
                    for (uint32_t a : regs) rids.push_back(b.bus.read(a));
                    rids.push_back(b.bus.read(0x02C));
                    ASSERT_TRUE(b.drain(500'000)) << b.bus.error();
                    for (size_t i = 0; i < regs.size(); ++i) {
                        EXPECT_EQ(b.bus.result(ids[i]).resp, kAxiOkay);
                        const hr::RegDesc* d = nullptr;
                        for (const auto& r : hr::kRegisters)
                            if (r.offset == regs[i]) d = &r;
                        ASSERT_NE(d, nullptr);
                        EXPECT_EQ(b.bus.result(rids[i]).data, values[i] & writable(*d));
                    }
                    EXPECT_EQ(b.bus.result(ids.back()).resp, kAxiSlverr);
                    EXPECT_EQ(b.bus.result(rids.back()).resp, kAxiSlverr);
                }
}

TEST(SystemRegisters, HeldResponsesDoNotDeadlock) {
    // BREADY and RREADY low for 500 cycles: the slave keeps its responses, takes at most one
    // more request per channel, and finishes everything once the master listens again.
    Bench b({AxilTraffic::Order::kTogether, 0, 1.0, 1.0, true, 3});
    const uint64_t w1 = b.bus.write(hr::kHarrisThreshold, 5);
    const uint64_t w2 = b.bus.write(hr::kHarrisThreshold, 6);
    const uint64_t r1 = b.bus.read(hr::kId);
    const uint64_t r2 = b.bus.read(hr::kHarrisThreshold);
    for (int i = 0; i < 500; ++i) b.sim.tick();
    EXPECT_FALSE(b.bus.done(w1));
    EXPECT_FALSE(b.bus.done(r1));
    EXPECT_TRUE(b.sim.dut().s_axil_bvalid);
    EXPECT_TRUE(b.sim.dut().s_axil_rvalid);
    EXPECT_FALSE(b.sim.dut().s_axil_arready) << "one read response is held: no second read";
    ASSERT_TRUE(b.bus.ok()) << b.bus.error();
    b.bus.set_traffic({AxilTraffic::Order::kTogether, 0, 0.0, 0.0, true, 3});
    ASSERT_TRUE(b.drain()) << b.bus.error();
    EXPECT_EQ(b.bus.result(w1).resp, kAxiOkay);
    EXPECT_EQ(b.bus.result(w2).resp, kAxiOkay);
    EXPECT_EQ(b.bus.result(r1).data, hr::kIdValue);
    EXPECT_EQ(b.bus.result(r2).data, 6u) << "the read after both writes sees the second";
    EXPECT_LT(b.bus.result(w1).finished, b.bus.result(w2).finished);
}

TEST(SystemInterrupts, RaiseMaskAndClear) {
    Bench b;
    // A 16x8 frame: FRAME_DONE when its last pixel is taken, FEATURES_DONE when Harris is done.
    EXPECT_EQ(b.write(hr::kFrameWidth, 16), kAxiOkay);
    EXPECT_EQ(b.write(hr::kFrameHeight, 8), kAxiOkay);
    EXPECT_EQ(b.rd(hr::kIrqStatus), 0u);
    std::vector<uint64_t> px(16 * 8, 0x1234);
    b.camera.push_frame(px, 16, 8);
    ASSERT_TRUE(b.sim.run_until([&] { return b.camera.idle(); }, 10'000));
    for (int i = 0; i < 2'000; ++i) b.sim.tick();  // Harris's flush and the color path's end
    const uint32_t st = b.rd(hr::kIrqStatus);
    EXPECT_TRUE(hr::IrqFrameDone::get(st));
    EXPECT_TRUE(hr::IrqFeaturesDone::get(st));
    EXPECT_TRUE(hr::IrqStreaksReady::get(st));
    EXPECT_FALSE(b.sim.dut().irq_o) << "no cause is enabled";
    EXPECT_EQ(b.write(hr::kIrqEnable, static_cast<uint32_t>(hr::IrqFrameDone::put(1))), kAxiOkay);
    b.sim.tick();
    EXPECT_TRUE(b.sim.dut().irq_o);
    EXPECT_EQ(b.write(hr::kIrqStatus, static_cast<uint32_t>(hr::IrqFrameDone::put(1))), kAxiOkay);
    b.sim.tick();
    EXPECT_FALSE(b.sim.dut().irq_o);
    EXPECT_EQ(b.rd(hr::kIrqStatus), st & ~static_cast<uint32_t>(hr::IrqFrameDone::put(1)))
        << "W1C clears only the bits written";
    EXPECT_EQ(b.rd(hr::kCntFrames), 1u);
    EXPECT_EQ(b.write(hr::kCntClear, 1), kAxiOkay);
    EXPECT_EQ(b.rd(hr::kCntFrames), 0u);
}

// docs/system.md, "Interrupts": a clear in the cycle of a new event leaves it set, for IRQ_STATUS
// against its W1C write and for ERR_TOP against ERR_CLEAR.TOP. Which edge a bus write's clear
// lands on depends on the bus, so instead of computing it the clear's write is started at every
// cycle of a window around the event, one fresh bench per offset. A clear before the event
// leaves it set, one after it clears it, and in between lies the one offset whose clear lands
// with the event: under the rule the event's interrupt is raised on every offset, under the
// other rule that offset alone loses it (and the window shows both outcomes, so it spans it).
struct ClearSweep {
    int offsets = 0;        // offsets tried
    int raised = 0;         // offsets on which irq_o rose at some cycle
    int kept = 0;           // offsets after which the cause (or error) still reads set
    std::vector<int> lost;  // offsets on which irq_o never rose
};

// `event(b)` starts the event on a configured bench; `clear` is the write that clears it,
// started `offset` cycles later; `cause` the IRQ_STATUS bit whose raise is watched, and `left`
// reads what is still set after the run.
template <class Event, class Left>
ClearSweep sweep_clear(Event event, uint32_t clear_addr, uint32_t clear_data, uint32_t cause,
                       Left left, int window) {
    ClearSweep r;
    for (int offset = 0; offset < window; ++offset) {
        Bench b;
        EXPECT_EQ(b.write(hr::kFrameWidth, 16), kAxiOkay);
        EXPECT_EQ(b.write(hr::kFrameHeight, 8), kAxiOkay);
        EXPECT_EQ(b.write(hr::kControl, 0), kAxiOkay) << "no core takes the frame";
        EXPECT_EQ(b.write(hr::kIrqEnable, cause), kAxiOkay);
        event(b);
        bool rose = false;
        for (int i = 0; i < offset; ++i) {
            b.sim.tick();
            rose = rose || b.sim.dut().irq_o;
        }
        b.bus.write(clear_addr, clear_data);
        for (int i = 0; i < 400; ++i) {
            b.sim.tick();
            rose = rose || b.sim.dut().irq_o;
        }
        EXPECT_TRUE(b.camera.idle() && b.bus.idle() && b.bus.ok()) << b.bus.error();
        ++r.offsets;
        if (rose)
            ++r.raised;
        else
            r.lost.push_back(offset);
        if (left(b)) ++r.kept;
    }
    return r;
}

// A 16x8 frame from the camera; `bad_last` puts an extra tlast on pixel (5, 2) (EOL_EARLY, a
// single error beat: the frame's geometry comes from FRAME_WIDTH, never from tlast).
void push_camera_frame(Bench& b, bool bad_last) {
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x)
            b.camera.push({0x1234, x == 15 || (bad_last && x == 5 && y == 2), x == 0 && y == 0});
}

TEST(SystemInterrupts, W1cInTheCycleOfANewEventLeavesItSet) {
    const uint32_t done = static_cast<uint32_t>(hr::IrqFrameDone::put(1));
    const ClearSweep r =
        sweep_clear([](Bench& b) { push_camera_frame(b, false); }, hr::kIrqStatus, done, done,
                    [&](Bench& b) { return (b.rd(hr::kIrqStatus) & done) != 0; }, 200);
    EXPECT_EQ(r.raised, r.offsets) << "FRAME_DONE lost to a W1C at offset " << r.lost.front();
    EXPECT_GT(r.kept, 0) << "no W1C came before the frame's end: widen the window";
    EXPECT_LT(r.kept, r.offsets) << "no W1C came after the frame's end: widen the window";
}

TEST(SystemRegisters, ErrClearInTheCycleOfANewErrorLeavesErrTopSet) {
    const ClearSweep r = sweep_clear(
        [](Bench& b) { push_camera_frame(b, true); }, hr::kErrClear,
        static_cast<uint32_t>(hr::ErrClearTop::put(1)), static_cast<uint32_t>(hr::IrqError::put(1)),
        [](Bench& b) {
            EXPECT_EQ(b.rd(hr::kErrHarris) | b.rd(hr::kErrTm) | b.rd(hr::kErrStreak) |
                          b.rd(hr::kErrPq) | b.rd(hr::kErrCam),
                      0u)
                << "only the top sees the frame, so ERROR comes from ERR_TOP alone";
            return b.rd(hr::kErrTop) != 0;
        },
        200);
    EXPECT_EQ(r.raised, r.offsets)
        << "the camera error lost to ERR_CLEAR at offset " << r.lost.front();
    EXPECT_GT(r.kept, 0) << "no clear came before the error: widen the window";
    EXPECT_LT(r.kept, r.offsets) << "no clear came after the error: widen the window";
}

TEST(SystemUart, BytesReachTheLine) {
    Bench b;
    EXPECT_EQ(b.write(hr::kUartDiv, 16), kAxiOkay);
    b.uart.set_div(16);
    const std::vector<uint8_t> msg{0xA5, 0x5A, 0x00, 0xFF, 0x13, 0x37};
    for (uint8_t c : msg) EXPECT_EQ(b.write(hr::kUartTx, c), kAxiOkay);
    EXPECT_TRUE(hr::UartBusy::get(b.rd(hr::kUartStatus)));
    ASSERT_TRUE(b.sim.run_until([&] { return b.uart.bytes().size() == msg.size(); }, 10'000));
    EXPECT_EQ(b.uart.bytes(), msg);
    EXPECT_EQ(b.uart.framing_errors(), 0u);
    // 10 bits of 16 cycles each per byte, back to back.
    for (int i = 0; i < 100; ++i) b.sim.tick();
    EXPECT_FALSE(hr::UartBusy::get(b.rd(hr::kUartStatus)));
}

}  // namespace
