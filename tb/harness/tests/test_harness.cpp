// SPDX-License-Identifier: Apache-2.0
// Self-tests of the co-simulation harness, run against the axis_fifo model, and overflow_counter.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "Vaxis_fifo.h"
#include "Voverflow_counter_w23.h"
#include "gtkwave/fstapi.h"
#include "helios/formats/framing.hpp"
#include "helios/tb/axis.hpp"
#include "helios/tb/bench.hpp"
#include "helios/tb/cycles.hpp"
#include "helios/tb/frame_settings.hpp"
#include "helios/tb/gtest_support.hpp"
#include "helios/tb/scoreboard.hpp"
#include "helios/tb/sim.hpp"
#include "helios/tb/trace.hpp"

namespace helios::tb {
namespace {

namespace fs = std::filesystem;

// From rtl/common/axis_fifo.v + sync_fifo.v: a beat written at edge c raises level_q, so
// m_axis_tvalid (= level_q != 0) is high for edge c + 1. Nothing is combinational from s_axis to
// m_axis, and s_axis_tready = !full depends only on level_q.
constexpr int64_t kFifoLatency = 1;
constexpr uint64_t kFifoDepth = 16;  // 1 << DEPTH_LOG2
constexpr unsigned kResetCycles = 4;

using Fifo = Sim<Vaxis_fifo>;

// Sets (or unsets) an environment variable for one scope, restoring what was there.
class EnvGuard {
public:
    EnvGuard(const char* name, const std::optional<std::string>& value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        if (value)
            ::setenv(name, value->c_str(), 1);
        else
            ::unsetenv(name);
    }
    ~EnvGuard() {
        if (old_)
            ::setenv(name_.c_str(), old_->c_str(), 1);
        else
            ::unsetenv(name_.c_str());
    }
    EnvGuard(const EnvGuard&) = delete;
    EnvGuard& operator=(const EnvGuard&) = delete;

private:
    std::string name_;
    std::optional<std::string> old_;
};

// A file path unique to this process and test, removed again at scope exit.
class TempFile {
public:
    explicit TempFile(const std::string& stem)
        : path_(fs::temp_directory_path() /
                ("helios_tb_" + std::to_string(::getpid()) + "_" + stem + ".fst")) {
        fs::remove(path_);
    }
    ~TempFile() {
        std::error_code ec;
        fs::remove(path_, ec);
    }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    const fs::path& path() const { return path_; }
    std::string str() const { return path_.string(); }

private:
    fs::path path_;
};

// What an FST reader sees in a finished file; nullopt if it cannot parse it.
struct FstInfo {
    uint64_t start_time;
    uint64_t end_time;
    uint64_t vars;
};
std::optional<FstInfo> read_fst(const fs::path& p) {
    void* ctx = fstReaderOpen(p.c_str());
    if (!ctx) return std::nullopt;
    FstInfo info{fstReaderGetStartTime(ctx), fstReaderGetEndTime(ctx), fstReaderGetVarCount(ctx)};
    fstReaderClose(ctx);
    return info;
}

std::vector<uint64_t> random_pixels(std::mt19937_64& rng, size_t n) {
    std::vector<uint64_t> v(n);
    for (auto& p : v) p = rng() & 0xffff;
    return v;
}

// One FIFO with a source on s_axis, a sink on m_axis and a protocol monitor on each side.
struct FifoBench {
    explicit FifoBench(const StallConfig& stall, uint64_t x_seed = 1)
        : sim(x_seed),
          src(HELIOS_AXIS_SLAVE(sim.dut(), s_axis), stall),
          sink(HELIOS_AXIS_MASTER(sim.dut(), m_axis), stall),
          in_mon(HELIOS_AXIS_SLAVE(sim.dut(), s_axis), "fifo.s_axis"),
          out_mon(HELIOS_AXIS_MASTER(sim.dut(), m_axis), "fifo.m_axis") {
        sim.add(src);
        sim.add(sink);
        sim.add(in_mon);
        sim.add(out_mon);
        sink.on_beat = sb.checker();
    }
    Fifo sim;
    AxisSource<SData> src;
    AxisSink<SData> sink;
    AxisMonitor<SData> in_mon;
    AxisMonitor<SData> out_mon;
    Scoreboard sb{"fifo"};
};

// ---------------------------------------------------------------------------------------------
// Stall patterns and seeds

TEST(Stall, ModesAndNames) {
    const auto modes = all_stall_modes();
    ASSERT_EQ(modes.size(), 5u);
    std::set<std::string> names;
    for (StallMode m : modes) names.insert(to_string(m));
    EXPECT_EQ(names,
              (std::set<std::string>{"None", "SourceIdle", "SinkBackpressure", "Both", "Random"}));
    const StallConfig none = make_stall(StallMode::None, 9);
    EXPECT_EQ(none.idle, 0.0);
    EXPECT_EQ(none.backpressure, 0.0);
    EXPECT_EQ(none.seed, 9u);
    EXPECT_GT(make_stall(StallMode::SourceIdle, 1).idle, 0.0);
    EXPECT_EQ(make_stall(StallMode::SourceIdle, 1).backpressure, 0.0);
    EXPECT_EQ(make_stall(StallMode::SinkBackpressure, 1).idle, 0.0);
    EXPECT_GT(make_stall(StallMode::SinkBackpressure, 1).backpressure, 0.0);
}

TEST(Stall, RandomModeIsDrawnFromTheSeed) {
    const StallConfig a = make_stall(StallMode::Random, 5);
    const StallConfig b = make_stall(StallMode::Random, 5);
    EXPECT_EQ(a.idle, b.idle);
    EXPECT_EQ(a.backpressure, b.backpressure);
    EXPECT_EQ(a.max_burst, b.max_burst);
    std::set<unsigned> bursts;
    std::set<double> idles;
    for (uint64_t s = 0; s < 32; ++s) {
        const StallConfig c = make_stall(StallMode::Random, s);
        EXPECT_GE(c.idle, 0.0);
        EXPECT_LT(c.idle, 1.0);
        EXPECT_GE(c.max_burst, 1u);
        bursts.insert(c.max_burst);
        idles.insert(c.idle);
    }
    EXPECT_GT(bursts.size(), 3u);
    EXPECT_EQ(idles.size(), 32u);
}

TEST(Stall, GeneratorRateBurstsAndReproducibility) {
    StallGen never(0.0, 4, 1, 1), always(1.0, 1, 1, 1), quarter(0.25, 1, 3, 1);
    int n_never = 0, n_always = 0, n_quarter = 0;
    constexpr int kCycles = 100000;
    for (int i = 0; i < kCycles; ++i) {
        n_never += never.stall();
        n_always += always.stall();
        n_quarter += quarter.stall();
    }
    EXPECT_EQ(n_never, 0);
    EXPECT_EQ(n_always, kCycles);
    EXPECT_NEAR(n_quarter / double(kCycles), 0.25, 0.01);

    // Bursts of 1..8 cycles average 4.5 (runs can also merge); without bursts the mean run at
    // p = 0.1 would be 1 / (1 - p) = 1.1.
    StallGen bursty(0.1, 8, 3, 1);
    int runs = 0, stalled = 0;
    bool prev = false;
    for (int i = 0; i < 20000; ++i) {
        const bool st = bursty.stall();
        stalled += st;
        runs += st && !prev;
        prev = st;
    }
    ASSERT_GT(runs, 0);
    EXPECT_GT(stalled / double(runs), 3.5);

    StallGen a(0.5, 3, 42, 7), b(0.5, 3, 42, 7), other_stream(0.5, 3, 42, 8);
    bool same = true, differs = false;
    for (int i = 0; i < 1000; ++i) {
        const bool x = a.stall();
        same = same && x == b.stall();
        differs = differs || x != other_stream.stall();
    }
    EXPECT_TRUE(same);
    EXPECT_TRUE(differs);

    EXPECT_THROW(StallGen(1.5, 1, 1, 1), std::invalid_argument);
    EXPECT_THROW(StallGen(0.5, 0, 1, 1), std::invalid_argument);
}

TEST(Seed, FromEnv) {
    {
        EnvGuard g("HELIOS_SEED", std::nullopt);
        EXPECT_EQ(seed_from_env(77), 77u);
    }
    {
        EnvGuard g("HELIOS_SEED", "12345");
        EXPECT_EQ(seed_from_env(77), 12345u);
    }
    {
        EnvGuard g("HELIOS_SEED", "0x10");
        EXPECT_EQ(seed_from_env(77), 16u);
    }
    {
        EnvGuard g("HELIOS_SEED", "12abc");
        EXPECT_THROW(seed_from_env(77), std::invalid_argument);
    }
    {
        EnvGuard g("HELIOS_SEED", "-3");
        EXPECT_THROW(seed_from_env(77), std::invalid_argument);
    }
}

// The one reader is what the software's tests use too (helios_sw_test::seed forwards to it):
// HELIOS_SEED or the default, printed with the command that reruns exactly this test.
TEST(Seed, TestSeedPrintsTheRerunCommand) {
    {
        EnvGuard g("HELIOS_SEED", std::nullopt);
        ::testing::internal::CaptureStdout();
        EXPECT_EQ(gtest::test_seed(77), 77u);
        const std::string out = ::testing::internal::GetCapturedStdout();
        EXPECT_NE(out.find("[  SEED    ] seed=77; rerun from the build directory: HELIOS_SEED=77 "
                           "ctest -R '^Seed.TestSeedPrintsTheRerunCommand( |$)'"),
                  std::string::npos)
            << out;
    }
    {
        EnvGuard g("HELIOS_SEED", "0x20");
        ::testing::internal::CaptureStdout();
        EXPECT_EQ(gtest::test_seed(77), 32u);
        EXPECT_NE(::testing::internal::GetCapturedStdout().find("HELIOS_SEED=32 "),
                  std::string::npos);
    }
    {
        EnvGuard g("HELIOS_SEED", "7 ");
        EXPECT_THROW(gtest::test_seed(77), std::invalid_argument);
    }
}

TEST(Seed, RerunHintNamesSeedModeAndTest) {
    const std::string h = rerun_hint(31, StallMode::Both, "Suite.Name");
    EXPECT_NE(h.find("stall=Both"), std::string::npos) << h;
    EXPECT_NE(h.find("HELIOS_SEED=31 ctest -R '^Suite.Name( |$)'"), std::string::npos) << h;
    EXPECT_EQ(gtest::current_test_name(), "Seed.RerunHintNamesSeedModeAndTest");
}

// ---------------------------------------------------------------------------------------------
// Data integrity through the FIFO in every stall mode

HELIOS_STALL_SWEEP(FifoTraffic);

void run_traffic(StallMode mode, uint64_t seed) {
    HELIOS_SCOPED_SEED(seed, mode);
    const StallConfig stall = make_stall(mode, seed);
    FifoBench b(stall, seed);
    std::mt19937_64 rng = make_rng(seed, 0xda7a);

    constexpr int kW = 23, kH = 7, kFrames = 3;
    for (int f = 0; f < kFrames; ++f) {
        const auto frame = random_pixels(rng, kW * kH);
        b.src.push_frame(frame, kW, kH);
        b.sb.expect_frame(frame, kW, kH);
    }
    constexpr uint64_t kBeats = uint64_t{kW} * kH * kFrames;
    b.sim.reset();
    ASSERT_TRUE(b.sim.run_until([&] { return b.sink.received() == kBeats; }, 40 * kBeats))
        << "hang: " << b.sink.received() << " of " << kBeats << " beats after " << b.sim.cycle()
        << " cycles";
    b.sim.run_until([] { return false; }, 20);  // nothing more may come out

    HELIOS_EXPECT_SCOREBOARD(b.sb);
    EXPECT_TRUE(b.in_mon.ok()) << b.in_mon.error();
    EXPECT_TRUE(b.out_mon.ok()) << b.out_mon.error();
    EXPECT_TRUE(b.src.idle());
    EXPECT_EQ(b.src.sent(), kBeats);
    EXPECT_EQ(b.in_mon.handshakes(), kBeats);
    EXPECT_EQ(b.out_mon.handshakes(), kBeats);
    ASSERT_EQ(b.src.user_cycles().size(), size_t{kFrames});
    ASSERT_EQ(b.sink.user_cycles().size(), size_t{kFrames});
    for (int f = 0; f < kFrames; ++f) EXPECT_GT(b.sink.user_cycles()[f], b.src.user_cycles()[f]);

    // The stall pattern must really have happened, or this test proves nothing about stalls.
    const FrameCycles fc = measure_cycles(b.src, b.sink);
    if (stall.idle > 0.05) {
        EXPECT_GT(b.in_mon.bubble_cycles(), 0u);
    }
    if (stall.backpressure > 0.05) {
        EXPECT_GT(b.out_mon.stall_cycles(), 0u);
    }
    if (mode == StallMode::None) {
        EXPECT_EQ(b.in_mon.bubble_cycles(), 0u);
        EXPECT_EQ(b.out_mon.stall_cycles(), 0u);
        EXPECT_EQ(fc.frame_cycles(), kBeats + kFifoLatency);
    } else {
        EXPECT_GT(fc.frame_cycles(), kBeats + kFifoLatency) << fc.to_string();
    }
}

TEST_P(FifoTraffic, ScoreboardAndProtocol) {
    const StallMode mode = GetParam();
    // A few seeds per randomized mode; HELIOS_SEED pins all of them to one.
    const int runs = mode == StallMode::None ? 1 : 3;
    for (int k = 0; k < runs; ++k) {
        run_traffic(mode, seed_from_env(1000 + 10 * static_cast<uint64_t>(mode) + k));
        if (HasFailure()) return;
    }
}

// ---------------------------------------------------------------------------------------------
// Exact cycle accounting

TEST(FifoCycles, ExactCountsWithoutStalls) {
    FifoBench b(make_stall(StallMode::None, 1));
    constexpr uint64_t kN = 100;
    for (uint64_t i = 0; i < kN; ++i) {
        b.src.push(Beat{i * 3 + 1, i % 10 == 9, i == 0});
        b.sb.expect(Expected{i * 3 + 1, i % 10 == 9, i == 0});
    }
    b.sim.reset(kResetCycles);
    EXPECT_EQ(b.sim.cycle(), uint64_t{kResetCycles});
    ASSERT_TRUE(b.sim.run_until([&] { return b.sink.received() == kN; }, 10 * kN));
    HELIOS_EXPECT_SCOREBOARD(b.sb);

    const FrameCycles fc = measure_cycles(b.src, b.sink);
    // Edges 0..3 are reset; the first beat is taken at the first edge after it.
    EXPECT_EQ(fc.first_in, uint64_t{kResetCycles});
    EXPECT_EQ(fc.last_in, kResetCycles + kN - 1);
    EXPECT_EQ(fc.first_out, kResetCycles + kFifoLatency);
    EXPECT_EQ(fc.last_out, kResetCycles + kN - 1 + kFifoLatency);
    EXPECT_EQ(fc.pixels, kN);
    EXPECT_EQ(fc.latency(), kFifoLatency);
    EXPECT_EQ(fc.drain(), kFifoLatency);
    EXPECT_EQ(fc.frame_cycles(), kN + kFifoLatency);
    EXPECT_DOUBLE_EQ(fc.pixels_per_clock(), double(kN) / double(kN + kFifoLatency));
    ASSERT_EQ(b.sink.beat_cycles().size(), kN);
    for (uint64_t i = 0; i < kN; ++i)
        EXPECT_EQ(b.sink.beat_cycles()[i], kResetCycles + i + kFifoLatency) << "beat " << i;
}

TEST(FifoCycles, AccountingBeforeAnyHandshakeThrows) {
    FifoBench b(make_stall(StallMode::None, 1));
    EXPECT_THROW(b.src.first_cycle(), std::logic_error);
    EXPECT_THROW(b.sink.last_cycle(), std::logic_error);
    EXPECT_THROW(measure_cycles(b.src, b.sink), std::logic_error);
}

TEST(FifoCycles, RunUntilReportsTimeout) {
    Fifo sim;
    sim.reset();
    const uint64_t start = sim.cycle();
    EXPECT_FALSE(sim.run_until([] { return false; }, 25));
    EXPECT_EQ(sim.cycle(), start + 25);
    EXPECT_TRUE(sim.run_until([&] { return sim.cycle() >= start + 30; }, 25));
    EXPECT_EQ(sim.cycle(), start + 30);
}

// ---------------------------------------------------------------------------------------------
// Backpressure and the AXI "tvalid never drops" rule

void fill_and_drain(StallMode source_mode) {
    const uint64_t seed = seed_from_env(21);
    HELIOS_SCOPED_SEED(seed, source_mode);
    Fifo sim(seed);
    AxisSource<SData> src(HELIOS_AXIS_SLAVE(sim.dut(), s_axis), make_stall(source_mode, seed));
    AxisSink<SData> sink(HELIOS_AXIS_MASTER(sim.dut(), m_axis));  // not added yet: tready = 0
    AxisMonitor<SData> in_mon(HELIOS_AXIS_SLAVE(sim.dut(), s_axis), "fifo.s_axis");
    Scoreboard sb("fifo");
    sink.on_beat = sb.checker();
    sim.add(src);
    sim.add(in_mon);
    constexpr uint64_t kN = 40;
    for (uint64_t i = 0; i < kN; ++i) {
        src.push(Beat{0xa000 + i});
        sb.expect(Expected{0xa000 + i, false, false});
    }
    sim.reset(kResetCycles);
    sim.run_until([] { return false; }, 80);

    // Exactly DEPTH beats went in, then s_axis_tready fell and stayed low while the source kept
    // presenting beat DEPTH.
    EXPECT_EQ(src.sent(), kFifoDepth);
    if (source_mode == StallMode::None) {
        EXPECT_EQ(src.last_cycle(), kResetCycles + kFifoDepth - 1) << "one beat per edge";
    }
    EXPECT_EQ(sim->s_axis_tready, 0);
    EXPECT_EQ(sim->s_axis_tvalid, 1);
    EXPECT_EQ(sim->s_axis_tdata, 0xa000 + kFifoDepth);
    EXPECT_EQ(sim->m_axis_tvalid, 1);
    EXPECT_GT(in_mon.stall_cycles(), 30u);
    EXPECT_TRUE(in_mon.ok()) << in_mon.error();

    sim.add(sink);
    ASSERT_TRUE(sim.run_until([&] { return sink.received() == kN; }, 20 * kN));
    HELIOS_EXPECT_SCOREBOARD(sb);
    EXPECT_TRUE(in_mon.ok()) << in_mon.error();
    sim.tick();
    EXPECT_EQ(sim->s_axis_tready, 1);
    EXPECT_EQ(sim->m_axis_tvalid, 0);
}

TEST(FifoBackpressure, FifoFillsAndSourceHoldsItsBeat) {
    fill_and_drain(StallMode::None);
}
// Idle insertion must never withdraw a beat that is already waiting.
TEST(FifoBackpressure, IdlingSourceStillHoldsItsBeat) {
    fill_and_drain(StallMode::SourceIdle);
}

TEST(Monitor, DetectsDroppedValidAndChangedData) {
    SData data = 0;
    CData valid = 0, ready = 0, last = 0, user = 0;
    const auto sig = axis_signals(&data, &valid, &ready, &last, &user);
    {
        AxisMonitor<SData> m(sig, "fake");
        valid = 1, data = 5, ready = 0;
        m.sample(10);
        valid = 0;
        m.sample(11);
        EXPECT_FALSE(m.ok());
        EXPECT_NE(m.error().find("fake"), std::string::npos) << m.error();
        EXPECT_NE(m.error().find("tvalid dropped"), std::string::npos) << m.error();
        EXPECT_NE(m.error().find("cycle 11"), std::string::npos) << m.error();
        EXPECT_NE(m.error().find("cycle 10"), std::string::npos) << m.error();
    }
    {
        AxisMonitor<SData> m(sig, "fake");
        valid = 1, data = 5, ready = 0;
        m.sample(0);
        data = 6;
        m.sample(1);
        EXPECT_NE(m.error().find("beat changed"), std::string::npos) << m.error();
    }
    {
        AxisMonitor<SData> m(sig, "fake");
        valid = 1, data = 5, ready = 0, user = 0;
        m.sample(0);
        user = 1;
        m.sample(1);
        EXPECT_FALSE(m.ok()) << "sideband change while stalled must be caught";
    }
    {
        AxisMonitor<SData> m(sig, "fake");
        valid = 1, data = 5, ready = 0, user = 0;
        m.sample(0);  // stalled
        ready = 1;
        m.sample(1);  // taken
        valid = 0;
        m.sample(2);  // bubble
        valid = 1, data = 9;
        m.sample(3);  // taken, new data is fine after a handshake
        data = 10;
        m.sample(4);
        EXPECT_TRUE(m.ok()) << m.error();
        EXPECT_EQ(m.handshakes(), 3u);
        EXPECT_EQ(m.stall_cycles(), 1u);
        EXPECT_EQ(m.bubble_cycles(), 1u);
    }
}

// A deliberately broken master: withdraws its beat whenever it is not taken at once.
class FlakySource : public Agent {
public:
    explicit FlakySource(Vaxis_fifo& dut) : dut_(dut) {}
    void sample(uint64_t) override {}
    void drive(uint64_t cycle) override {
        dut_.s_axis_tvalid = cycle % 2;
        dut_.s_axis_tdata = static_cast<SData>(cycle);
    }

private:
    Vaxis_fifo& dut_;
};

TEST(Monitor, CatchesABrokenSourceInSimulation) {
    Fifo sim;
    FlakySource bad(sim.dut());
    AxisMonitor<SData> mon(HELIOS_AXIS_SLAVE(sim.dut(), s_axis), "fifo.s_axis");
    sim.add(bad);
    sim.add(mon);
    sim->m_axis_tready = 0;  // let the FIFO fill so beats wait
    sim.reset();
    sim.run_until([] { return false; }, 60);
    EXPECT_FALSE(mon.ok());
    EXPECT_NE(mon.error().find("tvalid dropped"), std::string::npos) << mon.error();
}

// ---------------------------------------------------------------------------------------------
// The scoreboard itself

TEST(Scoreboard, Hex) {
    EXPECT_EQ(hex(0xab, 4), "0x00ab");
    EXPECT_EQ(hex(0, 1), "0x0");
    EXPECT_EQ(hex(0x12345, 2), "0x12345");
    EXPECT_EQ(hex(~uint64_t{0}, 1), "0xffffffffffffffff");
}

TEST(Scoreboard, DetectsWrongValueAndStops) {
    Scoreboard sb("harris.features");
    sb.expect({0x10, false, true, 0, 0});
    sb.expect({0xab, false, false, 1, 0});
    sb.expect({0x30, true, false, 2, 0});
    sb.check(Beat{0x10, false, true}, 10);
    EXPECT_TRUE(sb.ok());
    sb.check(Beat{0xac, false, false}, 11);
    EXPECT_FALSE(sb.ok());
    EXPECT_FALSE(sb.passed());
    const std::string e = sb.error();
    for (const char* part : {"harris.features", "item 1", "pixel (1,0)", "cycle 11",
                             "expected data=0xab", "got data=0xac", "last=0 user=0"})
        EXPECT_NE(e.find(part), std::string::npos) << "missing '" << part << "' in: " << e;
    EXPECT_EQ(sb.matched(), 1u);

    // Stopped: later items, right or wrong, change nothing.
    sb.check(Beat{0x30, true, false}, 12);
    sb.check(Beat{0x99, false, false}, 13);
    EXPECT_EQ(sb.error(), e);
    EXPECT_EQ(sb.matched(), 1u);
    EXPECT_EQ(sb.summary(), e);
}

TEST(Scoreboard, DetectsMissingItem) {
    Scoreboard sb("sb");
    sb.expect_frame({1, 2, 3, 4}, 2, 2);
    sb.check(Beat{1, false, true}, 0);
    sb.check(Beat{2, true, false}, 1);
    sb.check(Beat{3, false, false}, 2);
    EXPECT_TRUE(sb.ok());
    EXPECT_FALSE(sb.done());
    EXPECT_FALSE(sb.passed());
    EXPECT_EQ(sb.pending(), 1u);
    EXPECT_EQ(sb.matched(), 3u);
    EXPECT_NE(sb.summary().find("never arrived"), std::string::npos) << sb.summary();
    EXPECT_NE(sb.summary().find("item 3 (pixel (1,1))"), std::string::npos) << sb.summary();
    EXPECT_NONFATAL_FAILURE(HELIOS_EXPECT_SCOREBOARD(sb), "never arrived");
}

TEST(Scoreboard, DetectsExtraItem) {
    Scoreboard sb("sb");
    sb.expect({7});
    sb.check(Beat{7}, 3);
    EXPECT_TRUE(sb.passed());
    sb.check(Beat{8}, 4);
    EXPECT_FALSE(sb.ok());
    EXPECT_NE(sb.error().find("unexpected extra item 1 at cycle 4"), std::string::npos)
        << sb.error();
    EXPECT_NONFATAL_FAILURE(HELIOS_EXPECT_SCOREBOARD(sb), "unexpected extra item");
}

TEST(Scoreboard, SidebandCheckedUnlessDisabled) {
    Scoreboard strict("strict"), loose("loose", false);
    for (Scoreboard* sb : {&strict, &loose}) {
        sb->expect({5, true, false});
        sb->check(Beat{5, false, false}, 1);
    }
    EXPECT_FALSE(strict.ok());
    EXPECT_NE(strict.error().find("expected data=0x5 last=1"), std::string::npos) << strict.error();
    EXPECT_TRUE(loose.passed()) << loose.summary();
}

TEST(Scoreboard, CatchesCorruptionThroughTheFifo) {
    // The same bench as the traffic test, with one golden value deliberately wrong.
    FifoBench b(make_stall(StallMode::Both, 3));
    for (uint64_t i = 0; i < 50; ++i) {
        b.src.push(Beat{i});
        b.sb.expect({i == 37 ? 0x1234u : i, false, false, static_cast<int>(i % 10),
                     static_cast<int>(i / 10)});
    }
    b.sim.reset();
    ASSERT_TRUE(b.sim.run_until([&] { return b.sink.received() == 50; }, 2000));
    EXPECT_FALSE(b.sb.ok());
    EXPECT_NE(b.sb.error().find("item 37 (pixel (7,3))"), std::string::npos) << b.sb.error();
    EXPECT_NE(b.sb.error().find("expected data=0x1234"), std::string::npos) << b.sb.error();
    EXPECT_NE(b.sb.error().find("got data=0x0025"), std::string::npos) << b.sb.error();
}

// ---------------------------------------------------------------------------------------------
// Agents against a DUT whose tready is combinational on tvalid

// Hand-written stand-in with the surface of a verilated model: a wire whose s_axis_tready is
// s_axis_tvalid && m_axis_tready, so both handshakes happen at the same edge.
struct WireModel {
    WireModel(VerilatedContext*, const char*) {}
    CData clk = 0, rst = 0;
    SData s_axis_tdata = 0, m_axis_tdata = 0;
    CData s_axis_tvalid = 0, s_axis_tready = 0, s_axis_tlast = 0, s_axis_tuser = 0;
    CData m_axis_tvalid = 0, m_axis_tready = 0, m_axis_tlast = 0, m_axis_tuser = 0;
    void eval() {
        m_axis_tvalid = s_axis_tvalid;
        m_axis_tdata = s_axis_tdata;
        m_axis_tlast = s_axis_tlast;
        m_axis_tuser = s_axis_tuser;
        s_axis_tready = s_axis_tvalid && m_axis_tready;
    }
    void final() {}
    void trace(VerilatedFstC*, int) {}
};

TEST(CombinationalReady, SameCycleHandshakesInEveryMode) {
    for (StallMode mode : all_stall_modes()) {
        const uint64_t seed = seed_from_env(77);
        HELIOS_SCOPED_SEED(seed, mode);
        Sim<WireModel> sim(seed);
        const StallConfig stall = make_stall(mode, seed);
        AxisSource<SData> src(HELIOS_AXIS_SLAVE(sim.dut(), s_axis), stall);
        AxisSink<SData> sink(HELIOS_AXIS_MASTER(sim.dut(), m_axis), stall);
        AxisMonitor<SData> in_mon(HELIOS_AXIS_SLAVE(sim.dut(), s_axis), "wire.s_axis");
        Scoreboard sb("wire");
        sink.on_beat = sb.checker();
        sim.add(src);
        sim.add(sink);
        sim.add(in_mon);
        std::mt19937_64 rng = make_rng(seed, 1);
        const auto frame = random_pixels(rng, 12 * 5);
        src.push_frame(frame, 12, 5);
        sb.expect_frame(frame, 12, 5);
        sim.reset();
        ASSERT_TRUE(sim.run_until([&] { return src.idle(); }, 2000));
        HELIOS_EXPECT_SCOREBOARD(sb);
        EXPECT_TRUE(in_mon.ok()) << in_mon.error();
        EXPECT_EQ(measure_cycles(src, sink).latency(), 0);
        EXPECT_EQ(src.sent(), sink.received());
    }
}

// ---------------------------------------------------------------------------------------------
// The order in which Sim calls its agents

// Records every call with the clock level it saw.
class RecordingAgent : public Agent {
public:
    explicit RecordingAgent(const Vaxis_fifo& dut) : dut_(dut) {}
    void sample(uint64_t cycle) override { log.push_back("s" + std::to_string(cycle) + clk()); }
    void drive(uint64_t cycle) override { log.push_back("d" + std::to_string(cycle) + clk()); }
    void on_reset() override { log.push_back("r" + clk()); }
    std::vector<std::string> log;

private:
    std::string clk() const { return dut_.clk ? "^" : "_"; }
    const Vaxis_fifo& dut_;
};

TEST(SimContract, AgentCallOrder) {
    Fifo sim;
    RecordingAgent a(sim.dut());
    sim.add(a);    // drive for the coming edge 0
    sim.tick();    // sample before edge 0 (clock low), drive for edge 1 (clock still high)
    sim.reset(3);  // on_reset, edges 1..3 frozen, drive for edge 4
    sim.tick();
    EXPECT_EQ(a.log, (std::vector<std::string>{"d0_", "s0_", "d1^", "r_", "d4_", "s4_", "d5^"}));
    EXPECT_EQ(sim.cycle(), 5u);
}

TEST(SimContract, SourceAndSinkReleaseTheBusOnReset) {
    Fifo sim;
    AxisSource<SData> src(HELIOS_AXIS_SLAVE(sim.dut(), s_axis));
    AxisSink<SData> sink(HELIOS_AXIS_MASTER(sim.dut(), m_axis));
    src.push(Beat{1});
    sim.add(src);
    sim.add(sink);
    ASSERT_EQ(sim->s_axis_tvalid, 1);
    ASSERT_EQ(sim->m_axis_tready, 1);
    src.on_reset();
    sink.on_reset();
    EXPECT_EQ(sim->s_axis_tvalid, 0) << "AXI4-Stream: tvalid low during reset";
    EXPECT_EQ(sim->m_axis_tready, 0);
}

// ---------------------------------------------------------------------------------------------
// Reset and random initial state

TEST(Reset, MissingResetShowsUpAsRandomState) {
    // randReset(2) + --x-initial unique: each seed gives its own, reproducible initial state.
    std::set<unsigned> states;
    int dirty = 0, failed_without_reset = 0;
    for (uint64_t seed = 1; seed <= 8; ++seed) {
        {
            Fifo sim(seed), again(seed);
            EXPECT_EQ(sim->m_axis_tdata, again->m_axis_tdata) << "same seed, same state";
            states.insert(sim->m_axis_tdata);
            // Reset FIFO: empty (m_axis_tvalid 0) and not full (s_axis_tready 1).
            if (sim->m_axis_tvalid || !sim->s_axis_tready) ++dirty;
        }
        // The same traffic with and without reset(): only the reset run may pass.
        for (bool with_reset : {false, true}) {
            FifoBench b(make_stall(StallMode::None, 1), seed);
            for (uint64_t i = 0; i < 20; ++i) {
                b.src.push(Beat{0x100 + i});
                b.sb.expect({0x100 + i});
            }
            if (with_reset) b.sim.reset();
            b.sim.run_until([] { return false; }, 60);
            if (with_reset) {
                HELIOS_EXPECT_SCOREBOARD(b.sb) << " (seed " << seed << ")";
            } else if (!b.sb.passed()) {
                ++failed_without_reset;
            }
        }
    }
    EXPECT_GT(states.size(), 4u) << "initial state does not look random";
    EXPECT_GT(dirty, 0) << "no seed came up in a non-reset state";
    EXPECT_GT(failed_without_reset, 0) << "skipping reset went unnoticed for every seed";
}

TEST(Reset, AgentsAreHeldDuringReset) {
    Fifo sim;
    AxisSource<SData> src(HELIOS_AXIS_SLAVE(sim.dut(), s_axis));
    AxisMonitor<SData> in_mon(HELIOS_AXIS_SLAVE(sim.dut(), s_axis), "fifo.s_axis");
    sim.add(src);
    sim.add(in_mon);
    src.push(Beat{1});
    src.push(Beat{2});
    sim.tick();
    ASSERT_EQ(sim->s_axis_tvalid, 1) << "source should present beat 1 before reset";
    // Reset withdraws the beat (the one time AXI allows it) and nothing is taken meanwhile,
    // whatever the un-reset FIFO's tready was.
    sim.reset(3);
    EXPECT_EQ(src.sent(), 0u);
    EXPECT_EQ(sim.cycle(), 4u);
    sim.reset(3);  // again, as a mid-test reset would
    EXPECT_EQ(src.sent(), 0u);

    AxisSink<SData> sink(HELIOS_AXIS_MASTER(sim.dut(), m_axis));
    Scoreboard sb("fifo");
    sink.on_beat = sb.checker();
    sb.expect({1});
    sb.expect({2});
    sim.add(sink);
    ASSERT_TRUE(sim.run_until([&] { return sink.received() == 2; }, 20));
    HELIOS_EXPECT_SCOREBOARD(sb);
    EXPECT_EQ(src.first_cycle(), 7u);
    EXPECT_TRUE(in_mon.ok()) << in_mon.error();
}

TEST(AxisSource, PortWidthAndFrameSizeAreEnforced) {
    Fifo sim;
    auto sig = HELIOS_AXIS_SLAVE(sim.dut(), s_axis);
    sig.data_bits = 12;
    AxisSource<SData> src(sig);
    EXPECT_NO_THROW(src.push(Beat{0xfff}));
    EXPECT_THROW(src.push(Beat{0x1000}), std::invalid_argument);
    EXPECT_THROW(src.push_frame({1, 2, 3}, 2, 2), std::invalid_argument);
    EXPECT_THROW(src.push_frame({1, 2, 0x1000, 4}, 2, 2), std::invalid_argument);
    EXPECT_EQ(src.queued(), 1u) << "a rejected frame must not be half queued";
}

// ---------------------------------------------------------------------------------------------
// The per-frame settings agent

// A stream whose frames start at beats 0, 3 and 4, driven cycle by cycle as Sim would: a beat
// taken at edge c shows in `taken` at drive(c + 1).
struct SettingsRig {
    std::vector<uint64_t> starts{0, 3, 4};
    uint64_t taken = 0;
    int shown = -1;
    FrameSettings<int> agent{starts, [this] { return taken; },
                             [this](const int& v) {
                                 shown = v;
                             }};
    explicit SettingsRig(uint64_t delay = 0)
        : agent(
              starts, [this] { return taken; }, [this](const int& v) { shown = v; }, delay) {
        agent.add(10);
        agent.add(20);
        agent.add(30);
    }
    // The settings on the ports for edge `cycle`, when `beats` beats have been taken before it.
    int at(uint64_t cycle, uint64_t beats) {
        taken = beats;
        agent.drive(cycle);
        return shown;
    }
};

TEST(FrameSettings, NextFramesSettingsFromTheEdgeAfterItsFirstBeat) {
    SettingsRig r;
    EXPECT_EQ(r.at(0, 0), 10);  // frame 0's first beat is next
    EXPECT_EQ(r.at(1, 1), 20);  // taken at edge 0: frame 1's settings, two beats early
    EXPECT_EQ(r.at(2, 1), 20);  // a stalled beat changes nothing
    EXPECT_EQ(r.at(3, 3), 20);  // frame 1's first beat is next
    EXPECT_EQ(r.at(4, 4), 30);  // and frame 2's right after it
    EXPECT_EQ(r.at(5, 5), 30);  // after the last frame start, the last settings stay
}

TEST(FrameSettings, DelayHoldsAFrameUntilItsSamplingEdge) {
    SettingsRig r(2);  // sampled two edges after the first beat's handshake
    EXPECT_EQ(r.at(0, 0), 10);
    EXPECT_EQ(r.at(1, 1), 10);  // beat 0 taken at edge 0, sampled at edge 2
    EXPECT_EQ(r.at(2, 2), 10);
    EXPECT_EQ(r.at(3, 3), 20);
    EXPECT_EQ(r.at(4, 4), 20);  // frame 1 taken at edge 3, sampled at 5
    EXPECT_EQ(r.at(5, 5), 20);
    EXPECT_EQ(r.at(6, 5), 30);  // frame 2 taken at edge 4, sampled at 6
    EXPECT_EQ(r.at(7, 5), 30);
}

TEST(FrameSettings, JunkWhereNoFrameIsDue) {
    SettingsRig r;
    int draws = 0;
    r.agent.junk_between(
        [&draws](std::mt19937_64&) {
            ++draws;
            return -1;
        },
        make_rng(1, 2));
    EXPECT_EQ(r.at(0, 0), 10);
    EXPECT_EQ(r.at(1, 1), -1);
    EXPECT_EQ(r.at(2, 2), -1);
    EXPECT_EQ(r.at(3, 3), 20);
    EXPECT_EQ(r.at(4, 4), 30);
    EXPECT_EQ(r.at(5, 5), -1);
    EXPECT_EQ(draws, 3);
    SettingsRig d(1);
    d.agent.junk_between([](std::mt19937_64&) { return -1; }, make_rng(1, 2));
    EXPECT_EQ(d.at(0, 0), 10);
    EXPECT_EQ(d.at(1, 1), 10);  // frame 0 is still due at edge 1
    EXPECT_EQ(d.at(2, 1), -1);
}

// ---------------------------------------------------------------------------------------------
// The Bench base, on the FIFO

class FifoBase : public Bench<Vaxis_fifo> {
public:
    explicit FifoBase(StallConfig stall = {}, uint64_t seed = 1)
        : Bench(seed),
          in(add_input("fifo.s_axis", HELIOS_AXIS_SLAVE(dut(), s_axis), stall)),
          out(add_output("fifo.m_axis", HELIOS_AXIS_MASTER(dut(), m_axis), stall, true)) {
        start();
    }
    void frame(const std::vector<uint64_t>& px, int w, int h) {
        in.push_frame(px, w, h);
        out.scoreboard().expect_frame(px, w, h);
    }
    using Bench::add_agent;
    using Bench::add_check;
    using Bench::add_pending;
    Input<SData>& in;
    Output<SData>& out;
};

HELIOS_STALL_SWEEP(BenchBase);

TEST_P(BenchBase, RunsToTheLastPredictionInEveryMode) {
    const uint64_t seed = this->seed(3000);
    FifoBase b(stall(seed), seed);
    std::mt19937_64 rng = make_rng(seed, 1);
    for (int f = 0; f < 3; ++f) b.frame(random_pixels(rng, 15 * 4), 15, 4);
    ASSERT_TRUE(b.run(10000)) << b.summary();
    HELIOS_EXPECT_BENCH(b);
    EXPECT_EQ(b.in.frame_starts(), (std::vector<uint64_t>{0, 60, 120}));
    EXPECT_EQ(b.out.sink().received(), 180u);
    EXPECT_NE(b.summary().find("fifo.m_axis: ok, 180 item(s) matched"), std::string::npos)
        << b.summary();
    EXPECT_NE(b.summary().find("fifo.s_axis: 180 beat(s) sent, 0 queued"), std::string::npos)
        << b.summary();
    EXPECT_EQ(measure_cycles(b.in.source(), b.out.sink()).pixels, 180u);
}

TEST(BenchBase, MismatchStopsTheRunAndLeadsTheSummary) {
    FifoBase b;
    b.in.push({5});
    b.in.push({6});
    b.out.expect({5});
    b.out.expect({7});
    ASSERT_TRUE(b.run(1000));
    EXPECT_FALSE(b.ok());
    EXPECT_FALSE(b.passed());
    EXPECT_EQ(b.summary().rfind("fifo.m_axis: mismatch at item 1", 0), 0u) << b.summary();
}

TEST(BenchBase, ProtocolErrorFailsTheBench) {
    FifoBase b;
    FlakySource bad(b.dut());
    b.add_agent(bad);  // drives s_axis after the bench's own source: a master breaking the rule
    b.out.sink().hold(true);
    b.sim().run_until([] { return false; }, 60);
    EXPECT_FALSE(b.ok());
    EXPECT_NE(b.summary().find("fifo.s_axis: AXI4-Stream rule broken"), std::string::npos)
        << b.summary();
}

TEST(BenchBase, ChecksAndPendingWork) {
    FifoBase b;
    bool busy = true;
    std::string error;
    b.add_pending([&] { return busy; });
    b.add_check([&] { return error; });
    EXPECT_FALSE(b.run(20)) << "pending work must keep run() going";
    busy = false;
    EXPECT_TRUE(b.run(20));
    EXPECT_TRUE(b.passed()) << b.summary();
    error = "model: broken";
    EXPECT_FALSE(b.passed());
    EXPECT_EQ(b.summary().rfind("model: broken", 0), 0u) << b.summary();
}

TEST(BenchBase, UncheckedOutputRunsUntilQuiet) {
    FifoBase b;
    b.out.set_checked(false);
    for (uint64_t i = 0; i < 30; ++i) b.in.push({i});
    b.out.expect({12345});  // would mismatch if checked
    ASSERT_TRUE(b.run_quiet(10, 1000));
    EXPECT_TRUE(b.passed()) << b.summary();
    EXPECT_EQ(b.out.sink().received(), 30u);
    EXPECT_NE(b.summary().find("30 word(s), not checked word by word"), std::string::npos);
}

TEST(AxisSink, HoldKeepsTreadyLow) {
    FifoBase b;
    for (uint64_t i = 0; i < 10; ++i) b.in.push({i});
    for (uint64_t i = 0; i < 10; ++i) b.out.expect({i});
    b.out.sink().hold(true);
    b.sim().run_until([] { return false; }, 50);
    EXPECT_EQ(b.out.sink().received(), 0u);
    b.out.sink().hold(false);
    const uint64_t from = b.sim().cycle() + 3;
    b.out.sink().hold_between(from, from + 5);
    ASSERT_TRUE(b.run(100));
    HELIOS_EXPECT_BENCH(b);
    // One beat per cycle but for the five held cycles.
    const auto& c = b.out.sink().beat_cycles();
    ASSERT_EQ(c.size(), 10u);
    for (size_t i = 1; i < c.size(); ++i)
        EXPECT_EQ(c[i] - c[i - 1], c[i] == from + 5 ? 6u : 1u) << "beat " << i;
    EXPECT_EQ(std::count(c.begin(), c.end(), from + 5), 1);
}

// ---------------------------------------------------------------------------------------------
// Tracing

// Continuous random traffic through a FIFO; declare it after the Sim so it outlives every tick.
struct Traffic {
    Traffic(Fifo& sim, uint64_t beats)
        : src(HELIOS_AXIS_SLAVE(sim.dut(), s_axis), make_stall(StallMode::Both, 2)),
          sink(HELIOS_AXIS_MASTER(sim.dut(), m_axis), make_stall(StallMode::Both, 3), false) {
        sim.add(src);
        sim.add(sink);
        std::mt19937_64 rng(5);
        for (uint64_t i = 0; i < beats; ++i) src.push(Beat{rng() & 0xffff});
    }
    AxisSource<SData> src;
    AxisSink<SData> sink;
};

void run_traced(Fifo& sim, Traffic& /*keeps the agents alive*/, uint64_t cycles) {
    sim.reset();
    sim.run_until([] { return false; }, cycles);
}

TEST(Trace, OffByDefault) {
    EnvGuard g("HELIOS_TRACE", std::nullopt);
    Fifo sim;
    Traffic t(sim, 100);
    run_traced(sim, t, 100);
    EXPECT_FALSE(sim.tracing());
}

TEST(Trace, EnvTraceIsCompleteAndWindowIsSmall) {
    TempFile full("full"), window("window");
    EnvGuard from("HELIOS_TRACE_FROM", std::nullopt), to("HELIOS_TRACE_TO", std::nullopt);
    constexpr uint64_t kCycles = 3000;
    uint64_t end_cycle = 0;
    {
        EnvGuard g("HELIOS_TRACE", full.str());
        Fifo sim;
        Traffic t(sim, kCycles);
        run_traced(sim, t, kCycles);
        EXPECT_TRUE(sim.tracing());
        end_cycle = sim.cycle();
        // No close_trace(): the destructor must finish the file, as after a failed ASSERT.
    }
    ASSERT_TRUE(fs::exists(full.path()));
    const auto full_size = fs::file_size(full.path());
    EXPECT_GT(full_size, 0u);
    const auto info = read_fst(full.path());
    ASSERT_TRUE(info) << "FST reader cannot parse " << full.str();
    EXPECT_GT(info->vars, 10u);
    EXPECT_EQ(info->start_time, kTimePerCycle / 2);  // rising edge of cycle 0
    EXPECT_EQ(info->end_time, kTimePerCycle * end_cycle);

    {
        EnvGuard g("HELIOS_TRACE", window.str());
        EnvGuard f("HELIOS_TRACE_FROM", "2000"), t("HELIOS_TRACE_TO", "2010");
        Fifo sim;
        AxisSource<SData> src(HELIOS_AXIS_SLAVE(sim.dut(), s_axis));
        sim.add(src);
        sim.reset();
        sim.run_until([&] { return sim.cycle() == 1500; }, 5000);
        EXPECT_FALSE(sim.tracing()) << "opened before the window";
        EXPECT_FALSE(fs::exists(window.path()));
        sim.run_until([&] { return sim.cycle() == 2005; }, 5000);
        EXPECT_TRUE(sim.tracing());
        sim.run_until([&] { return sim.cycle() == 2100; }, 5000);
        EXPECT_FALSE(sim.tracing()) << "still open after the window";
        // Closed once past the window, so the file is complete while the Sim lives on.
        const auto w = read_fst(window.path());
        ASSERT_TRUE(w) << "windowed trace not readable";
        EXPECT_EQ(w->start_time, kTimePerCycle * 2000);
        EXPECT_EQ(w->end_time, kTimePerCycle * 2010 + kTimePerCycle / 2);
    }
    // The ratio, not an absolute size, so FST compression details do not matter.
    EXPECT_LT(fs::file_size(window.path()) * 5, full_size)
        << "window " << fs::file_size(window.path()) << " B vs full " << full_size << " B";
}

TEST(Trace, ExplicitOpenAndClose) {
    TempFile f("explicit");
    EnvGuard g("HELIOS_TRACE", std::nullopt);
    Fifo sim;
    sim.open_trace(f.str(), 0, 1000);
    Traffic t(sim, 50);
    run_traced(sim, t, 50);
    EXPECT_TRUE(sim.tracing());
    sim.close_trace();
    EXPECT_FALSE(sim.tracing());
    const auto size = fs::file_size(f.path());
    sim.run_until([] { return false; }, 50);
    EXPECT_EQ(fs::file_size(f.path()), size) << "dumped after close_trace()";
    const auto info = read_fst(f.path());
    ASSERT_TRUE(info);
    EXPECT_EQ(info->end_time, kTimePerCycle * 54);  // 4 reset + 50 cycles
}

TEST(Trace, ConfigFromEnv) {
    EnvGuard from("HELIOS_TRACE_FROM", std::nullopt), to("HELIOS_TRACE_TO", std::nullopt);
    {
        EnvGuard g("HELIOS_TRACE", std::nullopt);
        EXPECT_FALSE(TraceConfig::from_env());
    }
    EnvGuard g("HELIOS_TRACE", "x.fst");
    {
        const auto c = TraceConfig::from_env();
        ASSERT_TRUE(c);
        EXPECT_EQ(c->path, "x.fst");
        EXPECT_EQ(c->from, 0u);
        EXPECT_EQ(c->to, std::numeric_limits<uint64_t>::max());
    }
    {
        EnvGuard f("HELIOS_TRACE_FROM", "100"), t("HELIOS_TRACE_TO", "0x200");
        const auto c = TraceConfig::from_env();
        ASSERT_TRUE(c);
        EXPECT_EQ(c->from, 100u);
        EXPECT_EQ(c->to, 512u);
    }
    {
        EnvGuard f("HELIOS_TRACE_FROM", "300"), t("HELIOS_TRACE_TO", "200");
        EXPECT_THROW(TraceConfig::from_env(), std::invalid_argument);
    }
    {
        EnvGuard f("HELIOS_TRACE_FROM", "soon");
        EXPECT_THROW(TraceConfig::from_env(), std::invalid_argument);
    }
}

// rtl/common/overflow_counter.v (docs/framing.md section 4) with LOST_W = 23: three cycles of the
// widest loss take the count to kOverflowCountMax, where no core's flood ever gets.
using OverflowCounter = Sim<Voverflow_counter_w23>;
constexpr uint32_t kWidestLoss = (uint32_t{1} << 23) - 1;

TEST(OverflowCounter, SaturatesAtItsLimitAndStaysThere) {
    OverflowCounter s;
    s->clear_i = 0;
    s->lost_i = 0;
    s.reset();
    ASSERT_EQ(s->count_o, 0u);
    ASSERT_EQ(s->overflow_o, 0);
    // 2 * (2^23 - 1) = 2^24 - 2: one below the limit, then exactly at it, then past it.
    s->lost_i = kWidestLoss;
    s.tick();
    s.tick();
    EXPECT_EQ(s->count_o, formats::framing::kOverflowCountMax - 1);
    s->lost_i = 1;
    s.tick();
    EXPECT_EQ(s->count_o, formats::framing::kOverflowCountMax);
    s->lost_i = kWidestLoss;
    for (int i = 0; i < 4; ++i) {
        s.tick();
        EXPECT_EQ(s->count_o, formats::framing::kOverflowCountMax) << "cycle " << i;
        EXPECT_EQ(s->overflow_o, 1);
    }
    s->lost_i = 0;
    s.tick();
    EXPECT_EQ(s->count_o, formats::framing::kOverflowCountMax);
}

TEST(OverflowCounter, ClearInTheCycleOfALossKeepsThatLoss) {
    OverflowCounter s;
    s->clear_i = 0;
    s->lost_i = 5;
    s.reset();
    s.tick();
    ASSERT_EQ(s->count_o, 5u);
    // The new loss wins over the clear of its cycle (docs/framing.md section 4).
    s->clear_i = 1;
    s->lost_i = 3;
    s.tick();
    EXPECT_EQ(s->count_o, 3u);
    EXPECT_EQ(s->overflow_o, 1);
    // A clear alone empties it.
    s->lost_i = 0;
    s.tick();
    EXPECT_EQ(s->count_o, 0u);
    EXPECT_EQ(s->overflow_o, 0);
}

}  // namespace
}  // namespace helios::tb
