// SPDX-License-Identifier: Apache-2.0
// Printing of experiment results.
#include "helios/experiments/report.hpp"

#include <cstdio>
#include <string>

namespace helios::experiments {

namespace {

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

// Scale figures need more digits than degrees or pixels to show a 0.1 % difference.
const char* value_format(Quantity q) {
    return q == Quantity::kScale ? "%.4f" : "%.2f";
}

}  // namespace

void print_result_table(std::ostream& os, const ExperimentResult& r) {
    const Experiment& e = r.experiment;
    const char* vf = value_format(e.quantity);
    os << "### " << e.name << ": " << to_string(e.quantity) << ", " << r.frames << " frame pairs, "
       << e.legs.size() << " legs, true total " << fmt(vf, r.truth.total) << " (net "
       << fmt(vf, r.truth.net) << ")\n\n"
       << "Our front end: " << fmt("%.0f", r.mean_features) << " Harris features, "
       << fmt("%.0f", r.mean_pairs) << " correlated pairs per frame on average.\n\n"
       << "| method | estimated total | error (%) | end drift | path | unmeasured | inliers/frame "
          "| time (s) |\n"
       << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    if (e.thesis_truth > 0.0)
        os << "| thesis (Fig. 4.1, its own sequence: truth " << fmt(vf, e.thesis_truth) << ") | "
           << fmt(vf, e.thesis_estimate) << " | " << fmt("%.2f", e.thesis_error_pct)
           << " | | | | | |\n";
    for (const MethodResult& m : r.methods)
        os << "| " << method_name(m.method) << " | " << fmt(vf, m.totals.total) << " | "
           << fmt("%.3f", m.error_pct) << " | "
           << fmt(e.quantity == Quantity::kScale ? "%+.4f" : "%+.2f", m.end_error) << " | "
           << fmt(vf, m.totals.path) << " | " << m.unmeasured << " | "
           << fmt("%.0f", m.mean_inliers) << " | " << fmt("%.2f", m.seconds) << " |\n";
    os << "\nWall-clock (this run, not asserted): rendering " << fmt("%.1f", r.render_seconds)
       << " s, our front end (golden Harris + golden TM, plain C++ loops) "
       << fmt("%.1f", r.helios_front_seconds) << " s, OpenCV corners "
       << fmt("%.1f", r.opencv_corner_seconds) << " s.\n\n";
}

void print_summary_table(std::ostream& os, std::span<const ExperimentResult> results) {
    os << "| experiment | true total | thesis |";
    for (Method m : kAllMethods) os << ' ' << method_name(m) << " |";
    os << "\n|---|---:|---:|";
    for (std::size_t i = 0; i < kMethods; ++i) os << "---:|";
    os << '\n';
    for (const ExperimentResult& r : results) {
        os << "| " << r.experiment.name << " | "
           << fmt(value_format(r.experiment.quantity), r.truth.total) << " | "
           << (r.experiment.thesis_truth > 0.0 ? fmt("%.2f %%", r.experiment.thesis_error_pct) : "")
           << " |";
        for (const MethodResult& m : r.methods) os << ' ' << fmt("%.3f %%", m.error_pct) << " |";
        os << '\n';
    }
    os << '\n';
}

void write_curves_csv(std::ostream& os, const ExperimentResult& r) {
    os << "frame,truth";
    for (Method m : kAllMethods) os << ',' << method_name(m);
    os << '\n';
    for (std::size_t k = 0; k < r.truth_curve.size(); ++k) {
        os << k << ',' << fmt("%.6f", r.truth_curve[k]);
        for (const MethodResult& m : r.methods) os << ',' << fmt("%.6f", m.curve[k]);
        os << '\n';
    }
}

}  // namespace helios::experiments
