// SPDX-License-Identifier: Apache-2.0
// Algorithmic sanity check of the Harris golden model against OpenCV on the images of
// vectors/: the strongest N corners after 3x3 non-maximum suppression, compared with
//  (a) a floating-point reference built from OpenCV primitives with the thesis's kernels,
//      decomposed exactly as docs/harris.md 1.1-1.2 (rows of kernel 3.1, columns of 3.2;
//      the off-diagonal is the mean of the row-k/column-k and row-k/column-(-k) pairings),
//  (a') the same with the full 3x3 kernels 3.1 and 3.2 (Ix, Iy, then Ix^2, IxIy, Iy^2),
//  (b) plain cv::cornerHarris(blockSize 3, ksize 3, k 0.04).
//
// Ranking (documented in docs/harris.md section 6):
//  - golden: the core's own NMS output (nms_en_i = 1, threshold 0), ordered by strength,
//    ties by the golden model's full-precision integer response R (the value whose top bits
//    are the strength; bit-exact, but not visible at the core's ports), remaining ties in
//    raster order. A second figure ("raster ties") uses only what the core outputs: strength,
//    ties in raster order (a stable sort of the feature list).
//  - float references: the same asymmetric 3x3 NMS rule on R > 0, ordered by R, ties raster.
//  - every reference's response is zeroed on the 2-pixel frame (section 1.5), cornerHarris's
//    too (it would otherwise report corners the core can never produce there).
//  - agreement(N) = fraction of the golden top-N whose location is within 1 pixel
//    (Chebyshev distance <= 1, the 8-neighbourhood) of some location in the reference top-N.
//  - asserted (>= 90% against (a)): agreement at the tie-free N that bracket N = 100 and 500,
//    i.e. the class boundaries of equal golden strengths around the N-th place (see
//    StrongestCornersAfterNms).
//  - asserted at the nominal N = 500 with the tie rule both sides share (each side ranked by
//    its own response, golden strength or float R, ties in raster order): the misses against
//    (a) and against (b), at most the measured count plus 25% (kNominal500 below).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/golden/harris.hpp"
#include "helios/golden/rgb565.hpp"

namespace hg = helios::golden;

