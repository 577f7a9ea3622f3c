// SPDX-License-Identifier: Apache-2.0
// Test bench around a verilated pq_core: replays word streams, predicts the output with the golden
// stream model, checks it.
#pragma once

#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "helios/golden/pq.hpp"
#include "helios/golden/pq_stream.hpp"
#include "helios/tb/bench.hpp"
#include "helios/tb/random.hpp"
#include "pq_ready_model.hpp"

namespace helios::tb {

// Cycle figures that follow from docs/pq.md section 7, asserted by the tests.
struct PqTiming {
    // Marker's input handshake to the handshake of the list's first word (input register,
    // readout buffer, output register), with the readout buffer free and the sink ready.
    static constexpr uint64_t kMarkerToFirstOut = 3;
    // Section 7's formula: input words (candidates and marker) a frame needs after the previous
    // marker so that its own marker is taken without a stall, when the previous list had k
    // entries and the sink is ready (the readout hands k + 1 words on, one per clock).
    static constexpr uint64_t min_frame_words(uint64_t k) { return k + 2; }
};

// Builds the words of one well-formed frame: tuser on the first word, then the marker (with
// tuser when the frame is empty). The marker's data is the Harris count, which the core ignores.
inline std::vector<golden::PqWord> pq_frame_words(const std::vector<formats::Feature>& feats,
                                                  const golden::PqConfig& cfg) {
    std::vector<golden::PqWord> w;
    for (size_t i = 0; i < feats.size(); ++i)
        w.push_back({cfg.layout().pack(feats[i]), false, i == 0});
    w.push_back({feats.size() & ((uint64_t{1} << cfg.count_bits()) - 1), true, feats.empty()});
    return w;
}

// The D of each frame on min_dist_i: written at a frame's first word (where the core samples
// it, docs/pq.md section 2), random junk on every other cycle, so a core that samples at any
// other moment fails its scoreboard.
template <class Ports>
void apply_min_dist(Ports& p, uint64_t d) {
    p.min_dist_i = static_cast<std::remove_reference_t<decltype(p.min_dist_i)>>(d);
}

// T is the Verilator type of the tdata ports (IData for the 32-bit Harris word, SData for 16).
template <class Model, class T>
class PqBench : public Bench<Model> {
public:
    PqBench(golden::PqConfig cfg, StallConfig stall = {}, uint64_t x_seed = 1)
        : Bench<Model>(x_seed),
          cfg_(validated(cfg)),
          in_(this->add_input("pq.s_axis", HELIOS_AXIS_SLAVE(this->dut(), s_axis), stall)),
          out_(this->add_output("pq.m_axis", HELIOS_AXIS_MASTER(this->dut(), m_axis), stall,
                                /*keep=*/true)),
          dist_(this->template add_frame_settings<uint64_t>(
              first_words_, [this] { return in_.source().sent(); },
              [this](const uint64_t& d) { apply_min_dist(this->dut(), d); })),
          probe_(HELIOS_AXIS_SLAVE(this->dut(), s_axis)) {
        const uint64_t mask = (uint64_t{1} << cfg_.dist_bits()) - 1;
        dist_.junk_between([mask](std::mt19937_64& rng) { return rng() & mask; },
                           make_rng(stall.seed, 0x444953));  // "DIS"
        in_.on_beat = [this](const Beat&, uint64_t c) {
            in_cycles_.push_back(c);
        };
        out_.on_beat = [this](const Beat&, uint64_t c) {
            out_cycles_.push_back(c);
        };
        this->dut().err_clear_i = 0;
        apply_min_dist(this->dut(), 0);
        this->add_agent(probe_);
        this->start();
    }

    AxisSource<T>& source() { return in_.source(); }
    AxisSink<T>& sink() { return out_.sink(); }
    const AxisMonitor<T>& input_monitor() const { return in_.monitor(); }
    const AxisMonitor<T>& output_monitor() const { return out_.monitor(); }
    Scoreboard& scoreboard() { return out_.scoreboard(); }
    const golden::PqConfig& config() const { return cfg_; }

