// SPDX-License-Identifier: Apache-2.0
// Serial framing of setpoints to the Kestrel autopilot: sync, length, type, payload, CRC-16.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "helios/sw/link/setpoints.hpp"

namespace helios::sw {

// Frame layout (docs/estimation.md, Packet format), all multi-byte fields little-endian:
//   0xA5 0x5A | length L (payload bytes) | type | payload (L bytes) | CRC-16 (2 bytes)
// The CRC is CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor) over
// length, type and payload; it catches every 1-, 2- and 3-bit error and every burst up to 16
// bits in frames this short. The sync bytes are not covered: a damaged sync is a lost frame.
inline constexpr uint8_t kSync0 = 0xA5;
inline constexpr uint8_t kSync1 = 0x5A;
inline constexpr std::size_t kFrameOverhead = 6;  // sync x2, length, type, CRC x2

inline constexpr uint8_t kTypeSetpoint = 0x01;
inline constexpr std::size_t kSetpointPayloadSize = 13;
inline constexpr std::size_t kSetpointFrameSize = kFrameOverhead + kSetpointPayloadSize;

// Setpoint flags byte.
inline constexpr uint8_t kFlagValid = 1u << 0;       // the estimate behind it is valid
inline constexpr uint8_t kFlagTargetMode = 1u << 1;  // 0 = hover mode
inline constexpr uint8_t kFlagCoasting = 1u << 2;    // a dot is predicted, not measured
inline constexpr uint8_t kFlagSaturated = 1u << 3;   // set by the encoder: a field was clamped

// Fixed-point units of the setpoint payload.
inline constexpr double kAngleLsbRad = 1e-4;   // int16: +-3.2767 rad covers +-pi
inline constexpr double kAltitudeLsbM = 1e-3;  // uint16: 0 .. 65.535 m

uint16_t crc16_ccitt(std::span<const uint8_t> bytes, uint16_t crc = 0xFFFF);

struct SetpointPacket {
    uint16_t sequence = 0;  // frame counter, wraps
    uint8_t flags = 0;
    double pitch = 0.0, roll = 0.0, yaw = 0.0;  // rad
    double altitude_m = 0.0, altitude_estimate_m = 0.0;
};

SetpointPacket make_setpoint_packet(const Setpoint& sp, uint16_t sequence, uint8_t mode_flags);

// Rounds to the nearest LSB and saturates at the field limits (setting kFlagSaturated).
std::array<uint8_t, kSetpointFrameSize> encode_setpoint(const SetpointPacket& p);

enum class DecodeStatus {
    kOk,
    kTruncated,  // fewer bytes than the frame needs
    kBadSync,
    kBadLength,  // length field disagrees with the type's fixed payload size
    kUnknownType,
    kBadCrc,
    kTrailingBytes,  // more bytes than one frame
};
std::string_view to_string(DecodeStatus s);

struct Frame {
    uint8_t type = 0;
    std::vector<uint8_t> payload;
};

// One whole frame in `bytes`, nothing more, nothing less.
DecodeStatus decode_frame(std::span<const uint8_t> bytes, Frame& out);

struct SetpointDecode {
    DecodeStatus status = DecodeStatus::kTruncated;
    std::optional<SetpointPacket> packet;  // set iff status == kOk
};
SetpointDecode decode_setpoint(std::span<const uint8_t> bytes);
std::optional<SetpointPacket> parse_setpoint_payload(std::span<const uint8_t> payload);

// Byte-stream receiver for the serial line: finds frames among noise and resynchronises after
// a bad one by restarting the search one byte past its sync, so a good frame that begins inside
// a damaged one is still found. Frames of known types with the wrong length are rejected early.
class StreamDecoder {
public:
    std::vector<Frame> push(std::span<const uint8_t> bytes);
    std::vector<Frame> push(uint8_t byte) { return push(std::span<const uint8_t>(&byte, 1)); }

    std::size_t crc_errors() const { return crc_errors_; }
    std::size_t bytes_dropped() const { return dropped_; }
    std::size_t buffered() const { return buf_.size(); }

private:
    std::vector<uint8_t> buf_;
    std::size_t crc_errors_ = 0;
    std::size_t dropped_ = 0;
};

}  // namespace helios::sw