namespace {

const std::string kVectors = HELIOS_VECTORS_DIR;

// Kernel 3.1 (Ix: right minus left) and kernel 3.2 (Iy: top minus bottom), as correlation
// kernels (cv::filter2D correlates: dst(x,y) = sum K(i,j) * src(x+i-1, y+j-1)).
cv::Mat kernel31() {
    return (cv::Mat_<double>(3, 3) << -1, 0, 1, -1, 0, 1, -1, 0, 1);
}
cv::Mat kernel32() {
    return (cv::Mat_<double>(3, 3) << 1, 1, 1, 0, 0, 0, -1, -1, -1);
}
cv::Mat kernel31_row(int k) {  // row k in {-1, 0, 1} of kernel 3.1, the rest zero
    cv::Mat m = cv::Mat::zeros(3, 3, CV_64F);
    kernel31().row(k + 1).copyTo(m.row(k + 1));
    return m;
}
cv::Mat kernel32_col(int k) {  // column k of kernel 3.2
    cv::Mat m = cv::Mat::zeros(3, 3, CV_64F);
    kernel32().col(k + 1).copyTo(m.col(k + 1));
    return m;
}

cv::Mat filter(const cv::Mat& gray, const cv::Mat& kernel) {
    cv::Mat out;
    cv::filter2D(gray, out, CV_64F, kernel, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
    return out;
}
cv::Mat box3(const cv::Mat& m) {
    cv::Mat out;
    cv::boxFilter(m, out, CV_64F, cv::Size(3, 3), cv::Point(-1, -1), false, cv::BORDER_REPLICATE);
    return out;
}
void zero_frame(cv::Mat& m, int b) {
    m.rowRange(0, b).setTo(0);
    m.rowRange(m.rows - b, m.rows).setTo(0);
    m.colRange(0, b).setTo(0);
    m.colRange(m.cols - b, m.cols).setTo(0);
}

struct Tensor {
    cv::Mat sxx, syy, sxy;  // CV_64F, exact integers for 8-bit input
};

// The products of section 1.2 without the shifts, window sums of 1.3 in floating point:
// gxx = sum_k dx[k]^2 (the golden gxx times 16, before its >> 4), and
// gxy = ((dx[-1] + dx[1]) * (dy[-1] + dy[1]) + 2 * dx[0] * dy[0]) / 2 = pxy / 2, on the same
// scale (the golden gxy = pxy / 32 = (pxy / 2) / 16, rounded toward zero).
Tensor tensor_decomposed(const cv::Mat& gray) {
    cv::Mat gxx = cv::Mat::zeros(gray.size(), CV_64F), gyy = gxx.clone();
    cv::Mat dx[3], dy[3];
    for (int k = -1; k <= 1; ++k) {
        dx[k + 1] = filter(gray, kernel31_row(k));
        dy[k + 1] = filter(gray, kernel32_col(k));
        gxx += dx[k + 1].mul(dx[k + 1]);
        gyy += dy[k + 1].mul(dy[k + 1]);
    }
    const cv::Mat gxy = 0.5 * ((dx[0] + dx[2]).mul(dy[0] + dy[2]) + 2.0 * dx[1].mul(dy[1]));
    return {box3(gxx), box3(gyy), box3(gxy)};
}

Tensor tensor_full_kernel(const cv::Mat& gray) {
    const cv::Mat ix = filter(gray, kernel31());
    const cv::Mat iy = filter(gray, kernel32());
    return {box3(ix.mul(ix)), box3(iy.mul(iy)), box3(ix.mul(iy))};
}

cv::Mat response(const Tensor& t) {
    const cv::Mat tr = t.sxx + t.syy;
    cv::Mat r = t.sxx.mul(t.syy) - t.sxy.mul(t.sxy) - 0.04 * tr.mul(tr);
    zero_frame(r, 2);
    return r;
}

cv::Mat response_corner_harris(const cv::Mat& gray) {
    cv::Mat r32, r;
    cv::cornerHarris(gray, r32, 3, 3, 0.04);
    r32.convertTo(r, CV_64F);
    zero_frame(r, 2);
    return r;
}

struct Ranked {
    cv::Point p;
    double key1, key2;
};

// Sorted by key1 desc, key2 desc, then raster order.
std::vector<cv::Point> top_n(std::vector<Ranked> v, size_t n) {
    std::stable_sort(v.begin(), v.end(), [](const Ranked& a, const Ranked& b) {
        if (a.key1 != b.key1) return a.key1 > b.key1;
        return a.key2 > b.key2;
    });
    std::vector<cv::Point> out;
    for (size_t i = 0; i < std::min(n, v.size()); ++i) out.push_back(v[i].p);
    return out;
}

// Float reference: R > 0 and the asymmetric 3x3 rule of section 1.6, in raster order.
std::vector<Ranked> nms_float(const cv::Mat& r) {
    std::vector<Ranked> out;
    for (int y = 1; y < r.rows - 1; ++y) {
        for (int x = 1; x < r.cols - 1; ++x) {
            const double s = r.at<double>(y, x);
            if (!(s > 0)) continue;
            auto R = [&](int i, int j) {
                return r.at<double>(y + j, x + i);
            };
            if (s > R(-1, -1) && s > R(0, -1) && s > R(1, -1) && s > R(-1, 0) && s >= R(1, 0) &&
                s >= R(-1, 1) && s >= R(0, 1) && s >= R(1, 1)) {
                out.push_back({{x, y}, s, 0});
            }
        }
    }
    return out;
}

double agreement(const std::vector<cv::Point>& golden, const std::vector<cv::Point>& ref) {
    if (golden.empty()) return 0;
    size_t hit = 0;
    for (const cv::Point& g : golden) {
        hit += std::any_of(ref.begin(), ref.end(), [&](const cv::Point& q) {
            return std::abs(q.x - g.x) <= 1 && std::abs(q.y - g.y) <= 1;
        });
    }
    return static_cast<double>(hit) / golden.size();
}

// The image as the core sees it: grayscale vectors directly, the color vector through the
// golden RGB565 path (RGB888 -> RGB565 -> gray).
cv::Mat load_gray(const std::string& name) {
    const std::string path = kVectors + "/" + name;
    if (name.rfind("fruits", 0) == 0) {
        const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
        if (bgr.empty()) return {};
        cv::Mat rgb;
        cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
        return hg::rgb565_to_gray(hg::rgb888_to_rgb565(rgb), rgb.cols, rgb.rows);
    }
    return cv::imread(path, cv::IMREAD_UNCHANGED);
}

// The nominal N = 500 on the 640x480 images, raster ties on both sides: golden top-500
// features with no reference top-500 location within 1 pixel, as measured; the test allows
// 25% more.
struct Nominal500 {
    const char* image;
    size_t misses_vs_decomposed, misses_vs_corner_harris;
};
constexpr Nominal500 kNominal500[] = {{"aero1_640x480.png", 54, 85},
                                      {"aero3_640x480.png", 71, 132}};
constexpr double kMissMargin = 0.25;

std::string pct(double v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * v);
    return buf;
}

class OpenCVCompare : public ::testing::TestWithParam<const char*> {};
class OpenCVTensor : public ::testing::TestWithParam<const char*> {};

std::string param_name(const ::testing::TestParamInfo<const char*>& info) {
    std::string s = info.param;
    return s.substr(0, s.find('.'));
}

}  // namespace

