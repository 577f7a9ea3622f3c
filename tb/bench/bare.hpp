// SPDX-License-Identifier: Apache-2.0
// Verilated models clocked by hand on a fixed raster stimulus: the floor the harness is measured
// against (bench_sim), the loop scripts/verilator-flags times, and the stimulus of tb/icarus.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "verilated.h"
#include "verilated_fst_c.h"

namespace helios::bench {

// The bare loops' frame, also the Icarus benches' (tb/icarus/*_tb.v: W, H).
constexpr int kFrameW = 64;
constexpr int kFrameH = 48;

// A verilated model clocked by hand: what a user's own C++ loop costs, the floor the harness is
// measured against. Two evals per cycle (rising edge, then the inputs driven for the next).
template <class M>
class Bare {
public:
    explicit Bare(const std::string& trace = "") {
        ctx_.randReset(2);
        ctx_.traceEverOn(true);
        m_ = std::make_unique<M>(&ctx_, "top");
        if (!trace.empty()) {
            fst_ = std::make_unique<VerilatedFstC>();
            m_->trace(fst_.get(), 99);
            fst_->open(trace.c_str());
        }
        m_->clk = 0;
        m_->rst = 1;
        m_->eval();
    }
    ~Bare() {
        if (fst_) fst_->close();
        m_->final();
    }
    M& m() { return *m_; }

    template <class Stim>
    void run(Stim& s, uint64_t cycles) {
        for (uint64_t i = 0; i < cycles; ++i) {
            // Outputs are sampled out of reset only, as the Icarus benches do: before the first
            // edge they hold Verilator's random initial values.
            if (!m_->rst) s.sample(*m_);
            m_->clk = 1;
            m_->eval();
            if (fst_) fst_->dump(t_);
            t_ += 5;
            if (!m_->rst) s.drive(*m_);
            m_->clk = 0;
            m_->eval();
            if (fst_) fst_->dump(t_);
            t_ += 5;
        }
    }

private:
    VerilatedContext ctx_;
    std::unique_ptr<M> m_;
    std::unique_ptr<VerilatedFstC> fst_;
    uint64_t t_ = 0;
};

// One output beat folded into a stream's hash, as tb/icarus/*_tb.v do: hash * 961 + tdata * 31 +
// {tlast, tuser}, modulo 2^32. Comparing hashes compares every beat's data and sideband.
inline uint32_t fold(uint32_t hash, uint32_t data, unsigned last, unsigned user) {
    return hash * 961u + data * 31u + ((last & 1u) << 1 | (user & 1u));
}

inline std::string hex32(uint32_t v) {
    char b[9];
    std::snprintf(b, sizeof b, "%08x", v);
    return b;
}

// The raster stimulus of the Icarus benches: pixel (x, y) of frame f is pixel(x, y, f),
// presented whenever the previous one was taken; every output always ready.
struct Raster {
    int x = 0, y = 0, f = 0;
    bool valid = false;
    bool ready_seen = false;
    uint64_t in = 0;

