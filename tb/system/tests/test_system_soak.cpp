// SPDX-License-Identifier: Apache-2.0
// The soak run: per seed a random scenario of frames, stalls, camera faults, soft resets and
// register writes through the system top, every well-formed frame bit-exact against the golden.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "helios/formats/framing.hpp"
#include "helios/formats/registers.hpp"
#include "helios/golden/camera.hpp"
#include "helios/golden/rgb565.hpp"
#include "helios/golden/system_device.hpp"
#include "helios/tb/seed.hpp"
#include "helios/tb/system/rtl_device.hpp"
#include "helios/tb/vectors.hpp"
#include "lockstep.hpp"

namespace {

namespace hs = helios::sw::system;
namespace hr = helios::formats::regs;
namespace fr = helios::formats::framing;
using helios::golden::GoldenDevice;
using helios::tb::Beat;
using helios::tb::system::AbortPoint;
using helios::tb::system::FaultReport;
using helios::tb::system::RtlDevice;
using helios::tb::system::RtlDeviceOptions;

// The matcher's feature FIFO (helios_top's FEAT_FIFO_LOG2 = 13) holds the features of a frame
// while they wait for the next image, and the next frame's while the matcher drains them. After
// a camera fault that leaves a whole frame's features behind (a long frame, a tuser in mid-frame)
// three frames' can wait: the one before the fault (its search may outlast a short bad frame),
// the bad one's and the next. With a marker per frame, three frames of at most kNoFloodPixels
// pixels can never fill it, however many features they carry (seed 3000035: two frames of
// 4,094 pixels could, after two such faults in a row). Floods (more features than that) are kept
// out of the soak unless Options::floods is set: which of a flood's features find room depends on
// timing the golden back end does not model (docs/tm.md section 4, "What a flood leaves"), so only
// the kept pairs' subset relation can be checked then.
constexpr uint32_t kFeatFifoEntries = 1u << 13;
constexpr int kNoFloodPixels = static_cast<int>(kFeatFifoEntries - 3) / 3;
// STREAK_DATA (helios_top's STREAK_FIFO_LOG2 = 10): software reads a frame's records once its
// end is announced, so a frame with more records than this loses the excess (counted).
constexpr size_t kStreakDataRecords = size_t{1} << 10;

// Every ERR_CLEAR bit (docs/registers.md).
constexpr uint32_t kErrClearAll = static_cast<uint32_t>(
    hr::ErrClearHarris::put(1) | hr::ErrClearTm::put(1) | hr::ErrClearStreak::put(1) |
    hr::ErrClearPq::put(1) | hr::ErrClearTop::put(1) | hr::ErrClearCam::put(1));

struct Options {
    uint64_t seed_base = 0;  // shard i of n runs seeds seed_base + i, + i + n, + i + 2n, ...
    uint64_t shard = 0;
    uint64_t shards = 1;
    uint64_t count = 0;    // seeds per shard, 0: until the time budget is spent
    double seconds = 0;    // time budget: no seed starts after it (0: no budget)
    bool floods = false;   // allow frame pairs with more features than the matcher's FIFO
    bool verbose = false;  // every step of every seed
};

// The first difference between what the golden back end says and what the RTL delivered.
struct Mismatch : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The shipped photographs, read once per process (BGR).
struct Photos {
    std::vector<cv::Mat> bgr;
    Photos() {
        namespace v = helios::tb::vectors;
        for (const char* name : {"fruits_160x120.png", "aero1_640x480.png", "aero3_640x480.png"})
            bgr.push_back(v::load(name, v::Channels::kColor));
    }
};

// What one seed did, summed over seeds by main().
struct Totals {
    uint64_t seeds = 0, frames = 0, raw_frames = 0, faults = 0, resets = 0, writes = 0, cycles = 0;
    double worst_watchdog_use = 0;  // the largest fraction of its watchdog bound a frame took
    Totals& operator+=(const Totals& o) {
        seeds += o.seeds;
        frames += o.frames;
        raw_frames += o.raw_frames;
        faults += o.faults;
        resets += o.resets;
        writes += o.writes;
        cycles += o.cycles;
        worst_watchdog_use = std::max(worst_watchdog_use, o.worst_watchdog_use);
        return *this;
    }
};

template <class T>
void diff_list(std::string& out, const char* what, const std::vector<T>& want,
               const std::vector<T>& got) {
    if (want == got) return;
    const auto at = std::mismatch(want.begin(), want.end(), got.begin(), got.end());
    out += std::string(" ") + what + ": " + std::to_string(got.size()) + " instead of " +
           std::to_string(want.size()) + ", first difference at " +
           std::to_string(at.first - want.begin()) + ";";
}

// `sub` is `all` with some entries taken out, in order.
template <class T>
bool is_subsequence(const std::vector<T>& sub, const std::vector<T>& all) {
    auto it = all.begin();
    for (const T& x : sub) {
        it = std::find(it, all.end(), x);
        if (it == all.end()) return false;
        ++it;
    }
    return true;
}

std::string hex(uint32_t v) {
    char b[16];
    std::snprintf(b, sizeof b, "0x%x", v);
    return b;
}

// Every difference of two statuses, field by field.
std::string diff_status(const hs::Status& want, const hs::Status& got) {
    std::string out;
    hs::for_each_status_field([&](const char* name, auto field) {
        if (want.*field != got.*field)
            out += std::string(" status.") + name + " " + hex(got.*field) + " instead of " +
                   hex(want.*field) + ";";
    });
    return out;
}

// The settings that differ, for the log and a failure's message.
std::string changes(const hs::Settings& a, const hs::Settings& b) {
    std::string out;
    const auto field = [&](const char* name, long long x, long long y) {
        if (x != y)
            out += std::string(" ") + name + " " + std::to_string(x) + "->" + std::to_string(y);
    };
    field("threshold", a.harris_threshold, b.harris_threshold);
    field("nms", a.harris_nms, b.harris_nms);
    field("pq", a.features == hs::FeatureSource::kPriorityQueue,
          b.features == hs::FeatureSource::kPriorityQueue);
    field("pq_min_dist", a.pq_min_dist, b.pq_min_dist);
    field("search_dx", a.search_dx, b.search_dx);
    field("search_dy", a.search_dy, b.search_dy);
    field("pred_a", a.pred_a, b.pred_a);
    field("pred_b", a.pred_b, b.pred_b);
    field("color", a.color_enable, b.color_enable);
    field("mask", a.color_mask, b.color_mask);
    for (size_t c = 0; c < a.colors.size(); ++c)
        if (!(a.colors[c] == b.colors[c])) out += " box" + std::to_string(c);
    if (!(a.camera == b.camera)) out += " camera";
    return out.empty() ? " none" : out;
}

// What a well-formed frame's results must be beside the golden ones.
struct Expect {
    bool pairs = true;          // false: the pair list joins a broken frame into this one
    uint8_t cam_flags = 0;      // framing flags the frame itself or a fault it cut leaves
    std::vector<size_t> flips;  // pixels whose tlast is inverted (EOL faults)
    bool raw = false;           // through the sensor bus and the camera front end (no faults)
};

class Scenario {
public:
    Scenario(uint64_t seed, const Options& opt, const Photos& photos)
        : seed_(seed),
          opt_(opt),
          photos_(photos),
          rng_(seed),
          size_(draw_size()),
          rtl_(draw_device()) {
        s_.width = size_.width;
        s_.height = size_.height;
        s_ = mutate(s_, true);
        rtl_.configure(s_);
        fresh_golden();
        content_ = draw_content();
    }

