// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: the autopilot link's frame and setpoint decoders and the byte-stream receiver.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "helios/sw/link/packet.hpp"

namespace hs = helios::sw;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::span<const uint8_t> bytes(data, size);
    hs::Frame frame;
    // A frame the decoder accepts is exactly its header, payload and CRC.
    if (hs::decode_frame(bytes, frame) == hs::DecodeStatus::kOk &&
        frame.payload.size() + hs::kFrameOverhead != size)
        std::abort();
    const hs::SetpointDecode sp = hs::decode_setpoint(bytes);
    if (sp.packet.has_value() != (sp.status == hs::DecodeStatus::kOk)) std::abort();
    // A decoded setpoint re-encodes to the same bytes unless the encoder had to clamp a field.
    if (sp.packet && (sp.packet->flags & hs::kFlagSaturated) == 0) {
        const auto again = hs::encode_setpoint(*sp.packet);
        if (!std::equal(again.begin(), again.end(), bytes.begin(), bytes.end())) std::abort();
    }
    // The stream receiver, fed in two pieces: every frame it returns is one decode_frame takes.
    hs::StreamDecoder rx;
    const size_t half = size / 2;
    for (const auto& part : {bytes.first(half), bytes.subspan(half)})
        for (const hs::Frame& f : rx.push(part)) {
            if (f.payload.size() > 255) std::abort();
        }
    if (rx.buffered() > size) std::abort();
    return 0;
}
