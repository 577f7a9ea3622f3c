// SPDX-License-Identifier: Apache-2.0
// The stream-error flags every raster framer reports, in one layout (docs/framing.md).
#pragma once

#include <cstdint>

#include "helios/formats/field.hpp"

namespace helios::formats::framing {

// frame_err_o of every core that frames a raster stream (harris_core, streak_finder,
// tm_core's image side, and the cores that come; rtl/common/raster_framer.v): sticky bits, set
// by the event and cleared only by err_clear_i (a clear in the same cycle as a new event leaves
// the new event set).
// The names follow Xilinx's video IP (PG278): SOF early / late, EOL early / late.
inline constexpr unsigned kErrBits = 5;
using ErrSofEarly = Field<0, 1>;  // tuser inside a frame: the frame was cut short
using ErrEolEarly = Field<1, 1>;  // tlast before the line's last pixel
using ErrEolLate = Field<2, 1>;   // no tlast on the line's last pixel
using ErrSofLate = Field<3, 1>;   // a pixel with no frame open (no tuser since the last frame)
using ErrSize = Field<4, 1>;      // width_i / height_i outside the core's limits: its fallback used

inline constexpr uint8_t kErrSofEarly = 1u << ErrSofEarly::lsb;
inline constexpr uint8_t kErrEolEarly = 1u << ErrEolEarly::lsb;
inline constexpr uint8_t kErrEolLate = 1u << ErrEolLate::lsb;
inline constexpr uint8_t kErrSofLate = 1u << ErrSofLate::lsb;
inline constexpr uint8_t kErrSize = 1u << ErrSize::lsb;

// overflow_count_o of every core that drops words to a full FIFO instead of stalling its input
// (streak_finder, tm_core's feature FIFO): words lost since the last err_clear_i, saturating at
// kOverflowCountMax, next to the sticky overflow_o; same clear-versus-set rule as above.
inline constexpr unsigned kOverflowCountBits = 24;
inline constexpr uint32_t kOverflowCountMax = (uint32_t{1} << kOverflowCountBits) - 1;

}  // namespace helios::formats::framing
