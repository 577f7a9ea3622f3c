// SPDX-License-Identifier: Apache-2.0
// Golden template matching: docs/tm.md as plain loops over the two images.
#include "helios/golden/tm.hpp"

#include <algorithm>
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

TmArea tm_area(TmFeature f, const TmConfig& cfg, cv::Size ti, cv::Size si) {
    TmArea a;
    a.template_ok =
        f.x >= kTmAnchor && f.y >= kTmAnchor && f.x + 4 <= ti.width - 1 && f.y + 4 <= ti.height - 1;
    const int cx = f.x + cfg.search_dx;
    const int cy = f.y + cfg.search_dy;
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

TmFrame tm_match(const cv::Mat& tmpl, const cv::Mat& search, const std::vector<TmFeature>& feats,
                 const TmConfig& cfg) {
    check_image(tmpl, "template");
    check_image(search, "search");
    TmFrame out;
    for (const TmFeature& f : feats) {
        if (f.x < 0 || f.y < 0 || f.x >= tmpl.cols || f.y >= tmpl.rows)
            throw std::invalid_argument("tm_match: feature outside the template image");
        const TmArea a = tm_area(f, cfg, tmpl.size(), search.size());
        if (!a.matchable()) {
            ++out.dropped;
            continue;
        }
        // Strictly smaller wins, scanning v then u: ties go to the first window in raster order.
        uint32_t best = UINT32_MAX;
        int bu = 0, bv = 0;
        for (int v = a.v_lo; v <= a.v_hi; ++v)
            for (int u = a.u_lo; u <= a.u_hi; ++u) {
                const uint32_t s = tm_ssd(tmpl, search, f, a, u, v);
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
            p.ssd_nbr[k] = tm_ssd(tmpl, search, f, a, nu[k], nv[k]);
            p.nbr_valid |= static_cast<uint8_t>(1u << k);
        }
        out.pairs.push_back(p);
    }
    return out;
}

uint64_t tm_marker(const TmFrame& f) {
    return formats::tm::marker(f.pairs.size(), f.dropped);
}

}  // namespace helios::golden
