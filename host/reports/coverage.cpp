// SPDX-License-Identifier: Apache-2.0
// Per-module line and toggle coverage from a merged Verilator coverage file.
#include "coverage.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "markdown.hpp"
#include "report_io.hpp"

namespace helios::reports {

using nlohmann::json;

namespace {

// One line of a Verilator .dat: C '<\001key\002value...>' count.
struct Point {
    std::map<std::string, std::string> keys;
    uint64_t count = 0;
};

std::vector<Point> parse_dat(const std::string& text, const std::string& file) {
    std::vector<Point> points;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("C '", 0) != 0) continue;
        const size_t close = line.rfind('\'');
        if (close <= 2) throw std::runtime_error(file + ": malformed line: " + line);
        const std::string body = line.substr(3, close - 3);
        Point p;
        p.count = std::stoull(line.substr(close + 1));
        size_t i = 0;
        while (i < body.size()) {
            if (body[i] != '\001') throw std::runtime_error(file + ": malformed key in: " + line);
            const size_t sep = body.find('\002', i);
            const size_t next = body.find('\001', i + 1);
            if (sep == std::string::npos) throw std::runtime_error(file + ": key without value");
            p.keys[body.substr(i + 1, sep - i - 1)] =
                body.substr(sep + 1, (next == std::string::npos ? body.size() : next) - sep - 1);
            i = next == std::string::npos ? body.size() : next;
        }
        points.push_back(std::move(p));
    }
    return points;
}

struct Tally {
    // Key of a point across instances and parameterisations (file, line, column, comment):
    // covered when any of them hit it.
    std::map<std::tuple<std::string, int, std::string, std::string>, uint64_t> points;
    size_t total() const { return points.size(); }
    size_t hit() const {
        return static_cast<size_t>(std::count_if(points.begin(), points.end(),
                                                 [](const auto& p) { return p.second > 0; }));
    }
};

std::string relative(const std::string& file, const std::string& rtl_root) {
    const size_t at = file.find(rtl_root);
    return at == std::string::npos ? file : "rtl" + file.substr(at + rtl_root.size());
}

std::map<std::pair<std::string, int>, std::string> read_waivers(const std::filesystem::path& f) {
    std::map<std::pair<std::string, int>, std::string> w;
    if (f.empty()) return w;
    std::istringstream in(read_text(f));
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (line.empty() || line[0] == '#') continue;
        const size_t colon = line.find(':'), space = line.find(' ');
        int at = 0;
        if (colon == std::string::npos || space == std::string::npos || space < colon ||
            (at = std::atoi(line.substr(colon + 1, space - colon - 1).c_str())) <= 0)
            throw std::runtime_error(f.string() + ":" + std::to_string(n) +
                                     ": not '<file>:<line> <reason>'");
        w[{line.substr(0, colon), at}] = line.substr(space + 1);
    }
    return w;
}

}  // namespace

