// SPDX-License-Identifier: Apache-2.0
// The system's SRAM map (32-bit words): the template matcher's image ring and the result banks
// software reads.
#pragma once

#include <array>
#include <cstdint>

#include "helios/formats/tm.hpp"

namespace helios::formats::sram {

// 1 Mi words of 32 bits (the Helios board's 4 MiB). An image slot is {slot, y[8:0], x[9:2]}
// (docs/tm.md section 4), 128 Ki words; the system's ring has four slots, so the upper half
// holds what the top writes for software: the template matcher's pair lists, in two banks used
// alternately (frame f's list in bank f mod 2), so software can read one while the next fills.
inline constexpr unsigned kAddrBits = 20;
inline constexpr unsigned kRingSlotsLog2 = 2;
inline constexpr uint32_t kSlotWords = 1u << 17;
inline constexpr uint32_t kRowWords = 1u << 8;  // x[9:2]: the words of one image row in a slot
inline constexpr uint32_t kPairBank0 = 0x80000;
inline constexpr uint32_t kPairBankWords = 0x10000;
inline constexpr uint32_t kPairBanks = 2;

// The color mask (CONTROL.MASK_EN): each pixel's labels from the color thresholds, bit c for
// color c, one byte a pixel in the image ring's layout (word {y[8:0], x[9:2]}, pixel x in byte
// x mod 4), so a mask and the gray image of one frame share their word offsets. Masks alternate
// between two banks like the pair lists; MASK_ADDR gives the last complete one.
inline constexpr uint32_t kMaskBank0 = 0xA0000;
inline constexpr uint32_t kMaskBankWords = kSlotWords;
inline constexpr uint32_t kMaskBanks = 2;
inline constexpr unsigned kMaskPixelsPerWord = 4;

constexpr uint32_t mask_bank_base(uint32_t bank) {
    return kMaskBank0 + bank * kMaskBankWords;
}
// The word of pixel (x, y) in a mask bank, and the pixel's byte within it.
constexpr uint32_t mask_word(uint32_t x, uint32_t y) {
    return y * kRowWords + x / kMaskPixelsPerWord;
}
constexpr unsigned mask_byte_lsb(uint32_t x) {
    return 8 * (x % kMaskPixelsPerWord);
}

// A pair in SRAM: its three 64-bit beats, low word first.
inline constexpr uint32_t kPairWords = 2 * tm::kBeatsPerPair;
inline constexpr uint32_t kPairsPerBank = kPairBankWords / kPairWords;  // 10,922

constexpr uint32_t pair_bank_base(uint32_t bank) {
    return kPairBank0 + bank * kPairBankWords;
}

constexpr std::array<uint32_t, kPairWords> pack_pair(const tm::Pair& p) {
    const auto b = tm::pack(p);
    return {static_cast<uint32_t>(b[0]), static_cast<uint32_t>(b[0] >> 32),
            static_cast<uint32_t>(b[1]), static_cast<uint32_t>(b[1] >> 32),
            static_cast<uint32_t>(b[2]), static_cast<uint32_t>(b[2] >> 32)};
}
constexpr tm::Pair unpack_pair(const std::array<uint32_t, kPairWords>& w) {
    return tm::unpack({uint64_t{w[0]} | (uint64_t{w[1]} << 32),
                       uint64_t{w[2]} | (uint64_t{w[3]} << 32),
                       uint64_t{w[4]} | (uint64_t{w[5]} << 32)});
}

static_assert(kPairBank0 + kPairBanks * kPairBankWords <= kMaskBank0,
              "the mask banks start above the pair banks");
static_assert(kMaskBank0 + kMaskBanks * kMaskBankWords <= (1u << kAddrBits),
              "the mask banks fit the SRAM");
static_assert((1u << kRingSlotsLog2) * kSlotWords <= kPairBank0,
              "the image ring ends below the pair banks");

}  // namespace helios::formats::sram
