// SPDX-License-Identifier: Apache-2.0
// The generated regions of docs/performance.md: latency and throughput, simulation speed.
#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

#include "markdown.hpp"
#include "render.hpp"

namespace helios::reports {

using nlohmann::json;

namespace {

std::string n(const json& v) {
    return grouped(v.get<long long>());
}

void need(const json& j, const std::string& where, std::initializer_list<const char*> keys) {
    for (const char* k : keys)
        if (!j.contains(k) || j.at(k).is_null())
            throw std::runtime_error(where + ": field '" + k + "' missing");
}

}  // namespace

void check_profile(const json& p) {
    if (p.value("schema", "") != "helios-profile/1")
        throw std::runtime_error("profile.json: schema is not helios-profile/1");
    for (const json& c : p.at("cores"))
        need(c, "profile.json core",
             {"name", "first_in_to_first_out", "last_in_to_last_out", "cycles_per_frame",
              "pixels_per_clock", "fps_at_100mhz", "harness_mcycles_per_second"});
    if (p.at("tm").at("pe_sweep").empty()) throw std::runtime_error("profile.json: no PE sweep");
    for (const json& t : p.at("tm").at("pe_sweep"))
        need(t, "profile.json tm.pe_sweep", {"p", "cycles_per_feature", "first_in_to_first_out"});
    for (const json& t : p.at("tm").at("with_camera"))
        need(t, "profile.json tm.with_camera",
             {"p", "cycles_per_feature", "matched_within_frame_period",
              "features_per_frame_computed"});
    if (p.at("system").at("frames").empty())
        throw std::runtime_error("profile.json: no system frames");
    need(p.at("thesis"), "profile.json thesis",
         {"fps", "features_per_frame", "cycles_per_feature"});
}

std::string render_profile(const json& p) {
    check_profile(p);
    const double mhz = p.at("clock_hz").get<double>() / 1e6;
    std::string s;
    s += "### Streaming cores (one frame, no stall; `make profile`)\n\n";
    Table t({"core", "stimulus", "first in to first out", "last in to last out", "cycles / frame",
             "pixels / clock", "us / frame at 100 MHz", "fps at 100 MHz"},
            "llrrrrrr");
    for (const json& c : p.at("cores")) {
        // A core fed feature words (pq_core) has no frame rate of its own.
        const bool pixels = c.value("pixel_stream", true);
        t.row({"`" + c.at("name").get<std::string>() + "`", c.at("stimulus"),
               n(c.at("first_in_to_first_out")), n(c.at("last_in_to_last_out")),
               n(c.at("cycles_per_frame")), pixels ? fixed(c.at("pixels_per_clock"), 4) : "-",
               fixed(c.at("frame_us_at_100mhz"), 1),
               pixels ? fixed(c.at("fps_at_100mhz"), 1) : "-"});
    }
    s += t.str();
    s += "\nCycles are handshake edges of the harness (`tb::FrameCycles`): first in to first out "
         "is the latency, last in to last out the drain, cycles per frame counts both end "
         "edges. For `pq_core` the beats are feature words and the output is its list: its "
         "row is the time it adds after a frame's last feature, not a frame rate.\n";

    s += "\n### Template matching: cycles per feature against the number of PEs\n\n";
    const json& th = p.at("thesis");
    Table m({"P", "SRAM latency", "cycles / feature (measured)", "us / feature at 100 MHz",
             "first feature in to first pair out", "features / frame at 30 fps (computed)"},
            "rrrrrr");
    const double period = p.at("frame_period_cycles_30fps").get<double>();
    for (const json& e : p.at("tm").at("pe_sweep")) {
        const double cpf = e.at("cycles_per_feature");
        m.row({n(e.at("p")), n(e.at("sram_latency")), fixed(cpf, 1), fixed(cpf / mhz, 2),
               n(e.at("first_in_to_first_out")), grouped(static_cast<long long>(period / cpf))});
    }
    m.row({"thesis", "-", "about " + n(th.at("cycles_per_feature")),
           fixed(th.at("cycles_per_feature").get<double>() / mhz, 0), "-",
           n(th.at("features_per_frame")) + " (measured, thesis 3.4)"});
    s += m.str();
    s += "\nFeatures per frame here is the frame period (" +
         grouped(static_cast<long long>(period)) +
         " cycles at 30 fps and 100 MHz) over the measured cycles per feature, with both images "
         "already in SRAM. The plot: `docs/img/tm_cycles_per_feature.svg`.\n\n"
         "![cycles per feature against P](img/tm_cycles_per_feature.svg)\n";

    s += "\n### Template matching with the camera writing the next image\n\n";
    Table c({"P", "features offered", "cycles / feature (measured)",
             "matched within one frame period (measured)", "camera start to first pair",
             "features / frame at 30 fps (computed)", "thesis"},
            "rrrrrrr");
    for (const json& e : p.at("tm").at("with_camera"))
        c.row({n(e.at("p")), n(e.at("features_offered")), fixed(e.at("cycles_per_feature"), 1),
               n(e.at("matched_within_frame_period")), n(e.at("camera_start_to_first_result")),
               n(e.at("features_per_frame_computed")), n(th.at("features_per_frame"))});
    s += c.str();

    s += "\n### The system top (`helios_top`, 640x480, the thesis's settings)\n\n";
    Table y({"frame", "cycles (first pixel to last interrupt handled)", "camera cycles", "features",
             "pairs", "us at 100 MHz", "fps at 100 MHz"},
            "rrrrrrr");
    for (const json& f : p.at("system").at("frames"))
        y.row({n(f.at("frame")), n(f.at("cycles")), n(f.at("camera_cycles")), n(f.at("features")),
               n(f.at("pairs")), fixed(f.at("frame_us_at_100mhz"), 1),
               fixed(f.at("fps_at_100mhz"), 1)});
    s += y.str();
    long long max_p = 0;
    for (const json& e : p.at("tm").at("pe_sweep"))
        max_p = std::max(max_p, e.at("p").get<long long>());
    s += "\nPhysical limits (computed): one pixel per clock is " +
         fixed(p.at("limits").at("one_pixel_per_clock_fps_640x480"), 1) +
         " fps at 640x480 and 100 MHz; the thesis ran at " + n(th.at("fps")) +
         " fps. Matching is bound by the one SRAM port: at P = " + grouped(max_p) +
         ", the largest P of the sweep, the matcher asks for a word almost every clock, so more "
         "PEs would not shorten its cycles per feature (docs/tm.md section 6).\n";
    return s;
}

void check_simspeed(const json& b) {
    if (!b.contains("benchmarks") || b.at("benchmarks").empty())
        throw std::runtime_error("simspeed.json: no benchmarks");
    for (const json& e : b.at("benchmarks")) {
        need(e, "simspeed.json benchmark", {"name", "real_time"});
        if (e.value("run_type", "iteration") == "iteration" && !e.contains("cycles_per_second"))
            throw std::runtime_error("simspeed.json: " + e.at("name").get<std::string>() +
                                     " has no cycles_per_second counter");
    }
}

std::string render_simspeed(const json& b) {
    check_simspeed(b);
    // Benchmark names are BM_<How>/<core>: Bare, Harness, BareFst, Icarus.
    std::map<std::string, std::map<std::string, double>> speed;
    for (const json& e : b.at("benchmarks")) {
        if (e.value("run_type", "iteration") != "iteration") continue;
        const std::string name = e.at("name");
        const size_t slash = name.find('/');
        if (slash == std::string::npos || name.rfind("BM_", 0) != 0) continue;
        const std::string how = name.substr(3, slash - 3);
        std::string core = name.substr(slash + 1);
        if (const size_t more = core.find('/'); more != std::string::npos) core.resize(more);
        speed[core][how] = e.at("cycles_per_second").get<double>();
    }
    auto cell = [](const std::map<std::string, double>& m, const char* k) -> std::string {
        const auto it = m.find(k);
        return it == m.end() ? "-" : fixed(it->second / 1e6, it->second < 1e5 ? 4 : 2);
    };
    auto ratio = [](const std::map<std::string, double>& m, const char* a,
                    const char* b2) -> std::string {
        const auto x = m.find(a), y = m.find(b2);
        return x == m.end() || y == m.end() ? "-" : fixed(x->second / y->second, 2) + "x";
    };
    Table t({"model", "bare (Mcycles/s)", "harness", "bare, FST", "harness, FST", "bare / harness",
             "Icarus (Mcycles/s)", "Verilator / Icarus"},
            "lrrrrrrr");
    for (const auto& [core, m] : speed)
        t.row({"`" + core + "`", cell(m, "Bare"), cell(m, "Harness"), cell(m, "BareFst"),
               cell(m, "HarnessFst"), ratio(m, "Bare", "Harness"), cell(m, "Icarus"),
               ratio(m, "Bare", "Icarus")});
    std::string s = t.str();
    if (b.contains("context")) {
        const json& c = b.at("context");
        s += "\nMachine: " + std::to_string(c.value("num_cpus", 0)) + " CPUs at " +
             std::to_string(c.value("mhz_per_cpu", 0)) + " MHz, load average " +
             (c.contains("load_avg") && !c.at("load_avg").empty()
                  ? fixed(c.at("load_avg").at(0).get<double>(), 1)
                  : std::string("-")) +
             " when the benchmarks ran (`" + c.value("executable", std::string("bench_sim")) +
             "`, " + c.value("date", std::string("")) + ").\n";
    }
    return s;
}

}  // namespace helios::reports