// The window sums of the golden model are the floating-point ones divided by 16 and rounded
// term by term: 0 <= S_float - 16 * S_golden <= 27 * 15 for Sxx and Syy (27 squares, each
// rounded down by its >> 4, losing at most 15/16) and |Sxy_float - 16 * Sxy_golden| <=
// 9 * 31 / 2 for Sxy (9 values pxy / 2, each rounded toward zero by / 32, so each error has
// the sign of its pxy and magnitude at most 31/32 * 16), for every interior pixel. This pins
// down the pairing of rows of kernel 3.1 with columns of kernel 3.2 and the signs.
TEST_P(OpenCVTensor, WindowSumsAreTheFloatOnesShiftedTermByTerm) {
    const cv::Mat gray = load_gray(GetParam());
    ASSERT_FALSE(gray.empty()) << GetParam();
    ASSERT_EQ(gray.type(), CV_8UC1);
    const hg::HarrisPlanes p = hg::harris_planes(gray);
    const Tensor t = tensor_decomposed(gray);
    int bad = 0;
    double min_exy = 0, max_exy = 0;
    for (int y = 2; y <= gray.rows - 3; ++y) {
        for (int x = 2; x <= gray.cols - 3; ++x) {
            const size_t i = p.index(x, y);
            const double ex = t.sxx.at<double>(y, x) - 16.0 * p.sxx[i];
            const double ey = t.syy.at<double>(y, x) - 16.0 * p.syy[i];
            const double exy = t.sxy.at<double>(y, x) - 16.0 * p.sxy[i];
            bad += !(ex >= 0 && ex <= 405 && ey >= 0 && ey <= 405 && exy >= -139.5 && exy <= 139.5);
            min_exy = std::min(min_exy, exy);
            max_exy = std::max(max_exy, exy);
        }
    }
    EXPECT_EQ(bad, 0);
    std::cout << "[ tensor   ] " << GetParam() << ": Sxy_float - 16 * Sxy_golden in [" << min_exy
              << ", " << max_exy << "] (bound +-139.5)\n";
    RecordProperty("sxy_error_min", std::to_string(min_exy));
    RecordProperty("sxy_error_max", std::to_string(max_exy));
}