    // A well-formed frame with its minimum distance.
    void push_frame(const std::vector<formats::Feature>& feats, uint64_t min_dist) {
        push_words(pq_frame_words(feats, cfg_), {min_dist});
    }
    // Raw words; `dists` holds the D of each frame that starts in them (docs/pq.md section 2).
    void push_words(const std::vector<golden::PqWord>& words, const std::vector<uint64_t>& dists) {
        if (expected_) throw std::logic_error("PqBench: push after the expectation was built");
        words_.insert(words_.end(), words.begin(), words.end());
        dists_.insert(dists_.end(), dists.begin(), dists.end());
        for (const golden::PqWord& w : words) in_.push(Beat{w.data, w.last, w.user});
    }

    // The golden model's verdict on everything pushed; builds the scoreboard the first time.
    const golden::PqStreamResult& expected() {
        if (!expected_) {
            const std::vector<bool> first = golden::pq_first_words(words_);
            size_t frame = 0;
            for (size_t i = 0; i < words_.size(); ++i) {
                if (!first[i]) continue;
                if (frame >= dists_.size())
                    throw std::logic_error("PqBench: more frames than distances were given");
                first_words_.push_back(i);
                dist_.add(dists_[frame++]);
            }
            dist_.drive(this->sim().cycle());  // the coming edge may already take the first word
            result_ = golden::pq_stream(
                words_, [this](size_t k) { return dists_.at(k); }, cfg_);
            for (const golden::PqWord& w : result_.out) {
                const formats::Feature f = cfg_.layout().unpack(w.data);
                out_.expect({w.data, w.last, w.user, w.last ? -1 : static_cast<int>(f.x),
                             w.last ? -1 : static_cast<int>(f.y)});
            }
            expected_ = true;
        }
        return result_;
    }

    bool run(uint64_t max_cycles) {
        expected();
        return Bench<Model>::run(max_cycles);
    }

    // Then a few more clocks: nothing further may come out.
    bool quiet_after(unsigned cycles) {
        const uint64_t before = out_.sink().received();
        for (unsigned i = 0; i < cycles; ++i) this->sim().tick();
        return out_.sink().received() == before;
    }

    // docs/pq.md section 7 against the RTL: the edges at which the statement says s_axis_tready
    // is low, and the edges at which it was.
    std::vector<uint64_t> predicted_ready_low() {
        PqPortHistory h;
        h.in = words_;
        h.in.resize(in_cycles_.size());
        h.in_cycles = in_cycles_;
        h.out_cycles = out_cycles_;
        for (const auto& l : expected().lists) h.list_sizes.push_back(l.size());
        h.first_edge = probe_.first_edge();
        h.last_edge = probe_.last_edge();
        return pq_predict_ready_low(h, pq_out_fifo_words(cfg_.n));
    }
    const std::vector<uint64_t>& observed_ready_low() const { return probe_.low(); }
    // The stalls the statement predicts: its low edges at which the source presented a word.
    uint64_t ready_stalls() { return probe_.stalls_at(predicted_ready_low()); }
    std::string ready_mismatch() {
        return pq_ready_mismatch(predicted_ready_low(), observed_ready_low());
    }

private:
    static golden::PqConfig validated(golden::PqConfig cfg) {
        cfg.validate();
        if (static_cast<unsigned>(cfg.word_bits()) > 8 * sizeof(T))
            throw std::invalid_argument("PqBench: the word does not fit the port type");
        return cfg;
    }

    golden::PqConfig cfg_;
    std::vector<uint64_t> first_words_;  // before dist_, which refers to it
    Input<T>& in_;
    Output<T>& out_;
    FrameSettings<uint64_t>& dist_;
    PqReadyProbe<T> probe_;
    std::vector<uint64_t> in_cycles_;
    std::vector<uint64_t> out_cycles_;
    std::vector<golden::PqWord> words_;
    std::vector<uint64_t> dists_;
    golden::PqStreamResult result_;
    bool expected_ = false;
};

}  // namespace helios::tb
