// SPDX-License-Identifier: Apache-2.0
// Decoding pq_core's output words (see list.hpp).
#include "helios/sw/pq/list.hpp"

#include <stdexcept>
#include <string>

namespace helios::sw::pq {

std::vector<std::vector<Feature>> decode_lists(const std::vector<uint32_t>& words,
                                               const formats::pq::Layout& layout) {
    std::vector<std::vector<Feature>> lists;
    std::vector<Feature> cur;
    for (uint32_t w : words) {
        if (!layout.is_marker(w)) {
            cur.push_back(layout.unpack(w));
            continue;
        }
        const uint64_t count = layout.count().get(w);
        if (count != cur.size()) {
            throw std::runtime_error("helios::sw::pq::decode_lists: marker says " +
                                     std::to_string(count) + " entries, the list has " +
                                     std::to_string(cur.size()));
        }
        lists.push_back(std::move(cur));
        cur.clear();
    }
    return lists;
}

}  // namespace helios::sw::pq
