// SPDX-License-Identifier: Apache-2.0
// Golden template matching: docs/tm.md as plain loops over the two images.
#include "helios/golden/tm.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

namespace helios::golden {

namespace {

void check_image(const cv::Mat& m, const char* what) {
    if (m.type() != CV_8UC1 || m.cols < 8 || m.cols > 1024 || m.rows < 8 || m.rows > 512)
        throw std::invalid_argument(std::string("tm_match: ") + what +
                                    " image must be CV_8UC1, 8..1024 x 8..512");
}

// Floor to a multiple of 4, also for negative values (the RTL clears the two low bits of a
// two's-complement number).
int align_down4(int v) {
    return v >= 0 ? v & ~3 : -((-v + 3) & ~3);
}

}  // namespace

TmOffset tm_offset(TmFeature f, const TmConfig& cfg) {
    using namespace formats::tm;
    // Products and sums are exact in 64 bits; >> on a negative value is the floor (C++20).
    const int64_t a = std::clamp(cfg.pred_a, kPredMin, kPredMax);
    const int64_t b = std::clamp(cfg.pred_b, kPredMin, kPredMax);
    const int64_t half = int64_t{1} << (kPredFracBits - 1);
    const int64_t px = (a * f.x - b * f.y + half) >> kPredFracBits;
    const int64_t py = (b * f.x + a * f.y + half) >> kPredFracBits;
    return {static_cast<int>(std::clamp<int64_t>(cfg.search_dx + px, kSearchDxMin, kSearchDxMax)),
            static_cast<int>(std::clamp<int64_t>(cfg.search_dy + py, kSearchDyMin, kSearchDyMax))};
}

TmArea tm_area(TmFeature f, const TmConfig& cfg, cv::Size ti, cv::Size si) {
    TmArea a;
    a.template_ok =
        f.x >= kTmAnchor && f.y >= kTmAnchor && f.x + 4 <= ti.width - 1 && f.y + 4 <= ti.height - 1;
    const TmOffset off = tm_offset(f, cfg);
    const int cx = f.x + off.dx;
    const int cy = f.y + off.dy;
    a.sx0 = align_down4(cx - 31);
    a.sy0 = cy - 15;
    a.u_lo = std::max(0, -a.sx0);
    a.u_hi = std::min(kTmWindowsU - 1, si.width - kTmTemplate - a.sx0);
    a.v_lo = std::max(0, -a.sy0);
    a.v_hi = std::min(kTmWindowsV - 1, si.height - kTmTemplate - a.sy0);
    return a;
}

uint32_t tm_ssd(const cv::Mat& tmpl, const cv::Mat& search, TmFeature f, const TmArea& a, int u,
                int v) {
    uint32_t s = 0;
    for (int i = 0; i < kTmTemplate; ++i)
        for (int j = 0; j < kTmTemplate; ++j) {
            const int t = tmpl.at<uint8_t>(f.y - kTmAnchor + i, f.x - kTmAnchor + j);
            const int p = search.at<uint8_t>(a.sy0 + v + i, a.sx0 + u + j);
            s += static_cast<uint32_t>((t - p) * (t - p));
        }
    return s;
}

namespace {

// Section 2's minimum and its neighbours, from any source of window SSDs `ssd(u, v)`.
template <typename Ssd>
TmPair best_window(TmFeature f, const TmArea& a, const Ssd& ssd) {
    // Strictly smaller wins, scanning v then u: ties go to the first window in raster order.
    uint32_t best = UINT32_MAX;
    int bu = 0, bv = 0;
    for (int v = a.v_lo; v <= a.v_hi; ++v)
        for (int u = a.u_lo; u <= a.u_hi; ++u) {
            const uint32_t s = ssd(u, v);
            if (s < best) {
                best = s;
                bu = u;
                bv = v;
            }
        }
    TmPair p;
    p.x = static_cast<uint32_t>(f.x);
    p.y = static_cast<uint32_t>(f.y);
    p.x2 = static_cast<uint32_t>(a.sx0 + bu + kTmAnchor);  // a valid window lies in the image
    p.y2 = static_cast<uint32_t>(a.sy0 + bv + kTmAnchor);
    p.ssd = best;
    const int nu[4] = {bu - 1, bu + 1, bu, bu};
    const int nv[4] = {bv, bv, bv - 1, bv + 1};
    for (int k = 0; k < 4; ++k) {
        if (nu[k] < a.u_lo || nu[k] > a.u_hi || nv[k] < a.v_lo || nv[k] > a.v_hi) continue;
        p.ssd_nbr[k] = ssd(nu[k], nv[k]);
        p.nbr_valid |= static_cast<uint8_t>(1u << k);
    }
    return p;
}

// Checks, drops and feature order of a frame (sections 1 and 3); `pair(f, area)` matches one
// matchable feature.
template <typename MatchOne>
TmFrame match_frame(const cv::Mat& tmpl, const cv::Mat& search, const std::vector<TmFeature>& feats,
                    const TmConfig& cfg, const MatchOne& pair) {
    check_image(tmpl, "template");
    check_image(search, "search");
    TmFrame out;
    out.pairs.reserve(feats.size());
    for (const TmFeature& f : feats) {
        if (f.x < 0 || f.y < 0 || f.x >= tmpl.cols || f.y >= tmpl.rows)
            throw std::invalid_argument("tm_match: feature outside the template image");
        const TmArea a = tm_area(f, cfg, tmpl.size(), search.size());
        if (!a.matchable()) {
            ++out.dropped;
            continue;
        }
        out.pairs.push_back(pair(f, a));
    }
    return out;
}

}  // namespace

TmFrame tm_match_literal(const cv::Mat& tmpl, const cv::Mat& search,
                         const std::vector<TmFeature>& feats, const TmConfig& cfg) {
    return match_frame(tmpl, search, feats, cfg, [&](TmFeature f, const TmArea& a) {
        return best_window(f, a, [&](int u, int v) { return tm_ssd(tmpl, search, f, a, u, v); });
    });
}

namespace {

// The SSD of every window of one feature's search area at once, for tm_match: the search area
// (the rows and columns its valid windows cover) and the template as 16-bit rows, and for each
// template pixel (i, j) one pass over the 64 window columns u of a window row v. Each pass is
// a contiguous loop the compiler vectorises; the sums are the exact integers of section 2 (a
// squared difference is at most 65025, a window's SSD at most 4,161,600, so int32 holds every
// partial sum). Windows beyond u_hi or v_hi are computed from the zero padding and never read.
constexpr int kPadCols = kTmSearchCols + kTmTemplate;  // u + j < 64 + 8

struct SearchWorkspace {
    std::array<int16_t, kTmSearchRows * kPadCols> area{};
    std::array<int32_t, kTmWindowsV * kTmSearchCols> ssd{};
};

[[gnu::target_clones("arch=x86-64-v4", "avx2", "default")]] void ssd_all_windows(
    const int16_t* area, const int16_t* tmpl, int v_lo, int v_hi, int32_t* ssd) {
    for (int v = v_lo; v <= v_hi; ++v) {
        int32_t acc[kTmSearchCols] = {};
        for (int i = 0; i < kTmTemplate; ++i) {
            const int16_t* row = area + (v + i) * kPadCols;
            for (int j = 0; j < kTmTemplate; ++j) {
                const int32_t t = tmpl[i * kTmTemplate + j];
                for (int u = 0; u < kTmSearchCols; ++u) {
                    const int32_t d = row[u + j] - t;
                    acc[u] += d * d;
                }
            }
        }
        for (int u = 0; u < kTmSearchCols; ++u) ssd[v * kTmSearchCols + u] = acc[u];
    }
}

}  // namespace

TmFrame tm_match(const cv::Mat& tmpl, const cv::Mat& search, const std::vector<TmFeature>& feats,
                 const TmConfig& cfg) {
    auto ws = std::make_unique<SearchWorkspace>();
    std::array<int16_t, kTmTemplate * kTmTemplate> t{};
    return match_frame(tmpl, search, feats, cfg, [&](TmFeature f, const TmArea& a) {
        for (int i = 0; i < kTmTemplate; ++i) {
            const uint8_t* src = tmpl.ptr<uint8_t>(f.y - kTmAnchor + i) + (f.x - kTmAnchor);
            for (int j = 0; j < kTmTemplate; ++j) t[i * kTmTemplate + j] = src[j];
        }
        // Only the pixels of valid windows are copied; the rest of the area keeps what an
        // earlier feature left and feeds only windows that are never read.
        const int c0 = a.u_lo, c1 = a.u_hi + kTmTemplate - 1;
        for (int r = a.v_lo; r <= a.v_hi + kTmTemplate - 1; ++r) {
            const uint8_t* src = search.ptr<uint8_t>(a.sy0 + r) + a.sx0;
            int16_t* dst = ws->area.data() + r * kPadCols;
            for (int c = c0; c <= c1; ++c) dst[c] = src[c];
        }
        ssd_all_windows(ws->area.data(), t.data(), a.v_lo, a.v_hi, ws->ssd.data());
        return best_window(f, a, [&](int u, int v) {
            return static_cast<uint32_t>(ws->ssd[static_cast<size_t>(v * kTmSearchCols + u)]);
        });
    });
}

uint64_t tm_marker(const TmFrame& f) {
    return formats::tm::marker(f.pairs.size(), f.dropped);
}

}  // namespace helios::golden