    // The whole scenario; a mismatch or a hang throws, naming the step.
    Totals run() {
        const int steps = 8 + static_cast<int>(rng_() % 13);
        log("seed " + std::to_string(seed_) + ": " + std::to_string(size_.width) + "x" +
            std::to_string(size_.height) + ", " + std::to_string(steps) + " steps, " + stalls_ +
            ", settings:" + changes(hs::Settings{}, s_));
        for (step_ = 0; step_ < steps; ++step_) {
            const uint64_t r = rng_() % 100;
            if (r < 37) {
                frame("frame", {});
            } else if (r < 45) {
                Expect e;
                e.raw = true;
                frame("raw frame", e);
            } else if (r < 55) {
                settings_between_frames();
            } else if (r < 61) {
                settings_in_mid_frame();
            } else if (r < 67) {
                tlast_fault();
            } else if (r < 79) {
                camera_fault();
            } else if (r < 86) {
                soft_reset();
            } else if (r < 94) {
                clears_and_checks();
            } else {
                link_bytes();
            }
        }
        frame("last frame", {});
        clears_and_checks();
        link_check();
        t_.seeds = 1;
        t_.cycles = rtl_.cycle();
        return t_;
    }

    std::string where() const {
        return "seed " + std::to_string(seed_) + " step " + std::to_string(step_) + " (" + what_ +
               ")";
    }

private:
    enum class Content { kNoise, kBlurredNoise, kPhoto };
    struct ContentState {
        Content kind = Content::kPhoto;
        cv::Mat crop;  // kPhoto: the part of a photograph the camera sees, BGR
        int dx = 0, dy = 0;
        double sigma = 1;  // kBlurredNoise
    };

    uint32_t draw(uint32_t lo, uint32_t hi) {  // uniform in [lo, hi]
        return lo + static_cast<uint32_t>(rng_() % (uint64_t{hi} - lo + 1));
    }
    bool chance(unsigned percent) { return rng_() % 100 < percent; }

    cv::Size draw_size() {
        const int max_w = opt_.floods ? 160 : 96, max_h = opt_.floods ? 120 : 64;
        const int w = static_cast<int>(draw(hs::kMinFrameWidth, max_w));
        const int h_cap = opt_.floods ? max_h : std::min(max_h, kNoFloodPixels / w);
        return {w, static_cast<int>(draw(hs::kMinFrameHeight, h_cap))};
    }

    RtlDeviceOptions draw_device() {
        RtlDeviceOptions o;
        o.seed = seed_;
        // Cut frames read SRAM rows they never wrote (docs/framing.md section 4).
        o.sram_junk = true;
        if (chance(70)) {
            o.camera.idle = draw(1, 60) / 100.0;
            o.camera.max_burst = draw(1, 24);
            o.camera.seed = seed_;
        }
        if (chance(70)) {
            using Order = helios::tb::AxilTraffic::Order;
            o.bus.order = std::array{Order::kTogether, Order::kAddressFirst, Order::kDataFirst,
                                     Order::kRandom}[rng_() % 4];
            o.bus.gap = draw(0, 4);
            o.bus.bready_stall = draw(0, 50) / 100.0;
            o.bus.rready_stall = draw(0, 50) / 100.0;
            o.bus.pipelined = chance(50);
            o.bus.seed = seed_;
        }
        stalls_ = "camera idle " + std::to_string(o.camera.idle) + " burst " +
                  std::to_string(o.camera.max_burst) + ", bus rready " +
                  std::to_string(o.bus.rready_stall) + " bready " +
                  std::to_string(o.bus.bready_stall);
        camera_stretch_ = 1.0 + o.camera.idle * (o.camera.max_burst + 1) / 2.0;
        // A raw frame: its rows and vertical blanking in pixel clocks, each at most 4 clk
        // cycles (the default 4 enables in 15).
        raw_camera_cycles_ =
            4.0 * static_cast<double>(o.sensor_timing.frame_valid_time(size_.width, size_.height) +
                                      o.sensor_timing.vertical_blanking(size_.width));
        return o;
    }

