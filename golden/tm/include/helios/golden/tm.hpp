// SPDX-License-Identifier: Apache-2.0
// Bit-exact golden model of tm_core (docs/tm.md sections 1 to 3): features of one image matched by
// SSD in the next.
//
// Whole-image loops written from the specification; nothing here mirrors the RTL's SRAM
// traffic, PEs or timing (FIFO overflow, which depends on timing, is not modelled).
// tm_match_literal() is sections 1 and 2 word for word (one tm_ssd per window); tm_match()
// computes the same records with every window of a search area in one vectorised pass, fast
// enough to follow a camera (docs/performance.md); a test holds the two equal.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/formats/tm.hpp"

namespace helios::golden {

inline constexpr int kTmTemplate = 8;                                // template and window side
inline constexpr int kTmSearchCols = 64;                             // search area width
inline constexpr int kTmSearchRows = 32;                             // search area height
inline constexpr int kTmWindowsU = kTmSearchCols - kTmTemplate + 1;  // 57
inline constexpr int kTmWindowsV = kTmSearchRows - kTmTemplate + 1;  // 25
inline constexpr int kTmAnchor = 3;  // feature / match position inside the 8x8

struct TmFeature {
    int x;
    int y;
};

struct TmConfig {
    int search_dx = 0;  // search_dx_i: moves the search centre (feature prediction)
    int search_dy = 0;  // search_dy_i
    // pred_a_i, pred_b_i (Q0.16, formats::tm::kPred*): a per-feature offset, the displacement
    // of the feature's position under a predicted similarity (section 1).
    int pred_a = 0;
    int pred_b = 0;
};

// Section 1: the search-centre offset of a feature at (x, y), global plus predicted, saturated
// to the offset registers' ranges.
struct TmOffset {
    int dx = 0;
    int dy = 0;
};
TmOffset tm_offset(TmFeature f, const TmConfig& cfg);

// One matched pair, as the core reports it (helios/formats/tm.hpp).
using TmPair = formats::tm::Pair;

struct TmFrame {
    std::vector<TmPair> pairs;
    uint32_t dropped = 0;  // template outside the image, or no valid window
};

// Section 1: the search area of one feature and its valid windows.
struct TmArea {
    int sx0 = 0, sy0 = 0;  // top-left of the 64x32 area (sx0 a multiple of 4)
    int u_lo = 0, u_hi = -1, v_lo = 0, v_hi = -1;  // valid windows, inclusive
    bool template_ok = false;
    bool matchable() const { return template_ok && u_lo <= u_hi && v_lo <= v_hi; }
};
TmArea tm_area(TmFeature f, const TmConfig& cfg, cv::Size template_image, cv::Size search_image);

// SSD of window (u, v) of `area` (section 2); tmpl and search are CV_8UC1.
uint32_t tm_ssd(const cv::Mat& tmpl, const cv::Mat& search, TmFeature f, const TmArea& area, int u,
                int v);

// The whole frame: one TmPair per matchable feature, in input order. Throws
// std::invalid_argument unless both images are CV_8UC1 within 8..1024 x 8..512 and every
// feature is inside the template image.
TmFrame tm_match(const cv::Mat& tmpl, const cv::Mat& search, const std::vector<TmFeature>& feats,
                 const TmConfig& cfg = {});

// The same frame, one tm_ssd call per window: the specification's own loop, kept as the
// reference tm_match is tested against.
TmFrame tm_match_literal(const cv::Mat& tmpl, const cv::Mat& search,
                         const std::vector<TmFeature>& feats, const TmConfig& cfg = {});

// Section 3: the end-of-frame marker of a frame's list (formats::tm packs the pairs).
uint64_t tm_marker(const TmFrame& f);

}  // namespace helios::golden
