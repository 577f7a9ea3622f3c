// SPDX-License-Identifier: Apache-2.0
// Resource figures of every synthesized core from Yosys's outputs (stat -json, ltp, the log).
#include "resources.hpp"

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "report_io.hpp"

namespace helios::reports {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// LUTs one distributed-RAM primitive occupies (UG070 for Virtex-4, UG474 for 7 series).
const std::map<std::string, int>& lutram_luts() {
    static const std::map<std::string, int> m = {
        {"RAM16X1S", 1}, {"RAM16X1D", 2},   {"RAM32X1S", 2},   {"RAM32X1D", 4},    {"RAM64X1S", 4},
        {"RAM64X1D", 8}, {"RAM16X2S", 2},   {"RAM16X4S", 4},   {"RAM16X8S", 8},    {"RAM32X2S", 4},
        {"RAM32X4S", 8}, {"RAM32X8S", 16},  {"RAM128X1S", 8},  {"RAM128X1D", 16},  {"RAM32M", 4},
        {"RAM64M", 4},   {"RAM32X1D_1", 2}, {"RAM64X1D_1", 2}, {"RAM128X1D_1", 4}, {"RAM256X1S", 4},
    };
    return m;
}

bool starts(const std::string& s, const char* p) {
    return s.rfind(p, 0) == 0;
}

// The module's (or, flattened, the design's) cell counts in a stat -json file.
const json& cells_of(const json& stat, const fs::path& file) {
    if (stat.contains("design")) return stat.at("design").at("num_cells_by_type");
    if (stat.contains("modules") && stat.at("modules").size() == 1)
        return stat.at("modules").begin()->at("num_cells_by_type");
    throw std::runtime_error(file.string() + ": no design cell counts");
}

}  // namespace

json classify_cells(const json& cells, const std::string& family) {
    int lut = 0, inv = 0, lutram = 0, srl = 0, ff = 0, bram18 = 0, dsp = 0, carry = 0, muxf = 0,
        io = 0;
    json luts_by_size = json::object();
    for (const auto& [type, n_json] : cells.items()) {
        const int n = n_json.get<int>();
        if (std::regex_match(type, std::regex("LUT[1-6]"))) {
            lut += n;
            luts_by_size[type] = n;
        } else if (type == "INV") {
            // Yosys maps a lone inverter to INV on xc4v; it occupies a LUT like any other.
            inv += n;
        } else if (lutram_luts().count(type)) {
            lutram += n * lutram_luts().at(type);
        } else if (starts(type, "SRL")) {
            srl += n;
        } else if (starts(type, "FD")) {
            ff += n;
        } else if (type == "RAMB16" || type == "RAMB18E1" || type == "RAMB16BWE") {
            bram18 += n;
        } else if (type == "RAMB36E1" || type == "RAMB32_S64_ECC") {
            bram18 += 2 * n;
        } else if (starts(type, "DSP48")) {
            dsp += n;
        } else if (type == "MUXCY" || type == "XORCY" || type == "CARRY4" || type == "MULT_AND") {
            carry += n;
        } else if (starts(type, "MUXF")) {
            muxf += n;
        } else if (type == "IBUF" || type == "OBUF" || type == "BUFG" || type == "IOBUF" ||
                   type == "OBUFT" || type == "BUFGCTRL") {
            io += n;
        } else if (type == "GND" || type == "VCC") {
        } else {
            throw std::runtime_error("unknown " + family + " cell type '" + type +
                                     "': say in host/reports/resources.cpp what it occupies");
        }
    }
    return json{{"luts", lut + inv + lutram + srl},
                {"logic_luts", lut},
                {"inv", inv},
                {"lutram_luts", lutram},
                {"srl_luts", srl},
                {"luts_by_size", luts_by_size},
                {"ffs", ff},
                {"bram18", bram18},
                {"dsps", dsp},
                {"carry_cells", carry},
                {"muxf_cells", muxf},
                {"io_buffers", io}};
}

