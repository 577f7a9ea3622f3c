// SPDX-License-Identifier: Apache-2.0
// Test bench around harris_core feeding pq_core: both verilated cores as one clocked model, every
// stream checked against the golden models.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "Vharris_core.h"
#include "Vpq_core.h"
#include "harris_bench.hpp"
#include "helios/golden/harris.hpp"
#include "helios/golden/pq.hpp"
#include "helios/golden/pq_stream.hpp"
#include "helios/tb/bench.hpp"
#include "helios/tb/random.hpp"
#include "pq_bench.hpp"
#include "pq_ready_model.hpp"

namespace helios::tb {

// harris_core's feature stream wired into pq_core, as one model for a Sim: both in one context,
// so they take every edge together and trace into one file. Harris's m_axis_feat_* are FIFO
// outputs and pq_core's s_axis_tready depends on registers only, so the wires can be copied
// before the edge and again after it, with nothing combinational between the two cores.
struct HarrisPqChain {
    HarrisPqChain(VerilatedContext* ctx, const char* /*name*/)
        : harris(ctx, "harris"), pq(ctx, "pq") {}
    CData clk = 0;
    CData rst = 0;
    Vharris_core harris;
    Vpq_core pq;

    void eval() {
        connect();
        harris.clk = pq.clk = clk;
        harris.rst = pq.rst = rst;
        harris.eval();
        pq.eval();
        connect();
        harris.eval();
        pq.eval();
    }
    void final() {
        harris.final();
        pq.final();
    }
    void trace(VerilatedFstC* fst, int levels) {
        harris.trace(fst, levels);
        pq.trace(fst, levels);
    }

private:
    void connect() {
        pq.s_axis_tdata = harris.m_axis_feat_tdata;
        pq.s_axis_tvalid = harris.m_axis_feat_tvalid;
        pq.s_axis_tlast = harris.m_axis_feat_tlast;
        pq.s_axis_tuser = harris.m_axis_feat_tuser;
        harris.m_axis_feat_tready = pq.s_axis_tready;
    }
};

// The stall pattern of each of the chain's three ends.
struct ChainStalls {
    StallConfig pixels;
    StallConfig strength;
    StallConfig lists;
};

// Pixels in, Harris's strength image and the PQ's lists out, the link between them watched: its
// words against the golden Harris model, the lists against the golden PQ model fed by the
// golden Harris model, and pq_core's s_axis_tready against docs/pq.md section 7.
class PqHarrisBench : public Bench<HarrisPqChain> {
public:
    // One pattern for all three ends (the strength sink stalls independently of the PQ's).
    PqHarrisBench(StallConfig stall, uint64_t seed) : PqHarrisBench(same_stalls(stall), seed) {}

    PqHarrisBench(ChainStalls stalls, uint64_t seed)
        : Bench(seed),
          pixels_(
              add_input("harris.s_axis", HELIOS_AXIS_SLAVE(dut().harris, s_axis), stalls.pixels)),
          strength_(add_output("harris.m_axis_strength",
                               HELIOS_AXIS_MASTER(dut().harris, m_axis_strength), stalls.strength)),
          link_(add_tap("harris.m_axis_feat", HELIOS_AXIS_MASTER(dut().harris, m_axis_feat))),
          lists_(add_output("pq.m_axis", HELIOS_AXIS_MASTER(dut().pq, m_axis), stalls.lists)),
          harris_settings_(add_frame_settings<HarrisSettings>(
              pixels_,
              [this](const HarrisSettings& s) { apply_harris_settings(dut().harris, s); })),
          dist_(add_frame_settings<uint64_t>(
              link_first_words_, [this] { return link_.handshakes(); },
              [this](const uint64_t& d) { apply_min_dist(dut().pq, d); })),
          probe_(HELIOS_AXIS_SLAVE(dut().pq, s_axis)) {
        const uint64_t mask = (uint64_t{1} << cfg_.dist_bits()) - 1;
        dist_.junk_between([mask](std::mt19937_64& rng) { return rng() & mask; },
                           make_rng(seed, 0x444953));  // "DIS"
        link_.on_beat = [this](const Beat&, uint64_t c) {
            link_cycles_.push_back(c);
        };
        lists_.on_beat = [this](const Beat&, uint64_t c) {
            list_cycles_.push_back(c);
        };
        apply_harris_settings(dut().harris, HarrisSettings{});
        dut().harris.err_clear_i = 0;
        dut().pq.err_clear_i = 0;
        apply_min_dist(dut().pq, 0);
        add_agent(probe_);
        start();
    }

