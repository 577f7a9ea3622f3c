// SPDX-License-Identifier: Apache-2.0
// Words of tm_core: the matched-pair record and its three 64-bit beats, the end-of-frame marker,
// and the PE result bus.
#pragma once

#include <array>
#include <cstdint>

#include "helios/formats/field.hpp"

namespace helios::formats::tm {

// Bits of Pair::nbr_valid, in the order of Pair::ssd_nbr (docs/tm.md section 2).
inline constexpr uint8_t kNbrLeft = 1u << 0;   // SSD at (x2 - 1, y2)
inline constexpr uint8_t kNbrRight = 1u << 1;  // SSD at (x2 + 1, y2)
inline constexpr uint8_t kNbrUp = 1u << 2;     // SSD at (x2, y2 - 1)
inline constexpr uint8_t kNbrDown = 1u << 3;   // SSD at (x2, y2 + 1)
inline constexpr uint8_t kNbrAll = 0x0F;

// Per-feature search prediction (docs/tm.md section 1): the search centre of a feature at (x, y)
// moves by the global offsets plus (a x - b y, b x + a y) / 2^16, the displacement of (x, y) under
// a predicted similarity whose linear part is I + [a -b; b a] / 2^16. a and b are 16-bit two's
// complement (Q0.16, -0.5 .. 0.5 - 2^-16): rotations up to about 28 degrees a frame.
inline constexpr unsigned kPredBits = 16;
inline constexpr unsigned kPredFracBits = 16;
inline constexpr int kPredMin = -(1 << (kPredBits - 1));
inline constexpr int kPredMax = (1 << (kPredBits - 1)) - 1;
// The search offsets' ranges (search_dx_i 11 bits, search_dy_i 10 bits, signed); the sum of a
// global offset and a predicted one saturates to them.
inline constexpr int kSearchDxMin = -1024, kSearchDxMax = 1023;
inline constexpr int kSearchDyMin = -512, kSearchDyMax = 511;

// One matched pair as the core reports it: (x, y) the feature in the template image, (x2, y2)
// the minimum-SSD window's pixel (3, 3) in the search image, ssd its SSD, ssd_nbr the SSDs of
// the four neighbouring windows (0 where the nbr_valid bit is clear).
struct Pair {
    uint32_t x = 0, y = 0;
    uint32_t x2 = 0, y2 = 0;
    uint32_t ssd = 0;
    std::array<uint32_t, 4> ssd_nbr{};  // left, right, up, down
    uint8_t nbr_valid = 0;
    friend bool operator==(const Pair&, const Pair&) = default;
};

// m_axis_pair (docs/tm.md section 3): three beats per pair, then the marker (tlast = 1).
inline constexpr unsigned kBeatBits = 64;
inline constexpr unsigned kBeatsPerPair = 3;
// Beat 0.
using PairNbrValid = Field<0, 4>;
using PairSsd = Field<4, 22>;
using PairY2 = Field<26, 9>;
using PairX2 = Field<35, 10>;
using PairY = Field<45, 9>;
using PairX = Field<54, 10>;
// Beats 1 (left, right) and 2 (up, down).
using PairNbrLo = Field<0, 22>;
using PairNbrHi = Field<22, 22>;
// The marker: {26'd0, dropped[18:0], pairs[18:0]}.
using MarkerPairs = Field<0, 19>;
using MarkerDropped = Field<19, 19>;

constexpr std::array<uint64_t, kBeatsPerPair> pack(const Pair& p) {
    return {PairX::put(p.x) | PairY::put(p.y) | PairX2::put(p.x2) | PairY2::put(p.y2) |
                PairSsd::put(p.ssd) | PairNbrValid::put(p.nbr_valid),
            PairNbrHi::put(p.ssd_nbr[0]) | PairNbrLo::put(p.ssd_nbr[1]),
            PairNbrHi::put(p.ssd_nbr[2]) | PairNbrLo::put(p.ssd_nbr[3])};
}
constexpr Pair unpack(const std::array<uint64_t, kBeatsPerPair>& b) {
    Pair p;
    p.x = static_cast<uint32_t>(PairX::get(b[0]));
    p.y = static_cast<uint32_t>(PairY::get(b[0]));
    p.x2 = static_cast<uint32_t>(PairX2::get(b[0]));
    p.y2 = static_cast<uint32_t>(PairY2::get(b[0]));
    p.ssd = static_cast<uint32_t>(PairSsd::get(b[0]));
    p.nbr_valid = static_cast<uint8_t>(PairNbrValid::get(b[0]));
    p.ssd_nbr = {
        static_cast<uint32_t>(PairNbrHi::get(b[1])), static_cast<uint32_t>(PairNbrLo::get(b[1])),
        static_cast<uint32_t>(PairNbrHi::get(b[2])), static_cast<uint32_t>(PairNbrLo::get(b[2]))};
    return p;
}
constexpr uint64_t marker(uint64_t pairs, uint64_t dropped) {
    return MarkerPairs::put(pairs) | MarkerDropped::put(dropped);
}

// Inside tm_core: one PE's result bus to the dispatcher (163 bits), and the tag a job carries
// through its PE, {x, y, sx0 + 3, sy0 + 3}. Not seen outside the core; defined here so the RTL
// has one description of it.
using PeMetaBy = Field<0, 9>;   // sy0 + 3
using PeMetaBx = Field<9, 10>;  // sx0 + 3
using PeMetaY = Field<19, 9>;
using PeMetaX = Field<28, 10>;
inline constexpr unsigned kPeMetaBits = 38;
using PeResMeta = Field<0, kPeMetaBits>;
using PeResNbrValid = Field<38, 4>;
using PeResNbr = Field<42, 88>;  // {left, right, up, down}, 22 bits each
using PeResSsd = Field<130, 22>;
using PeResV = Field<152, 5>;
using PeResU = Field<157, 6>;
inline constexpr unsigned kPeResBits = 163;
// The four neighbour SSDs inside PeResNbr, as offsets from its lsb.
using PeNbrDown = Field<0, 22>;
using PeNbrUp = Field<22, 22>;
using PeNbrRight = Field<44, 22>;
using PeNbrLeft = Field<66, 22>;
static_assert(PeNbrLeft::msb + 1 == PeResNbr::width);

// The dispatcher's SRAM read tag, returned with each word: {off[1:0], last, pe[2:0], tmpl,
// row[4:0], word[3:0]}; off is the template's byte offset in its first word (template reads
// only), which the return path uses to align the template rows before they reach the PE.
using TagWord = Field<0, 4>;
using TagRow = Field<4, 5>;
using TagTmpl = Field<9, 1>;
using TagPe = Field<10, 3>;
using TagLast = Field<13, 1>;
using TagOff = Field<14, 2>;
inline constexpr unsigned kTagBits = 16;

}  // namespace helios::formats::tm
