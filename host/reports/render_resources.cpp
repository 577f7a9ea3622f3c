// SPDX-License-Identifier: Apache-2.0
// The generated region of docs/resources.md.
#include <stdexcept>
#include <string>

#include "markdown.hpp"
#include "render.hpp"

namespace helios::reports {

using nlohmann::json;

namespace {

const json* find_core(const json& r, const std::string& name) {
    for (const json& c : r.at("cores"))
        if (c.at("name") == name) return &c;
    return nullptr;
}

std::string n(const json& v) {
    return grouped(v.get<long long>());
}

std::string dsp_cell(const json& e) {
    const std::string d = n(e.at("dsps"));
    if (e.at("multipliers_in_dsp").is_null()) return d;
    return d + (e.at("multipliers_in_dsp").get<bool>() ? "" : " (multipliers in LUTs)");
}

std::string family_table(const json& r, const std::string& fam, const char* lut_word) {
    Table t({"core", std::string(lut_word) + "s", "of which LUT-RAM / SRL", "FFs", "BRAM (18 kb)",
             "DSPs", "multipliers", "longest path (cells)"},
            "lrrrrrrr");
    for (const json& c : r.at("cores")) {
        const json& e = c.at(fam);
        t.row({"`" + c.value("display", c.at("name").get<std::string>()) + "`", n(e.at("luts")),
               n(e.at("lutram_luts")) + " / " + n(e.at("srl_luts")), n(e.at("ffs")),
               n(e.at("bram18")), dsp_cell(e), n(e.at("multipliers")), n(e.at("path_cells"))});
    }
    return t.str();
}

}  // namespace

std::string render_resources(const json& r) {
    check_resources(r);
    const json& a = r.at("anchors");
    std::string s;
    bool has_xc4v = false;
    for (const json& fam : r.at("families")) {
        if (fam == "xc4v") {
            has_xc4v = true;
            s += "### Virtex-4 (`-family xc4v`, LUT4)\n\n" + family_table(r, "xc4v", "LUT4") + "\n";
        } else if (fam == "xc7") {
            s += "### Series 7 (`-family xc7`, LUT6)\n\n" + family_table(r, "xc7", "LUT6") + "\n";
        }
    }

    // The whole system on the thesis's part.
    s += "### The system top on the FX60, beside the thesis's Table 6.1\n\n";
    const json& cap = a.at("fx60_capacity");
    const json& t61 = a.at("thesis_table_6_1");
    Table sys({"", "LUT4s", "FFs", "BRAMs (18 kb)", "DSP48s", "slices"}, "lrrrrr");
    sys.row({"XC4VFX60 capacity", n(cap.at("luts")), n(cap.at("ffs")), n(cap.at("bram18")),
             n(cap.at("dsps")), n(cap.at("slices"))});
    sys.row({"thesis, whole Helios design (Table 6.1)", n(t61.at("luts")), n(t61.at("ffs")),
             n(t61.at("bram18")), n(t61.at("dsps")), n(t61.at("slices"))});
    sys.row({"thesis, share of the FX60", percent(t61.at("luts"), cap.at("luts")),
             percent(t61.at("ffs"), cap.at("ffs")), percent(t61.at("bram18"), cap.at("bram18")),
             percent(t61.at("dsps"), cap.at("dsps")), percent(t61.at("slices"), cap.at("slices"))});
    if (const json* top = has_xc4v ? find_core(r, "helios_top") : nullptr) {
        const json& e = top->at("xc4v");
        sys.row({"`helios_top` (Yosys)", n(e.at("luts")), n(e.at("ffs")), n(e.at("bram18")),
                 n(e.at("dsps")), "-"});
        sys.row({"`helios_top`, share of the FX60", percent(e.at("luts"), cap.at("luts")),
                 percent(e.at("ffs"), cap.at("ffs")), percent(e.at("bram18"), cap.at("bram18")),
                 percent(e.at("dsps"), cap.at("dsps")), "-"});
        sys.row({"`helios_top` / thesis", percent(e.at("luts"), t61.at("luts")),
                 percent(e.at("ffs"), t61.at("ffs")), percent(e.at("bram18"), t61.at("bram18")),
                 percent(e.at("dsps"), t61.at("dsps")), "-"});
    }
    s += sys.str();

    // Harris against the vendor library.
    s += "\n### `harris_core` beside Vitis Vision's Harris\n\n";
    const json& v = a.at("vitis_harris");
    Table h({"", "LUTs", "FFs", "BRAMs (18 kb)", "DSPs"}, "lrrrr");
    h.row({"Vitis Vision cornerHarris, 1 pixel/clock, UltraScale+ (LUT6, Vivado)", n(v.at("luts")),
           n(v.at("ffs")), n(v.at("bram18")), n(v.at("dsps"))});
    if (const json* hc = find_core(r, "harris_core")) {
        for (const char* fam : {"xc7", "xc4v"}) {
            if (!hc->contains(fam)) continue;
            const json& e = hc->at(fam);
            h.row({std::string("`harris_core` 640x480, ") + (std::string(fam) == "xc7"
                                                                 ? "Series 7 (LUT6, Yosys)"
                                                                 : "Virtex-4 (LUT4, Yosys)"),
                   n(e.at("luts")), n(e.at("ffs")), n(e.at("bram18")), n(e.at("dsps"))});
        }
    }
    s += h.str();

    // The Spartan-3 preprocessing.
    s += "\n### The thesis's camera preprocessing (Table 2.1)\n\n";
    const json& t21 = a.at("thesis_table_2_1");
    Table c({"", "LUT4s", "FFs", "BRAMs (18 kb)", "slices"}, "lrrrr");
    c.row({"thesis, Spartan-3 demosaic + colour balance + RGB565 (Table 2.1)", n(t21.at("luts")),
           n(t21.at("ffs")), n(t21.at("bram18")), n(t21.at("slices"))});
    for (const json& core : r.at("cores")) {
        const std::string name = core.at("name");
        if (!has_xc4v ||
            (name.rfind("camera", 0) != 0 && name != "color_path" && name != "rgb565_to_gray"))
            continue;
        const json& e = core.at("xc4v");
        c.row({"`" + name + "` (Virtex-4, Yosys)", n(e.at("luts")), n(e.at("ffs")),
               n(e.at("bram18")), "-"});
    }
    s += c.str();
    return s;
}

void check_resources(const json& r) {
    if (r.value("schema", "") != "helios-resources/1")
        throw std::runtime_error("resources.json: schema is not helios-resources/1");
    if (!r.at("cores").is_array() || r.at("cores").empty())
        throw std::runtime_error("resources.json: no cores");
    for (const json& c : r.at("cores"))
        for (const json& fam : r.at("families"))
            for (const char* k : {"luts", "lutram_luts", "srl_luts", "ffs", "bram18", "dsps",
                                  "multipliers", "path_cells"})
                if (!c.at(fam.get<std::string>()).at(k).is_number_integer())
                    throw std::runtime_error("resources.json: " + c.at("name").get<std::string>() +
                                             "." + fam.get<std::string>() + "." + k +
                                             " is not an integer");
    for (const char* k : {"thesis_table_6_1", "thesis_table_2_1", "fx60_capacity", "vitis_harris"})
        if (!r.at("anchors").contains(k))
            throw std::runtime_error(std::string("resources.json: anchor ") + k + " missing");
}

}  // namespace helios::reports
