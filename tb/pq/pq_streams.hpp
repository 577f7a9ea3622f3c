// SPDX-License-Identifier: Apache-2.0
// Synthetic candidate lists for the pq_core tests: the edge cases of docs/pq.md and seeded random
// frames.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "helios/golden/pq.hpp"

namespace helios::tb {

// One frame's candidates (stream order) and its minimum distance, with a name for messages.
struct PqCase {
    std::string name;
    std::vector<formats::Feature> feats;
    uint64_t min_dist;
};

namespace pq_detail {
inline uint32_t mask(int bits) {
    return static_cast<uint32_t>((uint64_t{1} << bits) - 1);
}
}  // namespace pq_detail

// `count` features with strengths 1..smax, inside the w x h box at (x0, y0), clipped to the
// field widths; small boxes and small smax make suppression and ties frequent.
inline std::vector<formats::Feature> pq_random_feats(std::mt19937_64& rng,
                                                     const golden::PqConfig& cfg, size_t count,
                                                     uint32_t smax, uint32_t x0, uint32_t y0,
                                                     uint32_t w, uint32_t h) {
    using pq_detail::mask;
    std::vector<formats::Feature> f;
    const uint32_t sm = std::min(smax, mask(cfg.s_bits));
    for (size_t i = 0; i < count; ++i) {
        f.push_back({1 + static_cast<uint32_t>(rng() % sm),
                     std::min(mask(cfg.x_bits), x0 + static_cast<uint32_t>(rng() % w)),
                     std::min(mask(cfg.y_bits), y0 + static_cast<uint32_t>(rng() % h))});
    }
    return f;
}

// The cases the issue lists, scaled to the configuration's N and field widths. Frames follow
// each other back to back, so the short ones start while the previous list is read out.
inline std::vector<PqCase> pq_edge_cases(const golden::PqConfig& cfg, uint64_t seed) {
    using pq_detail::mask;
    std::mt19937_64 rng(seed);
    const uint32_t xm = mask(cfg.x_bits), ym = mask(cfg.y_bits), sm = mask(cfg.s_bits);
    const size_t n = static_cast<size_t>(cfg.n);
    std::vector<PqCase> c;

    // Ties: one strength everywhere on a dense grid, then a few stronger ones among them.
    {
        std::vector<formats::Feature> f;
        for (uint32_t y = 0; y < 10; ++y)
            for (uint32_t x = 0; x < 10; ++x)
                f.push_back({std::min(3u, sm), std::min(xm, 2 * x), std::min(ym, 2 * y)});
        for (int i = 0; i < 5; ++i)
            f.push_back({std::min(4u, sm), std::min(xm, 3u + 4u * i), std::min(ym, 7u)});
        c.push_back({"ties on a grid", f, 5});
        c.push_back({"ties, D = 0", f, 0});
    }
    // Equal coordinates, weaker, equal and stronger, with and without suppression.
    {
        const uint32_t x = std::min(xm, 10u), y = std::min(ym, 10u);
        const std::vector<formats::Feature> f = {
            {std::min(5u, sm), x, y}, {std::min(5u, sm), x, y}, {std::min(7u, sm), x, y},
            {std::min(6u, sm), x, y}, {std::min(7u, sm), x, y}, {std::min(2u, sm), x, y}};
        c.push_back({"equal coordinates, D = 1", f, 1});
        c.push_back({"equal coordinates, D = 0", f, 0});
        c.push_back({"equal coordinates, D = 3", f, 3});
    }
    // D = 0 (plain top-N sort) and the maximum distance (every pair near).
    c.push_back({"D = 0, many", pq_random_feats(rng, cfg, 200, 12, 0, 0, xm + 1, ym + 1), 0});
    c.push_back({"maximum distance", pq_random_feats(rng, cfg, 100, 6, 0, 0, xm + 1, ym + 1),
                 cfg.max_dist()});
    c.push_back({"maximum distance, corners",
                 {{1, 0, 0},
                  {std::min(2u, sm), xm, ym},
                  {std::min(2u, sm), 0, ym},
                  {sm, xm, 0},
                  {sm, 0, 0}},
                 cfg.max_dist()});
    // The distance boundary: pairs at exactly D (not near) and D - 1 (near).
    {
        const uint32_t d = std::min(6u, (xm + ym) / 2);
        std::vector<formats::Feature> f;
        for (uint32_t k = 0; k < 4; ++k) {
            const uint32_t bx = std::min(xm, 4 * d * k), by = std::min(ym, 1u);
            f.push_back({std::min(2u + k, sm), bx, by});
            f.push_back({std::min(3u + k, sm), std::min(xm, bx + (k & 1 ? d : d - 1)), by});
        }
        c.push_back({"distance boundary", f, d});
    }
    // More than N, fewer than N, exactly N and N + 1 far apart, empty frames.
    c.push_back(
        {"more than N", pq_random_feats(rng, cfg, 40 * n + 7, 30, 0, 0, xm + 1, ym + 1), 8});
    {
        std::vector<formats::Feature> f;
        for (size_t i = 0; i < n + 1; ++i)
            f.push_back({std::min(1u + static_cast<uint32_t>(rng() % 4), sm),
                         static_cast<uint32_t>((i * 7) % (xm + 1)),
                         static_cast<uint32_t>((i * 5) % (ym + 1))});
        c.push_back({"N + 1 far apart", f, 0});
        f.pop_back();
        c.push_back({"exactly N", f, 0});
        f.resize(std::min<size_t>(3, f.size()));
        c.push_back({"fewer than N", f, 2});
    }
    c.push_back({"empty", {}, 5});
    c.push_back({"empty again", {}, 0});
    c.push_back({"empty a third time", {}, cfg.max_dist()});
    // docs/pq.md 3.1: the chained case, and a blocked candidate that still removes.
    {
        const uint32_t y = std::min(ym, 3u);
        c.push_back(
            {"chained case",
             {{std::min(3u, sm), 0, y}, {std::min(5u, sm), 6, y}, {std::min(8u, sm), 12, y}},
             8});
        c.push_back(
            {"blocked candidate removes",
             {{std::min(9u, sm), 0, y}, {std::min(2u, sm), 12, y}, {std::min(5u, sm), 6, y}},
             8});
    }
    // Largest field values.
    c.push_back({"largest fields", {{sm, xm, ym}, {sm, 0, 0}, {1, xm, 0}, {sm, xm, ym}}, 1});
    // A full list, then frames of 1, 2 and 0 candidates, each shorter than the readout.
    c.push_back({"full list before short frames",
                 pq_random_feats(rng, cfg, 5 * n, 40, 0, 0, xm + 1, ym + 1), 4});
    c.push_back({"one candidate during readout", {{1, 1, 1}}, 4});
    c.push_back({"two candidates during readout", {{1, 1, 1}, {std::min(2u, sm), 2, 1}}, 4});
    c.push_back({"empty during readout", {}, 4});
    c.push_back({"full list again", pq_random_feats(rng, cfg, 3 * n, 40, 0, 0, xm + 1, ym + 1), 3});
    // Clusters: suppression and removal freeing room, several rounds.
    for (int k = 0; k < 4; ++k)
        c.push_back(
            {"clustered " + std::to_string(k),
             pq_random_feats(rng, cfg, 150, 8, 0, 0, std::min(xm + 1, 48u), std::min(ym + 1, 32u)),
             static_cast<uint64_t>(2 + 3 * k)});
    return c;
}

}  // namespace helios::tb
