// SPDX-License-Identifier: Apache-2.0
// The RTL back end: helios_top verilated, its camera, SRAM, register bus and serial line modelled.
#include "helios/tb/system/rtl_device.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include "Vhelios_top.h"
#include "helios/formats/pq.hpp"
#include "helios/formats/registers.hpp"
#include "helios/formats/sram.hpp"
#include "helios/tb/axil_master.hpp"
#include "helios/tb/axis_source.hpp"
#include "helios/tb/sim.hpp"
#include "helios/tb/uart_monitor.hpp"
#include "sram_model.hpp"

namespace helios::tb::system {

namespace hr = formats::regs;
using sw::system::HardwareFrame;
using sw::system::Settings;

struct RtlDevice::Impl {
    explicit Impl(const RtlDeviceOptions& o)
        : opt(o),
          sim(o.seed),
          camera(HELIOS_AXIS_SLAVE(sim.dut(), s_axis_cam), o.camera),
          sram(sim.dut(), 3, size_t{1} << formats::sram::kAddrBits, o.seed),
          bus(HELIOS_AXIL_SIGNALS(sim.dut(), s_axil)),
          uart(&sim.dut().uart_tx_o, hr::kUartDivDefault) {
        sim.add(camera);
        sim.add(sram);
        sim.add(bus);
        sim.add(uart);
        sim.reset();
    }

