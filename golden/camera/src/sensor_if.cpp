// SPDX-License-Identifier: Apache-2.0
// camera_sensor_if (docs/camera.md section 2) as a sample-by-sample model.
#include <algorithm>
#include <stdexcept>

#include "helios/formats/camera.hpp"
#include "helios/formats/framing.hpp"
#include "helios/golden/camera_stream.hpp"

namespace helios::golden {

namespace hfr = formats::framing;

namespace {
// Counter widths of section 2.3.
constexpr uint32_t kCountMax = 65535;
constexpr int kSizeWMax = 2047;
constexpr int kSizeHMax = 1023;
// The line's pixel count saturates far above any W, so a long line is flagged once.
constexpr int kLineCountMax = 4095;
}  // namespace

SensorIfModel::SensorIfModel(int max_width, int max_height, int bits)
    : max_w_(max_width), max_h_(max_height), bits_(bits), w_(max_width), h_(max_height) {
    if (max_width < 1 || max_width > 1024 || max_height < 1 || max_height > 1021 ||
        (bits != 8 && bits != 10))
        throw std::invalid_argument("SensorIfModel: WIDTH 1..1024, HEIGHT 1..1021, DATA_W 8 or 10");
}

void SensorIfModel::bump(uint32_t& counter) {
    counter = std::min(counter + 1, kCountMax);
}

void SensorIfModel::clear_errors() {
    err_ = 0;
    bad_frames_ = 0;
    bad_lines_ = 0;
}

void SensorIfModel::sample(const SensorSample& s, int width, int height) {
    if ((s.data >> formats::camera::kSensorBits) != 0)
        throw std::invalid_argument("SensorIfModel: DOUT has 10 bits");
    // Section 2.1: after reset nothing counts until a sample with FRAME_VALID low, which is
    // itself ignored.
    if (state_ == State::kSync) {
        if (!s.fv) state_ = State::kIdle;
        prev_ = s;
        return;
    }
    const bool in_frame = state_ == State::kFrame || state_ == State::kCut;
    const bool frame_start = s.fv && !prev_.fv;
    if (in_frame && !s.lv && prev_.lv) line_end();
    if (in_frame && !s.fv && prev_.fv) frame_end(s.lv);
    if (frame_start) frame_start_at(width, height);
    // A line already running when FRAME_VALID rises starts, for this frame, at the frame start.
    if (s.lv) pixel(s.data, !prev_.lv || frame_start);
    prev_ = s;
}

void SensorIfModel::line_end() {
    if (lines_ <= h_ && !line_bad_) {
        if (x_ < w_) {
            err_ |= hfr::kErrEolEarly;
            bump(bad_lines_);
            if (state_ == State::kFrame) cut();
        } else if (state_ == State::kFrame && lines_ < h_ && hold_) {
            // The line's length is confirmed: its last pixel goes, with tlast.
            push(hold_data_, true, hold_user_);
            hold_ = false;
        }
    }
    x_ = 0;
}

void SensorIfModel::frame_end(bool lv_now) {
    size_w_ = first_w_;
    size_h_ = std::min(lines_, kSizeHMax);
    if (state_ == State::kFrame) {
        if (lines_ == h_ && hold_ && !lv_now) {
            push(hold_data_, true, hold_user_);
            frames_ = (frames_ + 1) & 0xFFFF;
        } else {
            err_ |= hfr::kErrSofEarly;
            bump(bad_frames_);
        }
    }
    hold_ = false;
    state_ = State::kIdle;
}

void SensorIfModel::frame_start_at(int width, int height) {
    w_ = width;
    h_ = height;
    if (w_ < 1 || w_ > max_w_ || h_ < 1 || h_ > max_h_) {
        err_ |= hfr::kErrSize;
        w_ = max_w_;
        h_ = max_h_;
    }
    state_ = State::kFrame;
    x_ = 0;
    lines_ = 0;
    first_w_ = 0;
    hold_ = false;
}

void SensorIfModel::pixel(uint16_t data, bool line_start) {
    if (state_ == State::kIdle) {
        err_ |= hfr::kErrSofLate;
        if (line_start) bump(bad_lines_);
        return;
    }
    if (line_start) {
        ++lines_;
        x_ = 0;
        line_bad_ = false;
    }
    const int x = x_;
    const uint64_t d = bits_ == 8 ? uint64_t{data} >> 2 : uint64_t{data};
    if (lines_ > h_) {
        if (line_start) {
            err_ |= hfr::kErrSofLate;
            bump(bad_lines_);
            line_bad_ = true;
            if (state_ == State::kFrame) cut();
        }
    } else if (x == w_) {
        err_ |= hfr::kErrEolLate;
        bump(bad_lines_);
        line_bad_ = true;
        if (state_ == State::kFrame) cut();
    } else if (x < w_ && state_ == State::kFrame) {
        const bool user = lines_ == 1 && x == 0;
        if (x == w_ - 1) {
            // Kept until the line end (or, on the last line, the frame end) confirms it.
            hold_ = true;
            hold_data_ = d;
            hold_user_ = user;
        } else {
            push(d, false, user);
        }
    }
    if (lines_ == 1) first_w_ = std::min(x + 1, kSizeWMax);
    x_ = std::min(x + 1, kLineCountMax);
}

void SensorIfModel::cut() {
    state_ = State::kCut;
    bump(bad_frames_);
    hold_ = false;
}

void SensorIfModel::push(uint64_t data, bool last, bool user) {
    out_.push_back({data, last, user});
}

}  // namespace helios::golden
