// SPDX-License-Identifier: Apache-2.0
// Golden model of harris_core, from docs/harris.md sections 1 and 2 (see harris.hpp).
#include "helios/golden/harris.hpp"

#include <stdexcept>
#include <string>

namespace helios::golden {
namespace {

void check_geometry(int width, int height, const char* what) {
    if (width < kHarrisMinWidth || width > kHarrisMaxWidth || height < kHarrisMinHeight ||
        height > kHarrisMaxHeight) {
        throw std::invalid_argument(std::string("helios::golden::") + what + ": size " +
                                    std::to_string(width) + "x" + std::to_string(height) +
                                    " is outside 5..1024 x 5..512");
    }
}

// Division by 32 of a signed value, rounded toward zero (docs/harris.md 1.2 and 1.4: "/ 32
// (rounded toward 0)"). C++ integer division truncates toward zero, so trunc(-v) = -trunc(v)
// and a mirror, which negates pxy exactly, maps gxy and c exactly. In hardware: add 31 to a
// negative value, then shift arithmetically by 5.
constexpr int64_t div32_toward_zero(int64_t v) {
    return v / 32;
}
static_assert(div32_toward_zero(-33) == -1 && div32_toward_zero(33) == 1 &&
              div32_toward_zero(-31) == 0 && div32_toward_zero(-32) == -1);

// The spec states the width of every intermediate ("no intermediate overflow anywhere").
// The model computes in 64 bits and checks each value against its stated range, so a wrong
// width in the spec shows up as an exception instead of a silent wrap in the RTL.
int64_t in_range(int64_t v, int64_t lo, int64_t hi, const char* name) {
    if (v < lo || v > hi) {
        throw std::logic_error(std::string("helios::golden::harris: ") + name + " = " +
                               std::to_string(v) + " is outside the range of docs/harris.md [" +
                               std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return v;
}

}  // namespace

uint32_t HarrisFrame::eof_marker() const {
    return formats::harris::marker(features.size());
}

void validate_harris_input(const cv::Mat& gray8) {
    if (gray8.empty()) {
        throw std::invalid_argument("helios::golden::harris: empty image");
    }
    if (gray8.type() != CV_8UC1) {
        throw std::invalid_argument("helios::golden::harris: image type is " +
                                    cv::typeToString(gray8.type()) + ", need CV_8UC1");
    }
    check_geometry(gray8.cols, gray8.rows, "harris");
}

HarrisPlanes harris_planes(const cv::Mat& gray8) {
    validate_harris_input(gray8);
    const int W = gray8.cols;
    const int H = gray8.rows;
    const size_t n = static_cast<size_t>(W) * H;

    HarrisPlanes p;
    p.width = W;
    p.height = H;
    p.gxx.assign(n, 0);
    p.gyy.assign(n, 0);
    p.gxy.assign(n, 0);
    p.sxx.assign(n, 0);
    p.syy.assign(n, 0);
    p.sxy.assign(n, 0);
    p.a.assign(n, 0);
    p.b.assign(n, 0);
    p.c.assign(n, 0);
    p.det.assign(n, 0);
    p.tr.assign(n, 0);
    p.r.assign(n, 0);
    p.strength.assign(n, 0);

    auto I = [&](int x, int y) -> int64_t {
        return gray8.at<uint8_t>(y, x);
    };

    // 1.1 and 1.2: row differences (rows of kernel 3.1), column differences (columns of
    // kernel 3.2) and their products, for 1 <= x <= W-2, 1 <= y <= H-2.
    for (int y = 1; y <= H - 2; ++y) {
        for (int x = 1; x <= W - 2; ++x) {
            int64_t dx[3], dy[3];  // index k + 1, k = -1, 0, +1
            int64_t gxx = 0, gyy = 0;
            for (int k = -1; k <= 1; ++k) {
                dx[k + 1] = in_range(I(x + 1, y + k) - I(x - 1, y + k), -255, 255, "dx");
                dy[k + 1] = in_range(I(x + k, y - 1) - I(x + k, y + 1), -255, 255, "dy");
                gxx += (dx[k + 1] * dx[k + 1]) >> 4;  // squares are >= 0: the shift is exact floor
                gyy += (dy[k + 1] * dy[k + 1]) >> 4;
            }
            // The mean of the row-k/column-k and row-k/column-(-k) pairings, times 2; the
            // division by 2 is folded into the division by 32, applied once to the sum.
            const int64_t pxy = in_range((dx[0] + dx[2]) * (dy[0] + dy[2]) + 2 * dx[1] * dy[1],
                                         -390150, 390150, "pxy");
            const int64_t gxy = div32_toward_zero(pxy);
            const size_t i = p.index(x, y);
            p.gxx[i] = static_cast<uint16_t>(in_range(gxx, 0, 12192, "gxx"));
            p.gyy[i] = static_cast<uint16_t>(in_range(gyy, 0, 12192, "gyy"));
            p.gxy[i] = static_cast<int16_t>(in_range(gxy, -12192, 12192, "gxy"));
        }
    }

    // 1.3 and 1.4: 3x3 window sums and the response, for 2 <= x <= W-3, 2 <= y <= H-3.
    // 1.5: everything else stays 0.
    for (int y = 2; y <= H - 3; ++y) {
        for (int x = 2; x <= W - 3; ++x) {
            int64_t sxx = 0, syy = 0, sxy = 0;
            for (int j = -1; j <= 1; ++j) {
                for (int i = -1; i <= 1; ++i) {
                    const size_t q = p.index(x + i, y + j);
                    sxx += p.gxx[q];
                    syy += p.gyy[q];
                    sxy += p.gxy[q];
                }
            }
            const int64_t a = sxx >> 5;  // unsigned: logical shift
            const int64_t b = syy >> 5;
            const int64_t c = div32_toward_zero(sxy);
            const int64_t det = a * b - c * c;
            const int64_t tr = a + b;
            const int64_t r = det - ((41 * tr * tr) >> 10);  // 41*tr^2 >= 0: logical shift
            const int64_t strength = (r > 0) ? (r >> 11) : 0;

            const size_t q = p.index(x, y);
            p.sxx[q] = static_cast<uint32_t>(in_range(sxx, 0, 109728, "Sxx"));
            p.syy[q] = static_cast<uint32_t>(in_range(syy, 0, 109728, "Syy"));
            p.sxy[q] = static_cast<int32_t>(in_range(sxy, -109728, 109728, "Sxy"));
            p.a[q] = static_cast<uint16_t>(in_range(a, 0, 3429, "a"));
            p.b[q] = static_cast<uint16_t>(in_range(b, 0, 3429, "b"));
            p.c[q] = static_cast<int16_t>(in_range(c, -3429, 3429, "c"));
            p.det[q] = static_cast<int32_t>(in_range(det, -(1 << 24) + 1, (1 << 24) - 1, "det"));
            p.tr[q] = static_cast<uint16_t>(in_range(tr, 0, 6858, "tr"));
            in_range(41 * tr * tr, 0, (int64_t{1} << 31) - 1, "41*tr*tr");
            p.r[q] = static_cast<int32_t>(in_range(r, -(1 << 24), (1 << 24) - 1, "R"));
            p.strength[q] = static_cast<uint16_t>(in_range(strength, 0, 4821, "strength"));
        }
    }
    return p;
}

std::vector<uint32_t> select_features(const std::vector<uint16_t>& strength,
                                      const HarrisConfig& cfg) {
    check_geometry(cfg.width, cfg.height, "select_features");
    const int W = cfg.width;
    const int H = cfg.height;
    if (strength.size() != static_cast<size_t>(W) * H) {
        throw std::invalid_argument("helios::golden::select_features: strength raster has " +
                                    std::to_string(strength.size()) + " values, need " +
                                    std::to_string(static_cast<size_t>(W) * H));
    }
    if (cfg.threshold > kHarrisMaxThreshold) {
        throw std::invalid_argument("helios::golden::harris: threshold " +
                                    std::to_string(cfg.threshold) + " does not fit 13 bits");
    }
    auto S = [&](int x, int y) {
        return strength[static_cast<size_t>(y) * W + x];
    };

    std::vector<uint32_t> words;
    // Only 2 <= x <= W-3, 2 <= y <= H-3 can be features (1.5), so every neighbour exists.
    for (int y = 2; y <= H - 3; ++y) {
        for (int x = 2; x <= W - 3; ++x) {
            const uint16_t s = S(x, y);
            if (s <= cfg.threshold) continue;
            if (cfg.nms) {
                // Before p in raster order: strictly greater. After p: greater or equal.
                const bool local_max = s > S(x - 1, y - 1) && s > S(x, y - 1) &&
                                       s > S(x + 1, y - 1) && s > S(x - 1, y) &&  //
                                       s >= S(x + 1, y) &&                        //
                                       s >= S(x - 1, y + 1) && s >= S(x, y + 1) &&
                                       s >= S(x + 1, y + 1);
                if (!local_max) continue;
            }
            words.push_back(
                formats::harris::pack({s, static_cast<uint32_t>(x), static_cast<uint32_t>(y)}));
        }
    }
    return words;
}

namespace {

// Sections 1.1 to 1.5 as one pass over the rows, for harris(): the same integer arithmetic as
// harris_planes, in the widths section 1 proves sufficient (every intermediate fits an int32),
// with three-row rings instead of full-frame planes and no range checks (harris_planes keeps
// them, and the test HarrisFast.EqualsThePlanesOnEveryPixel ties the two together). Rows are
// contiguous arrays indexed by x, so the compiler vectorises every inner loop.
std::vector<uint16_t> strength_rows(const cv::Mat& gray8) {
    const int W = gray8.cols;
    const int H = gray8.rows;
    const size_t w = static_cast<size_t>(W);
    std::vector<uint16_t> strength(w * static_cast<size_t>(H), 0);

    // Per row r: dxr[x] = I(x+1, r) - I(x-1, r) and its square >> 4 (x = 1..W-2).
    // Per product row y: dyr[x] = I(x, y-1) - I(x, y+1) and its square >> 4 (x = 0..W-1).
    // The gradient products of row y then need dx of rows y-1, y, y+1 and dy of row y only.
    std::vector<int32_t> dx_ring(3 * w, 0), qx_ring(3 * w, 0);
    std::vector<int32_t> dy(w, 0), qy(w, 0);
    // gxx, gyy, gxy of the last three product rows (section 1.2), and their column sums.
    std::vector<int32_t> pxx(3 * w, 0), pyy(3 * w, 0), pxy_ring(3 * w, 0);
    std::vector<int32_t> cxx(w, 0), cyy(w, 0), cxy(w, 0);

    auto row_diffs = [&](int r) {
        const uint8_t* I = gray8.ptr<uint8_t>(r);
        int32_t* d = &dx_ring[static_cast<size_t>(r % 3) * w];
        int32_t* q = &qx_ring[static_cast<size_t>(r % 3) * w];
        for (int x = 1; x <= W - 2; ++x) {
            const int32_t v = static_cast<int32_t>(I[x + 1]) - static_cast<int32_t>(I[x - 1]);
            d[x] = v;
            q[x] = (v * v) >> 4;
        }
    };
    row_diffs(0);
    row_diffs(1);

    for (int y = 1; y <= H - 2; ++y) {
        row_diffs(y + 1);
        const uint8_t* up = gray8.ptr<uint8_t>(y - 1);
        const uint8_t* down = gray8.ptr<uint8_t>(y + 1);
        for (int x = 0; x < W; ++x) {
            const int32_t v = static_cast<int32_t>(up[x]) - static_cast<int32_t>(down[x]);
            dy[x] = v;
            qy[x] = (v * v) >> 4;
        }
        const int32_t* dxm = &dx_ring[static_cast<size_t>((y - 1) % 3) * w];
        const int32_t* dx0 = &dx_ring[static_cast<size_t>(y % 3) * w];
        const int32_t* dxp = &dx_ring[static_cast<size_t>((y + 1) % 3) * w];
        const int32_t* qxm = &qx_ring[static_cast<size_t>((y - 1) % 3) * w];
        const int32_t* qx0 = &qx_ring[static_cast<size_t>(y % 3) * w];
        const int32_t* qxp = &qx_ring[static_cast<size_t>((y + 1) % 3) * w];
        int32_t* gxx = &pxx[static_cast<size_t>(y % 3) * w];
        int32_t* gyy = &pyy[static_cast<size_t>(y % 3) * w];
        int32_t* gxy = &pxy_ring[static_cast<size_t>(y % 3) * w];
        for (int x = 1; x <= W - 2; ++x) {
            gxx[x] = qxm[x] + qx0[x] + qxp[x];
            gyy[x] = qy[x - 1] + qy[x] + qy[x + 1];
            const int32_t p = (dxm[x] + dxp[x]) * (dy[x - 1] + dy[x + 1]) + 2 * dx0[x] * dy[x];
            gxy[x] = p / 32;  // toward zero (section 1.2)
        }
        // Window sums and response for row yc = y - 1 once its three product rows exist.
        const int yc = y - 1;
        if (yc < 2 || yc > H - 3) continue;
        const size_t r0 = static_cast<size_t>((yc - 1) % 3) * w;
        const size_t r1 = static_cast<size_t>(yc % 3) * w;
        const size_t r2 = static_cast<size_t>((yc + 1) % 3) * w;
        for (int x = 1; x <= W - 2; ++x) {
            cxx[x] = pxx[r0 + x] + pxx[r1 + x] + pxx[r2 + x];
            cyy[x] = pyy[r0 + x] + pyy[r1 + x] + pyy[r2 + x];
            cxy[x] = pxy_ring[r0 + x] + pxy_ring[r1 + x] + pxy_ring[r2 + x];
        }
        uint16_t* out = &strength[static_cast<size_t>(yc) * w];
        for (int x = 2; x <= W - 3; ++x) {
            const int32_t sxx = cxx[x - 1] + cxx[x] + cxx[x + 1];
            const int32_t syy = cyy[x - 1] + cyy[x] + cyy[x + 1];
            const int32_t sxy = cxy[x - 1] + cxy[x] + cxy[x + 1];
            const int32_t a = sxx >> 5;
            const int32_t b = syy >> 5;
            const int32_t c = sxy / 32;  // toward zero (section 1.4)
            const int32_t det = a * b - c * c;
            const int32_t tr = a + b;
            const int32_t r = det - ((41 * tr * tr) >> 10);
            out[x] = static_cast<uint16_t>(r > 0 ? r >> 11 : 0);
        }
    }
    return strength;
}

}  // namespace

HarrisFrame harris(const cv::Mat& gray8, const HarrisConfig& cfg) {
    validate_harris_input(gray8);
    if (gray8.cols != cfg.width || gray8.rows != cfg.height) {
        throw std::invalid_argument("helios::golden::harris: image is " +
                                    std::to_string(gray8.cols) + "x" + std::to_string(gray8.rows) +
                                    " but the config is " + std::to_string(cfg.width) + "x" +
                                    std::to_string(cfg.height));
    }
    if (cfg.threshold > kHarrisMaxThreshold) {
        throw std::invalid_argument("helios::golden::harris: threshold " +
                                    std::to_string(cfg.threshold) + " does not fit 13 bits");
    }
    HarrisFrame frame;
    frame.width = cfg.width;
    frame.height = cfg.height;
    frame.strength = strength_rows(gray8);
    frame.features = select_features(frame.strength, cfg);
    return frame;
}

}  // namespace helios::golden