    // Runs until `id` has its response; a bus error or a hang throws.
    const AxilResult& wait(uint64_t id, uint32_t addr, const char* what) {
        if (!sim.run_until([&] { return bus.done(id) || !bus.ok(); }, 100'000))
            throw std::runtime_error(std::string("rtl device: no response to the ") + what +
                                     " of register " + hex(addr));
        if (!bus.ok()) throw std::runtime_error("rtl device: " + bus.error());
        const AxilResult& r = bus.result(id);
        if (r.resp != kAxiOkay)
            throw std::runtime_error(std::string("rtl device: SLVERR on the ") + what +
                                     " of register " + hex(addr));
        return r;
    }

    uint32_t read(uint32_t addr) {
        const uint64_t id = bus.read(addr);
        const uint32_t v = wait(id, addr, "read").data;
        bus.forget(id);
        ++reads;
        return v;
    }
    void write(uint32_t addr, uint32_t value) {
        const uint64_t id = bus.write(addr, value);
        wait(id, addr, "write");
        bus.forget(id);
    }

    RtlDeviceOptions opt;
    Sim<Vhelios_top> sim;
    AxisSource<SData> camera;
    SramModel<Vhelios_top> sram;
    AxilMaster bus;
    UartMonitor uart;
    std::optional<Settings> written;  // what the registers hold
    uint64_t frames = 0;              // process() calls
    uint64_t hw_frames = 0;           // frames since the hardware's last (soft) reset
    // The sizes of the hardware's last two frames, older first (the matcher's image pair).
    std::array<std::pair<int, int>, 2> sizes{};
    uint64_t reads = 0;
};

RtlDevice::RtlDevice(RtlDeviceOptions options) : impl_(std::make_unique<Impl>(options)) {
    // Every cause interrupts; software reads IRQ_STATUS to see which.
    impl_->write(hr::kIrqEnable, 0x3F);
}

RtlDevice::~RtlDevice() = default;

uint64_t RtlDevice::cycle() const {
    return impl_->sim.cycle();
}
uint32_t RtlDevice::read_reg(uint32_t addr) {
    return impl_->read(addr);
}
void RtlDevice::write_reg(uint32_t addr, uint32_t value) {
    impl_->write(addr, value);
}

void RtlDevice::configure(const Settings& s) {
    sw::system::validate(s);
    Impl& d = *impl_;
    const auto put = [&](uint32_t addr, uint32_t value, auto member) {
        if (!d.written || (*d.written).*member != s.*member) d.write(addr, value);
    };
    put(hr::kFrameWidth, static_cast<uint32_t>(s.width), &Settings::width);
    put(hr::kFrameHeight, static_cast<uint32_t>(s.height), &Settings::height);
    put(hr::kHarrisThreshold, s.harris_threshold, &Settings::harris_threshold);
    put(hr::kHarrisNms, s.harris_nms ? 1u : 0u, &Settings::harris_nms);
    put(hr::kPqMinDist, s.pq_min_dist, &Settings::pq_min_dist);
    put(hr::kTmSearchDx,
        static_cast<uint32_t>(hr::TmSearchDx::put(static_cast<uint32_t>(s.search_dx))),
        &Settings::search_dx);
    put(hr::kTmSearchDy,
        static_cast<uint32_t>(hr::TmSearchDy::put(static_cast<uint32_t>(s.search_dy))),
        &Settings::search_dy);
    put(hr::kTmPredA, static_cast<uint32_t>(hr::TmPred::put(static_cast<uint32_t>(s.pred_a))),
        &Settings::pred_a);
    put(hr::kTmPredB, static_cast<uint32_t>(hr::TmPred::put(static_cast<uint32_t>(s.pred_b))),
        &Settings::pred_b);
    const bool tm = s.features == sw::system::FeatureSource::kTemplateMatch;
    const uint32_t control = static_cast<uint32_t>(
        hr::ControlHarrisEn::put(1) | hr::ControlTmEn::put(tm ? 1 : 0) |
        hr::ControlPqEn::put(tm ? 0 : 1) | hr::ControlColorEn::put(s.color_enable ? 1 : 0) |
        hr::ControlMode::put(hr::kModeBoth));
    if (!d.written || d.written->features != s.features ||
        d.written->color_enable != s.color_enable)
        d.write(hr::kControl, control);
    for (unsigned c = 0; c < s.colors.size(); ++c) {
        const sw::system::HsvBox& b = s.colors[c];
        if (d.written && d.written->colors[c] == b) continue;
        d.write(hr::color_h(c),
                static_cast<uint32_t>(hr::ColorLo::put(b.h_lo) | hr::ColorHi::put(b.h_hi) |
                                      hr::ColorEn::put(b.enable ? 1 : 0)));
        d.write(hr::color_s(c),
                static_cast<uint32_t>(hr::ColorLo::put(b.s_lo) | hr::ColorHi::put(b.s_hi)));
        d.write(hr::color_v(c),
                static_cast<uint32_t>(hr::ColorLo::put(b.v_lo) | hr::ColorHi::put(b.v_hi)));
    }
    d.written = s;
}

HardwareFrame RtlDevice::process(std::span<const uint16_t> rgb565) {
    Impl& d = *impl_;
    if (!d.written) configure(Settings{});
    const Settings& s = *d.written;
    if (rgb565.size() != static_cast<size_t>(s.width) * static_cast<size_t>(s.height))
        throw std::invalid_argument("rtl device: frame of " + std::to_string(rgb565.size()) +
                                    " pixels for a " + std::to_string(s.width) + "x" +
                                    std::to_string(s.height) + " setting");
    const uint64_t k = d.frames++;
    const uint64_t hk = d.hw_frames++;
    d.sizes = {d.sizes[1], {s.width, s.height}};
    if (!d.opt.trace_path.empty() && k == d.opt.trace_first)
        d.sim.open_trace(d.opt.trace_path, d.sim.cycle());

    const bool tm = s.features == sw::system::FeatureSource::kTemplateMatch;
    // The matcher sees every frame (docs/system.md): list n matches frame n-1 into frame n.
    bool want_pairs = tm && hk > 0;
    bool want_list = !tm;
    bool want_streaks = s.color_enable;
    bool want_features = true;
    bool want_frame = true;

    HardwareFrame out;
    out.index = k;
    d.reads = 0;
    std::vector<RtlEvent> events;
    const size_t starts_before = d.camera.user_cycles().size();
    d.camera.push_frame(std::vector<uint64_t>(rgb565.begin(), rgb565.end()), s.width, s.height);
    const uint64_t deadline = d.sim.cycle() + d.opt.watchdog;

    while (want_pairs || want_list || want_streaks || want_features || want_frame) {
        auto& dut = d.sim.dut();
        if (!dut.irq_o && !d.sim.run_until([&] { return d.sim.dut().irq_o != 0; },
                                           deadline > d.sim.cycle() ? deadline - d.sim.cycle() : 0))
            throw std::runtime_error("rtl device: frame " + std::to_string(k) +
                                     " not finished within " + std::to_string(d.opt.watchdog) +
                                     " cycles");
        const uint64_t irq_cycle = d.sim.cycle();
        const uint32_t cause = d.read(hr::kIrqStatus);
        d.write(hr::kIrqStatus, cause);
        for (const auto& [bit, name] : {std::pair{hr::IrqFrameDone::lsb, "FRAME_DONE"},
                                        std::pair{hr::IrqFeaturesDone::lsb, "FEATURES_DONE"},
                                        std::pair{hr::IrqPairsDone::lsb, "PAIRS_DONE"},
                                        std::pair{hr::IrqListReady::lsb, "LIST_READY"},
                                        std::pair{hr::IrqStreaksReady::lsb, "STREAKS_READY"},
                                        std::pair{hr::IrqError::lsb, "ERROR"}})
            if ((cause >> bit) & 1u) events.push_back({irq_cycle, std::string("irq ") + name});
        if (hr::IrqFrameDone::get(cause)) want_frame = false;
        if (hr::IrqFeaturesDone::get(cause)) {
            out.features = d.read(hr::kHarrisFeatures);
            want_features = false;
        }
        // A list of an earlier frame (one the priority queue served) is not this frame's.
        if (hr::IrqPairsDone::get(cause) && want_pairs && d.read(hr::kPairsFrame) == hk) {
            sw::system::PairList list;
            const uint32_t count = d.read(hr::kPairsCount);
            list.dropped = d.read(hr::kPairsDropped);
            const uint32_t base = d.read(hr::kPairsAddr);
            const uint32_t kept = std::min(count, formats::sram::kPairsPerBank);
            // Software reads the pairs from SRAM through its own memory port.
            for (uint32_t i = 0; i < kept; ++i) {
                std::array<uint32_t, formats::sram::kPairWords> w{};
                for (uint32_t j = 0; j < w.size(); ++j)
                    w[j] = d.sram.word(base + i * formats::sram::kPairWords + j);
                list.pairs.push_back(formats::sram::unpack_pair(w));
            }
            out.pairs = std::move(list);
            want_pairs = false;
        }
        if (hr::IrqListReady::get(cause)) {
            std::vector<formats::Feature> entries;
            for (;;) {
                const uint32_t w = d.read(hr::kListData);
                if (formats::pq::kHarrisLayout.is_marker(w)) break;
                entries.push_back(formats::pq::kHarrisLayout.unpack(w));
            }
            out.list = std::move(entries);
            want_list = false;
        }
        if (hr::IrqStreaksReady::get(cause)) {
            while (hr::StreakLevelEnds::get(d.read(hr::kStreakLevel)) > 0) {
                sw::color::StreakFrame f;
                const uint32_t end = d.read(hr::kStreakEnd);
                f.count = static_cast<uint32_t>(hr::StreakEndCount::get(end));
                f.dropped = hr::StreakEndDropped::get(end) != 0;
                const uint32_t words = d.read(hr::kStreakEndWords);
                for (uint32_t i = 0; i < words; ++i)
                    f.streaks.push_back(formats::color::unpack_streak(d.read(hr::kStreakData)));
                out.streaks = std::move(f);
            }
            want_streaks = false;
        }
    }

    out.status.harris_frame_err = static_cast<uint8_t>(d.read(hr::kErrHarris));
    out.status.tm_frame_err = static_cast<uint8_t>(hr::ErrFrame::get(d.read(hr::kErrTm)));
    out.status.streak_frame_err = static_cast<uint8_t>(d.read(hr::kErrStreak));
    out.status.tm_overflow = d.read(hr::kCntTmOverflow);
    out.status.streak_dropped = d.read(hr::kCntStreakDropped);

    const uint64_t start = d.camera.user_cycles().at(starts_before);
    stats_.cycles = d.sim.cycle() - start;
    stats_.camera_cycles = d.camera.last_cycle() - start + 1;
    stats_.register_reads = d.reads;
    events.push_back({d.camera.last_cycle(), "last pixel"});
    for (RtlEvent& e : events) e.cycle -= start;
    std::sort(events.begin(), events.end(),
              [](const RtlEvent& a, const RtlEvent& b) { return a.cycle < b.cycle; });
    stats_.events = std::move(events);
    out.cycles = stats_.cycles;
    if (!d.opt.trace_path.empty() && k == d.opt.trace_last) d.sim.close_trace();
    if (!d.sram.ok()) throw std::runtime_error("rtl device: " + d.sram.error());
    return out;
}

std::array<sw::system::GrayImage, 2> RtlDevice::matcher_images() {
    Impl& d = *impl_;
    std::array<sw::system::GrayImage, 2> out;
    if (d.hw_frames < 2) return out;
    namespace fs = formats::sram;
    for (std::size_t i = 0; i < 2; ++i) {
        // Image n of the hardware is in slot n mod 2^kRingSlotsLog2, word {slot, y, x / 4},
        // pixel x in byte x mod 4 (docs/tm.md section 4).
        const uint64_t n = d.hw_frames - 2 + i;
        const uint32_t base =
            static_cast<uint32_t>(n % (uint64_t{1} << fs::kRingSlotsLog2)) * fs::kSlotWords;
        const auto [w, h] = d.sizes[i];
        out[i].width = w;
        out[i].height = h;
        out[i].pixels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const uint32_t word = d.sram.word(base + static_cast<uint32_t>(y) * fs::kRowWords +
                                                  static_cast<uint32_t>(x) / 4u);
                out[i].pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                              static_cast<std::size_t>(x)] =
                    static_cast<uint8_t>(word >> (8 * (x % 4)));
            }
    }
    return out;
}

void RtlDevice::abort_frame(std::span<const uint16_t> rgb565, size_t pixels) {
    Impl& d = *impl_;
    if (!d.written) configure(Settings{});
    const Settings& s = *d.written;
    if (rgb565.size() != static_cast<size_t>(s.width) * static_cast<size_t>(s.height) ||
        pixels == 0 || pixels >= rgb565.size())
        throw std::invalid_argument("rtl device: abort_frame needs a part of a whole frame");
    for (size_t i = 0; i < pixels; ++i)
        d.camera.push(Beat{rgb565[i], (i + 1) % static_cast<size_t>(s.width) == 0, i == 0});
    if (!d.sim.run_until([&] { return d.camera.idle(); }, d.opt.watchdog))
        throw std::runtime_error("rtl device: the cut frame's pixels were not taken");
    d.write(hr::kControl,
            d.read(hr::kControl) | static_cast<uint32_t>(hr::ControlSoftReset::put(1)));
    for (int i = 0; i < 16; ++i) d.sim.tick();
    d.write(hr::kErrClear, 0xF);
    d.write(hr::kIrqStatus, 0x3F);
    d.write(hr::kCntClear, 1);
    d.hw_frames = 0;
    ++d.frames;
}

void RtlDevice::send_link(std::span<const uint8_t> bytes) {
    Impl& d = *impl_;
    for (uint8_t b : bytes) {
        // The queue holds 32 bytes; wait for room rather than lose a byte, as firmware would.
        for (int guard = 0; hr::UartFull::get(d.read(hr::kUartStatus)); ++guard) {
            if (guard > 10'000) throw std::runtime_error("rtl device: the UART never drained");
            for (int i = 0; i < 1000; ++i) d.sim.tick();
        }
        d.write(hr::kUartTx, b);
    }
}

std::vector<uint8_t> RtlDevice::received_link() {
    // What the harness's receiver has decoded off the line so far; the rest is on its way.
    Impl& d = *impl_;
    if (d.uart.framing_errors() > 0) throw std::runtime_error("rtl device: UART framing error");
    return d.uart.take();
}

}  // namespace helios::tb::system
