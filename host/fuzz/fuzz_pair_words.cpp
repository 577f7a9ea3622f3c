// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: a template-matching pair record as software reads it from SRAM
// (docs/formats.md).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "helios/formats/sram.hpp"

namespace sram = helios::formats::sram;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::array<uint32_t, sram::kPairWords> words{};
    std::memcpy(words.data(), data, std::min(size, sizeof(words)));
    // Every bit pattern decodes; what it decodes to packs into the same words but for the
    // bits no field owns, and decodes again to itself.
    const helios::formats::tm::Pair p = sram::unpack_pair(words);
    const auto again = sram::pack_pair(p);
    if (!(sram::unpack_pair(again) == p)) std::abort();
    for (size_t i = 0; i < words.size(); ++i)
        if ((again[i] & ~words[i]) != 0) std::abort();  // no bit made up
    if (!(sram::pack_pair(sram::unpack_pair(again)) == again)) std::abort();
    return 0;
}