    // A frame through both cores: Harris with these settings (threshold 0), the PQ with D.
    // Returns the golden Harris result.
    golden::HarrisFrame push_frame(const cv::Mat& gray8, bool nms, uint64_t min_dist) {
        const HarrisSettings s{gray8.cols, gray8.rows, 0, nms};
        golden::HarrisFrame g = golden::harris(gray8, s.golden());
        pixels_.push_frame(std::vector<uint64_t>(gray8.begin<uint8_t>(), gray8.end<uint8_t>()),
                           gray8.cols, gray8.rows);
        harris_settings_.add(s);
        expect_harris_strength(strength_.scoreboard(), g);
        expect_harris_features(link_.scoreboard(), g);
        // The link's words are the golden Harris stream; its frames start where pq_core's
        // framing says (after each marker), and the PQ's lists follow from them.
        const size_t before = link_words_.size();
        for (size_t i = 0; i < g.features.size(); ++i)
            link_words_.push_back({g.features[i], false, i == 0});
        link_words_.push_back({g.eof_marker(), true, g.features.empty()});
        link_first_words_.push_back(before);
        dist_.add(min_dist);
        dists_.push_back(min_dist);
        candidates_ += g.features.size();
        return g;
    }

    // The PQ's list stream from the golden models; call once, after the last push_frame().
    const golden::PqStreamResult& expect_lists() {
        result_ = golden::pq_stream(
            link_words_, [this](size_t k) { return dists_.at(k); }, cfg_);
        for (const golden::PqWord& w : result_.out) lists_.expect({w.data, w.last, w.user});
        return result_;
    }

    // The PQ's consumer stops for the cycles [from, to).
    void hold_lists(uint64_t from, uint64_t to) { lists_.sink().hold_between(from, to); }

    size_t candidates() const { return candidates_; }
    const AxisSource<CData>& pixels() const { return pixels_.source(); }
    const AxisMonitor<CData>& pixel_monitor() const { return pixels_.monitor(); }
    const AxisMonitor<IData>& link_monitor() const { return link_.monitor(); }
    const AxisSink<IData>& lists() const { return lists_.sink(); }
    // Handshake cycles of the link's markers and of the lists' first words.
    std::vector<uint64_t> link_marker_cycles() const {
        std::vector<uint64_t> m;
        for (size_t i = 0, w = 0; i < link_cycles_.size() && w < link_words_.size(); ++i, ++w)
            if (link_words_[w].last) m.push_back(link_cycles_[i]);
        return m;
    }

    // docs/pq.md section 7 against pq_core's s_axis_tready, edge by edge (empty: they agree),
    // the low edges, and the stalls the statement predicts on the link.
    std::string ready_mismatch() const {
        return pq_ready_mismatch(predicted_ready_low(), probe_.low());
    }
    const std::vector<uint64_t>& ready_low() const { return probe_.low(); }
    uint64_t predicted_link_stalls() const { return probe_.stalls_at(predicted_ready_low()); }

private:
    static ChainStalls same_stalls(StallConfig s) {
        StallConfig strength = s;
        strength.seed ^= 0x9e3779b97f4a7c15ull;
        return {s, strength, s};
    }

    std::vector<uint64_t> predicted_ready_low() const {
        PqPortHistory h;
        h.in.assign(link_words_.begin(),
                    link_words_.begin() +
                        static_cast<long>(std::min(link_words_.size(), link_cycles_.size())));
        h.in_cycles = link_cycles_;
        h.out_cycles = list_cycles_;
        for (const auto& l : result_.lists) h.list_sizes.push_back(l.size());
        h.first_edge = probe_.first_edge();
        h.last_edge = probe_.last_edge();
        return pq_predict_ready_low(h, pq_out_fifo_words(cfg_.n));
    }

    const golden::PqConfig cfg_{};            // Vpq_core: N = 20 on the Harris word
    std::vector<uint64_t> link_first_words_;  // before dist_, which refers to it
    Input<CData>& pixels_;
    Output<SData>& strength_;
    Tap<IData>& link_;
    Output<IData>& lists_;
    FrameSettings<HarrisSettings>& harris_settings_;
    FrameSettings<uint64_t>& dist_;
    PqReadyProbe<IData> probe_;
    std::vector<golden::PqWord> link_words_;
    std::vector<uint64_t> dists_;
    std::vector<uint64_t> link_cycles_;
    std::vector<uint64_t> list_cycles_;
    golden::PqStreamResult result_;
    size_t candidates_ = 0;
};

}  // namespace helios::tb
