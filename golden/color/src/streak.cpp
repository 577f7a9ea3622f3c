// SPDX-License-Identifier: Apache-2.0
// Golden model of streak_finder, from docs/color.md section 3.
#include "helios/golden/streak.hpp"

#include <stdexcept>
#include <string>

#include "helios/formats/framing.hpp"

namespace helios::golden {

namespace fr = helios::formats::framing;

std::vector<Streak> find_streaks(const std::vector<uint8_t>& labels, int width, int height,
                                 int colors) {
    if (width < 1 || height < 1 || colors < 1 || colors > 8 ||
        labels.size() != static_cast<size_t>(width) * static_cast<size_t>(height))
        throw std::invalid_argument("helios::golden::find_streaks: bad geometry or color count");
    std::vector<Streak> out;
    for (int y = 0; y < height; ++y) {
        const uint8_t* row = labels.data() + static_cast<size_t>(y) * static_cast<size_t>(width);
        // Scan each pixel; a run is reported at the pixel that ends it (the zero after it, or
        // its own last pixel at the row end), colors in increasing order within one pixel.
        for (int x = 0; x < width; ++x) {
            for (int c = 0; c < colors; ++c) {
                const bool on = (row[x] >> c) & 1;
                const bool prev = x > 0 && ((row[x - 1] >> c) & 1);
                int x_end = -1;
                if (prev && !on)
                    x_end = x - 1;
                else if (on && x == width - 1)
                    x_end = x;
                if (x_end < 0) continue;
                int x_start = x_end;
                while (x_start > 0 && ((row[x_start - 1] >> c) & 1)) --x_start;
                out.push_back(Streak{c, y, x_start, x_end});
            }
        }
    }
    return out;
}

StreakFinderModel::StreakFinderModel(int colors, int max_width, int max_height)
    : colors_(colors),
      max_w_(max_width),
      max_h_(max_height),
      open_(static_cast<size_t>(colors), false),
      x_start_(static_cast<size_t>(colors), 0) {
    if (colors < 1 || colors > 8 || max_width < 2 || max_width > 1024 || max_height < 1 ||
        max_height > 512)
        throw std::invalid_argument("helios::golden::StreakFinderModel: bad parameters");
}

void StreakFinderModel::beat(uint8_t label, bool last, bool user, int width, int height) {
    if (user) {
        if (in_frame_) {
            // Cut short: close what is open at the previous pixel, then the frame's end.
            err_ |= fr::kErrSofEarly;
            for (int c = 0; c < colors_; ++c)
                if (open_[static_cast<size_t>(c)]) emit_record(c, x_ - 1);
            end_frame();
        }
        start_frame(width, height);
    } else if (!in_frame_) {
        err_ |= fr::kErrSofLate;
        return;
    }
    pixel(label, last);
}

void StreakFinderModel::start_frame(int width, int height) {
    const bool ok = width >= 2 && width <= max_w_ && height >= 1 && height <= max_h_;
    if (!ok) err_ |= fr::kErrSize;
    w_ = ok ? width : max_w_;
    h_ = ok ? height : max_h_;
    x_ = 0;
    y_ = 0;
    count_ = 0;
    in_frame_ = true;
    for (int c = 0; c < colors_; ++c) open_[static_cast<size_t>(c)] = false;
}

void StreakFinderModel::pixel(uint8_t label, bool last) {
    const bool eol = x_ == w_ - 1;
    if (last && !eol) err_ |= fr::kErrEolEarly;
    if (!last && eol) err_ |= fr::kErrEolLate;
    for (int c = 0; c < colors_; ++c) {
        const size_t i = static_cast<size_t>(c);
        const bool on = (label >> c) & 1;
        if (open_[i] && !on) {
            emit_record(c, x_ - 1);
        } else if (on && !open_[i]) {
            open_[i] = true;
            x_start_[i] = x_;
        }
        if (eol && open_[i]) emit_record(c, x_);
    }
    if (!eol) {
        ++x_;
    } else if (y_ == h_ - 1) {
        end_frame();
    } else {
        x_ = 0;
        ++y_;
    }
}

void StreakFinderModel::emit_record(int color, int x_end) {
    const size_t i = static_cast<size_t>(color);
    out_.push_back(
        StreakOut{helios::formats::color::pack_streak(Streak{color, y_, x_start_[i], x_end}), false,
                  first_word_});
    first_word_ = false;
    open_[i] = false;
    ++count_;
}

void StreakFinderModel::end_frame() {
    out_.push_back(StreakOut{helios::formats::color::frame_end(count_, false), true, first_word_});
    first_word_ = true;
    in_frame_ = false;
}

}  // namespace helios::golden
