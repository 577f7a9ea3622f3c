// SPDX-License-Identifier: Apache-2.0
// Sequences with known motion through the golden Harris model and both golden queues (see
// sequence_eval.hpp).
#include "helios/experiments/pq_sequence_eval.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "helios/experiments/synthetic_sequence.hpp"
#include "helios/golden/harris.hpp"
#include "helios/golden/pq.hpp"
#include "helios/golden/pq_divergence.hpp"
#include "helios/sw/pq/correlate.hpp"

namespace helios::experiments {
namespace {

using sw::Point2;
using sw::pq::correlate;
using sw::pq::Feature;
using sw::pq::is_correct;
using sw::pq::Match;
using sw::pq::score;

namespace hg = helios::golden;

Feature to_sw(const helios::formats::Feature& f) {
    return {f.strength, f.x, f.y};
}

std::vector<Feature> to_sw(const std::vector<helios::formats::Feature>& l) {
    std::vector<Feature> out;
    out.reserve(l.size());
    for (const auto& f : l) out.push_back(to_sw(f));
    return out;
}

// Half the steps one way, half back, so the cumulative motion stays bounded.
std::vector<Similarity> there_and_back(Point2 c, std::size_t steps, double theta, double scale,
                                       double dx, double dy) {
    std::vector<Similarity> s;
    for (std::size_t k = 0; k < steps; ++k) {
        const double sign = k < steps / 2 ? 1.0 : -1.0;
        s.push_back(
            Similarity::about(c, sign * theta, std::pow(scale, sign), sign * dx, sign * dy));
    }
    return s;
}

cv::Mat render(const SyntheticSequence& seq, std::size_t k, const EvalSettings& s) {
    const cv::Mat full = seq.frame(k);
    const cv::Rect roi(s.margin, s.margin, full.cols - 2 * s.margin, full.rows - 2 * s.margin);
    cv::Mat f = full(roi).clone();
    if (s.noise_sigma > 0) {
        // cv::RNG is a fully specified generator: the same noise on every machine.
        cv::RNG rng(s.seed * 1000003u + k);
        cv::Mat n(f.size(), CV_32F);
        rng.fill(n, cv::RNG::NORMAL, 0.0, s.noise_sigma);
        cv::Mat g;
        f.convertTo(g, CV_32F);
        g += n;
        g.convertTo(f, CV_8U);  // rounds and saturates
    }
    return f;
}

}  // namespace

SequenceResult& SequenceResult::operator+=(const SequenceResult& o) {
    frames += o.frames;
    hw += o.hw;
    ideal += o.ideal;
    hw_swaps += o.hw_swaps;
    hw_swaps_similar += o.hw_swaps_similar;
    lists_differing += o.lists_differing;
    ideal_entries += o.ideal_entries;
    ideal_missing += o.ideal_missing;
    return *this;
}

std::vector<MotionSpec> standard_motions(cv::Size size, std::size_t steps, uint64_t seed) {
    const Point2 c{size.width / 2.0, size.height / 2.0};
    const double deg = std::numbers::pi / 180.0;
    std::vector<MotionSpec> m;
    m.push_back({"shift", std::vector<Similarity>(steps, Similarity{0.0, 1.0, 1.7, -0.9})});
    {
        std::mt19937_64 rng(seed);
        std::vector<Similarity> s;
        for (std::size_t k = 0; k < steps; ++k) {
            // Uniform in [-2.5, 2.5] in 1/64 px, pulled back towards the start so it cannot drift
            // out.
            const double dx = (static_cast<double>(rng() % 321) - 160.0) / 64.0;
            const double dy = (static_cast<double>(rng() % 321) - 160.0) / 64.0;
            s.push_back(Similarity{0.0, 1.0, dx, dy});
        }
        Point2 at{0, 0};
        for (auto& st : s) {
            if (std::abs(at.x + st.tx) > 40) st.tx = -st.tx;
            if (std::abs(at.y + st.ty) > 40) st.ty = -st.ty;
            at = {at.x + st.tx, at.y + st.ty};
        }
        m.push_back({"hover", s});
    }
    m.push_back({"rotate", there_and_back(c, steps, 0.75 * deg, 1.0, 0, 0)});
    m.push_back({"zoom", there_and_back(c, steps, 0.0, 1.01, 0, 0)});
    m.push_back({"mixed", there_and_back(c, steps, 0.4 * deg, 1.005, 1.2, 0.8)});
    return m;
}

SequenceResult evaluate_sequence(const cv::Mat& base, const MotionSpec& motion,
                                 const EvalSettings& s) {
    if (base.type() != CV_8UC1) throw std::invalid_argument("evaluate_sequence: need CV_8UC1");
    const SyntheticSequence seq(base, motion.steps, cv::INTER_LINEAR, cv::Scalar::all(0));
    const hg::PqConfig cfg{s.n, 13, 10, 9};
    // Frame coordinates are the base's minus the margin.
    const Similarity to_full{0.0, 1.0, static_cast<double>(s.margin),
                             static_cast<double>(s.margin)};
    const Similarity to_frame = to_full.inverse();

    SequenceResult r;
    std::vector<Feature> prev_hw, prev_ideal;
    std::vector<helios::formats::Feature> prev_cand;
    for (std::size_t k = 0; k < seq.size(); ++k) {
        const cv::Mat f = render(seq, k, s);
        const hg::HarrisFrame h = hg::harris(f, {f.cols, f.rows, 0, s.nms});
        std::vector<helios::formats::Feature> cand;
        cand.reserve(h.features.size());
        for (uint32_t w : h.features) cand.push_back(cfg.layout().unpack(w));
        const auto hw = hg::pq_hardware(cand, s.min_dist, cfg);
        const auto ideal = hg::pq_ideal(cand, s.min_dist, cfg);
        const hg::PqDivergence d = hg::pq_compare(hw, ideal);
        ++r.frames;
        if (!d.identical()) ++r.lists_differing;
        r.ideal_entries += ideal.size();
        r.ideal_missing += d.only_ideal;

        const std::vector<Feature> cur_hw = to_sw(hw), cur_ideal = to_sw(ideal);
        if (k > 0) {
            const Similarity step = to_frame.compose(seq.step(k).compose(to_full));
            const uint32_t dmin = static_cast<uint32_t>(s.min_dist);
            const auto m_hw = correlate(prev_hw, cur_hw, dmin);
            r.hw += score(prev_hw, cur_hw, m_hw, step, s.tolerance);
            r.ideal += score(prev_ideal, cur_ideal, correlate(prev_ideal, cur_ideal, dmin), step,
                             s.tolerance);
            // Where did each wrong partner come from? Its true origin in the earlier frame.
            const Similarity back = step.inverse();
            for (const Match& m : m_hw) {
                const Feature& a = prev_hw[m.prev];
                const Feature& b = cur_hw[m.cur];
                if (is_correct(a, b, step, s.tolerance)) continue;
                const Point2 o = back.apply({static_cast<double>(b.x), static_cast<double>(b.y)});
                const helios::formats::Feature* best = nullptr;
                double best_d = s.tolerance;
                for (const auto& c : prev_cand) {
                    const double dd =
                        distance(o, {static_cast<double>(c.x), static_cast<double>(c.y)});
                    if (dd <= best_d) {
                        best = &c;
                        best_d = dd;
                    }
                }
                if (best == nullptr || manhattan(a, to_sw(*best)) >= dmin || to_sw(*best) == a)
                    continue;
                ++r.hw_swaps;
                const uint32_t ds = a.strength > best->strength ? a.strength - best->strength
                                                                : best->strength - a.strength;
                if (ds <= std::max<uint32_t>(1, a.strength / 4)) ++r.hw_swaps_similar;
            }
        }
        prev_hw = cur_hw;
        prev_ideal = cur_ideal;
        prev_cand = std::move(cand);
    }
    return r;
}

}  // namespace helios::experiments
