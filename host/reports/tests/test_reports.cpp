// SPDX-License-Identifier: Apache-2.0
// helios_report's pieces: the docs' generated regions, the cell classification, the coverage
// summary and the rendered tables.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "coverage.hpp"
#include "markdown.hpp"
#include "render.hpp"
#include "report_io.hpp"
#include "resources.hpp"

namespace hr = helios::reports;
using nlohmann::json;

namespace {

TEST(ReportRegion, ReplacesOnlyBetweenTheMarkers) {
    const std::string page =
        "# T\nhand above\n<!-- BEGIN GENERATED: x -->\nold\n<!-- END GENERATED: x -->\nhand "
        "below\n";
    const std::string out = hr::replace_region(page, "x", "new table");
    EXPECT_EQ(out,
              "# T\nhand above\n<!-- BEGIN GENERATED: x -->\nnew table\n<!-- END GENERATED: x "
              "-->\nhand below\n");
    // Regenerating is idempotent.
    EXPECT_EQ(hr::replace_region(out, "x", "new table"), out);
    EXPECT_THROW(hr::replace_region(page, "y", "t"), std::runtime_error);
}

TEST(ReportCells, EveryLutOccupyingCellCounts) {
    const json cells = {{"LUT4", 100}, {"INV", 7},    {"FDRE", 50},    {"RAMB16", 2}, {"DSP48", 3},
                        {"MUXCY", 9},  {"SRL16E", 4}, {"RAM16X1D", 5}, {"IBUF", 10},  {"MUXF5", 2}};
    const json r = hr::classify_cells(cells, "xc4v");
    EXPECT_EQ(r["luts"], 100 + 7 + 4 + 2 * 5);
    EXPECT_EQ(r["inv"], 7);
    EXPECT_EQ(r["srl_luts"], 4);
    EXPECT_EQ(r["lutram_luts"], 10);
    EXPECT_EQ(r["ffs"], 50);
    EXPECT_EQ(r["bram18"], 2);
    EXPECT_EQ(r["dsps"], 3);
    EXPECT_EQ(hr::classify_cells({{"RAMB36E1", 3}, {"RAMB18E1", 1}}, "xc7")["bram18"], 7);
    EXPECT_THROW(hr::classify_cells({{"FANCY_NEW_CELL", 1}}, "xc7"), std::runtime_error);
}

TEST(ReportNumbers, Grouping) {
    EXPECT_EQ(hr::grouped(19236), "19,236");
    EXPECT_EQ(hr::grouped(-1234567), "-1,234,567");
    EXPECT_EQ(hr::grouped(12), "12");
    EXPECT_EQ(hr::fixed(3333.333, 1), "3,333.3");
    EXPECT_EQ(hr::fixed(0.9996, 3), "1.000");
    EXPECT_EQ(hr::percent(19236, 50560), "38.0 %");
}

// A merged coverage file of two instances of one module, one of them a parameterisation with a
// name of its own (m__P2): a point hit in either is hit, and both count as module m.
TEST(ReportCoverage, PerModuleAcrossInstances) {
    const auto dir = std::filesystem::temp_directory_path() / "helios_report_cov";
    std::filesystem::create_directories(dir / "rtl");
    const std::string rtl = std::filesystem::weakly_canonical(dir / "rtl").string();
    auto point = [&](const char* kind, int line, const char* what, const char* inst, int count) {
        const char* name = std::string(inst) == "top.u1" ? "/m__P2" : "/m";
        return std::string("C '\001t\002x\001page\002") + kind + name + "\001f\002" + rtl +
               "/a/m.v" + "\001l\002" + std::to_string(line) + "\001n\0020\001o\002" + what +
               "\001h\002" + inst + "' " + std::to_string(count) + "\n";
    };
    const std::string dat =
        "# SystemC::Coverage-3\n" + point("v_line", 10, "block", "top.u0", 0) +
        point("v_line", 10, "block", "top.u1", 3) + point("v_line", 12, "if", "top.u0", 0) +
        point("v_line", 12, "if", "top.u1", 0) + point("v_toggle", 0, "q:0->1", "top.u0", 1);
    std::ofstream(dir / "cov.dat") << dat;
    const hr::CoverageReport r = hr::summarize_coverage(dir / "cov.dat", dir / "rtl", 90.0);
    ASSERT_EQ(r.json["modules"].size(), 1u);
    EXPECT_EQ(r.json["modules"][0]["line_points"], 2);
    EXPECT_EQ(r.json["modules"][0]["line_hit"], 1);
    EXPECT_EQ(r.json["modules"][0]["toggle_hit"], 1);
    ASSERT_EQ(r.below.size(), 1u);
    EXPECT_NE(r.text.find("m: 12"), std::string::npos) << r.text;
    EXPECT_NO_THROW(hr::check_coverage(r.json));
    // The docs' table: the module at 50.0 %, in bold below the floor, and the totals.
    const std::string page = hr::render_coverage(r.json);
    EXPECT_NE(page.find("| `m` | rtl/a/m.v | 2 | **50.0** | 1 | 100.0 |"), std::string::npos)
        << page;
    EXPECT_NE(page.find("50.0 % of 2 line points, 100.0 % of 1 toggle points; 1 module(s) below"),
              std::string::npos)
        << page;
    // A waiver takes line 12 out of the figures and lists it; one that matches no point fails.
    std::ofstream(dir / "waivers") << "# why\nrtl/a/m.v:12 unreachable\n";
    const hr::CoverageReport w =
        hr::summarize_coverage(dir / "cov.dat", dir / "rtl", 90.0, dir / "waivers");
    EXPECT_EQ(w.json["modules"][0]["line_points"], 1);
    EXPECT_TRUE(w.below.empty());
    EXPECT_NE(w.text.find("rtl/a/m.v:12 unreachable"), std::string::npos) << w.text;
    std::ofstream(dir / "stale") << "rtl/a/m.v:99 gone\n";
    EXPECT_THROW(hr::summarize_coverage(dir / "cov.dat", dir / "rtl", 90.0, dir / "stale"),
                 std::runtime_error);
    std::filesystem::remove_all(dir);
}

TEST(ReportResources, TablesCarryTheAnchors) {
    const json cells = {{"LUT4", 900}, {"FDRE", 1000}, {"RAMB16", 3}, {"DSP48", 6}};
    json e = hr::classify_cells(cells, "xc4v");
    e["multipliers"] = 6;
    e["multipliers_in_dsp"] = true;
    e["path_cells"] = 12;
    e["srl_inference"] = false;
    const json r = {{"schema", "helios-resources/1"},
                    {"families", {"xc4v", "xc7"}},
                    {"cores",
                     {{{"name", "harris_core"}, {"xc4v", e}, {"xc7", e}},
                      {{"name", "helios_top"}, {"xc4v", e}, {"xc7", e}}}},
                    {"anchors", hr::resource_anchors()}};
    const std::string md = hr::render_resources(r);
    for (const char* s :
         {"19,236", "16,784", "15,818", "50,560", "3,522", "3,254", "979", "1,463", "1.8 %"})
        EXPECT_NE(md.find(s), std::string::npos) << s;
    json bad = r;
    bad["cores"][0]["xc7"].erase("ffs");
    EXPECT_ANY_THROW(hr::check_resources(bad));
}

// Yosys's files for one core on disk: the multipliers come from the file written before DSP
// mapping, the path length from ltp, the SRL flag from the log.
TEST(ReportResources, CollectsFromYosysFiles) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / "helios_test_reports_synth";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "xc4v");
    const auto write = [&](const std::string& name, const std::string& text) {
        std::ofstream(dir / "xc4v" / name) << text;
    };
    write("core.json",
          R"({"design": {"num_cells_by_type": {"LUT4": 10, "INV": 2, "FDRE": 5, "DSP48": 3}}})");
    write("core.mul.json", R"({"design": {"num_cells_by_type": {"$mul": 3, "$add": 4}}})");
    write("core.ltp", "Longest topological path in core (length=17):\n");
    write("core.log", "Warning: Shift register inference not yet supported for family xc4v.\n");
    std::ofstream(dir / "manifest.txt") << "families|xc4v\ncore|core|P=2\n";
    const json r = hr::collect_resources(dir, dir / "manifest.txt");
    const json& e = r.at("cores").at(0).at("xc4v");
    EXPECT_EQ(e.at("luts"), 12);
    EXPECT_EQ(e.at("ffs"), 5);
    EXPECT_EQ(e.at("dsps"), 3);
    EXPECT_EQ(e.at("multipliers"), 3);
    EXPECT_EQ(e.at("multipliers_in_dsp"), true);
    EXPECT_EQ(e.at("path_cells"), 17);
    EXPECT_EQ(e.at("srl_inference"), false);
    EXPECT_EQ(r.at("cores").at(0).at("display"), "core (P=2)");
    std::filesystem::remove_all(dir);
}

}  // namespace
