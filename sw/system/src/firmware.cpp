// SPDX-License-Identifier: Apache-2.0
// The main loop per frame: configure, process, estimate, decide the mode, send the setpoints.
#include "helios/sw/system/firmware.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

#include "helios/sw/estimation/two_point_similarity.hpp"
#include "helios/sw/pq/correlate.hpp"

namespace helios::sw::system {

const char* to_string(Mode m) {
    return m == Mode::kHover ? "hover" : "track";
}

Firmware::Firmware(Device& device, FirmwareConfig config)
    : device_(device),
      cfg_(std::move(config)),
      mode_(cfg_.start_mode),
      hover_(cfg_.ransac, cfg_.keyframe),
      target_(cfg_.target) {
    if (cfg_.switching.acquire_frames < 1 || cfg_.switching.lose_frames < 1)
        throw std::invalid_argument(
            "helios::sw::system::Firmware: acquire_frames and lose_frames must be >= 1");
}

FrameRecord Firmware::step(std::span<const uint16_t> rgb565, int width, int height) {
    return step_frame(rgb565, width, height, false);
}

FrameRecord Firmware::step_raw(std::span<const uint16_t> raw, int width, int height) {
    return step_frame(raw, width, height, true);
}

FrameRecord Firmware::step_frame(std::span<const uint16_t> pixels, int width, int height,
                                 bool raw) {
    Settings s = cfg_.settings;
    s.width = width;
    s.height = height;
    if (cfg_.predict_search) {
        s.search_dx = next_search_.dx;
        s.search_dy = next_search_.dy;
        s.pred_a = next_search_.a;
        s.pred_b = next_search_.b;
    }
    // Registers are written only when something changed, as firmware would between frames.
    if (!configured_ || *configured_ != s) {
        device_.configure(s);
        configured_ = s;
    }
    FrameRecord rec;
    rec.frame = frame_;
    rec.settings = s;
    rec.hw = raw ? device_.process_raw(pixels) : device_.process(pixels);
    run_hover(rec.hw, rec);
    run_track(rec.hw, rec);
    decide_mode(rec);
    send_setpoint(rec);
    next_search_ = predicted_search(rec);
    ++frame_;
    return rec;
}

void Firmware::run_hover(const HardwareFrame& hw, FrameRecord& rec) {
    HoverRecord& h = rec.hover;
    if (hw.pairs) {
        h.ran = true;
        // The gradient refinement and the keyframe read their windows from the matcher's two
        // images.
        std::array<GrayImage, 2> im;
        if (cfg_.ransac.gradient.enable || cfg_.keyframe.enable) im = device_.matcher_images();
        const ImagePair images{{im[0].pixels, im[0].width, im[0].height},
                               {im[1].pixels, im[1].width, im[1].height}};
        hover_.push(std::span<const formats::tm::Pair>(hw.pairs->pairs), images);
        h.points = hover_.last_ransac().points;
    } else if (hw.list) {
        // Thesis 3.4.1: the priority queue's list of this frame correlated with the previous
        // one by minimum distance; the first list has nothing to pair with.
        h.ran = prev_list_.has_value();
        if (prev_list_) {
            const uint32_t min_dist = rec.settings.pq_min_dist;
            for (const pq::Match& m : pq::correlate(*prev_list_, *hw.list, min_dist)) {
                const formats::Feature& a = (*prev_list_)[m.prev];
                const formats::Feature& b = (*hw.list)[m.cur];
                h.points.push_back({static_cast<double>(a.x), static_cast<double>(a.y),
                                    static_cast<double>(b.x), static_cast<double>(b.y)});
            }
        }
        prev_list_ = *hw.list;
        hover_.push(std::span<const PointPair>(h.points));
    } else {
        // No correspondences this frame: the accumulator holds still (an identity step).
        hover_.push(std::span<const PointPair>{});
    }
    const RansacResult& r = hover_.last_ransac();
    h.status = r.status;
    h.estimate = r.estimate;
    h.inliers = r.inliers;
    h.sample = hover_.accumulator().last();
    h.hold_pose = h.sample.cumulative.compose(hold_origin_.inverse());
}

SearchPrediction Firmware::predicted_search(const FrameRecord& rec) const {
    if (!cfg_.predict_search) return {};
    // Constant velocity: the next frame pair moves as the last did. In target mode the target's
    // dots say it best (each one's filtered position plus the velocity its filter used, eq.
    // 5.14), as long as they are far enough apart to fix a rotation.
    if (rec.mode == Mode::kTrack) {
        const auto& d = rec.track.target.dots;
        if (d[0].valid && d[1].valid) {
            const auto ahead = [](const DotEstimate& e) {
                return pair_from_points(e.position,
                                        {e.position.x + e.velocity.x, e.position.y + e.velocity.y});
            };
            if (const auto s = similarity_from_two_pairs(ahead(d[0]), ahead(d[1]), 2.0))
                return search_prediction(*s);
        }
    }
    // The hover step (from the keyframe where there is one), not the frame-to-frame estimate.
    if (rec.hover.sample.measured) return search_prediction(rec.hover.sample.step);
    return {};
}

void Firmware::run_track(const HardwareFrame& hw, FrameRecord& rec) {
    TrackRecord& t = rec.track;
    if (!hw.streaks) return;
    t.ran = true;
    t.components = color::connected_components(hw.streaks->streaks, cfg_.components);
    for (const color::Component& c : t.components) {
        if (c.color < 0 || c.color > 1 || c.mass < cfg_.target.min_mass) continue;
        auto& best = t.dots[static_cast<std::size_t>(c.color)];
        // The heaviest component of a colour is the dot; equal masses keep the first.
        if (!best || c.mass > best->mass) best = c;
    }
    t.target = target_.step(t.dots[0], t.dots[1]);
    for (std::size_t d = 0; d < 2; ++d) {
        if (!t.dots[d]) continue;
        const color::Component& c = *t.dots[d];
        const Point2 centre = cfg_.target.centre == DotCentre::kBoundingBox
                                  ? Point2{c.box_x, c.box_y}
                                  : Point2{c.centroid_x, c.centroid_y};
        t.measured[d] = cfg_.target.undistort ? cfg_.target.undistort(centre) : centre;
    }
}

void Firmware::decide_mode(FrameRecord& rec) {
    const bool both = rec.track.dots[0] && rec.track.dots[1];
    const bool any = rec.track.dots[0] || rec.track.dots[1];
    seen_both_run_ = both ? seen_both_run_ + 1 : 0;
    unseen_run_ = any ? 0 : unseen_run_ + 1;
    if (cfg_.switching.enabled) {
        if (mode_ == Mode::kHover && seen_both_run_ >= cfg_.switching.acquire_frames) {
            mode_ = Mode::kTrack;
            rec.switched = true;
            // The target's reference is the first frame of this visit with both dots inliers.
            target_.reset_reference();
        } else if (mode_ == Mode::kTrack && unseen_run_ >= cfg_.switching.lose_frames) {
            mode_ = Mode::kHover;
            rec.switched = true;
            // Hold over the scene as it is now, not where hover mode was last left.
            hold_origin_ = rec.hover.sample.cumulative;
            rec.hover.hold_pose = Similarity::identity();
        }
    }
    rec.mode = mode_;
}

void Firmware::send_setpoint(FrameRecord& rec) {
    const Point2 centre{rec.settings.width / 2.0, rec.settings.height / 2.0};
    uint8_t flags = 0;
    if (rec.mode == Mode::kHover) {
        // Steer back to where hover began; a frame without an estimate sends a level attitude.
        const std::optional<Similarity> pose =
            rec.hover.estimate ? std::optional<Similarity>(rec.hover.hold_pose) : std::nullopt;
        rec.setpoint = compute_setpoint(pose, centre, centre, cfg_.gains);
    } else {
        flags |= kFlagTargetMode;
        const TargetEstimate& te = rec.track.target;
        std::optional<Similarity> pose;
        Point2 aim = centre;
        const std::optional<std::array<Point2, 2>> ref = target_.reference();
        if (te.valid && ref) {
            pose = te.reference_to_current;
            aim = {((*ref)[0].x + (*ref)[1].x) / 2.0, ((*ref)[0].y + (*ref)[1].y) / 2.0};
        }
        rec.setpoint = compute_setpoint(pose, aim, centre, cfg_.gains);
        for (const DotEstimate& d : te.dots)
            if (d.status != DotStatus::kInlier) flags |= kFlagCoasting;
    }
    rec.packet =
        make_setpoint_packet(rec.setpoint, static_cast<uint16_t>(rec.frame & 0xFFFF), flags);
    const auto bytes = encode_setpoint(rec.packet);
    rec.packet_bytes.assign(bytes.begin(), bytes.end());
    device_.send_link(rec.packet_bytes);
    rec.link_received = device_.received_link();
}

}  // namespace helios::sw::system
