// SPDX-License-Identifier: Apache-2.0
// Golden model of pq_core's streams, from docs/pq.md sections 1, 2 and 5 (see pq_stream.hpp).
#include "helios/golden/pq_stream.hpp"

namespace helios::golden {

std::vector<bool> pq_first_words(const std::vector<PqWord>& in) {
    std::vector<bool> first(in.size(), false);
    for (size_t i = 0; i < in.size(); ++i) {
        // After reset, after a marker, or a tuser (which in mid-frame ends the frame before it).
        first[i] = i == 0 || in[i - 1].last || in[i].user;
    }
    return first;
}

PqStreamResult pq_stream(const std::vector<PqWord>& in,
                         const std::function<uint64_t(size_t)>& min_dist_of_frame,
                         const PqConfig& cfg) {
    cfg.validate();
    PqStreamResult r;
    const std::vector<bool> first = pq_first_words(in);

    std::vector<formats::Feature> candidates;
    uint64_t min_dist = 0;
    size_t frame = 0;
    size_t words = 0;  // words of the current frame so far

    auto end_frame = [&] {
        std::vector<formats::Feature> list = pq_hardware(candidates, min_dist, cfg);
        for (size_t i = 0; i < list.size(); ++i) {
            r.out.push_back({cfg.layout().pack(list[i]), false, i == 0});
        }
        r.out.push_back({cfg.layout().marker(list.size()), true, list.empty()});
        r.lists.push_back(std::move(list));
        r.candidates.push_back(std::move(candidates));
        candidates.clear();
        words = 0;
    };

    for (size_t i = 0; i < in.size(); ++i) {
        const PqWord& w = in[i];
        if (first[i]) {
            if (words > 0) {  // a tuser in mid-frame: the frame ends before this word
                r.errors |= kPqErrCut;
                end_frame();
            }
            if (!w.user) r.errors |= kPqErrNoUser;
            min_dist = min_dist_of_frame(frame++);
        }
        ++words;
        if (w.last) {
            end_frame();
            continue;
        }
        const formats::Feature f = cfg.layout().unpack(w.data);
        if (f.strength == 0) {
            r.errors |= kPqErrZeroStrength;
        } else {
            candidates.push_back(f);
        }
    }
    r.open_words = words;
    return r;
}

}  // namespace helios::golden
