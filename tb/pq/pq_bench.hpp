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
#include "helios/tb/agent.hpp"
#include "helios/tb/axis_monitor.hpp"
#include "helios/tb/axis_sink.hpp"
#include "helios/tb/axis_source.hpp"
#include "helios/tb/cycles.hpp"
#include "helios/tb/random.hpp"
#include "helios/tb/scoreboard.hpp"
#include "helios/tb/sim.hpp"
#include "helios/tb/stall.hpp"

namespace helios::tb {

// Cycle figures that follow from docs/pq.md section 7, asserted by the tests.
struct PqTiming {
    // Marker's input handshake to the handshake of the list's first word (input register,
    // readout buffer, output register), with the readout buffer free and the sink ready.
    static constexpr uint64_t kMarkerToFirstOut = 3;
    // Input words (candidates and marker) a frame needs after the previous marker so that its
    // own marker is taken without a stall, when the previous list had k entries.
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

// Presents min_dist_i: the frame's D while the next word to be taken is a frame's first word
// (where the core samples it, docs/pq.md section 2), and random junk on every other cycle, so
// a core that samples at any other moment fails its scoreboard.
template <class Model, class T>
class PqSettingsAgent : public Agent {
public:
    PqSettingsAgent(Model& dut, const AxisSource<T>& src, unsigned dist_bits, uint64_t seed)
        : dut_(dut),
          src_(src),
          mask_((uint64_t{1} << dist_bits) - 1),
          rng_(make_rng(seed, kStream)) {}

    // dist_of_word[i] is the D of word i's frame when word i is a first word, else -1.
    void set(std::vector<int64_t> dist_of_word) { dist_of_word_ = std::move(dist_of_word); }
    void sample(uint64_t) override {}
    void drive(uint64_t) override {
        const size_t k = src_.sent();
        const bool first = k < dist_of_word_.size() && dist_of_word_[k] >= 0;
        const uint64_t v = first ? static_cast<uint64_t>(dist_of_word_[k]) : (rng_() & mask_);
        dut_.min_dist_i = static_cast<std::remove_reference_t<decltype(dut_.min_dist_i)>>(v);
    }

private:
    static constexpr uint64_t kStream = 0x444953;  // "DIS"
    Model& dut_;
    const AxisSource<T>& src_;
    uint64_t mask_;
    std::mt19937_64 rng_;
    std::vector<int64_t> dist_of_word_;
};

// T is the Verilator type of the tdata ports (IData for the 32-bit Harris word, SData for 16).
template <class Model, class T>
class PqBench {
public:
    PqBench(golden::PqConfig cfg, StallConfig stall = {}, uint64_t x_seed = 1)
        : cfg_(cfg),
          sim_(x_seed),
          src_(HELIOS_AXIS_SLAVE(sim_.dut(), s_axis), stall),
          sink_(HELIOS_AXIS_MASTER(sim_.dut(), m_axis), stall),
          in_mon_(HELIOS_AXIS_SLAVE(sim_.dut(), s_axis), "pq.s_axis"),
          out_mon_(HELIOS_AXIS_MASTER(sim_.dut(), m_axis), "pq.m_axis"),
          settings_(sim_.dut(), src_, static_cast<unsigned>(cfg.dist_bits()), stall.seed),
          sb_("pq.list") {
        cfg_.validate();
        if (static_cast<unsigned>(cfg_.word_bits()) > 8 * sizeof(T))
            throw std::invalid_argument("PqBench: the word does not fit the port type");
        sim_.dut().err_clear_i = 0;
        sim_.dut().min_dist_i = 0;
        sink_.on_beat = sb_.checker();
        sim_.add(src_);
        sim_.add(sink_);
        sim_.add(in_mon_);
        sim_.add(out_mon_);
        sim_.add(settings_);
        sim_.reset();
    }

    Sim<Model>& sim() { return sim_; }
    Model& dut() { return sim_.dut(); }
    AxisSource<T>& source() { return src_; }
    AxisSink<T>& sink() { return sink_; }
    const AxisMonitor<T>& input_monitor() const { return in_mon_; }
    const AxisMonitor<T>& output_monitor() const { return out_mon_; }
    Scoreboard& scoreboard() { return sb_; }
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
        for (const golden::PqWord& w : words) src_.push(Beat{w.data, w.last, w.user});
    }

    // The golden model's verdict on everything pushed; builds the scoreboard the first time.
    const golden::PqStreamResult& expected() {
        if (!expected_) {
            const std::vector<bool> first = golden::pq_first_words(words_);
            std::vector<int64_t> dist_of_word(words_.size(), -1);
            size_t frame = 0;
            for (size_t i = 0; i < words_.size(); ++i) {
                if (!first[i]) continue;
                if (frame >= dists_.size())
                    throw std::logic_error("PqBench: more frames than distances were given");
                dist_of_word[i] = static_cast<int64_t>(dists_[frame++]);
            }
            settings_.set(std::move(dist_of_word));
            settings_.drive(sim_.cycle());  // the coming edge may already take the first word
            result_ = golden::pq_stream(
                words_, [this](size_t k) { return dists_.at(k); }, cfg_);
            for (const golden::PqWord& w : result_.out) {
                const formats::Feature f = cfg_.layout().unpack(w.data);
                sb_.expect({w.data, w.last, w.user, w.last ? -1 : static_cast<int>(f.x),
                            w.last ? -1 : static_cast<int>(f.y)});
            }
            expected_ = true;
        }
        return result_;
    }

    // Clocks until every word is sent and every predicted word has come out (or a mismatch).
    // False on a hang.
    bool run(uint64_t max_cycles) {
        expected();
        return sim_.run_until([this] { return !sb_.ok() || (src_.idle() && sb_.done()); },
                              max_cycles);
    }

    // Then a few more clocks: nothing further may come out.
    bool quiet_after(unsigned cycles) {
        const uint64_t before = sink_.received();
        for (unsigned i = 0; i < cycles; ++i) sim_.tick();
        return sink_.received() == before;
    }

    bool passed() const { return sb_.passed() && in_mon_.ok() && out_mon_.ok(); }
    std::string summary() const {
        return sb_.summary() + (in_mon_.ok() ? "" : "; " + in_mon_.error()) +
               (out_mon_.ok() ? "" : "; " + out_mon_.error());
    }

private:
    golden::PqConfig cfg_;
    Sim<Model> sim_;
    AxisSource<T> src_;
    AxisSink<T> sink_;
    AxisMonitor<T> in_mon_;
    AxisMonitor<T> out_mon_;
    PqSettingsAgent<Model, T> settings_;
    Scoreboard sb_;
    std::vector<golden::PqWord> words_;
    std::vector<uint64_t> dists_;
    golden::PqStreamResult result_;
    bool expected_ = false;
};

}  // namespace helios::tb
