// SPDX-License-Identifier: Apache-2.0
// Stream-level golden models of the camera front end: camera_demosaic's framing beat by beat
// (docs/camera.md section 4.1) and camera_sensor_if sample by sample (section 2).
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "helios/golden/camera.hpp"

namespace helios::golden {

// One output beat with its sideband (tuser = first pixel of a frame, tlast = end of line).
struct CameraBeat {
    uint64_t data = 0;
    bool last = false;
    bool user = false;
    bool operator==(const CameraBeat&) const = default;
};

// What camera_demosaic samples with a frame's first beat.
struct DemosaicSettings {
    int width = 0;   // width_i
    int height = 0;  // height_i
    BayerPattern pattern = BayerPattern::kRggb;
};

// Section 4.1: every accepted input beat in order; out() is the output stream, frame_err() the
// sticky flags (formats::framing). A frame contributes its output when it completes or is cut;
// expected() adds what the core has already sent of the frame still open, which is the whole
// output once the input has stopped.
class DemosaicStreamModel {
public:
    // max_width/max_height/bits: the core's WIDTH, HEIGHT and DATA_W.
    DemosaicStreamModel(int max_width, int max_height, int bits);

    // `s` is what width_i, height_i and pattern_i hold at this beat (used if it starts a frame).
    void beat(uint64_t data, bool last, bool user, const DemosaicSettings& s);
    void clear_errors() { err_ = 0; }

    const std::vector<CameraBeat>& out() const { return out_; }
    std::vector<CameraBeat> expected() const;
    unsigned frame_err() const { return err_; }
    // Output pixels a frame of `accepted` pixels sends before it is cut: max(0, k - 2W - 2).
    static int cut_outputs(int accepted, int width);

private:
    enum class State { kIdle, kFrame, kDrop };
    void start(uint64_t data, bool last, const DemosaicSettings& s);
    void pixel(uint64_t data, bool last);
    void emit(int outputs, std::vector<CameraBeat>& to) const;

    int max_w_, max_h_, bits_;
    State state_ = State::kIdle;
    int w_ = 0, h_ = 0, k_ = 0;
    BayerPattern pattern_ = BayerPattern::kRggb;
    cv::Mat raw_;  // the open frame, zeros where no pixel has come
    unsigned err_ = 0;
    std::vector<CameraBeat> out_;
};

// One sample of the sensor bus (a cycle with pix_ce_i = 1).
struct SensorSample {
    bool fv = false;
    bool lv = false;
    uint16_t data = 0;  // DOUT[9:0]
    bool operator==(const SensorSample&) const = default;
};

// Section 2 for a consumer that never lets the output FIFO fill (overflow needs the cycle
// timing of the RTL and is not modelled).
class SensorIfModel {
public:
    // max_width/max_height/bits: the core's WIDTH, HEIGHT and DATA_W (8 or 10).
    SensorIfModel(int max_width, int max_height, int bits);

    // width_i/height_i as they are at this sample (used at a frame start).
    void sample(const SensorSample& s, int width, int height);
    void clear_errors();

    const std::vector<CameraBeat>& out() const { return out_; }
    unsigned frame_err() const { return err_; }
    uint32_t frames() const { return frames_; }
    uint32_t bad_frames() const { return bad_frames_; }
    uint32_t bad_lines() const { return bad_lines_; }
    int size_w() const { return size_w_; }
    int size_h() const { return size_h_; }
    int frame_w() const { return w_; }
    int frame_h() const { return h_; }

private:
    enum class State { kSync, kIdle, kFrame, kCut };
    void line_end();
    void frame_end(bool lv_now);
    void frame_start_at(int width, int height);
    void pixel(uint16_t data, bool line_start);
    void cut();
    void push(uint64_t data, bool last, bool user);
    static void bump(uint32_t& counter);

    int max_w_, max_h_, bits_;
    State state_ = State::kSync;
    SensorSample prev_;
    int w_, h_;
    int x_ = 0;              // pixels of the line so far
    int lines_ = 0;          // line starts in this frame
    int first_w_ = 0;        // pixels of the frame's first line
    bool line_bad_ = false;  // this line has been counted as bad
    bool hold_ = false;
    uint64_t hold_data_ = 0;
    bool hold_user_ = false;
    unsigned err_ = 0;
    uint32_t frames_ = 0, bad_frames_ = 0, bad_lines_ = 0;
    int size_w_ = 0, size_h_ = 0;
    std::vector<CameraBeat> out_;
};

}  // namespace helios::golden