    // Legal settings: each field redrawn with some chance (all of them at first).
    hs::Settings mutate(hs::Settings s, bool all) {
        const auto maybe = [&](unsigned percent) {
            return all || chance(percent);
        };
        if (maybe(30))
            // Mostly thresholds that leave features in small frames; now and then any.
            s.harris_threshold = static_cast<uint16_t>(chance(5)    ? draw(0, 8191)
                                                       : chance(50) ? draw(0, 60)
                                                                    : 0);
        if (maybe(20)) s.harris_nms = !chance(15);
        if (maybe(20))
            s.features =
                chance(70) ? hs::FeatureSource::kTemplateMatch : hs::FeatureSource::kPriorityQueue;
        if (maybe(20)) s.pq_min_dist = draw(0, 40);
        if (maybe(20)) {
            s.search_dx = static_cast<int>(draw(0, 16)) - 8;
            s.search_dy = static_cast<int>(draw(0, 16)) - 8;
        }
        if (maybe(15)) {
            s.pred_a = chance(50) ? 0 : static_cast<int>(draw(0, 4000)) - 2000;
            s.pred_b = chance(50) ? 0 : static_cast<int>(draw(0, 4000)) - 2000;
        }
        if (maybe(20)) s.color_enable = !chance(20);
        if (maybe(20)) s.color_mask = chance(35);
        for (hs::HsvBox& b : s.colors) {
            if (!maybe(20)) continue;
            if (chance(40)) {
                b = &b == &s.colors[0] ? hs::kRedBox : hs::kCyanBox;
                continue;
            }
            const auto range = [&](uint8_t& lo, uint8_t& hi, uint32_t max) {
                lo = static_cast<uint8_t>(draw(0, max));
                hi = static_cast<uint8_t>(draw(0, max));
            };
            b.enable = !chance(20);
            range(b.h_lo, b.h_hi, 179);  // h_lo > h_hi wraps through 0
            range(b.s_lo, b.s_hi, 255);
            range(b.v_lo, b.v_hi, 255);
        }
        if (maybe(10))
            for (uint16_t* g : {&s.camera.gains.r, &s.camera.gains.g, &s.camera.gains.b})
                *g = static_cast<uint16_t>(draw(0, (1u << hr::CamGain::width) - 1));
        hs::validate(s);
        return s;
    }

    ContentState draw_content() {
        ContentState c;
        const uint64_t r = rng_() % 100;
        c.kind = r < 20 ? Content::kNoise : r < 40 ? Content::kBlurredNoise : Content::kPhoto;
        c.sigma = 0.6 + draw(0, 25) / 10.0;
        const cv::Mat& photo = photos_.bgr[rng_() % photos_.bgr.size()];
        const int x = static_cast<int>(draw(0, static_cast<uint32_t>(photo.cols - size_.width)));
        const int y = static_cast<int>(draw(0, static_cast<uint32_t>(photo.rows - size_.height)));
        c.crop = photo(cv::Rect(x, y, size_.width, size_.height)).clone();
        return c;
    }

    // The camera's next frame: the scene moves by up to 2 pixels, or new noise; now and then
    // the camera looks at something else.
    // The next frame as the RGB565 camera sends it, or (raw) as the sensor reads it out behind
    // the colour filter the hardware is set to, in 10-bit words. Noise is drawn as words.
    std::vector<uint16_t> next_image(bool raw = false) {
        const cv::Mat rgb = next_rgb();
        if (rgb.empty()) {
            std::vector<uint16_t> f(static_cast<size_t>(size_.area()));
            const uint32_t mask = raw ? (1u << hs::kSensorBits) - 1 : 0xFFFFu;
            for (uint16_t& p : f) p = static_cast<uint16_t>(rng_() & mask);
            return f;
        }
        if (!raw) return helios::golden::rgb888_to_rgb565(rgb);
        const cv::Mat words = helios::golden::widen_raw(
            helios::golden::bayer_mosaic(rgb, s_.camera.pattern), hs::kSensorBits);
        return std::vector<uint16_t>(words.begin<uint16_t>(), words.end<uint16_t>());
    }

    // The next frame's picture (RGB), empty for noise content.
    cv::Mat next_rgb() {
        if (chance(10)) content_ = draw_content();
        ContentState& c = content_;
        if (c.kind == Content::kNoise) return {};
        cv::Mat rgb;
        if (c.kind == Content::kBlurredNoise) {
            cv::Mat m(size_, CV_8UC3);
            for (auto it = m.begin<cv::Vec3b>(); it != m.end<cv::Vec3b>(); ++it)
                *it = cv::Vec3b(static_cast<uint8_t>(rng_()), static_cast<uint8_t>(rng_()),
                                static_cast<uint8_t>(rng_()));
            cv::GaussianBlur(m, rgb, {0, 0}, c.sigma, c.sigma, cv::BORDER_REFLECT);
        } else {
            c.dx = std::clamp(c.dx + static_cast<int>(draw(0, 4)) - 2, -6, 6);
            c.dy = std::clamp(c.dy + static_cast<int>(draw(0, 4)) - 2, -6, 6);
            rgb = helios::tb::system::scene_rgb(c.crop, c.dx, c.dy, size_);
        }
        return rgb;
    }

    void fresh_golden() {
        golden_ = std::make_unique<GoldenDevice>();
        golden_->configure(s_);
        last_features_ = 0;
        flood_ = false;
        last_source_tm_ = false;
        fresh_matcher_ = true;
        matcher_may_finish_ = false;
    }

