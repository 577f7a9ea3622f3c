// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: splitting pq_core's output words into lists (docs/pq.md section 5).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "helios/sw/pq/list.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<uint32_t> words(size / 4);
    if (!words.empty()) std::memcpy(words.data(), data, words.size() * 4);
    try {
        const auto lists = helios::sw::pq::decode_lists(words);
        size_t entries = 0;
        for (const auto& l : lists) entries += l.size() + 1;  // and its marker
        if (entries > words.size()) std::abort();
    } catch (const std::runtime_error&) {
        // A marker whose count disagrees with its list: the documented rejection.
    }
    return 0;
}
