// SPDX-License-Identifier: Apache-2.0
// The RTL back end: helios_top verilated, its camera, SRAM, register bus and serial line modelled.
#include "helios/tb/system/rtl_device.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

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
          bus(HELIOS_AXIL_SIGNALS(sim.dut(), s_axil), o.bus),
          uart(&sim.dut().uart_tx_o, hr::kUartDivDefault),
          sensor(HELIOS_SENSOR_PINS(sim.dut(), cam_), o.sensor_clock) {
        o.sensor_timing.check();
        sim.add(camera);
        sim.add(sensor);
        sim.add(sram);
        sim.add(bus);
        sim.add(uart);
        if (o.sram_junk) sram.power_up_junk();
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

    // The pair list PAIRS_* announce, read from SRAM through software's own memory port.
    sw::system::PairList read_pairs() {
        sw::system::PairList list;
        const uint32_t count = read(hr::kPairsCount);
        list.dropped = read(hr::kPairsDropped);
        const uint32_t base = read(hr::kPairsAddr);
        const uint32_t kept = std::min(count, formats::sram::kPairsPerBank);
        for (uint32_t i = 0; i < kept; ++i) {
            std::array<uint32_t, formats::sram::kPairWords> w{};
            for (uint32_t j = 0; j < w.size(); ++j)
                w[j] = sram.word(base + i * formats::sram::kPairWords + j);
            list.pairs.push_back(formats::sram::unpack_pair(w));
        }
        return list;
    }
    // The oldest whole list in LIST_DATA (lists go in whole or not at all).
    std::vector<formats::Feature> read_list() {
        std::vector<formats::Feature> entries;
        for (;;) {
            const uint32_t w = read(hr::kListData);
            if (formats::pq::kHarrisLayout.is_marker(w)) return entries;
            entries.push_back(formats::pq::kHarrisLayout.unpack(w));
        }
    }
    // The oldest frame end in STREAK_END and the records queued ahead of any later frame's.
    sw::color::StreakFrame read_streak_frame() {
        sw::color::StreakFrame f;
        const uint32_t end = read(hr::kStreakEnd);
        f.count = static_cast<uint32_t>(hr::StreakEndCount::get(end));
        f.dropped = hr::StreakEndDropped::get(end) != 0;
        const uint32_t words = read(hr::kStreakEndWords);
        for (uint32_t i = 0; i < words; ++i)
            f.streaks.push_back(formats::color::unpack_streak(read(hr::kStreakData)));
        return f;
    }

    RtlDeviceOptions opt;
    Sim<Vhelios_top> sim;
    AxisSource<SData> camera;
    SramModel<Vhelios_top> sram;
    AxilMaster bus;
    UartMonitor uart;
    SensorDriver<Vhelios_top> sensor;
    std::optional<Settings> written;
    bool sensor_source = false;  // CAM_CONTROL.SOURCE as written
    // After a (soft) reset the sensor interface waits for FRAME_VALID low before a frame.
    bool sensor_needs_blanking = true;  // what the registers hold
    uint64_t frames = 0;                // process() calls
    uint64_t hw_frames = 0;             // frames since the hardware's last (soft) reset
    // The sizes of the hardware's last two frames, older first (the matcher's image pair).
    std::array<std::pair<int, int>, 2> sizes{};
    uint64_t reads = 0;
    std::optional<Settings> mid_frame;  // to write in the middle of the next frame
    bool after_fault = false;           // the next frame's list matches a broken frame into it
    bool cut_pending = false;           // the next frame's tuser cuts a frame a fault left open
    // Results of that cut frame the next frame must skip, one of each kind it produces.
    unsigned skip_features = 0, skip_lists = 0, skip_streaks = 0;
};

namespace {

uint32_t camera_control(bool sensor, formats::camera::BayerPattern p) {
    return static_cast<uint32_t>(
        hr::CamControlSource::put(sensor ? hr::kSourceSensor : hr::kSourceRgb565) |
        hr::CamControlPattern::put(formats::camera::pattern_code(p)));
}

// Every ERR_CLEAR bit: the four cores' flags and counts, ERR_TOP and ERR_CAM.
constexpr uint32_t kErrClearAll = static_cast<uint32_t>(
    hr::ErrClearHarris::put(1) | hr::ErrClearTm::put(1) | hr::ErrClearStreak::put(1) |
    hr::ErrClearPq::put(1) | hr::ErrClearTop::put(1) | hr::ErrClearCam::put(1));

}  // namespace

