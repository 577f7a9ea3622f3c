// SPDX-License-Identifier: Apache-2.0
// camera_demosaic's framing (docs/camera.md section 4.1) as a beat-by-beat model.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "helios/formats/framing.hpp"
#include "helios/golden/camera_stream.hpp"

namespace helios::golden {

namespace hfr = formats::framing;

DemosaicStreamModel::DemosaicStreamModel(int max_width, int max_height, int bits)
    : max_w_(max_width), max_h_(max_height), bits_(bits) {
    if (max_width < 3 || max_width > 1024 || max_height < 3 || max_height > 1021 || bits < 8 ||
        bits > 16)
        throw std::invalid_argument(
            "DemosaicStreamModel: WIDTH 3..1024, HEIGHT 3..1021, DATA_W 8..16");
}

int DemosaicStreamModel::cut_outputs(int accepted, int width) {
    return std::max(0, accepted - 2 * width - 2);
}

void DemosaicStreamModel::beat(uint64_t data, bool last, bool user, const DemosaicSettings& s) {
    if ((data >> bits_) != 0)
        throw std::invalid_argument("DemosaicStreamModel: a beat wider than DATA_W");
    if (user) {
        if (state_ == State::kFrame) {
            err_ |= hfr::kErrSofEarly;
            emit(cut_outputs(k_, w_), out_);
        }
        start(data, last, s);
        return;
    }
    switch (state_) {
        case State::kIdle:
            err_ |= hfr::kErrSofLate;
            return;
        case State::kDrop:
            return;
        case State::kFrame:
            pixel(data, last);
            return;
    }
}

void DemosaicStreamModel::start(uint64_t data, bool last, const DemosaicSettings& s) {
    w_ = s.width;
    h_ = s.height;
    if (w_ < 3 || w_ > max_w_ || h_ < 3 || h_ > max_h_) {
        err_ |= hfr::kErrSize;
        w_ = max_w_;
        h_ = max_h_;
    }
    pattern_ = s.pattern;
    raw_ = cv::Mat::zeros(h_, w_, bits_ == 8 ? CV_8UC1 : CV_16UC1);
    k_ = 0;
    state_ = State::kFrame;
    pixel(data, last);
}

void DemosaicStreamModel::pixel(uint64_t data, bool last) {
    const int x = k_ % w_, y = k_ / w_;
    const bool at_x_last = x == w_ - 1;
    if (last != at_x_last) {
        err_ |= last ? hfr::kErrEolEarly : hfr::kErrEolLate;
        emit(cut_outputs(k_, w_), out_);
        state_ = State::kDrop;
        return;
    }
    if (bits_ == 8)
        raw_.at<uint8_t>(y, x) = static_cast<uint8_t>(data);
    else
        raw_.at<uint16_t>(y, x) = static_cast<uint16_t>(data);
    if (++k_ == w_ * h_) {
        emit(w_ * h_, out_);
        state_ = State::kIdle;
    }
}

void DemosaicStreamModel::emit(int outputs, std::vector<CameraBeat>& to) const {
    if (outputs <= 0) return;
    const std::vector<uint64_t> words = rgb_words(bayer_demosaic(raw_, pattern_), bits_);
    for (int o = 0; o < outputs; ++o)
        to.push_back({words[static_cast<size_t>(o)], o % w_ == w_ - 1, o == 0});
}

std::vector<CameraBeat> DemosaicStreamModel::expected() const {
    std::vector<CameraBeat> all = out_;
    if (state_ == State::kFrame) emit(cut_outputs(k_, w_), all);
    return all;
}

}  // namespace helios::golden
