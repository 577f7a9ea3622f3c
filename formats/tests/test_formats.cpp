// SPDX-License-Identifier: Apache-2.0
// The word formats against the bit tables of docs/: each expected word is written out from the
// spec.
#include <gtest/gtest.h>

#include <stdexcept>

#include "helios/formats/camera.hpp"
#include "helios/formats/color.hpp"
#include "helios/formats/harris.hpp"
#include "helios/formats/pq.hpp"
#include "helios/formats/tm.hpp"

namespace hf = helios::formats;

namespace {

TEST(Formats, HarrisFeatureWordIsStrengthXY) {
    // docs/harris.md section 2: [31:19] strength, [18:9] x, [8:0] y.
    const uint32_t w = hf::harris::pack({4821, 639, 479});
    EXPECT_EQ(w, (4821u << 19) | (639u << 9) | 479u);
    EXPECT_EQ(hf::harris::unpack(w), (hf::Feature{4821, 639, 479}));
    EXPECT_EQ(hf::harris::marker(286), 286u);
    EXPECT_EQ(hf::harris::marker_count(hf::harris::marker(0x7FFFF)), 0x7FFFFu);
    EXPECT_THROW(hf::harris::pack({0, 1, 1}), std::out_of_range);
    EXPECT_THROW(hf::harris::pack({8192, 1, 1}), std::out_of_range);
    EXPECT_THROW(hf::harris::pack({1, 1024, 1}), std::out_of_range);
    EXPECT_THROW(hf::harris::pack({1, 1, 512}), std::out_of_range);
}

TEST(Formats, PqLayoutIsParametric) {
    // docs/pq.md section 5 with S_W = 5, X_W = 6, Y_W = 5: a 16-bit word.
    const hf::pq::Layout small{5, 6, 5};
    EXPECT_EQ(small.word_bits(), 16u);
    EXPECT_EQ(small.dist_bits(), 7u);
    EXPECT_EQ(small.pack({31, 63, 31}), 0xFFFFu);
    EXPECT_EQ(small.pack({1, 2, 3}), (1u << 11) | (2u << 5) | 3u);
    EXPECT_EQ(small.unpack(0xFFFF), (hf::Feature{31, 63, 31}));
    EXPECT_EQ(small.marker(20), 20u);
    EXPECT_TRUE(small.is_marker(small.marker(20)));
    EXPECT_THROW(small.pack({32, 0, 0}), std::out_of_range);
    // The default layout is the Harris word.
    EXPECT_EQ(hf::pq::kHarrisLayout.pack({7, 8, 9}), hf::harris::pack({7, 8, 9}));
}

TEST(Formats, ManhattanIsSymmetricAndExact) {
    EXPECT_EQ(hf::manhattan({1, 10, 20}, {1, 13, 16}), 7u);
    EXPECT_EQ(hf::manhattan({1, 13, 16}, {1, 10, 20}), 7u);
    EXPECT_EQ(hf::manhattan({1, 0, 0}, {1, 65535, 65535}), 131070u);
}

TEST(Formats, TmPairBeatsFollowTheTable) {
    // docs/tm.md section 3.
    hf::tm::Pair p;
    p.x = 1023;
    p.y = 0;
    p.x2 = 1;
    p.y2 = 511;
    p.ssd = 4161600;
    p.ssd_nbr = {0x3FFFFF, 1, 2, 0x2AAAAA};
    p.nbr_valid = hf::tm::kNbrLeft | hf::tm::kNbrDown;
    const auto b = hf::tm::pack(p);
    EXPECT_EQ(b[0], (1023ull << 54) | (0ull << 45) | (1ull << 35) | (511ull << 26) |
                        (4161600ull << 4) | 0x9ull);
    EXPECT_EQ(b[1], (0x3FFFFFull << 22) | 1ull);
    EXPECT_EQ(b[2], (2ull << 22) | 0x2AAAAAull);
    EXPECT_EQ(b[1] >> 44, 0u);
    EXPECT_EQ(hf::tm::unpack(b), p);
    EXPECT_EQ(hf::tm::marker(5, 3), (3ull << 19) | 5ull);
    EXPECT_EQ(hf::tm::kPeResBits, hf::tm::PeResU::msb + 1);
    EXPECT_EQ(hf::tm::PeResMeta::width, hf::tm::PeMetaX::msb + 1);
}

TEST(Formats, ColorWordsFollowTheTables) {
    // RGB565 {R[15:11], G[10:5], B[4:0]}; HSV {V[23:16], S[15:8], H[7:0]}.
    EXPECT_EQ(hf::color::pack_rgb565(hf::color::Rgb565{31, 0, 1}), 0xF801u);
    EXPECT_EQ(hf::color::unpack_rgb565(0x07E0), (hf::color::Rgb565{0, 63, 0}));
    EXPECT_EQ(hf::color::pack_hsv(hf::color::Hsv{179, 0x22, 0x33}), 0x3322B3u);
    EXPECT_EQ(hf::color::unpack_hsv(0x3322B3), (hf::color::Hsv{179, 0x22, 0x33}));
    // docs/color.md 3.3: {color[31:29], y[28:20], x_start[19:10], x_end[9:0]}.
    const hf::color::Streak s{5, 479, 3, 639};
    EXPECT_EQ(hf::color::pack_streak(s), (5u << 29) | (479u << 20) | (3u << 10) | 639u);
    EXPECT_EQ(hf::color::unpack_streak(hf::color::pack_streak(s)), s);
    EXPECT_EQ(hf::color::frame_end(12, true), 0x8000000Cu);
    EXPECT_EQ(hf::color::frame_end(0xFFFFFF, false), 0x00FFFFFFu);
}

TEST(Formats, CameraPatternCodeIsThePositionOfRed) {
    // docs/camera.md section 3.1: bit 0 the column of red in the top-left 2x2 cell, bit 1 its row.
    namespace hc = hf::camera;
    using P = hc::BayerPattern;
    EXPECT_EQ(hc::site(P::kRggb, 0, 0), hc::Site::kRed);
    EXPECT_EQ(hc::site(P::kRggb, 1, 0), hc::Site::kGreenRedRow);
    EXPECT_EQ(hc::site(P::kRggb, 0, 1), hc::Site::kGreenBlueRow);
    EXPECT_EQ(hc::site(P::kRggb, 1, 1), hc::Site::kBlue);
    EXPECT_EQ(hc::site(P::kGrbg, 1, 0), hc::Site::kRed);
    EXPECT_EQ(hc::site(P::kGrbg, 0, 1), hc::Site::kBlue);
    EXPECT_EQ(hc::site(P::kGbrg, 0, 1), hc::Site::kRed);
    EXPECT_EQ(hc::site(P::kGbrg, 1, 0), hc::Site::kBlue);
    EXPECT_EQ(hc::site(P::kBggr, 1, 1), hc::Site::kRed);
    EXPECT_EQ(hc::site(P::kBggr, 0, 0), hc::Site::kBlue);
    EXPECT_EQ(hc::site(P::kBggr, 2, 3), hc::Site::kGreenRedRow);  // any 2x2 cell repeats
    for (P p : hc::kAllPatterns) EXPECT_EQ(hc::parse_pattern(hc::pattern_name(p)), p);
    EXPECT_FALSE(hc::parse_pattern("rggb").has_value());
    EXPECT_FALSE(hc::parse_pattern("RGB").has_value());
}

TEST(Formats, CameraRgbWordIsRGBWithBlueLow) {
    // docs/camera.md section 4.2: channel c at [c*bits +: bits], B = 0, G = 1, R = 2.
    namespace hc = hf::camera;
    EXPECT_EQ(hc::pack_rgb({0x3FF, 0x001, 0x200}, 10), (0x3FFull << 20) | (0x001ull << 10) | 0x200);
    EXPECT_EQ(hc::pack_rgb({0xAB, 0xCD, 0xEF}, 8), 0xABCDEFull);
    EXPECT_EQ(hc::unpack_rgb(0xABCDEF, 8), (hc::Rgb{0xAB, 0xCD, 0xEF}));
    EXPECT_EQ(hc::unpack_rgb(hc::pack_rgb({1023, 512, 7}, 10), 10), (hc::Rgb{1023, 512, 7}));
    EXPECT_EQ(hc::kGainOne, 256);
    EXPECT_EQ(hc::kGainMax, 4095);
}

}  // namespace