RtlDevice::RtlDevice(RtlDeviceOptions options) : impl_(std::make_unique<Impl>(options)) {
    // Every cause interrupts; software reads IRQ_STATUS to see which.
    impl_->write(hr::kIrqEnable, hr::kIrqAll);
}

RtlDevice::~RtlDevice() = default;

void RtlDevice::set_watchdog(uint64_t cycles) {
    impl_->opt.watchdog = cycles;
}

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
        hr::ControlMaskEn::put(s.color_mask ? 1 : 0) | hr::ControlMode::put(hr::kModeBoth));
    if (!d.written || d.written->features != s.features ||
        d.written->color_enable != s.color_enable || d.written->color_mask != s.color_mask)
        d.write(hr::kControl, control);
    if (!d.written || d.written->camera.pattern != s.camera.pattern)
        d.write(hr::kCamControl, camera_control(d.sensor_source, s.camera.pattern));
    put(hr::kCamGainR, s.camera.gains.r, &Settings::camera);
    put(hr::kCamGainG, s.camera.gains.g, &Settings::camera);
    put(hr::kCamGainB, s.camera.gains.b, &Settings::camera);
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

void RtlDevice::use_source(bool sensor) {
    Impl& d = *impl_;
    if (!d.written) configure(Settings{});
    if (d.sensor_source == sensor) return;
    d.write(hr::kCamControl, camera_control(sensor, d.written->camera.pattern));
    d.sensor_source = sensor;
}

RtlDevice::FrameStart RtlDevice::begin_frame(size_t pixels, bool sensor, const char* what) {
    Impl& d = *impl_;
    if (!d.written) configure(Settings{});
    const Settings& s = *d.written;
    if (pixels != static_cast<size_t>(s.width) * static_cast<size_t>(s.height))
        throw std::invalid_argument("rtl device: " + std::string(what) + " of " +
                                    std::to_string(pixels) + " pixels for a " +
                                    std::to_string(s.width) + "x" + std::to_string(s.height) +
                                    " setting");
    use_source(sensor);
    const FrameStart f{d.frames++, d.hw_frames++};
    d.sizes = {d.sizes[1], {s.width, s.height}};
    if (!d.opt.trace_path.empty() && f.k == d.opt.trace_first)
        d.sim.open_trace(d.opt.trace_path, d.sim.cycle());
    followed_fault_ = d.after_fault;
    cut_a_fault_ = d.cut_pending;
    d.after_fault = false;
    d.cut_pending = false;
    return f;
}

HardwareFrame RtlDevice::process_with_tlast_faults(std::span<const uint16_t> rgb565,
                                                   const std::vector<size_t>& flip) {
    HardwareFrame out = run_frame(rgb565, &flip);
    impl_->write(hr::kErrClear, kErrClearAll);
    return out;
}

void RtlDevice::configure_in_mid_frame(const Settings& settings) {
    sw::system::validate(settings);
    impl_->mid_frame = settings;
}

HardwareFrame RtlDevice::process(std::span<const uint16_t> rgb565) {
    return run_frame(rgb565, nullptr);
}

HardwareFrame RtlDevice::run_frame(std::span<const uint16_t> rgb565,
                                   const std::vector<size_t>* flip) {
    Impl& d = *impl_;
    const auto [k, hk] = begin_frame(rgb565.size(), false, "frame");
    // This frame's settings: a write in its middle is for the next one.
    const Settings s = *d.written;
    std::vector<RtlEvent> events;
    const size_t starts_before = d.camera.user_cycles().size();
    const size_t w = static_cast<size_t>(s.width);
    for (size_t i = 0; i < rgb565.size(); ++i) {
        bool last = (i + 1) % w == 0;
        if (flip && std::find(flip->begin(), flip->end(), i) != flip->end()) last = !last;
        d.camera.push(Beat{rgb565[i], last, i == 0});
    }
    if (d.mid_frame) {
        // Software writes the next frame's settings while this one streams in: once half of
        // its pixels are taken (counted from the beats queued ahead of it, not the ones taken).
        const uint64_t half = d.camera.pushed() - rgb565.size() + rgb565.size() / 2;
        if (!d.sim.run_until([&] { return d.camera.sent() >= half; }, d.opt.watchdog))
            throw std::runtime_error("rtl device: frame " + std::to_string(k) +
                                     " stopped before its middle");
        const Settings next = *d.mid_frame;
        d.mid_frame.reset();
        configure(next);
    }
    HardwareFrame out = collect(k, hk, s, events);
    finish_stats(k, d.camera.user_cycles().at(starts_before), d.camera.last_cycle(),
                 std::move(events));
    out.cycles = stats_.cycles;
    return out;
}

