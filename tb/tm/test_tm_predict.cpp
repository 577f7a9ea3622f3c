// SPDX-License-Identifier: Apache-2.0
// tm_predict (the dispatcher's per-feature search offset) against golden::tm_offset: the extremes
// of every input, saturation both ways, and random cases.
#include <array>
#include <cstdint>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "Vtm_predict.h"
#include "helios/golden/tm.hpp"
#include "helios/tb/gtest_support.hpp"
#include "helios/tb/random.hpp"
#include "verilated.h"

namespace {

using helios::golden::tm_offset;
using helios::golden::TmConfig;
using helios::golden::TmFeature;
using helios::golden::TmOffset;

int sign_extend(uint32_t v, unsigned bits) {
    const uint32_t m = (1u << bits) - 1;
    v &= m;
    return (v >> (bits - 1)) ? static_cast<int>(v) - static_cast<int>(1u << bits)
                             : static_cast<int>(v);
}

class Predict {
public:
    Predict() : ctx_(std::make_unique<VerilatedContext>()) {
        model_ = std::make_unique<Vtm_predict>(ctx_.get(), "top");
    }
    ~Predict() { model_->final(); }
    Predict(const Predict&) = delete;
    Predict& operator=(const Predict&) = delete;

    TmOffset eval(TmFeature f, const TmConfig& c) {
        Vtm_predict& m = *model_;
        m.x_i = static_cast<SData>(f.x);
        m.y_i = static_cast<SData>(f.y);
        m.search_dx_i = static_cast<SData>(c.search_dx & 0x7FF);
        m.search_dy_i = static_cast<SData>(c.search_dy & 0x3FF);
        m.pred_a_i = static_cast<SData>(c.pred_a & 0xFFFF);
        m.pred_b_i = static_cast<SData>(c.pred_b & 0xFFFF);
        m.eval();
        return {sign_extend(m.dx_o, 11), sign_extend(m.dy_o, 10)};
    }

private:
    std::unique_ptr<VerilatedContext> ctx_;
    std::unique_ptr<Vtm_predict> model_;
};

struct Count {
    uint64_t cases = 0, failures = 0, sat_x = 0, sat_y = 0, moved = 0;
};

void check(Predict& p, TmFeature f, const TmConfig& c, Count& n) {
    const TmOffset g = tm_offset(f, c);
    const TmOffset r = p.eval(f, c);
    ++n.cases;
    n.sat_x += (g.dx == -1024 || g.dx == 1023);
    n.sat_y += (g.dy == -512 || g.dy == 511);
    n.moved += (g.dx != c.search_dx || g.dy != c.search_dy);
    if (g.dx != r.dx || g.dy != r.dy) {
        if (++n.failures <= 5)
            ADD_FAILURE() << "feature (" << f.x << ", " << f.y << ") offsets (" << c.search_dx
                          << ", " << c.search_dy << ") a " << c.pred_a << " b " << c.pred_b
                          << ": golden (" << g.dx << ", " << g.dy << "), RTL (" << r.dx << ", "
                          << r.dy << ")";
    }
}

}  // namespace

// Every combination of the inputs' extremes and a few inner values: products at their largest
// magnitude, rounding at the half, saturation at both ends of both offsets.
TEST(TmPredict, ExtremesMatchGolden) {
    Predict p;
    Count n;
    const std::array<int, 7> xs{0, 1, 3, 319, 639, 1022, 1023};
    const std::array<int, 6> ys{0, 1, 239, 479, 510, 511};
    const std::array<int, 5> dxs{-1024, -31, 0, 17, 1023};
    const std::array<int, 5> dys{-512, -15, 0, 9, 511};
    const std::array<int, 9> coef{-32768, -32767, -4096, -1, 0, 1, 2048, 32766, 32767};
    for (int x : xs)
        for (int y : ys)
            for (int dx : dxs)
                for (int dy : dys)
                    for (int a : coef)
                        for (int b : coef) check(p, {x, y}, {dx, dy, a, b}, n);
    EXPECT_EQ(n.failures, 0u);
    EXPECT_GT(n.sat_x, 1000u);
    EXPECT_GT(n.sat_y, 1000u);
}

// Zero coefficients: the global offsets unchanged, as before the prediction existed.
TEST(TmPredict, ZeroPredictionIsTheGlobalOffset) {
    Predict p;
    for (int dx : {-1024, -3, 0, 5, 1023})
        for (int dy : {-512, -2, 0, 7, 511})
            for (int x : {0, 400, 1023})
                for (int y : {0, 300, 511}) {
                    const TmOffset r = p.eval({x, y}, {dx, dy, 0, 0});
                    EXPECT_EQ(r.dx, dx);
                    EXPECT_EQ(r.dy, dy);
                }
}

// The rounding: (a x - b y + 2^15) >> 16 is the nearest integer, halves rounded up.
TEST(TmPredict, RoundsToNearest) {
    Predict p;
    // a = 2^15 (0.5 exactly is out of range; 32767 is 0.49998): x = 1 gives 0.49998 -> 0,
    // x = 3 gives 1.49995 -> 1; b = -2^14 at y = 2 gives +0.5 -> 1 (halves up).
    EXPECT_EQ(p.eval({1, 0}, {0, 0, 32767, 0}).dx, 0);
    EXPECT_EQ(p.eval({3, 0}, {0, 0, 32767, 0}).dx, 1);
    EXPECT_EQ(p.eval({0, 2}, {0, 0, 0, -16384}).dx, 1);
    EXPECT_EQ(p.eval({0, 2}, {0, 0, 0, 16384}).dx, 0);  // -0.5 -> 0: floor(-0.5 + 0.5)
}

// Random cases over the whole input space.
TEST(TmPredict, RandomMatchGolden) {
    const uint64_t seed = helios::tb::seed_from_env(4243);
    HELIOS_SCOPED_SEED_ONLY(seed);
    std::mt19937_64 rng = helios::tb::make_rng(seed, 0);
    Predict p;
    Count n;
    for (int i = 0; i < 200'000; ++i) {
        const TmFeature f{static_cast<int>(rng() % 1024), static_cast<int>(rng() % 512)};
        const TmConfig c{
            static_cast<int>(rng() % 2048) - 1024, static_cast<int>(rng() % 1024) - 512,
            static_cast<int>(rng() % 65536) - 32768, static_cast<int>(rng() % 65536) - 32768};
        check(p, f, c, n);
    }
    EXPECT_EQ(n.failures, 0u);
    EXPECT_GT(n.moved, 190'000u);
}