    void log(const std::string& line) const {
        if (opt_.verbose) {
            std::printf("  %s\n", line.c_str());
            std::fflush(stdout);
        }
    }
    void begin(const std::string& what) {
        what_ = what;
        log("step " + std::to_string(step_) + ": " + what);
    }

    // The matcher's search of `features` waiting (about 700 cycles each at P = 3,
    // docs/performance.md) and software's reads around it.
    static double matcher_work(uint32_t features) { return 1000.0 * features + 20'000.0; }

    // The bound on every wait of a frame: the camera's pixels (stretched by its idle cycles),
    // the matcher's work and software's reads of the results, times 4, plus 400,000.
    uint64_t watchdog(uint32_t features, size_t records, bool raw = false) const {
        const double camera =
            raw ? raw_camera_cycles_ : static_cast<double>(size_.area()) * camera_stretch_;
        const double estimate =
            camera + matcher_work(features) + 40.0 * static_cast<double>(records);
        return static_cast<uint64_t>(4 * estimate) + 400'000;
    }

    // One well-formed frame through both back ends, every result compared.
    void frame(const std::string& what, const Expect& e) {
        begin(what);
        // A sensor cannot wait: while the top holds the camera stream (the matcher still on the
        // frame before), its 32-pixel FIFO overflows and the frame is lost (ERR_CAM overflow,
        // CAM_BAD; seeds 25, 7000011, 7000351). A sensor set up for its frame rate has the
        // vertical blanking for that work; the soak gives it as idle cycles before a raw frame.
        if (e.raw) rtl_.idle(static_cast<uint64_t>(matcher_work(last_features_)));
        const std::vector<uint16_t> f = next_image(e.raw);
        hs::HardwareFrame g = e.raw ? golden_->process_raw(f) : golden_->process(f);
        const size_t records = g.streaks ? g.streaks->streaks.size() : 0;
        const uint64_t bound = watchdog(last_features_ + g.features, records, e.raw);
        rtl_.set_watchdog(bound);
        const uint64_t start = rtl_.cycle();
        const hs::HardwareFrame r = e.raw             ? rtl_.process_raw(f)
                                    : e.flips.empty() ? rtl_.process(f)
                                                      : rtl_.process_with_tlast_faults(f, e.flips);
        t_.worst_watchdog_use =
            std::max(t_.worst_watchdog_use, static_cast<double>(rtl_.cycle() - start) / bound);
        gates_open_ = true;
        color_gate_ = s_.color_enable;  // this frame's (a mid-frame write is for the next)
        log("  " + std::to_string(rtl_.last_stats().cycles) + " cycles, " +
            std::to_string(g.features) + " features, bound " + std::to_string(bound));
        // Floods (Options::floods): this frame's features came while the FIFO may have held
        // more than it has room for, so some may be lost (and counted); the pairs that join
        // them, next frame's, are then the golden ones with some taken out.
        const bool lossy_pairs = flood_;
        flood_ = last_features_ + g.features + 3 > kFeatFifoEntries;
        if (flood_ && !opt_.floods)
            throw std::logic_error("a feature flood with floods off (the frame size bound)");
        last_features_ = g.features;
        ++t_.frames;
        if (e.raw) ++t_.raw_frames;
        g.index = rtl_frames_++;

        if (e.cam_flags) {
            // A disabled color path sees no frame (its gate takes whole frames only).
            g.status.harris_frame_err = g.status.tm_frame_err = e.cam_flags;
            g.status.streak_frame_err = s_.color_enable ? e.cam_flags : 0;
            g.status.top_err = static_cast<uint16_t>(hr::ErrTopCamera::put(e.cam_flags));
        }
        std::string out;
        if (r.index != g.index)
            out += " index " + std::to_string(r.index) + " instead of " + std::to_string(g.index);
        if (r.features != g.features)
            out += " features " + std::to_string(r.features) + " instead of " +
                   std::to_string(g.features) + ";";
        if (e.pairs) {
            if (r.pairs.has_value() != g.pairs.has_value()) {
                out += " pairs present " + std::to_string(r.pairs.has_value()) + ";";
            } else if (g.pairs && lossy_pairs) {
                if (!is_subsequence(r.pairs->pairs, g.pairs->pairs) ||
                    r.pairs->dropped > g.pairs->dropped)
                    out += " pairs after a flood: not the golden ones minus the lost;";
            } else if (g.pairs) {
                diff_list(out, "pairs", g.pairs->pairs, r.pairs->pairs);
                if (r.pairs->dropped != g.pairs->dropped)
                    out += " pairs.dropped " + std::to_string(r.pairs->dropped) + " instead of " +
                           std::to_string(g.pairs->dropped) + ";";
            }
        }
        if (r.list.has_value() != g.list.has_value())
            out += " list present " + std::to_string(r.list.has_value()) + ";";
        else if (g.list)
            diff_list(out, "list", *g.list, *r.list);
        bool streaks_lost = false;
        if (r.streaks.has_value() != g.streaks.has_value()) {
            out += " streaks present " + std::to_string(r.streaks.has_value()) + ";";
        } else if (g.streaks) {
            const auto& want = *g.streaks;
            const auto& got = *r.streaks;
            if (want.streaks.size() > kStreakDataRecords) {
                // More than STREAK_DATA holds: the excess is dropped and counted, the frame's
                // end marked, its count the true one, the kept records the golden ones in order.
                const uint32_t lost = r.status.streak_dropped;
                if (!got.dropped || got.count != want.count ||
                    got.streaks.size() + lost != want.streaks.size() ||
                    !is_subsequence(got.streaks, want.streaks))
                    out += " streak overflow: " + std::to_string(got.streaks.size()) + " kept, " +
                           std::to_string(lost) + " lost of " +
                           std::to_string(want.streaks.size()) + ";";
                g.status.streak_dropped = lost;
                streaks_lost = true;
            } else {
                diff_list(out, "streaks", want.streaks, got.streaks);
                if (got.count != want.count || got.dropped != want.dropped)
                    out += " streak end " + std::to_string(got.count) + "/" +
                           std::to_string(got.dropped) + " instead of " +
                           std::to_string(want.count) + "/" + std::to_string(want.dropped) + ";";
            }
        }
        if (r.mask.has_value() != g.mask.has_value())
            out += " mask present " + std::to_string(r.mask.has_value()) + ";";
        else if (g.mask && !(*r.mask == *g.mask))
            out += " mask differs;";
        // The losses of a flood are counted as they happen, all before the frame's end.
        if (flood_) g.status.tm_overflow = r.status.tm_overflow;
        out += diff_status(g.status, r.status);
        if (!out.empty()) throw Mismatch("frame " + std::to_string(g.index) + ":" + out);

        if (lossy_pairs || flood_) counts_valid_ = false;  // CNT_PAIRS counts the kept ones
        // A priority-queue frame after a matcher frame: the matcher still joins the features of
        // the one before into this frame's image and counts those pairs (CNT_PAIRS,
        // CNT_TM_DROPPED), but software takes no pair list for it.
        // The first matcher frame after priority-queue frames can count a list that joins
        // features the golden back end never gave the matcher (seed 7000260), so a switch
        // either way leaves the counters unpredicted until the next CNT_CLEAR.
        const bool tm = s_.features == hs::FeatureSource::kTemplateMatch;
        if (tm != last_source_tm_ && !fresh_matcher_) counts_valid_ = false;
        fresh_matcher_ = false;
        // After a switch to the priority queue the matcher may finish its last list frames
        // later, after a CNT_CLEAR (seed 7000295); a pair list taken proves the older ones done.
        if (!tm && last_source_tm_) matcher_may_finish_ = true;
        if (tm && r.pairs) matcher_may_finish_ = false;
        last_source_tm_ = tm;
        if (counts_valid_) {
            ++sum_.frames;
            sum_.features += g.features;
            if (g.pairs && s_.features == hs::FeatureSource::kTemplateMatch) {
                sum_.pairs += g.pairs->pairs.size();
                sum_.tm_dropped += g.pairs->dropped;
            }
            if (g.streaks) sum_.streaks += r.streaks->streaks.size();
        }
        cam_errors_ += e.flips.size();
        if (flood_) {
            rtl_.write_reg(hr::kErrClear, static_cast<uint32_t>(hr::ErrClearTm::put(1)));
            ++t_.writes;
        }
        if (streaks_lost) {
            rtl_.write_reg(hr::kErrClear, static_cast<uint32_t>(hr::ErrClearStreak::put(1)));
            ++t_.writes;
        }
    }

    void settings_between_frames() {
        const hs::Settings next = mutate(s_, false);
        begin("settings:" + changes(s_, next));
        s_ = next;
        rtl_.configure(s_);
        golden_->configure(s_);
        ++t_.writes;
    }

    // Written while a frame streams in: the cores take them with the next frame's first pixel.
    void settings_in_mid_frame() {
        const hs::Settings next = mutate(s_, false);
        rtl_.configure_in_mid_frame(next);
        // The matcher samples its offsets per feature as it dispatches them (docs/tm.md section
        // 4, item 11): this frame's pairs are searched partly with the old ones, partly with the
        // new ones; the next frame's with the new ones alone.
        Expect e;
        e.pairs = next.search_dx == s_.search_dx && next.search_dy == s_.search_dy &&
                  next.pred_a == s_.pred_a && next.pred_b == s_.pred_b;
        frame("frame with settings written in its middle:" + changes(s_, next), e);
        s_ = next;
        golden_->configure(s_);
        ++t_.writes;
    }

    // A frame whose only faults are tlasts early or missing: every result the clean frame's,
    // the flags set for this frame (and cleared after it), one CNT_CAM_ERRORS count per beat.
    void tlast_fault() {
        Expect e;
        const size_t n = static_cast<size_t>(size_.area()), w = static_cast<size_t>(size_.width);
        const unsigned k = draw(1, 3);
        for (unsigned i = 0; i < k; ++i) {
            const size_t at = rng_() % n;
            if (std::find(e.flips.begin(), e.flips.end(), at) != e.flips.end()) continue;
            e.flips.push_back(at);
            e.cam_flags |= (at + 1) % w == 0 ? fr::kErrEolLate : fr::kErrEolEarly;
        }
        ++t_.faults;
        frame("frame with tlast faults at " + std::to_string(e.flips.size()) + " pixels", e);
    }

    // The camera faults of PG278 between two well-formed frames (docs/robustness.md section 1):
    // flagged in every framer, counted, and the next frame exact (its pairs only where the
    // frame before it was whole).
    void camera_fault() {
        enum Kind { kUnframed, kLongFrame, kShortFrame, kSofInMidFrame };
        static constexpr const char* kNames[] = {"unframed pixels", "long frame", "short frame",
                                                 "tuser in mid-frame"};
        const Kind kind = static_cast<Kind>(rng_() % 4);
        begin(std::string("camera fault: ") + kNames[kind]);
        ++t_.faults;
        const std::vector<uint16_t> bad = next_image();
        const size_t n = bad.size(), w = static_cast<size_t>(size_.width);
        std::vector<Beat> beats;
        const auto frame_beats = [&](size_t pixels) {
            for (size_t i = 0; i < pixels; ++i) beats.push_back({bad[i], (i + 1) % w == 0, i == 0});
        };
        uint32_t errors = 0;
        uint8_t flags = 0;
        switch (kind) {
            case kUnframed:
                errors = draw(1, 200);
                for (uint32_t i = 0; i < errors; ++i)
                    beats.push_back({rng_() & 0xFFFF, chance(10), false});
                flags = fr::kErrSofLate;
                break;
            case kLongFrame:
                frame_beats(n);
                errors = draw(1, 200);
                for (uint32_t i = 0; i < errors; ++i)
                    beats.push_back({rng_() & 0xFFFF, chance(10), false});
                flags = fr::kErrSofLate;
                break;
            case kShortFrame:
                frame_beats(draw(1, static_cast<uint32_t>(n - 1)));
                break;
            case kSofInMidFrame:
                frame_beats(draw(1, static_cast<uint32_t>(n - 1)));
                frame_beats(n);
                errors = 1;
                flags = fr::kErrSofEarly;
                break;
        }
        rtl_.set_watchdog(watchdog(last_features_ + static_cast<uint32_t>(2 * n), 2 * n));
        const FaultReport rep = rtl_.inject_camera(beats);
        const bool open = kind == kShortFrame;
        std::string out;
        const auto check = [&](const char* name, uint32_t got, uint32_t want) {
            if (got != want)
                out += std::string(" ") + name + " " + hex(got) + " instead of " + hex(want) + ";";
        };
        check("left open", rep.left_open, open);
        // Beats outside a frame reach a core only through a gate that passed the last frame:
        // after a (soft) reset the gates swallow everything up to the first tuser
        // (axis_frame_gate), so only ERR_TOP.CAMERA and CNT_CAM_ERRORS see such beats.
        const uint8_t core_flags = kind != kUnframed || gates_open_ ? flags : 0;
        const uint8_t color_flags =
            kind != kUnframed ? (s_.color_enable ? flags : 0) : (color_gate_ ? core_flags : 0);
        check("ERR_HARRIS", rep.err_harris, core_flags);
        check("ERR_TM.FRAME", static_cast<uint32_t>(hr::ErrFrame::get(rep.err_tm)), core_flags);
        check("ERR_TM.MARKER_LOST", static_cast<uint32_t>(hr::ErrTmMarkerLost::get(rep.err_tm)), 0);
        check("ERR_STREAK", rep.err_streak, color_flags);
        check("ERR_TOP", rep.err_top, static_cast<uint32_t>(hr::ErrTopCamera::put(flags)));
        check("CNT_CAM_ERRORS", rep.cam_errors, errors + static_cast<uint32_t>(cam_errors_));
        if (!out.empty()) throw Mismatch("fault report:" + out);
        // inject_camera cleared the flags and the counters.
        cam_errors_ = 0;
        if (kind != kUnframed) {
            gates_open_ = true;
            color_gate_ = s_.color_enable;
        }
        counts_valid_ = false;
        // A frame that came in whole is one the golden back end can see too: the next pairs
        // join it into the next frame. A frame left open is cut by the next one's tuser.
        if (kind == kLongFrame || kind == kSofInMidFrame) {
            const uint32_t before = last_features_;
            last_features_ = golden_->process(bad).features;
            last_features_ += before;  // both may still wait in the matcher's FIFO
        }
        Expect e;
        e.pairs = !open;
        if (open) e.cam_flags = fr::kErrSofEarly;
        frame("the frame after the fault", e);
        if (open) cam_errors_ = 1;  // the cut, counted in the frame after it (its flags cleared)
    }

    // CONTROL.SOFT_RESET at a random point of a frame's work: afterwards no stale result, and
    // the next frames equal a golden back end built anew.
    void soft_reset() {
        static constexpr const char* kNames[] = {"mid-frame", "mid-search", "mid-readout"};
        // A readout to cut needs a result software reads from a FIFO: a list (priority queue)
        // or streaks.
        const bool readout = s_.color_enable || s_.features == hs::FeatureSource::kPriorityQueue;
        const auto point = static_cast<AbortPoint>(rng_() % (readout ? 3 : 2));
        // The reset empties the UART queue too: firmware lets the link drain first.
        link_check();
        begin(std::string("soft reset ") + kNames[static_cast<int>(point)]);
        ++t_.resets;
        const std::vector<uint16_t> f = next_image();
        const size_t pixels = draw(1, static_cast<uint32_t>(f.size() - 1));
        rtl_.set_watchdog(watchdog(last_features_ + static_cast<uint32_t>(f.size()), f.size()));
        const bool cut = rtl_.abort(f, point, pixels);
        std::string out;
        if (!cut) out += " the reset cut no work;";
        for (const auto& [addr, name] :
             {std::pair{hr::kPairsFrame, "PAIRS_FRAME"}, std::pair{hr::kListLevel, "LIST_LEVEL"},
              std::pair{hr::kStreakLevel, "STREAK_LEVEL"}, std::pair{hr::kErrTop, "ERR_TOP"}}) {
            const uint32_t v = rtl_.read_reg(addr);
            if (v != 0) out += std::string(" ") + name + " " + hex(v) + " after the reset;";
        }
        if (!out.empty()) throw Mismatch(out);
        ++rtl_frames_;
        cam_errors_ = 0;
        counts_valid_ = false;
        gates_open_ = false;
        fresh_golden();
    }

    // Register writes that change nothing of a healthy device's state (ERR_CLEAR, IRQ_STATUS
    // with nothing pending) or restart the counters (CNT_CLEAR), then every flag, level and
    // counter read back against what the frames since say.
    void clears_and_checks() {
        begin("clears and register checks");
        if (chance(50)) {
            rtl_.write_reg(hr::kErrClear, static_cast<uint32_t>(rng_()) & kErrClearAll);
            ++t_.writes;
        }
        if (chance(30)) {
            rtl_.write_reg(hr::kIrqStatus, hr::kIrqAll);
            ++t_.writes;
        }
        const bool clear_counts = chance(50);
        if (clear_counts) {
            rtl_.write_reg(hr::kCntClear, 1);
            ++t_.writes;
        }
        std::string out;
        const auto expect = [&](uint32_t addr, const char* name, uint64_t want) {
            const uint32_t got = rtl_.read_reg(addr);
            if (got != want)
                out += std::string(" ") + name + " " + std::to_string(got) + " instead of " +
                       std::to_string(want) + ";";
        };
        for (const auto& [addr, name] :
             {std::pair{hr::kErrHarris, "ERR_HARRIS"}, std::pair{hr::kErrTm, "ERR_TM"},
              std::pair{hr::kErrStreak, "ERR_STREAK"}, std::pair{hr::kErrPq, "ERR_PQ"},
              std::pair{hr::kErrTop, "ERR_TOP"}, std::pair{hr::kCntTmOverflow, "CNT_TM_OVERFLOW"},
              std::pair{hr::kCntStreakDropped, "CNT_STREAK_DROPPED"},
              std::pair{hr::kCntListLost, "CNT_LIST_LOST"},
              std::pair{hr::kCntUartLost, "CNT_UART_LOST"},
              std::pair{hr::kCntMaskDropped, "CNT_MASK_DROPPED"},
              std::pair{hr::kListLevel, "LIST_LEVEL"}, std::pair{hr::kStreakLevel, "STREAK_LEVEL"}})
            expect(addr, name, 0);
        // With the priority queue serving, software takes no pair list, yet the matcher may still
        // be finishing the one that joins the last matcher frame's features (seed 6000077: two
        // short frames after the switch), so its PAIRS_DONE may stand; every other bit must not.
        const uint32_t irq = rtl_.read_reg(hr::kIrqStatus);
        const uint32_t idle_ok = s_.features == hs::FeatureSource::kPriorityQueue
                                     ? static_cast<uint32_t>(hr::IrqPairsDone::put(1))
                                     : 0u;
        if ((irq & ~idle_ok) != 0) out += " IRQ_STATUS " + std::to_string(irq) + " instead of 0;";
        if (irq & idle_ok) {
            rtl_.write_reg(hr::kIrqStatus, irq & idle_ok);
            ++t_.writes;
        }
        expect(hr::kCntCamErrors, "CNT_CAM_ERRORS", clear_counts ? 0 : cam_errors_);
        expect(hr::kFrameWidth, "FRAME_WIDTH", static_cast<uint32_t>(s_.width));
        expect(hr::kFrameHeight, "FRAME_HEIGHT", static_cast<uint32_t>(s_.height));
        expect(hr::kHarrisThreshold, "HARRIS_THRESHOLD", s_.harris_threshold);
        expect(hr::kPqMinDist, "PQ_MIN_DIST", s_.pq_min_dist);
        if (counts_valid_ && !clear_counts) {
            // Only well-formed frames since the counters started: the sums of the golden ones.
            expect(hr::kCntFrames, "CNT_FRAMES", sum_.frames);
            expect(hr::kCntFeatures, "CNT_FEATURES", sum_.features);
            if (!matcher_may_finish_) {
                expect(hr::kCntPairs, "CNT_PAIRS", sum_.pairs);
                expect(hr::kCntTmDropped, "CNT_TM_DROPPED", sum_.tm_dropped);
            }
            expect(hr::kCntStreaks, "CNT_STREAKS", sum_.streaks);
        }
        if (!out.empty()) throw Mismatch("registers:" + out);
        if (clear_counts) {
            cam_errors_ = 0;
            counts_valid_ = true;
            sum_ = {};
        }
    }

    // Bytes for the autopilot, written as firmware does (waiting for room in the queue); they
    // leave while the frames go on.
    void link_bytes() {
        begin("link bytes");
        std::vector<uint8_t> b(draw(1, 40));
        for (uint8_t& x : b) x = static_cast<uint8_t>(rng_());
        rtl_.send_link(b);
        sent_.insert(sent_.end(), b.begin(), b.end());
        t_.writes += b.size();
    }

    // Every byte sent arrived, in order, within the time the line needs for them.
    void link_check() {
        begin("link check");
        std::vector<uint8_t> got;
        const uint64_t byte_cycles = 10ull * hr::kUartDivDefault;
        for (uint64_t waited = 0; got.size() < sent_.size();) {
            const std::vector<uint8_t> more = rtl_.received_link();
            got.insert(got.end(), more.begin(), more.end());
            if (waited > (sent_.size() + 2) * byte_cycles) break;
            rtl_.idle(byte_cycles);
            waited += byte_cycles;
        }
        if (got != sent_)
            throw Mismatch("link: " + std::to_string(got.size()) + " bytes of " +
                           std::to_string(sent_.size()) + " (or different ones)");
        sent_.clear();
    }

    struct Sums {
        uint64_t frames = 0, features = 0, pairs = 0, tm_dropped = 0, streaks = 0;
    };

    uint64_t seed_;
    const Options& opt_;
    const Photos& photos_;
    std::mt19937_64 rng_;
    cv::Size size_;
    std::string stalls_;
    double camera_stretch_ = 1;
    double raw_camera_cycles_ = 0;
    RtlDevice rtl_;
    std::unique_ptr<GoldenDevice> golden_;
    hs::Settings s_;
    ContentState content_;
    uint32_t last_features_ = 0;       // features that may still wait in the matcher's FIFO
    bool flood_ = false;               // the last frame's features may have found the FIFO full
    bool last_source_tm_ = false;      // the last frame's features went to the matcher
    bool fresh_matcher_ = true;        // no frame since the (soft) reset: the matcher holds nothing
    bool matcher_may_finish_ = false;  // a list of the last matcher frame may still be counted
    uint64_t rtl_frames_ = 0;          // RtlDevice's frame index of the next frame
    uint64_t cam_errors_ = 0;          // CNT_CAM_ERRORS as the faults since its last clear say
    bool counts_valid_ = true;         // only well-formed frames since the counters started
    bool gates_open_ = false;          // a frame has passed the cores' gates since the last reset
    bool color_gate_ = false;          // and the color path's gate passed the last one
    Sums sum_;
    std::vector<uint8_t> sent_;
    int step_ = -1;
    std::string what_ = "set-up";
    Totals t_;
};

// Settings from the environment win over the command line, so that a CI job or `make soak`
// changes a run without reconfiguring: HELIOS_SOAK_SECONDS, HELIOS_SOAK_SEED_BASE.
void apply_environment(Options& o) {
    if (const char* s = std::getenv("HELIOS_SOAK_SECONDS"); s && *s) o.seconds = std::stod(s);
    if (const char* s = std::getenv("HELIOS_SOAK_SEED_BASE"); s && *s) o.seed_base = std::stoull(s);
    if (const char* s = std::getenv("HELIOS_SOAK_FLOODS"); s && *s)
        o.floods = std::string(s) == "1";
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app{
        "The system top's soak run: random scenarios, every well-formed frame against "
        "the golden back end (docs/robustness.md). HELIOS_SEED=<n> reruns one seed."};
    app.add_option("--seed-base", o.seed_base, "first seed of shard 0 (HELIOS_SOAK_SEED_BASE)");
    app.add_option("--shard", o.shard, "this shard's index, 0..shards-1");
    app.add_option("--shards", o.shards, "shards that split the seeds")->check(CLI::PositiveNumber);
    app.add_option("--count", o.count, "seeds to run (0: until --seconds are spent)");
    app.add_option("--seconds", o.seconds,
                   "time budget: no seed starts after it (HELIOS_SOAK_SECONDS)");
    app.add_flag("--floods", o.floods,
                 "allow frames whose features flood the matcher's FIFO (HELIOS_SOAK_FLOODS=1)");
    app.add_flag("-v,--verbose", o.verbose, "print every step");
    CLI11_PARSE(app, argc, argv);
    try {
        apply_environment(o);
        if (o.shard >= o.shards) throw std::invalid_argument("--shard must be below --shards");
        if (o.count == 0 && o.seconds <= 0)
            throw std::invalid_argument("give --count or --seconds (a soak needs an end)");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "test_system_soak: %s\n", e.what());
        return 2;
    }
    const char* only = std::getenv("HELIOS_SEED");
    const bool one = only && *only;
    const uint64_t first = one ? helios::tb::seed_from_env(0) : o.seed_base + o.shard;

