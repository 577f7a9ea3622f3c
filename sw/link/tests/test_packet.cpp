// SPDX-License-Identifier: Apache-2.0
// Setpoint packets: CRC, layout, round trip, and rejection of every corruption and truncation.
#include <gtest/gtest.h>

#include <random>
#include <string_view>
#include <vector>

#include "helios/sw/link/packet.hpp"
#include "helios_sw_test/seed.hpp"

using namespace helios::sw;

namespace {
SetpointPacket sample() {
    SetpointPacket p;
    p.sequence = 0x1234;
    p.flags = kFlagValid | kFlagTargetMode;
    p.pitch = 0.1;
    p.roll = -0.05;
    p.yaw = 3.0;
    p.altitude_m = 1.83;
    p.altitude_estimate_m = 2.0;
    return p;
}
}  // namespace

TEST(Crc16, CcittFalseCheckValue) {
    constexpr std::string_view s = "123456789";
    EXPECT_EQ(crc16_ccitt({reinterpret_cast<const uint8_t*>(s.data()), s.size()}), 0x29B1);
}

TEST(Packet, LayoutIsAsDocumented) {
    const auto f = encode_setpoint(sample());
    const std::vector<uint8_t> head(f.begin(), f.begin() + 17);
    // A5 5A | 0D | 01 | seq 34 12 | flags 03 | pitch 1000 = E8 03 | roll -500 = 0C FE |
    // yaw 30000 = 30 75 | alt 1830 mm = 26 07 | est 2000 mm = D0 07 | CRC
    const std::vector<uint8_t> expect{0xA5, 0x5A, 0x0D, 0x01, 0x34, 0x12, 0x03, 0xE8, 0x03,
                                      0x0C, 0xFE, 0x30, 0x75, 0x26, 0x07, 0xD0, 0x07};
    EXPECT_EQ(head, expect);
    const uint16_t crc = crc16_ccitt(std::span<const uint8_t>(f.data() + 2, 15));
    EXPECT_EQ(f[17], crc & 0xFF);
    EXPECT_EQ(f[18], crc >> 8);
}

TEST(Packet, RoundTripsWithinHalfAnLsb) {
    std::mt19937_64 rng(helios_sw_test::seed(60));
    std::uniform_real_distribution<double> ang(-3.2, 3.2), alt(0, 60);
    std::uniform_int_distribution<int> u16(0, 65535), flags(0, 7);
    for (int k = 0; k < 2000; ++k) {
        SetpointPacket p;
        p.sequence = static_cast<uint16_t>(u16(rng));
        p.flags = static_cast<uint8_t>(flags(rng));
        p.pitch = ang(rng);
        p.roll = ang(rng);
        p.yaw = ang(rng);
        p.altitude_m = alt(rng);
        p.altitude_estimate_m = alt(rng);
        const auto f = encode_setpoint(p);
        const auto d = decode_setpoint(f);
        ASSERT_EQ(d.status, DecodeStatus::kOk);
        EXPECT_EQ(d.packet->sequence, p.sequence);
        EXPECT_EQ(d.packet->flags, p.flags);
        EXPECT_NEAR(d.packet->pitch, p.pitch, kAngleLsbRad / 2 + 1e-12);
        EXPECT_NEAR(d.packet->roll, p.roll, kAngleLsbRad / 2 + 1e-12);
        EXPECT_NEAR(d.packet->yaw, p.yaw, kAngleLsbRad / 2 + 1e-12);
        EXPECT_NEAR(d.packet->altitude_m, p.altitude_m, kAltitudeLsbM / 2 + 1e-12);
        EXPECT_NEAR(d.packet->altitude_estimate_m, p.altitude_estimate_m,
                    kAltitudeLsbM / 2 + 1e-12);
        // Decoding what was decoded is exact: the codec is idempotent on its own grid.
        EXPECT_EQ(encode_setpoint(*d.packet), f);
    }
}

