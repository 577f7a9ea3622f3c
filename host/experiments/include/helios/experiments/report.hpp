// SPDX-License-Identifier: Apache-2.0
// Markdown tables and CSV curves of experiment results, for docs/estimation.md and plotting.
#pragma once

#include <ostream>
#include <span>

#include "helios/experiments/runner.hpp"

namespace helios::experiments {

// One row per method (and the thesis's): per quantity the estimated total, its error and the
// end drift; the per-frame RMS errors, inliers, time.
void print_result_table(std::ostream& os, const ExperimentResult& r);
// One row per experiment and quantity, one column per method: the accumulated errors.
void print_summary_table(std::ostream& os, std::span<const ExperimentResult> results);
// One row per experiment and step error, one column per method: the per-frame RMS errors.
void print_rms_table(std::ostream& os, std::span<const ExperimentResult> results);
// frame, truth, then every method's curve value (Fig. 4.1's data).
void write_curves_csv(std::ostream& os, const ExperimentResult& r);

}  // namespace helios::experiments
