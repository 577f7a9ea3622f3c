// SPDX-License-Identifier: Apache-2.0
// tm_geometry (the dispatcher's search geometry) against golden::tm_area: every border band of
// many image sizes under many search offsets, and random cases.
#include <cstdint>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "Vtm_geometry.h"
#include "helios/golden/tm.hpp"
#include "helios/tb/gtest_support.hpp"
#include "helios/tb/random.hpp"
#include "verilated.h"

namespace {

using helios::golden::tm_area;
using helios::golden::TmArea;
using helios::golden::TmConfig;
using helios::golden::TmFeature;

// The combinational model with its own context.
class Geometry {
public:
    Geometry() : ctx_(std::make_unique<VerilatedContext>()) {
        model_ = std::make_unique<Vtm_geometry>(ctx_.get(), "top");
    }
    ~Geometry() { model_->final(); }
    Geometry(const Geometry&) = delete;
    Geometry& operator=(const Geometry&) = delete;

    struct Result {
        int sx0, sy0, u_lo, u_hi, v_lo, v_hi;
        bool tmpl_ok, ok;
    };

    Result eval(TmFeature f, const TmConfig& c, cv::Size ti, cv::Size si) {
        Vtm_geometry& m = *model_;
        m.x_i = static_cast<SData>(f.x);
        m.y_i = static_cast<SData>(f.y);
        m.search_dx_i = static_cast<SData>(c.search_dx & 0x7FF);
        m.search_dy_i = static_cast<SData>(c.search_dy & 0x3FF);
        m.tmpl_x_last_i = static_cast<SData>(ti.width - 1);
        m.tmpl_y_last_i = static_cast<SData>(ti.height - 1);
        m.srch_x_last_i = static_cast<SData>(si.width - 1);
        m.srch_y_last_i = static_cast<SData>(si.height - 1);
        m.eval();
        return {signed14(m.sx0_o), signed14(m.sy0_o), m.u_lo_o,         m.u_hi_o,
                m.v_lo_o,          m.v_hi_o,          m.tmpl_ok_o != 0, m.ok_o != 0};
    }

private:
    static int signed14(uint32_t v) {
        v &= 0x3FFF;
        return (v & 0x2000) ? static_cast<int>(v) - 0x4000 : static_cast<int>(v);
    }