    template <class P>
    void sample(P tvalid, P tready) {
        ready_seen = tready;
        if (tvalid && tready) ++in;
    }
    // Returns true when a new pixel goes on the bus, with its coordinates in x, y, f before the
    // advance (the caller reads them through cur_*).
    bool advance() {
        if (valid && !ready_seen) return false;
        valid = true;
        cx = x;
        cy = y;
        cf = f;
        if (++x == kFrameW) {
            x = 0;
            if (++y == kFrameH) {
                y = 0;
                ++f;
            }
        }
        return true;
    }
    int cx = 0, cy = 0, cf = 0;
};

template <class M>  // Vharris_core
struct HarrisStim {
    Raster r;
    uint64_t feats = 0, strengths = 0;
    uint32_t feat_hash = 0, str_hash = 0;
    void sample(M& m) {
        r.sample(m.s_axis_tvalid, m.s_axis_tready);
        feats += m.m_axis_feat_tvalid;
        strengths += m.m_axis_strength_tvalid;
        if (m.m_axis_feat_tvalid)
            feat_hash =
                fold(feat_hash, m.m_axis_feat_tdata, m.m_axis_feat_tlast, m.m_axis_feat_tuser);
        if (m.m_axis_strength_tvalid)
            str_hash = fold(str_hash, m.m_axis_strength_tdata, m.m_axis_strength_tlast,
                            m.m_axis_strength_tuser);
    }
    void drive(M& m) {
        if (!r.advance()) return;
        m.s_axis_tvalid = 1;
        m.s_axis_tdata = static_cast<CData>((7 * r.cx + 13 * r.cy + r.cf) & 255);
        m.s_axis_tlast = r.cx == kFrameW - 1;
        m.s_axis_tuser = r.cx == 0 && r.cy == 0;
    }
    static void setup(M& m) {
        m.width_i = kFrameW;
        m.height_i = kFrameH;
        m.threshold_i = 0;
        m.nms_en_i = 1;
        m.err_clear_i = 0;
        m.s_axis_tvalid = 0;
        m.m_axis_feat_tready = 1;
        m.m_axis_strength_tready = 1;
    }
    std::string counts() const {
        return "pixels=" + std::to_string(r.in) + " features=" + std::to_string(feats) +
               " strengths=" + std::to_string(strengths) + " feat_hash=" + hex32(feat_hash) +
               " str_hash=" + hex32(str_hash);
    }
};

// RGB565 word of pixel (x, y) of frame f, shared by the gray and colour benches.
inline uint16_t rgb_word(int x, int y, int f) {
    return static_cast<uint16_t>((977 * x + 1291 * y + 31 * f) & 0xFFFF);
}

template <class M>  // Vrgb565_to_gray
struct GrayStim {
    Raster r;
    uint64_t out = 0;
    uint32_t hash = 0;
    void sample(M& m) {
        r.sample(m.s_axis_tvalid, m.s_axis_tready);
        out += m.m_axis_tvalid;
        if (m.m_axis_tvalid) hash = fold(hash, m.m_axis_tdata, m.m_axis_tlast, m.m_axis_tuser);
    }
    void drive(M& m) {
        if (!r.advance()) return;
        m.s_axis_tvalid = 1;
        m.s_axis_tdata = rgb_word(r.cx, r.cy, r.cf);
        m.s_axis_tlast = r.cx == kFrameW - 1;
        m.s_axis_tuser = r.cx == 0 && r.cy == 0;
    }
    static void setup(M& m) {
        m.s_axis_tvalid = 0;
        m.m_axis_tready = 1;
    }
    std::string counts() const {
        return "pixels=" + std::to_string(r.in) + " outputs=" + std::to_string(out) +
               " hash=" + hex32(hash);
    }
};

template <class M>  // Vcolor_path
struct ColorStim {
    Raster r;
    uint64_t out = 0;
    uint32_t hash = 0;
    void sample(M& m) {
        r.sample(m.s_axis_tvalid, m.s_axis_tready);
        out += m.m_axis_tvalid;
        if (m.m_axis_tvalid) hash = fold(hash, m.m_axis_tdata, m.m_axis_tlast, m.m_axis_tuser);
    }
    void drive(M& m) {
        if (!r.advance()) return;
        m.s_axis_tvalid = 1;
        m.s_axis_tdata = rgb_word(r.cx, r.cy, r.cf);
        m.s_axis_tlast = r.cx == kFrameW - 1;
        m.s_axis_tuser = r.cx == 0 && r.cy == 0;
    }
    // Two wide colour boxes, so records come often (tb/icarus/color_path_tb.v: the same).
    static void setup(M& m) {
        m.s_axis_tvalid = 0;
        m.m_axis_tready = 1;
        m.color_en_i = 3;
        m.h_lo_i = 0x8000;
        m.h_hi_i = 0xFF7F;
        m.s_lo_i = 0x4040;
        m.s_hi_i = 0xFFFF;
        m.v_lo_i = 0x4040;
        m.v_hi_i = 0xFFFF;
        m.width_i = kFrameW;
        m.height_i = kFrameH;
        m.err_clear_i = 0;
    }
    std::string counts() const {
        return "pixels=" + std::to_string(r.in) + " records=" + std::to_string(out) +
               " hash=" + hex32(hash);
    }
};

// The system top with registers at their reset values (nothing enabled), camera pixels
// streaming and the SRAM returning zeros: the cost of evaluating the whole model each cycle.
template <class M>  // Vhelios_top
struct TopStim {
    Raster r;
    void sample(M& m) { r.sample(m.s_axis_cam_tvalid, m.s_axis_cam_tready); }
    void drive(M& m) {
        if (!r.advance()) return;
        m.s_axis_cam_tvalid = 1;
        m.s_axis_cam_tdata = rgb_word(r.cx, r.cy, r.cf);
        m.s_axis_cam_tlast = r.cx == kFrameW - 1;
        m.s_axis_cam_tuser = r.cx == 0 && r.cy == 0;
    }
    static void setup(M& m) {
        m.s_axis_cam_tvalid = 0;
        m.s_axil_awvalid = 0;
        m.s_axil_wvalid = 0;
        m.s_axil_arvalid = 0;
        m.s_axil_bready = 1;
        m.s_axil_rready = 1;
        m.sram_rdata_i = 0;
    }
    std::string counts() const { return "pixels=" + std::to_string(r.in); }
};

}  // namespace helios::bench