TEST(Packet, OutOfRangeValuesSaturateAndSaySo) {
    SetpointPacket p = sample();
    p.pitch = 10.0;
    p.altitude_m = -1.0;
    const auto d = decode_setpoint(encode_setpoint(p));
    ASSERT_EQ(d.status, DecodeStatus::kOk);
    EXPECT_NEAR(d.packet->pitch, 32767 * kAngleLsbRad, 1e-12);
    EXPECT_EQ(d.packet->altitude_m, 0.0);
    EXPECT_TRUE(d.packet->flags & kFlagSaturated);
    EXPECT_FALSE(decode_setpoint(encode_setpoint(sample())).packet->flags & kFlagSaturated);
}

TEST(Packet, EverySingleBitCorruptionIsRejected) {
    const auto good = encode_setpoint(sample());
    for (std::size_t byte = 0; byte < good.size(); ++byte)
        for (int bit = 0; bit < 8; ++bit) {
            auto bad = good;
            bad[byte] ^= static_cast<uint8_t>(1u << bit);
            const auto d = decode_setpoint(bad);
            EXPECT_NE(d.status, DecodeStatus::kOk) << "byte " << byte << " bit " << bit;
            EXPECT_FALSE(d.packet);
            StreamDecoder s;
            EXPECT_TRUE(s.push(bad).empty()) << "stream accepted byte " << byte << " bit " << bit;
            // ... and the stream recovers on the next good frame.
            const auto next = s.push(good);
            EXPECT_EQ(next.size(), 1u) << "byte " << byte << " bit " << bit;
        }
}

TEST(Packet, EveryTruncationIsRejected) {
    const auto good = encode_setpoint(sample());
    for (std::size_t len = 0; len < good.size(); ++len) {
        const std::span<const uint8_t> cut(good.data(), len);
        EXPECT_EQ(decode_setpoint(cut).status, DecodeStatus::kTruncated) << len;
        StreamDecoder s;
        EXPECT_TRUE(s.push(cut).empty()) << len;
    }
    std::vector<uint8_t> longer(good.begin(), good.end());
    longer.push_back(0);
    EXPECT_EQ(decode_setpoint(longer).status, DecodeStatus::kTrailingBytes);
}

TEST(Packet, OtherFramingErrors) {
    auto f = encode_setpoint(sample());
    auto g = f;
    g[3] = 0x7F;
    EXPECT_EQ(decode_setpoint(g).status, DecodeStatus::kUnknownType);
    g = f;
    g[2] = 12;
    EXPECT_EQ(decode_setpoint(g).status, DecodeStatus::kBadLength);
    g = f;
    g[10] ^= 0x81;  // two bits
    EXPECT_EQ(decode_setpoint(g).status, DecodeStatus::kBadCrc);
}

TEST(StreamDecoder, FindsFramesInNoiseAndAfterADamagedOne) {
    std::mt19937_64 rng(helios_sw_test::seed(61));
    std::uniform_int_distribution<int> byte(0, 255);
    std::vector<uint8_t> stream;
    std::vector<uint16_t> sent;
    for (int k = 0; k < 200; ++k) {
        for (int j = byte(rng) % 8; j > 0; --j) stream.push_back(static_cast<uint8_t>(byte(rng)));
        SetpointPacket p = sample();
        p.sequence = static_cast<uint16_t>(k);
        auto f = encode_setpoint(p);
        if (k % 7 == 3) {
            // Damage it and start the next frame inside it: the receiver must skip the bad one and
            // still find the good one that begins before the bad one "ends".
            f[10] ^= 0x10;
            stream.insert(stream.end(), f.begin(), f.begin() + 12);
        } else {
            stream.insert(stream.end(), f.begin(), f.end());
            sent.push_back(p.sequence);
        }
    }
    StreamDecoder dec;
    std::vector<uint16_t> got;
    // Feed in uneven chunks, as a UART driver would deliver them.
    std::size_t pos = 0;
    while (pos < stream.size()) {
        const std::size_t n = std::min<std::size_t>(1 + byte(rng) % 23, stream.size() - pos);
        for (const auto& f : dec.push(std::span<const uint8_t>(stream.data() + pos, n))) {
            ASSERT_EQ(f.type, kTypeSetpoint);
            got.push_back(parse_setpoint_payload(f.payload)->sequence);
        }
        pos += n;
    }
    EXPECT_EQ(got, sent);
}