HardwareFrame RtlDevice::process_raw(std::span<const uint16_t> raw) {
    Impl& d = *impl_;
    const auto [k, hk] = begin_frame(raw.size(), true, "raw frame");
    const Settings& s = *d.written;

    if (d.sensor_needs_blanking) {
        d.sensor.push(blanking_samples(2));
        d.sensor_needs_blanking = false;
    }
    SensorFrame frame;
    frame.raw = cv::Mat(s.height, s.width, CV_16UC1);
    std::copy(raw.begin(), raw.end(), frame.raw.ptr<uint16_t>(0));
    const std::vector<golden::SensorSample> samples =
        sensor_samples(frame, d.opt.sensor_timing, d.opt.seed + k);
    size_t last_pixel = 0;
    for (size_t i = 0; i < samples.size(); ++i)
        if (samples[i].lv) last_pixel = i;
    const size_t base = d.sensor.queue().size();
    d.sensor.push(samples);

    std::vector<RtlEvent> events;
    HardwareFrame out = collect(k, hk, s, events);
    const std::vector<uint64_t>& at = d.sensor.driven_cycles();
    if (at.size() <= base + last_pixel)
        throw std::runtime_error("rtl device: raw frame " + std::to_string(k) +
                                 " finished before the sensor sent its last pixel");
    finish_stats(k, at[base], at[base + last_pixel], std::move(events));
    out.cycles = stats_.cycles;
    // After the frame's cycles are taken, so that they count the same reads as an RGB frame's.
    out.status.camera_err = d.read(hr::kErrCam);
    return out;
}