    std::unique_ptr<VerilatedContext> ctx_;
    std::unique_ptr<Vtm_geometry> model_;
};

// Counts of the border situations a sweep reached, so a sweep that misses them fails.
struct Coverage {
    uint64_t cases = 0, matched = 0, tmpl_out = 0, no_window = 0;
    uint64_t u_lo_clamped = 0, u_hi_clamped = 0, v_lo_clamped = 0, v_hi_clamped = 0;
};

class GeometryCheck {
public:
    // Compares one case; records at most a few failures so a broken build does not flood.
    void check(TmFeature f, const TmConfig& c, cv::Size ti, cv::Size si) {
        const TmArea g = tm_area(f, c, ti, si);
        const Geometry::Result r = rtl_.eval(f, c, ti, si);
        ++cov_.cases;
        bool same =
            r.sx0 == g.sx0 && r.sy0 == g.sy0 && r.tmpl_ok == g.template_ok && r.ok == g.matchable();
        if (g.matchable()) {
            ++cov_.matched;
            same = same && r.u_lo == g.u_lo && r.u_hi == g.u_hi && r.v_lo == g.v_lo &&
                   r.v_hi == g.v_hi;
            cov_.u_lo_clamped += g.u_lo > 0;
            cov_.u_hi_clamped += g.u_hi < helios::golden::kTmWindowsU - 1;
            cov_.v_lo_clamped += g.v_lo > 0;
            cov_.v_hi_clamped += g.v_hi < helios::golden::kTmWindowsV - 1;
        } else if (!g.template_ok) {
            ++cov_.tmpl_out;
        } else {
            ++cov_.no_window;
        }
        if (!same && failures_++ < 10) {
            std::ostringstream os;
            os << "feature (" << f.x << ", " << f.y << ") offset (" << c.search_dx << ", "
               << c.search_dy << ") template " << ti.width << "x" << ti.height << " search "
               << si.width << "x" << si.height << ": golden sx0 " << g.sx0 << " sy0 " << g.sy0
               << " u " << g.u_lo << ".." << g.u_hi << " v " << g.v_lo << ".." << g.v_hi
               << " template_ok " << g.template_ok << " matchable " << g.matchable() << "; RTL sx0 "
               << r.sx0 << " sy0 " << r.sy0 << " u " << r.u_lo << ".." << r.u_hi << " v " << r.v_lo
               << ".." << r.v_hi << " tmpl_ok " << r.tmpl_ok << " ok " << r.ok;
            ADD_FAILURE() << os.str();
        }
    }
    const Coverage& coverage() const { return cov_; }
    uint64_t failures() const { return failures_; }

private:
    Geometry rtl_;
    Coverage cov_;
    uint64_t failures_ = 0;
};

// Columns (or rows) 0..9 and n-10..n-1, where the template and the windows meet the border,
// plus a stride through the middle.
std::vector<int> border_bands(int n, int stride) {
    std::vector<int> v;
    for (int i = 0; i < n; ++i)
        if (i < 10 || i >= n - 10 || i % stride == 0) v.push_back(i);
    return v;
}

// Image pairs (template, search): the 8x8 and 1024x512 extremes, the thesis's 640x480, exactly
// the search area, crops the other tests use, and pairs of different sizes.
const std::vector<std::pair<cv::Size, cv::Size>> kSizes = {
    {{8, 8}, {8, 8}},         {{61, 23}, {61, 23}},     {{64, 32}, {64, 32}},
    {{17, 9}, {40, 20}},      {{640, 480}, {640, 480}}, {{1024, 512}, {1024, 512}},
    {{1024, 512}, {8, 8}},    {{8, 8}, {1024, 512}},    {{13, 11}, {97, 31}},
    {{160, 120}, {159, 119}},
};
// Offsets around the alignment and clamp thresholds of docs/tm.md section 1, and the extremes
// of search_dx_i / search_dy_i.
const std::vector<int> kDx = {0, 1, -1, 2, 3, -3, 4, -4, 31, -31, 32, -32, 57, -60, 1023, -1024};
const std::vector<int> kDy = {0, 1, -1, 15, -15, 16, -16, 24, -25, 511, -512};

TEST(TmGeometry, EveryBorderBandOfEverySizeAndOffset) {
    GeometryCheck check;
    for (const auto& [ti, si] : kSizes) {
        const std::vector<int> xs = border_bands(ti.width, 37), ys = border_bands(ti.height, 23);
        for (int dx : kDx)
            for (int dy : kDy)
                for (int y : ys)
                    for (int x : xs) check.check({x, y}, {dx, dy}, ti, si);
    }
    const Coverage& c = check.coverage();
    EXPECT_EQ(check.failures(), 0u) << "of " << c.cases << " cases";
    // Every kind of border was reached.
    EXPECT_GT(c.matched, 1000u);
    EXPECT_GT(c.tmpl_out, 1000u);
    EXPECT_GT(c.no_window, 1000u);
    EXPECT_GT(c.u_lo_clamped, 100u);
    EXPECT_GT(c.u_hi_clamped, 100u);
    EXPECT_GT(c.v_lo_clamped, 100u);
    EXPECT_GT(c.v_hi_clamped, 100u);
}

TEST(TmGeometry, EveryPositionOfSmallImages) {
    GeometryCheck check;
    for (const auto& [ti, si] : kSizes) {
        if (ti.area() > 64 * 32) continue;
        for (int dx : kDx)
            for (int dy : kDy)
                for (int y = 0; y < ti.height; ++y)
                    for (int x = 0; x < ti.width; ++x) check.check({x, y}, {dx, dy}, ti, si);
    }
    EXPECT_EQ(check.failures(), 0u) << "of " << check.coverage().cases << " cases";
    EXPECT_GT(check.coverage().matched, 1000u);
}

// Anything the ports can carry: positions over the whole 10/9-bit range (features outside the
// template image are dropped), any offset, any legal image sizes.
TEST(TmGeometry, RandomCases) {
    const uint64_t seed = helios::tb::seed_from_env(4242);
    HELIOS_SCOPED_SEED_ONLY(seed);
    std::mt19937_64 rng = helios::tb::make_rng(seed, 0);
    auto uniform = [&rng](int lo, int hi) {
        return std::uniform_int_distribution<int>(lo, hi)(rng);
    };
    GeometryCheck check;
    for (int i = 0; i < 200000; ++i) {
        const cv::Size ti(uniform(8, 1024), uniform(8, 512));
        const cv::Size si(uniform(8, 1024), uniform(8, 512));
        check.check({uniform(0, 1023), uniform(0, 511)}, {uniform(-1024, 1023), uniform(-512, 511)},
                    ti, si);
    }
    EXPECT_EQ(check.failures(), 0u) << "of " << check.coverage().cases << " cases";
    EXPECT_GT(check.coverage().matched, 1000u);
}

}  // namespace
