// SPDX-License-Identifier: Apache-2.0
// CRC-16/CCITT framing, setpoint payload codec, and the resynchronising stream receiver.
#include "helios/sw/link/packet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace helios::sw {

uint16_t crc16_ccitt(std::span<const uint8_t> bytes, uint16_t crc) {
    // Bitwise on purpose: 19-byte frames at 30 Hz do not justify a 512-byte table on the PowerPC.
    for (uint8_t b : bytes) {
        crc ^= static_cast<uint16_t>(b) << 8;
        for (int i = 0; i < 8; ++i)
            crc = (crc & 0x8000) ? static_cast<uint16_t>((crc << 1) ^ 0x1021)
                                 : static_cast<uint16_t>(crc << 1);
    }
    return crc;
}

std::string_view to_string(DecodeStatus s) {
    switch (s) {
        case DecodeStatus::kOk:
            return "ok";
        case DecodeStatus::kTruncated:
            return "truncated";
        case DecodeStatus::kBadSync:
            return "bad sync";
        case DecodeStatus::kBadLength:
            return "bad length";
        case DecodeStatus::kUnknownType:
            return "unknown type";
        case DecodeStatus::kBadCrc:
            return "bad CRC";
        case DecodeStatus::kTrailingBytes:
            return "trailing bytes";
    }
    return "?";
}

namespace {

std::optional<std::size_t> payload_size_of(uint8_t type) {
    if (type == kTypeSetpoint) return kSetpointPayloadSize;
    return std::nullopt;
}

struct Writer {
    uint8_t* p;
    bool saturated = false;
    void u8(uint8_t v) { *p++ = v; }
    void u16(uint16_t v) {
        *p++ = static_cast<uint8_t>(v & 0xFF);
        *p++ = static_cast<uint8_t>(v >> 8);
    }
    // Round half away from zero, then saturate; NaN encodes as 0 and counts as saturated.
    template <typename Int>
    Int quantise(double value, double lsb) {
        const double q = std::round(value / lsb);
        constexpr double lo = std::numeric_limits<Int>::min(), hi = std::numeric_limits<Int>::max();
        if (!(q >= lo && q <= hi)) {
            saturated = true;
            if (std::isnan(q)) return 0;
            return q < lo ? std::numeric_limits<Int>::min() : std::numeric_limits<Int>::max();
        }
        return static_cast<Int>(q);
    }
};

uint16_t rd16(const uint8_t* p) {
    return static_cast<uint16_t>(p[0] | (p[1] << 8));
}

}  // namespace

SetpointPacket make_setpoint_packet(const Setpoint& sp, uint16_t sequence, uint8_t mode_flags) {
    SetpointPacket p;
    p.sequence = sequence;
    p.flags = static_cast<uint8_t>((mode_flags & ~(kFlagValid | kFlagSaturated)) |
                                   (sp.valid ? kFlagValid : 0));
    p.pitch = sp.pitch;
    p.roll = sp.roll;
    p.yaw = sp.yaw;
    p.altitude_m = sp.altitude_m;
    p.altitude_estimate_m = sp.altitude_estimate_m;
    return p;
}

std::array<uint8_t, kSetpointFrameSize> encode_setpoint(const SetpointPacket& sp) {
    std::array<uint8_t, kSetpointFrameSize> f{};
    f[0] = kSync0;
    f[1] = kSync1;
    f[2] = static_cast<uint8_t>(kSetpointPayloadSize);
    f[3] = kTypeSetpoint;
    Writer w{f.data() + 4};
    w.u16(sp.sequence);
    uint8_t* flags_at = w.p;
    w.u8(sp.flags);
    w.u16(static_cast<uint16_t>(w.quantise<int16_t>(sp.pitch, kAngleLsbRad)));
    w.u16(static_cast<uint16_t>(w.quantise<int16_t>(sp.roll, kAngleLsbRad)));
    w.u16(static_cast<uint16_t>(w.quantise<int16_t>(sp.yaw, kAngleLsbRad)));
    w.u16(w.quantise<uint16_t>(sp.altitude_m, kAltitudeLsbM));
    w.u16(w.quantise<uint16_t>(sp.altitude_estimate_m, kAltitudeLsbM));
    if (w.saturated) *flags_at |= kFlagSaturated;
    const uint16_t crc =
        crc16_ccitt(std::span<const uint8_t>(f.data() + 2, 2 + kSetpointPayloadSize));
    f[4 + kSetpointPayloadSize] = static_cast<uint8_t>(crc & 0xFF);
    f[5 + kSetpointPayloadSize] = static_cast<uint8_t>(crc >> 8);
    return f;
}

