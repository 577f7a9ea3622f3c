// SPDX-License-Identifier: Apache-2.0
// SORT, the standard-deviation outlier rejection of thesis section 5.5, for one dot.
#pragma once

#include <cstddef>
#include <vector>

#include "helios/sw/estimation/types.hpp"

namespace helios::sw {

enum class SortMetric {
    // One dispersion for the set of 2-D points, sqrt(sum |p - mean|^2 / (n - 1)), against the
    // distance |z - mean|: a dot moving fast along y while turning in x is not flagged for the
    // small spread of its x values.
    kRadial,
    // The range method on x and on y separately (an outlier if either is outside).
    kPerAxis,
};

struct SortConfig {
    std::size_t history = 20;  // positions kept (thesis: the previous 20)
    double n_sigma = 3.0;      // thesis: n = 3, found empirically
    // Lower limit of n * stdev, in pixels: a hovering platform makes stdev tiny, and then every
    // pixel of centroid noise would be an outlier (the thesis saturates it, value not given).
    double floor_px = 5.0;
    // Below this many stored positions everything passes: the stdev of a handful of samples is
    // too noisy to gate with (5 samples of a freshly found, moving dot gave false rejections).
    std::size_t min_history = 10;
    SortMetric metric = SortMetric::kRadial;
};

struct SortVerdict {
    bool outlier = false;
    Point2 mean;   // of the stored positions
    Point2 limit;  // max(n * stdev, floor): per axis, or the radial limit in both fields
};

// Stores every measured position, inlier or outlier. That is what lets a real, persistent jump
// through: each new sample at the new place widens stdev until it is no longer an outlier
// (thesis 5.7.3). A missing dot stores nothing.
class SortGate {
public:
    explicit SortGate(const SortConfig& config = {});

    // The range method, mean +- max(n stdev, floor), judged against the stored positions only
    // (not z itself), with the sample (n - 1) stdev; radially or per axis (SortMetric).
    SortVerdict classify(Point2 z) const;
    void record(Point2 z);
    SortVerdict classify_and_record(Point2 z) {
        const SortVerdict v = classify(z);
        record(z);
        return v;
    }

    std::size_t size() const { return count_; }
    void reset() {
        count_ = 0;
        head_ = 0;
    }
    const SortConfig& config() const { return cfg_; }

private:
    SortConfig cfg_;
    std::vector<Point2> ring_;  // fixed capacity cfg_.history: no allocation per frame
    std::size_t head_ = 0;      // next slot to write
    std::size_t count_ = 0;
};

}  // namespace helios::sw
