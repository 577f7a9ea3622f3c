// SPDX-License-Identifier: Apache-2.0
// Strict JSON reader for the register settings: every key known, every value in range.
#include "run_config.hpp"

#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "helios/formats/camera.hpp"
#include "helios/golden/harris.hpp"
#include "run_input.hpp"

namespace helios::app {

namespace {

using nlohmann::json;
using sw::system::FirmwareConfig;
using sw::system::HsvBox;

class Reader {
public:
    explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& key, const std::string& what) const {
        throw InputError("config file '" + file_.string() +
                         "': " + (key.empty() ? what : "key '" + key + "' " + what));
    }
    void only(const json& obj, const std::string& where, std::set<std::string> keys) const {
        if (!obj.is_object()) fail(where, "must be an object");
        for (const auto& [k, v] : obj.items())
            if (!keys.count(k)) fail(where.empty() ? k : where + "." + k, "is not a known key");
    }
    int64_t integer(const json& obj, const std::string& where, const std::string& key, int64_t lo,
                    int64_t hi, int64_t current) const {
        if (!obj.contains(key)) return current;
        const json& v = obj.at(key);
        const std::string name = where.empty() ? key : where + "." + key;
        if (!v.is_number_integer())
            fail(name, "must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
        const int64_t x = v.get<int64_t>();
        if (x < lo || x > hi)
            fail(name, "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + " (got " +
                           std::to_string(x) + ")");
        return x;
    }
    bool boolean(const json& obj, const std::string& where, const std::string& key,
                 bool current) const {
        if (!obj.contains(key)) return current;
        const json& v = obj.at(key);
        if (!v.is_boolean()) fail(where.empty() ? key : where + "." + key, "must be true or false");
        return v.get<bool>();
    }
    // [lo, hi], both inclusive, in 0..max.
    void range(const json& obj, const std::string& where, const std::string& key, int max,
               uint8_t& lo, uint8_t& hi) const {
        if (!obj.contains(key)) return;
        const json& v = obj.at(key);
        const std::string name = where + "." + key;
        if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() ||
            !v[1].is_number_integer())
            fail(name, "must be [low, high], two integers in 0.." + std::to_string(max));
        const int64_t a = v[0].get<int64_t>(), b = v[1].get<int64_t>();
        if (a < 0 || a > max || b < 0 || b > max)
            fail(name, "must be [low, high] in 0.." + std::to_string(max));
        lo = static_cast<uint8_t>(a);
        hi = static_cast<uint8_t>(b);
    }
    void box(const json& obj, const std::string& where, HsvBox& b) const {
        only(obj, where, {"enable", "h", "s", "v"});
        b.enable = boolean(obj, where, "enable", b.enable);
        range(obj, where, "h", 179, b.h_lo, b.h_hi);  // h_lo > h_hi wraps through 0 (red)
        range(obj, where, "s", 255, b.s_lo, b.s_hi);
        range(obj, where, "v", 255, b.v_lo, b.v_hi);
        if (b.s_lo > b.s_hi) fail(where + ".s", "must have low <= high");
        if (b.v_lo > b.v_hi) fail(where + ".v", "must have low <= high");
    }

private:
    std::filesystem::path file_;
};

}  // namespace

void apply_config_file(const std::filesystem::path& file, FirmwareConfig& cfg) {
    const Reader r(file);
    if (!std::filesystem::is_regular_file(file)) r.fail("", "no such file");
    std::ifstream in(file);
    json j;
    try {
        j = json::parse(in);
    } catch (const json::exception& e) {
        // A syntax error (parse_error) or a number too large for a double (out_of_range 406,
        // found by fuzz_config): either way the file is not JSON this reads.
        std::string msg = e.what();
        for (char& c : msg)
            if (c == '\n') c = ' ';
        r.fail("", "not valid JSON (" + msg + ")");
    }
    r.only(j, "",
           {"harris", "features", "pq", "tm", "color", "camera", "mode_switching", "target"});
    auto& s = cfg.settings;
    if (j.contains("harris")) {
        const json& h = j["harris"];
        r.only(h, "harris", {"threshold", "nms"});
        s.harris_threshold = static_cast<uint16_t>(r.integer(
            h, "harris", "threshold", 0, golden::kHarrisMaxThreshold, s.harris_threshold));
        s.harris_nms = r.boolean(h, "harris", "nms", s.harris_nms);
    }
    if (j.contains("features")) {
        const json& f = j["features"];
        if (f == "tm")
            s.features = sw::system::FeatureSource::kTemplateMatch;
        else if (f == "pq")
            s.features = sw::system::FeatureSource::kPriorityQueue;
        else
            r.fail("features", "must be \"tm\" (template matcher) or \"pq\" (priority queue)");
    }
    if (j.contains("pq")) {
        const json& p = j["pq"];
        r.only(p, "pq", {"min_dist"});
        // min_dist_i: max(X_W, Y_W) + 1 = 11 bits for the Harris word (docs/pq.md).
        s.pq_min_dist =
            static_cast<uint32_t>(r.integer(p, "pq", "min_dist", 0, 2047, s.pq_min_dist));
    }
    if (j.contains("tm")) {
        const json& t = j["tm"];
        r.only(t, "tm", {"search_dx", "search_dy"});
        // search_dx_i, search_dy_i: 11 and 10 bits signed (docs/tm.md, Ports).
        s.search_dx = static_cast<int>(r.integer(t, "tm", "search_dx", -1024, 1023, s.search_dx));
        s.search_dy = static_cast<int>(r.integer(t, "tm", "search_dy", -512, 511, s.search_dy));
    }
    if (j.contains("color")) {
        const json& c = j["color"];
        r.only(c, "color", {"enable", "mask", "red", "cyan"});
        s.color_enable = r.boolean(c, "color", "enable", s.color_enable);
        s.color_mask = r.boolean(c, "color", "mask", s.color_mask);
        if (c.contains("red")) r.box(c["red"], "color.red", s.colors[0]);
        if (c.contains("cyan")) r.box(c["cyan"], "color.cyan", s.colors[1]);
    }
    if (j.contains("camera")) {
        const json& c = j["camera"];
        r.only(c, "camera", {"pattern", "gains"});
        if (c.contains("pattern")) {
            const json& p = c["pattern"];
            const auto code =
                p.is_string() ? formats::camera::parse_pattern(p.get<std::string>()) : std::nullopt;
            if (!code) r.fail("camera.pattern", "must be \"RGGB\", \"GRBG\", \"GBRG\" or \"BGGR\"");
            s.camera.pattern = *code;
        }
        if (c.contains("gains")) {
            const json& g = c["gains"];
            const int max = formats::camera::kGainMax;
            if (!g.is_array() || g.size() != 3 || !g[0].is_number_integer() ||
                !g[1].is_number_integer() || !g[2].is_number_integer() || g[0] < 0 || g[1] < 0 ||
                g[2] < 0 || g[0] > max || g[1] > max || g[2] > max)
                r.fail("camera.gains", "must be [r, g, b], three U4.8 integers in 0.." +
                                           std::to_string(max) + " (256 = 1.0)");
            s.camera.gains = {g[0].get<uint16_t>(), g[1].get<uint16_t>(), g[2].get<uint16_t>()};
        }
    }
    if (j.contains("mode_switching")) {
        const json& m = j["mode_switching"];
        r.only(m, "mode_switching", {"enabled", "acquire_frames", "lose_frames"});
        auto& w = cfg.switching;
        w.enabled = r.boolean(m, "mode_switching", "enabled", w.enabled);
        w.acquire_frames = static_cast<int>(
            r.integer(m, "mode_switching", "acquire_frames", 1, 1000, w.acquire_frames));
        w.lose_frames =
            static_cast<int>(r.integer(m, "mode_switching", "lose_frames", 1, 1000, w.lose_frames));
    }
    if (j.contains("target")) {
        const json& t = j["target"];
        r.only(t, "target", {"min_mass"});
        cfg.target.min_mass = r.integer(t, "target", "min_mass", 1, 640 * 480, cfg.target.min_mass);
    }
}

std::string default_config_json() {
    const FirmwareConfig c;
    const auto& s = c.settings;
    const auto box = [](const HsvBox& b) {
        return json{{"enable", b.enable},
                    {"h", {b.h_lo, b.h_hi}},
                    {"s", {b.s_lo, b.s_hi}},
                    {"v", {b.v_lo, b.v_hi}}};
    };
    const json j = {
        {"harris", {{"threshold", s.harris_threshold}, {"nms", s.harris_nms}}},
        {"features", s.features == sw::system::FeatureSource::kTemplateMatch ? "tm" : "pq"},
        {"pq", {{"min_dist", s.pq_min_dist}}},
        {"tm", {{"search_dx", s.search_dx}, {"search_dy", s.search_dy}}},
        {"color",
         {{"enable", s.color_enable},
          {"mask", s.color_mask},
          {"red", box(s.colors[0])},
          {"cyan", box(s.colors[1])}}},
        {"camera",
         {{"pattern", std::string(formats::camera::pattern_name(s.camera.pattern))},
          {"gains", {s.camera.gains.r, s.camera.gains.g, s.camera.gains.b}}}},
        {"mode_switching",
         {{"enabled", c.switching.enabled},
          {"acquire_frames", c.switching.acquire_frames},
          {"lose_frames", c.switching.lose_frames}}},
        {"target", {{"min_mass", c.target.min_mass}}},
    };
    return j.dump(2) + "\n";
}

}  // namespace helios::app