json collect_resources(const fs::path& synth_dir, const fs::path& manifest,
                       const std::vector<std::string>& only) {
    std::istringstream lines(read_text(manifest));
    json cores = json::array();
    std::vector<std::string> families = only;
    std::string line;
    while (std::getline(lines, line)) {
        if (line.empty()) continue;
        if (starts(line, "families|")) {
            if (!only.empty()) continue;
            std::istringstream f(line.substr(9));
            for (std::string fam; std::getline(f, fam, ',');) families.push_back(fam);
            continue;
        }
        std::istringstream f(line);
        std::string name, top, params;
        std::getline(f, name, '|');
        std::getline(f, top, '|');
        std::getline(f, params, '|');
        std::string display = top;
        if (!params.empty()) {
            std::string p = params;
            for (size_t at = p.find(','); at != std::string::npos; at = p.find(',', at + 2))
                p.replace(at, 1, ", ");
            display += " (" + p + ")";
        }
        json core = {{"name", name}, {"top", top}, {"params", params}, {"display", display}};
        for (const std::string& fam : families) {
            const fs::path base = synth_dir / fam / name;
            const fs::path stat_file = base.string() + ".json";
            const json r = classify_cells(cells_of(read_json(stat_file), stat_file), fam);
            json e = r;
            // Multipliers still $mul when DSP mapping starts; constant products are adders by
            // then.
            const fs::path mul_file = base.string() + ".mul.json";
            const json pre_stat = read_json(mul_file);
            const json& pre = cells_of(pre_stat, mul_file);
            const int muls = pre.contains("$mul") ? pre.at("$mul").get<int>() : 0;
            e["multipliers"] = muls;
            e["multipliers_in_dsp"] = muls == 0 ? json(nullptr) : json(r.at("dsps").get<int>() > 0);
            const fs::path ltp_file = base.string() + ".ltp";
            std::smatch m;
            const std::string ltp = read_text(ltp_file);
            if (!std::regex_search(ltp, m, std::regex(R"(length=(-?\d+))")))
                throw std::runtime_error(ltp_file.string() + ": no longest-path length");
            e["path_cells"] = std::stoi(m[1]);
            const std::string log = read_text(base.string() + ".log");
            e["srl_inference"] =
                log.find("Shift register inference not yet supported") == std::string::npos;
            core[fam] = e;
        }
        cores.push_back(core);
    }
    if (families.empty()) throw std::runtime_error(manifest.string() + ": no families line");
    return json{{"schema", "helios-resources/1"},
                {"tool", "Yosys 0.23 synth_xilinx -flatten"},
                {"families", families},
                {"cores", cores},
                {"anchors", resource_anchors()}};
}

json resource_anchors() {
    return json{
        {"thesis_table_6_1",
         {{"what", "the whole Helios design on the Virtex-4 FX60 (thesis Table 6.1, ISE map)"},
          {"luts", 19236},
          {"ffs", 16784},
          {"bram18", 129},
          {"dsps", 39},
          {"slices", 15818}}},
        {"thesis_table_2_1",
         {{"what",
           "the camera preprocessing on the AVT's Spartan-3: demosaicing, colour balance, "
           "RGB565 formatting (thesis Table 2.1, ISE map)"},
          {"luts", 979},
          {"ffs", 1463},
          {"bram18", 3},
          {"slices", 1028}}},
        {"fx60_capacity",
         {{"what", "Virtex-4 XC4VFX60 (thesis Table 6.1, capacity column)"},
          {"luts", 50560},
          {"ffs", 50560},
          {"bram18", 232},
          {"dsps", 128},
          {"slices", 25280}}},
        {"vitis_harris",
         {{"what",
           "Vitis Vision library cornerHarris, one pixel per clock, UltraScale+ (AMD's "
           "published utilization, Vivado flow)"},
          {"luts", 3522},
          {"ffs", 3254},
          {"bram18", 33},
          {"dsps", 10}}},
    };
}

}  // namespace helios::reports