TEST_P(OpenCVCompare, StrongestCornersAfterNms) {
    const std::string name = GetParam();
    const cv::Mat gray = load_gray(name);
    ASSERT_FALSE(gray.empty()) << name;
    ASSERT_EQ(gray.type(), CV_8UC1);
    const int W = gray.cols, H = gray.rows;

    const hg::HarrisPlanes planes = hg::harris_planes(gray);
    const hg::HarrisFrame frame = hg::harris(gray, {W, H, 0, true});
    const int nonzero = static_cast<int>(
        std::count_if(frame.strength.begin(), frame.strength.end(), [](uint16_t s) { return s; }));
    const int smax = *std::max_element(frame.strength.begin(), frame.strength.end());

    std::vector<Ranked> golden_by_r, golden_raster;
    for (uint32_t w : frame.features) {
        const hg::Feature f = helios::formats::harris::unpack(w);
        const cv::Point p(f.x, f.y);
        golden_by_r.push_back({p, double(f.strength), double(planes.r[planes.index(f.x, f.y)])});
        golden_raster.push_back({p, double(f.strength), 0});
    }
    // For context: NMS and ranking on the golden model's integer R (same non-zero set as the
    // strength, R >= 2048) instead of the 13-bit strength, to separate the cost of the final
    // >> 11 from that of the earlier shifts.
    cv::Mat golden_r(H, W, CV_64F);
    for (int y = 0; y < H; ++y) {
        for (int x = 0; x < W; ++x) {
            const int32_t r = planes.r[planes.index(x, y)];
            golden_r.at<double>(y, x) = r >= 2048 ? r : 0;
        }
    }
    const std::vector<Ranked> golden_rnms = nms_float(golden_r);
    const std::vector<Ranked> ref_dec = nms_float(response(tensor_decomposed(gray)));
    const std::vector<Ranked> ref_full = nms_float(response(tensor_full_kernel(gray)));
    const std::vector<Ranked> ref_ch = nms_float(response_corner_harris(gray));

    std::cout << "[ harris   ] " << name << ": " << nonzero << " non-zero strengths, max " << smax
              << ", " << frame.features.size() << " features after NMS\n";
    RecordProperty("nonzero_strengths", std::to_string(nonzero));
    RecordProperty("max_strength", std::to_string(smax));
    RecordProperty("nms_features", std::to_string(frame.features.size()));

    // The strongest n golden features by strength alone, and the tie class at a rank.
    const auto golden_sorted = top_n(golden_raster, golden_raster.size());
    auto strength_at = [&](const cv::Point& p) {
        return int(frame.strength[p.y * W + p.x]);
    };
    auto count_if_strength = [&](auto pred) {
        return static_cast<size_t>(
            std::count_if(golden_raster.begin(), golden_raster.end(),
                          [&](const Ranked& r) { return pred(int(r.key1)); }));
    };
    // Misses of the golden top-n against the decomposed top-n, and how many of them lie on a
    // plateau of equal strength (a neighbour with the same strength) with no reference maximum
    // of any rank within 1 pixel: NMS kept the first pixel of the plateau in raster order.
    const auto ref_dec_all = top_n(ref_dec, ref_dec.size());
    auto near = [](const cv::Point& p, const std::vector<cv::Point>& v) {
        return std::any_of(v.begin(), v.end(), [&](const cv::Point& q) {
            return std::abs(q.x - p.x) <= 1 && std::abs(q.y - p.y) <= 1;
        });
    };
    struct Misses {
        int total = 0, plateau_location = 0, at_strength = 0;
        int on_plateau = 0;  // features of g (matched or not) with an equal-strength neighbour
    };
    // at_strength: misses whose strength is `cutoff` (the tie class cut by the nominal N).
    auto misses = [&](const std::vector<cv::Point>& g, const std::vector<cv::Point>& d,
                      int cutoff = -1) {
        Misses m;
        for (const cv::Point& p : g) {
            bool plateau = false;
            for (int j = -1; j <= 1; ++j)
                for (int i = -1; i <= 1; ++i)
                    plateau =
                        plateau || ((i || j) && strength_at({p.x + i, p.y + j}) == strength_at(p));
            m.on_plateau += plateau;
            if (near(p, d)) continue;
            ++m.total;
            m.at_strength += strength_at(p) == cutoff;
            m.plateau_location += plateau && !near(p, ref_dec_all);
        }
        return m;
    };

    std::cout << "| image | N | N-th strength | naive: vs decomposed | vs full kernel | vs "
                 "cornerHarris | naive, raster ties: vs decomposed | vs full | vs cornerHarris | "
                 "tie class: ref top-N' | vs decomposed | raster ties | tie-free N_lo | vs "
                 "decomposed | tie-free N_hi | vs decomposed | decomposed vs full | full vs "
                 "cornerHarris | golden R-NMS vs decomposed | decomposed vs cornerHarris |\n";

    // The criterion needs N corners: on the 640x480 vectors it is asserted for N = 100 and 500.
    // The small vectors have fewer corners than N (the >> 11 of section 1.4 leaves few non-zero
    // strengths); they compare all of them and only guard against regressions (>= 75%).
    //
    // The golden strengths are small integers, so the N-th place usually falls inside a class
    // of equal strengths, and "the strongest N" is then not a set the core defines: which of
    // the tied features make the cut is decided by a tie rule, not by the core's response. The
    // asserted rule (docs/harris.md section 6) therefore evaluates the criterion unchanged at
    // the two N that do not cut through a tie class and bracket the nominal N: N_lo = the
    // number of features stronger than the N-th, N_hi = the number at least as strong (N_lo =
    // N_hi = N when N ends a class). There the golden top-N is the same set under any tie rule,
    // and both references' top-N are taken at the same N. Both must reach 90%. The naive
    // figures at the nominal N (both tie rules) and the tie-class figure (golden top-N against
    // the reference's top-N', N' = N_hi) are reported, not asserted.
    const bool full_criterion = frame.features.size() >= 500;
    for (size_t n : {size_t{100}, size_t{500}}) {
        const size_t nn = std::min({n, golden_by_r.size(), ref_dec.size()});
        if (n == 500 && nn < 500 && golden_by_r.size() < 100) break;  // same as the N=100 row
        const auto g = top_n(golden_by_r, nn);
        const auto g_raster = top_n(golden_raster, nn);
        const auto d = top_n(ref_dec, nn), f = top_n(ref_full, nn), c = top_n(ref_ch, nn);
        const double a_dec = agreement(g, d), a_full = agreement(g, f), a_ch = agreement(g, c);
        const double r_dec = agreement(g_raster, d), r_full = agreement(g_raster, f),
                     r_ch = agreement(g_raster, c);
        // For context: the two float references against each other, and the golden R ranking.
        const double d_full = agreement(d, f), f_ch = agreement(f, c);
        const double rnms_dec = agreement(top_n(golden_rnms, nn), d);
        const double d_ch = agreement(d, c);
        // The strength of the N-th golden feature and its tie class, ranks N_lo+1 .. N_hi.
        const int cutoff = nn ? strength_at(golden_sorted[nn - 1]) : 0;
        const size_t n_lo = count_if_strength([&](int s) { return s > cutoff; });
        const size_t n_hi = count_if_strength([&](int s) { return s >= cutoff; });
        const size_t tied = n_hi - n_lo;
        // Tie class: the golden top-N (either tie rule) against the reference's top-N_hi.
        const auto d_hi = top_n(ref_dec, n_hi);
        const double tc_dec = agreement(g, d_hi), tc_raster = agreement(g_raster, d_hi);
        // Tie-free N (asserted). n_lo can be 0 only if the N-th feature has the maximum strength.
        const auto g_lo = top_n(golden_raster, n_lo), g_hi = top_n(golden_raster, n_hi);
        const auto d_lo = top_n(ref_dec, n_lo);
        const double tf_lo = n_lo ? agreement(g_lo, d_lo) : 1.0, tf_hi = agreement(g_hi, d_hi);
        const Misses m_lo = misses(g_lo, d_lo), m_hi = misses(g_hi, d_hi);
        const Misses m_naive = misses(g_raster, d, cutoff);

        std::cout << "| " << name << " | " << nn << " | " << cutoff << " (" << n_lo << " above, "
                  << tied << " equal) | " << pct(a_dec) << " | " << pct(a_full) << " | "
                  << pct(a_ch) << " | " << pct(r_dec) << " | " << pct(r_full) << " | " << pct(r_ch)
                  << " | " << n_hi << " | " << pct(tc_dec) << " | " << pct(tc_raster) << " | "
                  << n_lo << " | " << pct(tf_lo) << " | " << n_hi << " | " << pct(tf_hi) << " | "
                  << pct(d_full) << " | " << pct(f_ch) << " | " << pct(rnms_dec) << " | "
                  << pct(d_ch) << " |\n";
        std::cout << "[ misses   ] " << name << " N=" << nn << ": naive (raster ties) "
                  << m_naive.total << " (" << m_naive.at_strength << " of strength " << cutoff
                  << ", " << m_naive.plateau_location << " on a plateau, no reference maximum "
                  << "within 1 px); tie-free N_lo=" << n_lo << ": " << m_lo.total << " ("
                  << m_lo.plateau_location << " on a plateau, no reference maximum within"
                  << " 1 px; " << m_lo.on_plateau << " of the " << n_lo
                  << " on a plateau), N_hi=" << n_hi << ": " << m_hi.total << " ("
                  << m_hi.plateau_location << "; " << m_hi.on_plateau << " of " << n_hi << ")\n";
        std::string tag = "N";
        tag += std::to_string(n);
        RecordProperty(tag + "_n_used", std::to_string(nn));
        RecordProperty(tag + "_nth_strength", std::to_string(cutoff));
        RecordProperty(tag + "_tie_class", std::to_string(n_lo + 1) + ".." + std::to_string(n_hi));
        RecordProperty(tag + "_vs_decomposed", pct(a_dec));
        RecordProperty(tag + "_vs_full_kernel", pct(a_full));
        RecordProperty(tag + "_vs_cornerHarris", pct(a_ch));
        RecordProperty(tag + "_raster_ties_vs_decomposed", pct(r_dec));
        RecordProperty(tag + "_raster_ties_vs_full_kernel", pct(r_full));
        RecordProperty(tag + "_raster_ties_vs_cornerHarris", pct(r_ch));
        RecordProperty(tag + "_tie_class_vs_decomposed", pct(tc_dec));
        RecordProperty(tag + "_tie_class_raster_ties_vs_decomposed", pct(tc_raster));
        RecordProperty(tag + "_tie_free_lo_vs_decomposed", pct(tf_lo));
        RecordProperty(tag + "_tie_free_hi_vs_decomposed", pct(tf_hi));
        RecordProperty(tag + "_decomposed_float_vs_full_kernel_float", pct(d_full));
        RecordProperty(tag + "_full_kernel_float_vs_cornerHarris", pct(f_ch));
        RecordProperty(tag + "_golden_r_nms_vs_decomposed", pct(rnms_dec));
        RecordProperty(tag + "_decomposed_float_vs_cornerHarris", pct(d_ch));
        if (full_criterion) {
            EXPECT_EQ(nn, n);
            EXPECT_LE(n_lo, n);
            EXPECT_GE(n_hi, n);
            EXPECT_GT(n_lo, 0u);
            EXPECT_GE(tf_lo, 0.90) << name << " N=" << n << ": tie-free N_lo=" << n_lo
                                   << " vs the decomposed float reference";
            EXPECT_GE(tf_hi, 0.90) << name << " N=" << n << ": tie-free N_hi=" << n_hi
                                   << " vs the decomposed float reference";
            // The nominal N with the shared tie rule: raster order breaks ties on both sides.
            if (n == 500) {
                const auto want =
                    std::find_if(std::begin(kNominal500), std::end(kNominal500),
                                 [&](const Nominal500& m) { return name == m.image; });
                ASSERT_NE(want, std::end(kNominal500)) << name << ": no measured figure";
                const auto miss_dec = static_cast<size_t>(misses(g_raster, d).total);
                const auto miss_ch = static_cast<size_t>(misses(g_raster, c).total);
                std::cout << "[ nominal  ] " << name << " N=500, raster ties: " << n - miss_dec
                          << " of 500 within 1 px of the decomposed reference (" << pct(r_dec)
                          << "), " << n - miss_ch << " of cv::cornerHarris (" << pct(r_ch) << ")\n";
                EXPECT_LE(miss_dec,
                          static_cast<size_t>((1 + kMissMargin) * want->misses_vs_decomposed))
                    << name << ": measured " << want->misses_vs_decomposed << " misses";
                EXPECT_LE(miss_ch,
                          static_cast<size_t>((1 + kMissMargin) * want->misses_vs_corner_harris))
                    << name << ": measured " << want->misses_vs_corner_harris << " misses";
            }
        } else {
            EXPECT_EQ(n_hi, nn) << name << ": all features compared, a tie-free N";
            EXPECT_GE(a_dec, 0.75) << name << " N=" << nn << " vs the decomposed float reference";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Vectors, OpenCVTensor,
                         ::testing::Values("aero1_640x480.png", "aero3_640x480.png",
                                           "fruits_160x120.png", "aero1_crop_61x23.png",
                                           "aero1_crop_17x9.png"),
                         param_name);
INSTANTIATE_TEST_SUITE_P(Vectors, OpenCVCompare,
                         ::testing::Values("aero1_640x480.png", "aero3_640x480.png",
                                           "fruits_160x120.png", "aero1_crop_61x23.png"),
                         param_name);
