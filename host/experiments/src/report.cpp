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
const char* drift_format(Quantity q) {
    return q == Quantity::kScale ? "%+.4f" : "%+.2f";
}

std::string short_name(Quantity q) {
    switch (q) {
        case Quantity::kRotation:
            return "rotation";
        case Quantity::kScale:
            return "scale";
        case Quantity::kTranslationX:
            return "x";
        case Quantity::kTranslationY:
            return "y";
    }
    return "?";
}

}  // namespace

void print_result_table(std::ostream& os, const ExperimentResult& r) {
    const Experiment& e = r.experiment;
    os << "**" << e.name << ":** " << e.source << " at " << e.frame_width << "x" << e.frame_height
       << ", view " << fmt("%.2f", e.view_scale) << ", " << r.frames << " frame pairs, "
       << e.legs.size() << " legs" << (e.ramp_fraction > 0.0 ? "" : ", constant speed")
       << (e.noise_sigma > 0.0 ? ", sensor noise sigma " + fmt("%.1f", e.noise_sigma) : "")
       << "; true totals";
    for (std::size_t j = 0; j < e.quantities.size(); ++j)
        os << (j ? ", " : " ") << to_string(e.quantities[j]) << " "
           << fmt(value_format(e.quantities[j]), r.truth[j].total) << " (net "
           << fmt(value_format(e.quantities[j]), r.truth[j].net) << ")";
    os << ".\n\nOur front end: " << fmt("%.0f", r.mean_features) << " Harris features, "
       << fmt("%.0f", r.mean_pairs) << " correlated pairs per frame on average.\n\n| method |";
    for (Quantity q : e.quantities)
        os << ' ' << short_name(q) << " total | " << short_name(q) << " error (%) | "
           << short_name(q) << " end drift |";
    os << " RMS step: rotation (deg) | scale (%) | centre (px) | unmeasured | inliers/frame | "
          "time (s) |\n|---|";
    for (std::size_t j = 0; j < e.quantities.size(); ++j) os << "---:|---:|---:|";
    os << "---:|---:|---:|---:|---:|---:|\n";
    if (e.thesis_truth > 0.0) {
        os << "| thesis (Fig. 4.1, its own sequence: truth "
           << fmt(value_format(e.quantities[0]), e.thesis_truth) << ") | "
           << fmt(value_format(e.quantities[0]), e.thesis_estimate) << " | "
           << fmt("%.2f", e.thesis_error_pct) << " | |";
        for (std::size_t j = 1; j < e.quantities.size(); ++j) os << " | | |";
        os << " | | | | | |\n";
    }
    for (const MethodResult& m : r.methods) {
        os << "| " << method_name(m.method) << " |";
        for (const QuantityResult& q : m.quantities)
            os << ' ' << fmt(value_format(q.quantity), q.totals.total) << " | "
               << fmt("%.3f", q.error_pct) << " | " << fmt(drift_format(q.quantity), q.end_error)
               << " |";
        os << ' ' << fmt("%.4f", m.rms.rotation_deg) << " | " << fmt("%.4f", m.rms.scale_pct)
           << " | " << fmt("%.3f", m.rms.translation_px) << " | " << m.unmeasured << " | "
           << fmt("%.0f", m.mean_inliers) << " | " << fmt("%.2f", m.seconds) << " |\n";
    }
    os << "\nWall-clock (this run, not asserted): rendering " << fmt("%.1f", r.render_seconds)
       << " s, our front end (golden Harris + golden TM twice, plain C++ loops) "
       << fmt("%.1f", r.helios_front_seconds) << " s, OpenCV corners "
       << fmt("%.1f", r.opencv_corner_seconds) << " s.\n\n";
}

void print_summary_table(std::ostream& os, std::span<const ExperimentResult> results) {
    os << "| experiment | quantity | true total | thesis |";
    for (Method m : kAllMethods) os << ' ' << method_name(m) << " |";
    os << "\n|---|---|---:|---:|";
    for (std::size_t i = 0; i < kMethods; ++i) os << "---:|";
    os << '\n';
    for (const ExperimentResult& r : results) {
        const Experiment& e = r.experiment;
        for (std::size_t j = 0; j < e.quantities.size(); ++j) {
            os << "| " << e.name << " | " << short_name(e.quantities[j]) << " | "
               << fmt(value_format(e.quantities[j]), r.truth[j].total) << " | "
               << (j == 0 && e.thesis_truth > 0.0 ? fmt("%.2f %%", e.thesis_error_pct) : "")
               << " |";
            for (const MethodResult& m : r.methods)
                os << ' ' << fmt("%.3f %%", m.q(j).error_pct) << " |";
            os << '\n';
        }
    }
    os << '\n';
}

void print_rms_table(std::ostream& os, std::span<const ExperimentResult> results) {
    os << "| experiment | RMS step error |";
    for (Method m : kAllMethods) os << ' ' << method_name(m) << " |";
    os << "\n|---|---|";
    for (std::size_t i = 0; i < kMethods; ++i) os << "---:|";
    os << '\n';
    for (const ExperimentResult& r : results) {
        const auto row = [&](const char* what, auto get, const char* f) {
            os << "| " << r.experiment.name << " | " << what << " |";
            for (const MethodResult& m : r.methods) os << ' ' << fmt(f, get(m.rms)) << " |";
            os << '\n';
        };
        row(
            "rotation (deg)", [](const StepErrors& s) { return s.rotation_deg; }, "%.4f");
        row(
            "scale (%)", [](const StepErrors& s) { return s.scale_pct; }, "%.4f");
        row(
            "centre (px)", [](const StepErrors& s) { return s.translation_px; }, "%.3f");
    }
    os << '\n';
}

void write_curves_csv(std::ostream& os, const ExperimentResult& r) {
    os << "frame";
    for (Quantity q : r.experiment.quantities) {
        os << ",truth " << short_name(q);
        for (Method m : kAllMethods) os << ',' << method_name(m) << ' ' << short_name(q);
    }
    os << '\n';
    for (std::size_t k = 0; k <= r.frames; ++k) {
        os << k;
        for (std::size_t j = 0; j < r.experiment.quantities.size(); ++j) {
            os << ',' << fmt("%.6f", r.truth_curves[j][k]);
            for (const MethodResult& m : r.methods) os << ',' << fmt("%.6f", m.q(j).curve[k]);
        }
        os << '\n';
    }
}

}  // namespace helios::experiments