HardwareFrame RtlDevice::collect(uint64_t k, uint64_t hk, const Settings& s,
                                 std::vector<RtlEvent>& events) {
    Impl& d = *impl_;
    const bool tm = s.features == sw::system::FeatureSource::kTemplateMatch;
    // The matcher sees every frame (docs/system.md): list n matches frame n-1 into frame n.
    bool want_pairs = tm && hk > 0;
    bool want_list = !tm;
    bool want_streaks = s.color_enable;
    bool want_mask = s.color_enable && s.color_mask;
    bool want_features = true;
    bool want_frame = true;

    HardwareFrame out;
    out.index = k;
    d.reads = 0;
    const uint64_t deadline = d.sim.cycle() + d.opt.watchdog;
    const auto left = [&] {
        return deadline > d.sim.cycle() ? deadline - d.sim.cycle() : 0;
    };

    while (want_pairs || want_list || want_streaks || want_mask || want_features || want_frame) {
        auto& dut = d.sim.dut();
        if (!dut.irq_o && !d.sim.run_until([&] { return d.sim.dut().irq_o != 0; }, left()))
            throw std::runtime_error(
                "rtl device: frame " + std::to_string(k) + " not finished within " +
                std::to_string(d.opt.watchdog) + " cycles (waiting for" +
                (want_frame ? " FRAME_DONE" : "") + (want_features ? " FEATURES_DONE" : "") +
                (want_pairs ? " PAIRS_DONE" : "") + (want_list ? " LIST_READY" : "") +
                (want_streaks ? " STREAKS_READY" : "") + (want_mask ? " MASK_READY" : "") +
                "); ERR_CAM " + std::to_string(d.read(hr::kErrCam)) + ", CAM_BAD " +
                std::to_string(d.read(hr::kCamBad)) + ", CNT_CAM_STALL " +
                std::to_string(d.read(hr::kCntCamStall)) + ", ERR_TOP " +
                std::to_string(d.read(hr::kErrTop)));
        const uint64_t irq_cycle = d.sim.cycle();
        const uint32_t cause = d.read(hr::kIrqStatus);
        d.write(hr::kIrqStatus, cause);
        for (const auto& [bit, name] : {std::pair{hr::IrqFrameDone::lsb, "FRAME_DONE"},
                                        std::pair{hr::IrqFeaturesDone::lsb, "FEATURES_DONE"},
                                        std::pair{hr::IrqPairsDone::lsb, "PAIRS_DONE"},
                                        std::pair{hr::IrqListReady::lsb, "LIST_READY"},
                                        std::pair{hr::IrqStreaksReady::lsb, "STREAKS_READY"},
                                        std::pair{hr::IrqError::lsb, "ERROR"},
                                        std::pair{hr::IrqMaskReady::lsb, "MASK_READY"}})
            if ((cause >> bit) & 1u) events.push_back({irq_cycle, std::string("irq ") + name});
        if (hr::IrqFrameDone::get(cause)) want_frame = false;
        if (hr::IrqFeaturesDone::get(cause)) {
            // The frame a fault left open ends (cut by this frame's tuser) before this one.
            if (d.skip_features > 0) {
                --d.skip_features;
            } else {
                out.features = d.read(hr::kHarrisFeatures);
                want_features = false;
            }
        }
        // A list of an earlier frame (one the priority queue served) is not this frame's.
        if (hr::IrqPairsDone::get(cause) && want_pairs && d.read(hr::kPairsFrame) == hk) {
            out.pairs = d.read_pairs();
            want_pairs = false;
        }
        if (hr::IrqListReady::get(cause)) {
            // Every whole list waiting, oldest first; a cut frame's comes before this one's.
            while (d.read(hr::kListLevel) > 0) {
                std::vector<formats::Feature> entries = d.read_list();
                if (d.skip_lists > 0) {
                    --d.skip_lists;
                    continue;
                }
                out.list = std::move(entries);
                want_list = false;
            }
        }
        if (hr::IrqMaskReady::get(cause) && want_mask) {
            // Software reads the mask from SRAM, one byte a pixel in the image layout.
            namespace fs = formats::sram;
            const uint32_t base = d.read(hr::kMaskAddr);
            sw::system::GrayImage m{s.width, s.height, {}};
            m.pixels.resize(static_cast<size_t>(s.width) * static_cast<size_t>(s.height));
            for (uint32_t y = 0; y < static_cast<uint32_t>(s.height); ++y)
                for (uint32_t x = 0; x < static_cast<uint32_t>(s.width); ++x)
                    m.pixels[y * static_cast<uint32_t>(s.width) + x] = static_cast<uint8_t>(
                        d.sram.word(base + fs::mask_word(x, y)) >> fs::mask_byte_lsb(x));
            out.mask = std::move(m);
            want_mask = false;
        }
        if (hr::IrqStreaksReady::get(cause)) {
            while (hr::StreakLevelEnds::get(d.read(hr::kStreakLevel)) > 0) {
                sw::color::StreakFrame f = d.read_streak_frame();
                if (d.skip_streaks > 0) {
                    --d.skip_streaks;
                    continue;
                }
                out.streaks = std::move(f);
                want_streaks = false;
            }
        }
    }
    // Everything announced was this frame's: nothing of an earlier one may be left behind.
    if (d.read(hr::kListLevel) != 0 || d.read(hr::kStreakLevel) != 0)
        throw std::runtime_error("rtl device: frame " + std::to_string(k) +
                                 " left results of another frame in LIST_DATA / STREAK_DATA");

    out.status.harris_frame_err = static_cast<uint8_t>(d.read(hr::kErrHarris));
    out.status.tm_frame_err = static_cast<uint8_t>(hr::ErrFrame::get(d.read(hr::kErrTm)));
    out.status.streak_frame_err = static_cast<uint8_t>(d.read(hr::kErrStreak));
    out.status.tm_overflow = d.read(hr::kCntTmOverflow);
    out.status.streak_dropped = d.read(hr::kCntStreakDropped);
    out.status.top_err = static_cast<uint16_t>(d.read(hr::kErrTop));
    if (cut_a_fault_) d.write(hr::kErrClear, kErrClearAll);

    return out;
}

void RtlDevice::finish_stats(uint64_t k, uint64_t start, uint64_t last_pixel,
                             std::vector<RtlEvent> events) {
    Impl& d = *impl_;
    stats_.cycles = d.sim.cycle() - start;
    stats_.camera_cycles = last_pixel - start + 1;
    stats_.register_reads = d.reads;
    events.push_back({last_pixel, "last pixel"});
    for (RtlEvent& e : events) e.cycle -= start;
    std::sort(events.begin(), events.end(),
              [](const RtlEvent& a, const RtlEvent& b) { return a.cycle < b.cycle; });
    stats_.events = std::move(events);
    if (!d.opt.trace_path.empty() && k == d.opt.trace_last) d.sim.close_trace();
    if (!d.sram.ok()) throw std::runtime_error("rtl device: " + d.sram.error());
}

