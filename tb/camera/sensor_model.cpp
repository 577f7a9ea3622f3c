// SPDX-License-Identifier: Apache-2.0
// MT9V022 frame timing (datasheet Table 4) and faults as bus samples.
#include "sensor_model.hpp"

#include <algorithm>
#include <cmath>

namespace helios::tb {

void SensorTiming::check() const {
    if (hblank < kMinHblank || hblank > 1023)
        throw std::invalid_argument("SensorTiming: R0x05 = " + std::to_string(hblank) +
                                    " is outside 43..1023");
    if (vblank_rows < kMinVblankRows || vblank_rows > 3000)
        throw std::invalid_argument("SensorTiming: R0x06 = " + std::to_string(vblank_rows) +
                                    " is outside 4..3000");
}

const char* to_string(SensorFault f) {
    switch (f) {
        case SensorFault::kNone:
            return "none";
        case SensorFault::kShortLine:
            return "short line";
        case SensorFault::kLongLine:
            return "long line";
        case SensorFault::kMissingFrameValid:
            return "missing FRAME_VALID";
        case SensorFault::kCutShort:
            return "frame cut short";
        case SensorFault::kTallFrame:
            return "frame too tall";
    }
    return "?";
}

std::vector<golden::SensorSample> sensor_samples(const SensorFrame& f, const SensorTiming& t,
                                                 uint64_t seed) {
    t.check();
    if (f.raw.empty() || f.raw.type() != CV_16UC1)
        throw std::invalid_argument("sensor_samples: the raw frame must be CV_16UC1");
    const int w = f.raw.cols, h = f.raw.rows;
    std::mt19937_64 rng = make_rng(seed, 0x424c414e4b);  // "BLANK"
    const bool fv = f.fault != SensorFault::kMissingFrameValid;
    std::vector<golden::SensorSample> out;
    auto blank = [&](bool frame_valid, long n) {
        for (long i = 0; i < n; ++i)
            out.push_back({frame_valid, false, static_cast<uint16_t>(rng() & 0x3ff)});
    };
    int lines = h;
    if (f.fault == SensorFault::kCutShort) lines = std::clamp(f.line, 0, h);
    if (f.fault == SensorFault::kTallFrame) lines = h + f.amount;
    blank(fv, t.frame_start_blanking());
    for (int y = 0; y < lines; ++y) {
        int n = w, q = t.hblank;
        if (y == f.line && f.fault == SensorFault::kShortLine) n = std::max(0, w - f.amount);
        if (y == f.line && f.fault == SensorFault::kLongLine) n = w + f.amount;
        q += w - n;  // the row time stays A + Q
        for (int x = 0; x < n; ++x) {
            // Pixels beyond the frame (a long line, extra lines) repeat the frame's edge.
            const uint16_t v = f.raw.at<uint16_t>(std::min(y, h - 1), std::min(x, w - 1));
            if (v > 0x3ff) throw std::invalid_argument("sensor_samples: a raw value above 10 bits");
            out.push_back({fv, true, v});
        }
        const bool last = y == lines - 1;
        blank(fv, last ? SensorTiming::kFrameEndBlanking : std::max(1, q));
    }
    // Rows a cut frame did not send are blanking, so the frame time stays the datasheet's.
    blank(false,
          t.vertical_blanking(w) + static_cast<long>(h - std::min(lines, h)) * t.row_time(w));
    return out;
}

std::vector<golden::SensorSample> blanking_samples(int n) {
    return std::vector<golden::SensorSample>(static_cast<size_t>(std::max(0, n)),
                                             {false, false, 0});
}

double free_share(double p, unsigned max_burst) {
    return (1 - p) / ((1 - p) + p * (max_burst + 1) / 2.0);
}

SensorClock sensor_clock_for(const StallConfig& stall) {
    const double free = free_share(stall.backpressure, stall.max_burst);
    const unsigned den =
        stall.backpressure == 0 ? 1u : static_cast<unsigned>(std::ceil(2.0 / free));
    return {1, den, stall.idle, stall.max_burst, stall.seed};
}

}  // namespace helios::tb
