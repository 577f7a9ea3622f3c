// SPDX-License-Identifier: Apache-2.0
// helios_report: turns the synth, profile and benchmark outputs into build/reports/*.json and the
// generated regions of docs/resources.md and docs/performance.md.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "coverage.hpp"
#include "render.hpp"
#include "report_io.hpp"
#include "resources.hpp"

namespace hr = helios::reports;
using nlohmann::json;

int main(int argc, char** argv) {
    CLI::App app{"Helios Vision reports: resources, profile and simulation speed"};
    app.require_subcommand(1);

    std::string synth_dir, manifest, out;
    CLI::App* res = app.add_subcommand("resources", "resources.json from the synth outputs");
    res->add_option("--synth", synth_dir, "build/synth")->required();
    res->add_option("--manifest", manifest, "the variants list the synth targets wrote")
        ->required();
    res->add_option("--out", out, "resources.json to write")->required();
    std::vector<std::string> families;
    res->add_option("--families", families, "only these families (default: the manifest's)");

    std::string kind, in, page;
    const std::map<std::string, std::string> kinds = {{"resources", "resources"},
                                                      {"profile", "profile"},
                                                      {"simspeed", "simspeed"},
                                                      {"coverage", "coverage"}};
    CLI::App* render = app.add_subcommand(
        "render", "replace a page's generated region with the tables of a report");
    render->add_option("--kind", kind, "resources, profile, simspeed or coverage")
        ->required()
        ->check(CLI::IsMember(kinds));
    render->add_option("--in", in, "the report (JSON)")->required();
    render->add_option("--page", page, "the Markdown page holding the region")->required();

    std::string dat, rtl, json_out;
    double min_line = 90.0;
    CLI::App* cov = app.add_subcommand("coverage", "per-module summary of merged coverage");
    cov->add_option("--dat", dat, "merged Verilator coverage file")->required();
    cov->add_option("--rtl", rtl, "the rtl/ directory (only its modules are reported)")->required();
    cov->add_option("--out", out, "coverage.txt to write")->required();
    cov->add_option("--json", json_out, "coverage.json to write")->required();
    std::string waivers;
    cov->add_option("--waivers", waivers, "lines no test can reach, with the reason");
    cov->add_option("--min-line", min_line, "line coverage every module must reach (%)")
        ->capture_default_str();

    CLI::App* check = app.add_subcommand("check", "a report has every field the docs use");
    check->add_option("--kind", kind, "resources, profile, simspeed or coverage")
        ->required()
        ->check(CLI::IsMember(kinds));
    check->add_option("--in", in, "the report (JSON)")->required();

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        if (*res) {
            hr::write_text(out,
                           hr::collect_resources(synth_dir, manifest, families).dump(2) + "\n");
            std::printf("helios_report: wrote %s\n", out.c_str());
        } else if (*render) {
            const json j = hr::read_json(in);
            const std::string body = kind == "resources"  ? hr::render_resources(j)
                                     : kind == "profile"  ? hr::render_profile(j)
                                     : kind == "coverage" ? hr::render_coverage(j)
                                                          : hr::render_simspeed(j);
            hr::write_text(page, hr::replace_region(hr::read_text(page), kind, body));
            // The PE sweep as columns for scripts/plot-tm-pe, beside the report.
            if (kind == "profile") {
                std::string dat = "# P cycles_per_feature (measured, make profile)\n";
                for (const json& e : j.at("tm").at("pe_sweep"))
                    dat += std::to_string(e.at("p").get<int>()) + " " +
                           std::to_string(e.at("cycles_per_feature").get<double>()) + "\n";
                hr::write_text(std::filesystem::path(in).parent_path() / "tm_pe.dat", dat);
            }
            std::printf("helios_report: %s region of %s regenerated from %s\n", kind.c_str(),
                        page.c_str(), in.c_str());
        } else if (*cov) {
            const hr::CoverageReport r = hr::summarize_coverage(dat, rtl, min_line, waivers);
            hr::write_text(out, r.text);
            hr::write_text(json_out, r.json.dump(2) + "\n");
            std::printf("helios_report: wrote %s and %s\n", out.c_str(), json_out.c_str());
            if (!r.below.empty()) {
                std::fprintf(stderr, "helios_report: %zu module(s) below %.0f %% line coverage\n",
                             r.below.size(), min_line);
                return 1;
            }
        } else if (*check) {
            const json j = hr::read_json(in);
            if (kind == "resources")
                hr::check_resources(j);
            else if (kind == "coverage")
                hr::check_coverage(j);
            else if (kind == "profile")
                hr::check_profile(j);
            else
                hr::check_simspeed(j);
            std::printf("helios_report: %s is a complete %s report\n", in.c_str(), kind.c_str());
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "helios_report: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