FaultReport RtlDevice::inject_camera(const std::vector<Beat>& beats) {
    Impl& d = *impl_;
    if (!d.written) configure(Settings{});
    const Settings s = *d.written;
    use_source(false);
    FaultReport r;
    for (const Beat& b : beats) {
        d.camera.push(b);
        if (b.user) ++r.frames;
    }
    if (!d.sim.run_until([&] { return d.camera.idle(); }, d.opt.watchdog))
        throw std::runtime_error("rtl device: the camera's broken beats were not taken");
    // Software takes every result the broken frames bring and drops it, until the hardware
    // has been quiet for a while (a frame's worth of Harris flush and matching).
    const uint64_t quiet = 8ull * static_cast<uint64_t>(s.width) * s.height + 200'000;
    const uint64_t deadline = d.sim.cycle() + d.opt.watchdog;
    for (;;) {
        const uint64_t until = d.sim.cycle() + quiet;
        d.sim.run_until([&] { return d.sim.dut().irq_o != 0 || d.sim.cycle() >= until; },
                        quiet + 1);
        if (!d.sim.dut().irq_o) break;
        if (d.sim.cycle() > deadline)
            throw std::runtime_error("rtl device: the hardware never settled after broken beats");
        const uint32_t cause = d.read(hr::kIrqStatus);
        d.write(hr::kIrqStatus, cause);
        while (d.read(hr::kListLevel) > 0) d.read_list();
        while (hr::StreakLevelEnds::get(d.read(hr::kStreakLevel)) > 0) d.read_streak_frame();
    }
    r.left_open = hr::StatusCamActive::get(d.read(hr::kStatus)) != 0;
    r.err_harris = d.read(hr::kErrHarris);
    r.err_tm = d.read(hr::kErrTm);
    r.err_streak = d.read(hr::kErrStreak);
    r.err_pq = d.read(hr::kErrPq);
    r.err_top = d.read(hr::kErrTop);
    r.cam_errors = d.read(hr::kCntCamErrors);
    d.write(hr::kErrClear, kErrClearAll);
    d.write(hr::kIrqStatus, hr::kIrqAll);
    d.write(hr::kCntClear, 1);
    d.hw_frames += r.frames;
    d.after_fault = true;
    if (r.left_open) {
        // The open frame's results arrive during the next frame, ahead of its own.
        d.cut_pending = true;
        d.skip_features = 1;
        d.skip_lists = s.features == sw::system::FeatureSource::kPriorityQueue ? 1 : 0;
        d.skip_streaks = s.color_enable ? 1 : 0;
    }
    if (!d.sram.ok() && !d.opt.sram_junk) throw std::runtime_error("rtl device: " + d.sram.error());
    return r;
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
    abort(rgb565, AbortPoint::kMidFrame, pixels);
}