CoverageReport summarize_coverage(const std::filesystem::path& dat,
                                  const std::filesystem::path& rtl_root, double min_line,
                                  const std::filesystem::path& waivers) {
    const auto waived = read_waivers(waivers);
    std::set<std::pair<std::string, int>> used;
    const std::vector<Point> points = parse_dat(read_text(dat), dat.string());
    if (points.empty()) throw std::runtime_error(dat.string() + ": no coverage points");
    std::string root = std::filesystem::weakly_canonical(rtl_root).string();
    std::map<std::string, Tally> line, toggle;
    std::map<std::string, std::string> file_of;
    for (const Point& p : points) {
        const auto page = p.keys.find("page");
        if (page == p.keys.end()) continue;
        const std::string& pg = page->second;
        const size_t slash = pg.find('/');
        if (slash == std::string::npos) continue;
        const std::string kind = pg.substr(0, slash);
        const std::string file = p.keys.count("f") ? p.keys.at("f") : "";
        // Only the RTL's own modules: test benches and Verilator's internals are not reported.
        if (file.find(root) == std::string::npos) continue;
        // One module per file, named after it: every parameterisation Verilator gives a name of
        // its own (camera_sensor_if__W280, ...) counts as the module, so a line hit in any of
        // them is hit.
        const std::string module = std::filesystem::path(file).stem().string();
        const int l = p.keys.count("l") ? std::stoi(p.keys.at("l")) : 0;
        const std::string col = p.keys.count("n") ? p.keys.at("n") : "";
        const std::string what = p.keys.count("o") ? p.keys.at("o") : "";
        auto key = std::make_tuple(relative(file, root), l, col, what);
        Tally* t = kind == "v_line"     ? &line[module]
                   : kind == "v_toggle" ? &toggle[module]
                                        : nullptr;
        if (!t) continue;
        if (t == &line[module]) {
            const std::pair<std::string, int> at{std::get<0>(key), l};
            if (waived.count(at)) {
                used.insert(at);
                continue;
            }
        }
        t->points[key] += p.count;
        file_of[module] = relative(file, root);
    }
    CoverageReport r;
    json modules = json::array();
    Table tab(
        {"module", "file", "line points", "hit", "line %", "toggle points", "hit", "toggle %"},
        "llrrrrrr");
    std::string uncovered;
    for (const auto& [module, file] : file_of) {
        const Tally& l = line[module];
        const Tally& t = toggle[module];
        const double lp = l.total() ? 100.0 * l.hit() / l.total() : 100.0;
        const double tp = t.total() ? 100.0 * t.hit() / t.total() : 100.0;
        tab.row({module, file, std::to_string(l.total()), std::to_string(l.hit()), fixed(lp, 1),
                 std::to_string(t.total()), std::to_string(t.hit()), fixed(tp, 1)});
        modules.push_back({{"module", module},
                           {"file", file},
                           {"line_points", l.total()},
                           {"line_hit", l.hit()},
                           {"line_percent", lp},
                           {"toggle_points", t.total()},
                           {"toggle_hit", t.hit()},
                           {"toggle_percent", tp}});
        if (lp < min_line) r.below.push_back(module);
        std::set<std::pair<std::string, int>> missed;
        for (const auto& [k, c] : l.points)
            if (c == 0) missed.insert({std::get<0>(k), std::get<1>(k)});
        if (!missed.empty()) {
            uncovered += module + ":";
            for (const auto& [f, ln] : missed) {
                uncovered += ' ';
                uncovered += std::to_string(ln);
            }
            uncovered += "\n";
        }
    }
    std::string waived_text;
    json waived_json = json::array();
    for (const auto& [at, why] : waived) {
        if (!used.count(at))
            throw std::runtime_error(waivers.string() + ": " + at.first + ":" +
                                     std::to_string(at.second) + " matches no line point");
        waived_text += at.first + ":" + std::to_string(at.second) + " " + why + "\n";
        waived_json.push_back({{"file", at.first}, {"line", at.second}, {"reason", why}});
    }
    r.text =
        "Verilator line and toggle coverage of the whole regression (make coverage), per "
        "module; a point counts as hit when any instance hit it.\n\n" +
        tab.str() + "\nLines never reached (module: line numbers in its file):\n" +
        (uncovered.empty() ? std::string("none\n") : uncovered) +
        "\nWaived (left out of the figures):\n" +
        (waived_text.empty() ? std::string("none\n") : waived_text);
    if (!r.below.empty()) {
        r.text += "\nBelow " + fixed(min_line, 0) + " % line coverage:";
        for (const auto& m : r.below) r.text += " " + m;
        r.text += "\n";
    }
    r.json = {{"schema", "helios-coverage/1"},
              {"min_line_percent", min_line},
              {"modules", modules},
              {"waived", waived_json}};
    return r;
}

void check_coverage(const json& c) {
    if (c.value("schema", "") != "helios-coverage/1")
        throw std::runtime_error("coverage.json: schema is not helios-coverage/1");
    if (c.at("modules").empty()) throw std::runtime_error("coverage.json: no modules");
    for (const json& m : c.at("modules"))
        for (const char* k : {"module", "line_points", "line_hit", "toggle_points", "toggle_hit"})
            if (!m.contains(k)) throw std::runtime_error(std::string("coverage.json: no ") + k);
}

std::string render_coverage(const json& c) {
    check_coverage(c);
    const double floor = c.at("min_line_percent").get<double>();
    Table tab({"module", "file", "line points", "line %", "toggle points", "toggle %"}, "llrrrr");
    size_t below = 0, lines = 0, lines_hit = 0, toggles = 0, toggles_hit = 0;
    for (const json& m : c.at("modules")) {
        const size_t lp = m.at("line_points"), lh = m.at("line_hit");
        const size_t tp = m.at("toggle_points"), th = m.at("toggle_hit");
        const double lpc = lp ? 100.0 * static_cast<double>(lh) / static_cast<double>(lp) : 100.0;
        const double tpc = tp ? 100.0 * static_cast<double>(th) / static_cast<double>(tp) : 100.0;
        const bool low = lpc < floor;
        below += low ? 1 : 0;
        lines += lp;
        lines_hit += lh;
        toggles += tp;
        toggles_hit += th;
        tab.row({std::string("`").append(m.at("module").get<std::string>()).append("`"),
                 m.at("file").get<std::string>(), std::to_string(lp),
                 low ? std::string("**").append(fixed(lpc, 1)).append("**") : fixed(lpc, 1),
                 std::to_string(tp), fixed(tpc, 1)});
    }
    const auto pct = [](size_t hit, size_t all) {
        return fixed(all ? 100.0 * static_cast<double>(hit) / static_cast<double>(all) : 100.0, 1);
    };
    return tab.str() + "\nAll modules: " + pct(lines_hit, lines) + " % of " +
           std::to_string(lines) + " line points, " + pct(toggles_hit, toggles) + " % of " +
           std::to_string(toggles) + " toggle points; " + std::to_string(below) +
           " module(s) below the " + fixed(floor, 0) + " % line floor (bold).\n";
}

}  // namespace helios::reports