DecodeStatus decode_frame(std::span<const uint8_t> b, Frame& out) {
    if (b.size() >= 1 && b[0] != kSync0) return DecodeStatus::kBadSync;
    if (b.size() >= 2 && b[1] != kSync1) return DecodeStatus::kBadSync;
    if (b.size() < 4) return DecodeStatus::kTruncated;
    const std::size_t len = b[2];
    const auto expected = payload_size_of(b[3]);
    if (!expected) return DecodeStatus::kUnknownType;
    if (len != *expected) return DecodeStatus::kBadLength;
    const std::size_t total = kFrameOverhead + len;
    if (b.size() < total) return DecodeStatus::kTruncated;
    if (b.size() > total) return DecodeStatus::kTrailingBytes;
    const uint16_t crc = crc16_ccitt(b.subspan(2, 2 + len));
    if (crc != rd16(&b[4 + len])) return DecodeStatus::kBadCrc;
    out.type = b[3];
    out.payload.assign(b.begin() + 4, b.begin() + 4 + static_cast<std::ptrdiff_t>(len));
    return DecodeStatus::kOk;
}

std::optional<SetpointPacket> parse_setpoint_payload(std::span<const uint8_t> q) {
    if (q.size() != kSetpointPayloadSize) return std::nullopt;
    SetpointPacket p;
    p.sequence = rd16(&q[0]);
    p.flags = q[2];
    p.pitch = static_cast<int16_t>(rd16(&q[3])) * kAngleLsbRad;
    p.roll = static_cast<int16_t>(rd16(&q[5])) * kAngleLsbRad;
    p.yaw = static_cast<int16_t>(rd16(&q[7])) * kAngleLsbRad;
    p.altitude_m = rd16(&q[9]) * kAltitudeLsbM;
    p.altitude_estimate_m = rd16(&q[11]) * kAltitudeLsbM;
    return p;
}

SetpointDecode decode_setpoint(std::span<const uint8_t> bytes) {
    SetpointDecode r;
    Frame f;
    r.status = decode_frame(bytes, f);
    if (r.status != DecodeStatus::kOk) return r;
    if (f.type != kTypeSetpoint) {
        r.status = DecodeStatus::kUnknownType;
        return r;
    }
    r.packet = parse_setpoint_payload(f.payload);
    if (!r.packet) r.status = DecodeStatus::kBadLength;
    return r;
}

std::vector<Frame> StreamDecoder::push(std::span<const uint8_t> bytes) {
    std::vector<Frame> frames;
    buf_.insert(buf_.end(), bytes.begin(), bytes.end());
    std::size_t start = 0;
    auto drop = [&] {
        ++start;
        ++dropped_;
    };
    while (start < buf_.size()) {
        const std::span<const uint8_t> b(buf_.data() + start, buf_.size() - start);
        if (b[0] != kSync0) {
            drop();
            continue;
        }
        if (b.size() < 2) break;
        if (b[1] != kSync1) {
            drop();
            continue;
        }
        if (b.size() < 4) break;
        const auto expected = payload_size_of(b[3]);
        // An unknown type is passed up if its CRC is good; a known one must have its length.
        if (expected && b[2] != *expected) {
            drop();
            continue;
        }
        const std::size_t total = kFrameOverhead + b[2];
        if (b.size() < total) break;
        Frame f;
        if (crc16_ccitt(b.subspan(2, 2 + b[2])) != rd16(&b[4 + b[2]])) {
            ++crc_errors_;
            drop();
            continue;
        }
        f.type = b[3];
        f.payload.assign(b.begin() + 4, b.begin() + 4 + b[2]);
        frames.push_back(std::move(f));
        start += total;
    }
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(start));
    return frames;
}

}  // namespace helios::sw