    const Photos photos;
    const auto t0 = std::chrono::steady_clock::now();
    const auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    Totals total;
    std::vector<uint64_t> failed;
    uint64_t seed = first;
    for (uint64_t k = 0;; ++k, seed += o.shards) {
        if (one ? k == 1 : (o.count ? k == o.count : elapsed() >= o.seconds)) break;
        const double t = elapsed();
        std::optional<Scenario> sc;
        try {
            sc.emplace(seed, o, photos);
            const Totals r = sc->run();
            total += r;
            std::printf(
                "seed %llu: ok, %llu frames (%llu raw), %llu faults, %llu resets, %llu writes, "
                "%llu cycles, %.1f s\n",
                static_cast<unsigned long long>(seed), static_cast<unsigned long long>(r.frames),
                static_cast<unsigned long long>(r.raw_frames),
                static_cast<unsigned long long>(r.faults),
                static_cast<unsigned long long>(r.resets),
                static_cast<unsigned long long>(r.writes),
                static_cast<unsigned long long>(r.cycles), elapsed() - t);
        } catch (const std::exception& e) {
            failed.push_back(seed);
            std::printf("seed %llu: FAIL at %s: %s\n  rerun: HELIOS_SEED=%llu %s --count 1 -v\n",
                        static_cast<unsigned long long>(seed), sc ? sc->where().c_str() : "set-up",
                        e.what(), static_cast<unsigned long long>(seed), argv[0]);
        }
        std::fflush(stdout);
    }
    const double secs = elapsed();
    std::printf(
        "soak: %llu seeds from %llu step %llu, %llu frames (%llu raw), %llu faults, %llu resets, "
        "%llu register writes, %llu cycles, %.1f s (%.0f frames/min), worst watchdog "
        "use %.3f: %s\n",
        static_cast<unsigned long long>(total.seeds + failed.size()),
        static_cast<unsigned long long>(first), static_cast<unsigned long long>(o.shards),
        static_cast<unsigned long long>(total.frames),
        static_cast<unsigned long long>(total.raw_frames),
        static_cast<unsigned long long>(total.faults),
        static_cast<unsigned long long>(total.resets),
        static_cast<unsigned long long>(total.writes),
        static_cast<unsigned long long>(total.cycles), secs,
        secs > 0 ? 60.0 * static_cast<double>(total.frames) / secs : 0.0, total.worst_watchdog_use,
        failed.empty() ? "PASS" : "FAIL");
    for (uint64_t f : failed)
        std::printf("soak: failed seed %llu\n", static_cast<unsigned long long>(f));
    return failed.empty() ? 0 : 1;
}
