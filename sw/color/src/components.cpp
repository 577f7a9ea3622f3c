// SPDX-License-Identifier: Apache-2.0
// Connected components from streaks: union-find over row-adjacent overlapping streaks
// (docs/color.md 5).
#include "helios/sw/color/components.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <tuple>

namespace helios::sw::color {
namespace {

// Union-find with path halving; the smaller index stays root, so a root is its component's
// first streak in sorted (raster) order.
class DisjointSets {
public:
    explicit DisjointSets(size_t n) : parent_(n) {
        std::iota(parent_.begin(), parent_.end(), size_t{0});
    }
    size_t find(size_t i) {
        while (parent_[i] != i) {
            parent_[i] = parent_[parent_[i]];
            i = parent_[i];
        }
        return i;
    }
    void join(size_t a, size_t b) {
        a = find(a);
        b = find(b);
        if (a == b) return;
        if (b < a) std::swap(a, b);
        parent_[b] = a;
    }

private:
    std::vector<size_t> parent_;
};

}  // namespace

std::vector<Component> connected_components(std::span<const Streak> input,
                                            const ComponentOptions& options) {
    std::vector<Streak> s(input.begin(), input.end());
    for (const Streak& t : s)
        if (t.x_end < t.x_start || t.color < 0 || t.y < 0)
            throw std::invalid_argument(
                "helios::sw::color::connected_components: malformed streak");
    std::sort(s.begin(), s.end(), [](const Streak& a, const Streak& b) {
        return std::tie(a.color, a.y, a.x_start) < std::tie(b.color, b.y, b.x_start);
    });
    // 8-connectivity also joins streaks that only touch diagonally: widen by one pixel.
    const int reach = options.connectivity == Connectivity::Eight ? 1 : 0;

    DisjointSets sets(s.size());
    // Row ranges [begin, end) of one color; the previous row's streaks are swept with a
    // second pointer, since both rows are sorted by x_start and do not overlap within a row.
    size_t prev_begin = 0, prev_end = 0, row_begin = 0;
    while (row_begin < s.size()) {
        size_t row_end = row_begin;
        while (row_end < s.size() && s[row_end].color == s[row_begin].color &&
               s[row_end].y == s[row_begin].y)
            ++row_end;
        const bool adjacent = prev_end > prev_begin && s[prev_begin].color == s[row_begin].color &&
                              s[prev_begin].y + 1 == s[row_begin].y;
        if (adjacent) {
            size_t j = prev_begin;
            for (size_t i = row_begin; i < row_end; ++i) {
                // Skip previous-row streaks that end before this one can reach them; they
                // cannot reach later (further right) streaks of this row either.
                while (j < prev_end && s[j].x_end + reach < s[i].x_start) ++j;
                for (size_t k = j; k < prev_end && s[k].x_start <= s[i].x_end + reach; ++k)
                    sets.join(i, k);
            }
        }
        prev_begin = row_begin;
        prev_end = row_end;
        row_begin = row_end;
    }

    // Statistics per root; roots come in sorted order, which is the result order.
    std::vector<size_t> slot(s.size(), SIZE_MAX);
    std::vector<Component> comps;
    std::vector<std::pair<double, double>> sums;  // sum x, sum y
    for (size_t i = 0; i < s.size(); ++i) {
        const size_t r = sets.find(i);
        if (slot[r] == SIZE_MAX) {
            slot[r] = comps.size();
            Component c;
            c.color = s[i].color;
            c.x_min = s[i].x_start;
            c.x_max = s[i].x_end;
            c.y_min = c.y_max = s[i].y;
            comps.push_back(c);
            sums.emplace_back(0.0, 0.0);
        }
        Component& c = comps[slot[r]];
        const Streak& t = s[i];
        const int64_t len = t.x_end - t.x_start + 1;
        c.x_min = std::min(c.x_min, t.x_start);
        c.x_max = std::max(c.x_max, t.x_end);
        c.y_min = std::min(c.y_min, t.y);
        c.y_max = std::max(c.y_max, t.y);
        c.mass += len;
        ++c.streaks;
        // Sum of x over the run: len * (x_start + x_end) / 2, exact in double for these sizes.
        sums[slot[r]].first += static_cast<double>(len) * (t.x_start + t.x_end) / 2.0;
        sums[slot[r]].second += static_cast<double>(len) * t.y;
    }
    std::vector<Component> out;
    for (size_t i = 0; i < comps.size(); ++i) {
        Component c = comps[i];
        if (c.mass < options.min_mass) continue;
        c.box_x = (c.x_min + c.x_max) / 2.0;
        c.box_y = (c.y_min + c.y_max) / 2.0;
        c.centroid_x = sums[i].first / static_cast<double>(c.mass);
        c.centroid_y = sums[i].second / static_cast<double>(c.mass);
        out.push_back(c);
    }
    return out;
}

}  // namespace helios::sw::color