bool RtlDevice::abort(std::span<const uint16_t> rgb565, AbortPoint point, size_t pixels) {
    Impl& d = *impl_;
    if (!d.written) configure(Settings{});
    const Settings& s = *d.written;
    const size_t n = rgb565.size();
    if (n != static_cast<size_t>(s.width) * static_cast<size_t>(s.height) ||
        (point == AbortPoint::kMidFrame && (pixels == 0 || pixels >= n)))
        throw std::invalid_argument(
            "rtl device: abort needs a whole frame (and for kMidFrame a "
            "part of it)");
    use_source(false);
    const size_t in = point == AbortPoint::kMidFrame ? pixels : n;
    for (size_t i = 0; i < in; ++i)
        d.camera.push(Beat{rgb565[i], (i + 1) % static_cast<size_t>(s.width) == 0, i == 0});
    if (!d.sim.run_until([&] { return d.camera.idle(); }, d.opt.watchdog))
        throw std::runtime_error("rtl device: the cut frame's pixels were not taken");
    bool cut_work = true;
    if (point != AbortPoint::kMidFrame) {
        // The first announcement of the kind asked for: the frame is in (the matcher starts on
        // it), or a result software starts to read.
        const uint32_t want =
            point == AbortPoint::kMidSearch
                ? static_cast<uint32_t>(hr::IrqFrameDone::put(1))
                : static_cast<uint32_t>(hr::IrqListReady::put(1) | hr::IrqStreaksReady::put(1));
        cut_work = false;
        const uint64_t deadline = d.sim.cycle() + d.opt.watchdog;
        while (!cut_work && d.sim.cycle() < deadline) {
            if (!d.sim.run_until([&] { return d.sim.dut().irq_o != 0; }, deadline - d.sim.cycle()))
                break;
            const uint32_t cause = d.read(hr::kIrqStatus);
            d.write(hr::kIrqStatus, cause);
            if ((cause & want) == 0) continue;
            cut_work = true;
            if (point == AbortPoint::kMidReadout) {
                // Half of what is waiting, then the reset.
                const uint32_t words = d.read(hr::kListLevel);
                for (uint32_t i = 0; i < words / 2; ++i) d.read(hr::kListData);
                const uint32_t recs = hr::StreakLevelRecords::get(d.read(hr::kStreakLevel));
                for (uint32_t i = 0; i < recs / 2; ++i) d.read(hr::kStreakData);
            }
        }
    }
    d.write(hr::kControl,
            d.read(hr::kControl) | static_cast<uint32_t>(hr::ControlSoftReset::put(1)));
    for (int i = 0; i < 16; ++i) d.sim.tick();
    d.write(hr::kErrClear, kErrClearAll);
    d.write(hr::kIrqStatus, hr::kIrqAll);
    d.write(hr::kCntClear, 1);
    d.hw_frames = 0;
    d.sensor_needs_blanking = true;
    d.after_fault = false;
    d.cut_pending = false;
    d.skip_features = d.skip_lists = d.skip_streaks = 0;
    ++d.frames;
    return cut_work;
}

void RtlDevice::stream_unread(std::span<const uint16_t> rgb565) {
    Impl& d = *impl_;
    if (!d.written) configure(Settings{});
    const Settings& s = *d.written;
    if (rgb565.size() != static_cast<size_t>(s.width) * static_cast<size_t>(s.height))
        throw std::invalid_argument("rtl device: stream_unread needs a whole frame");
    use_source(false);
    d.camera.push_frame(std::vector<uint64_t>(rgb565.begin(), rgb565.end()), s.width, s.height);
    ++d.frames;
    ++d.hw_frames;
    bool harris = false;
    const uint64_t deadline = d.sim.cycle() + d.opt.watchdog;
    while (!harris) {
        if (!d.sim.run_until([&] { return d.sim.dut().irq_o != 0; },
                             deadline > d.sim.cycle() ? deadline - d.sim.cycle() : 0))
            throw std::runtime_error("rtl device: an unread frame never finished");
        const uint32_t cause = d.read(hr::kIrqStatus);
        d.write(hr::kIrqStatus, cause);
        harris = hr::IrqFeaturesDone::get(cause) != 0;
    }
    // The priority queue's readout and the streak finder's last words follow Harris's marker.
    for (int i = 0; i < 2000; ++i) d.sim.tick();
    d.write(hr::kIrqStatus, hr::kIrqAll);
}

std::vector<formats::Feature> RtlDevice::read_list() {
    if (impl_->read(hr::kListLevel) == 0) return {};
    return impl_->read_list();
}

std::optional<sw::color::StreakFrame> RtlDevice::read_streaks() {
    if (hr::StreakLevelEnds::get(impl_->read(hr::kStreakLevel)) == 0) return std::nullopt;
    return impl_->read_streak_frame();
}

void RtlDevice::drain_results() {
    Impl& d = *impl_;
    while (d.read(hr::kListLevel) > 0) d.read_list();
    while (hr::StreakLevelEnds::get(d.read(hr::kStreakLevel)) > 0) d.read_streak_frame();
    while (hr::StreakLevelRecords::get(d.read(hr::kStreakLevel)) > 0) d.read(hr::kStreakData);
    d.write(hr::kIrqStatus, hr::kIrqAll);
}

void RtlDevice::push_link_unchecked(std::span<const uint8_t> bytes) {
    for (uint8_t b : bytes) impl_->write(hr::kUartTx, b);
}

void RtlDevice::idle(uint64_t cycles) {
    for (uint64_t i = 0; i < cycles; ++i) impl_->sim.tick();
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
