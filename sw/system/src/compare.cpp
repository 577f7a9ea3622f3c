// SPDX-License-Identifier: Apache-2.0
// Field-by-field comparison of two frame records, stopping at the first difference.
#include "helios/sw/system/compare.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string_view>

namespace helios::sw::system {
namespace {

std::string str(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}
std::string str(uint64_t v) {
    return std::to_string(v);
}
std::string str(int64_t v) {
    return std::to_string(v);
}
std::string str(int v) {
    return std::to_string(v);
}
std::string str(uint32_t v) {
    return std::to_string(v);
}
std::string str(bool v) {
    return v ? "true" : "false";
}
std::string str(const std::string& v) {
    return v;
}

// Collects the first difference; later checks are skipped once one is found.
class Diff {
public:
    explicit Diff(uint64_t frame) { m_.frame = frame; }
    bool found() const { return found_; }
    const Mismatch& mismatch() const { return m_; }

    template <typename T>
    void field(std::string_view block, const std::string& item, const T& a, const T& b) {
        if (found_ || a == b) return;
        found_ = true;
        m_.block = block;
        m_.item = item;
        m_.expected = str(a);
        m_.actual = str(b);
    }
    // Two optionals: present on one side only is a difference of presence.
    template <typename T, typename F>
    void optional(std::string_view block, const std::string& item, const std::optional<T>& a,
                  const std::optional<T>& b, F&& each) {
        if (found_) return;
        if (a.has_value() != b.has_value()) {
            found_ = true;
            m_.block = block;
            m_.item = item;
            m_.expected = a ? "present" : "absent";
            m_.actual = b ? "present" : "absent";
            return;
        }
        if (a) each(*a, *b);
    }
    // Sizes first, then each pair of entries.
    template <typename V, typename F>
    void list(std::string_view block, const std::string& item, const V& a, const V& b, F&& each) {
        field(block, item.empty() ? std::string("size") : item + ".size",
              static_cast<uint64_t>(a.size()), static_cast<uint64_t>(b.size()));
        for (std::size_t i = 0; i < a.size() && !found_; ++i)
            each(item.empty() ? std::to_string(i) : item + "." + std::to_string(i), a[i], b[i]);
    }
    void similarity(std::string_view block, const std::string& item, const Similarity& a,
                    const Similarity& b) {
        field(block, item + ".theta", a.theta, b.theta);
        field(block, item + ".scale", a.scale, b.scale);
        field(block, item + ".tx", a.tx, b.tx);
        field(block, item + ".ty", a.ty, b.ty);
    }
    void point(std::string_view block, const std::string& item, const Point2& a, const Point2& b) {
        field(block, item + ".x", a.x, b.x);
        field(block, item + ".y", a.y, b.y);
    }

private:
    Mismatch m_;
    bool found_ = false;
};

void hardware(Diff& d, const HardwareFrame& a, const HardwareFrame& b) {
    d.field("frame", "index", a.index, b.index);
    d.field("features", "count", a.features, b.features);
    d.optional("pairs", "list", a.pairs, b.pairs, [&](const PairList& pa, const PairList& pb) {
        d.field("pairs", "dropped", pa.dropped, pb.dropped);
        d.list("pairs", "", pa.pairs, pb.pairs,
               [&](const std::string& i, const formats::tm::Pair& x, const formats::tm::Pair& y) {
                   d.field("pairs", i + ".x", x.x, y.x);
                   d.field("pairs", i + ".y", x.y, y.y);
                   d.field("pairs", i + ".x2", x.x2, y.x2);
                   d.field("pairs", i + ".y2", x.y2, y.y2);
                   d.field("pairs", i + ".ssd", x.ssd, y.ssd);
                   static constexpr const char* kNbr[4] = {"left", "right", "up", "down"};
                   for (int k = 0; k < 4; ++k)
                       d.field("pairs", i + ".ssd_" + kNbr[k], x.ssd_nbr[k], y.ssd_nbr[k]);
                   d.field("pairs", i + ".nbr_valid", uint32_t{x.nbr_valid}, uint32_t{y.nbr_valid});
               });
    });
    d.optional("list", "list", a.list, b.list, [&](const auto& la, const auto& lb) {
        d.list("list", "", la, lb,
               [&](const std::string& i, const formats::Feature& x, const formats::Feature& y) {
                   d.field("list", i + ".strength", x.strength, y.strength);
                   d.field("list", i + ".x", x.x, y.x);
                   d.field("list", i + ".y", x.y, y.y);
               });
    });
    d.optional("streaks", "frame", a.streaks, b.streaks,
               [&](const color::StreakFrame& sa, const color::StreakFrame& sb) {
                   d.field("streaks", "count", sa.count, sb.count);
                   d.field("streaks", "dropped", sa.dropped, sb.dropped);
                   d.list(
                       "streaks", "", sa.streaks, sb.streaks,
                       [&](const std::string& i, const color::Streak& x, const color::Streak& y) {
                           d.field("streaks", i + ".color", x.color, y.color);
                           d.field("streaks", i + ".y", x.y, y.y);
                           d.field("streaks", i + ".x_start", x.x_start, y.x_start);
                           d.field("streaks", i + ".x_end", x.x_end, y.x_end);
                       });
               });
    d.optional("mask", "image", a.mask, b.mask, [&](const GrayImage& ma, const GrayImage& mb) {
        d.field("mask", "width", ma.width, mb.width);
        d.field("mask", "height", ma.height, mb.height);
        d.list("mask", "pixel", ma.pixels, mb.pixels,
               [&](const std::string& i, uint8_t x, uint8_t y) {
                   d.field("mask", i, uint32_t{x}, uint32_t{y});
               });
    });
    for_each_status_field([&](const char* name, auto field) {
        d.field("status", name, uint32_t{a.status.*field}, uint32_t{b.status.*field});
    });
}

void hover(Diff& d, const HoverRecord& a, const HoverRecord& b) {
    d.field("hover", "ran", a.ran, b.ran);
    d.list("hover", "points", a.points, b.points,
           [&](const std::string& i, const PointPair& x, const PointPair& y) {
               d.point("hover", i + ".from", x.from(), y.from());
               d.point("hover", i + ".to", x.to(), y.to());
           });
    d.field("hover", "status", std::string(to_string(a.status)), std::string(to_string(b.status)));
    d.optional(
        "hover", "estimate", a.estimate, b.estimate,
        [&](const Similarity& x, const Similarity& y) { d.similarity("hover", "estimate", x, y); });
    d.list("hover", "inliers", a.inliers, b.inliers,
           [&](const std::string& i, std::size_t x, std::size_t y) {
               d.field("hover", i, static_cast<uint64_t>(x), static_cast<uint64_t>(y));
           });
    d.similarity("hover", "accumulated", a.sample.cumulative, b.sample.cumulative);
    d.similarity("hover", "hold_pose", a.hold_pose, b.hold_pose);
}

void track(Diff& d, const TrackRecord& a, const TrackRecord& b) {
    d.field("track", "ran", a.ran, b.ran);
    d.list("track", "components", a.components, b.components,
           [&](const std::string& i, const color::Component& x, const color::Component& y) {
               d.field("track", i + ".color", x.color, y.color);
               d.field("track", i + ".x_min", x.x_min, y.x_min);
               d.field("track", i + ".x_max", x.x_max, y.x_max);
               d.field("track", i + ".y_min", x.y_min, y.y_min);
               d.field("track", i + ".y_max", x.y_max, y.y_max);
               d.field("track", i + ".mass", x.mass, y.mass);
           });
    for (std::size_t k = 0; k < 2; ++k) {
        const std::string dot = "dot" + std::to_string(k);
        d.optional(
            "track", dot + ".measured", a.measured[k], b.measured[k],
            [&](const Point2& x, const Point2& y) { d.point("track", dot + ".measured", x, y); });
        const DotEstimate& x = a.target.dots[k];
        const DotEstimate& y = b.target.dots[k];
        d.field("track", dot + ".valid", x.valid, y.valid);
        d.field("track", dot + ".status", static_cast<int>(x.status), static_cast<int>(y.status));
        d.point("track", dot + ".filtered", x.position, y.position);
    }
    d.field("track", "target.valid", a.target.valid, b.target.valid);
    d.similarity("track", "target.pose", a.target.reference_to_current,
                 b.target.reference_to_current);
}

}  // namespace

std::string Mismatch::describe(const std::string& expected_name,
                               const std::string& actual_name) const {
    std::ostringstream o;
    o << "frame " << frame << ", block " << block << ", item " << item << ": " << expected_name
      << " " << expected << ", " << actual_name << " " << actual;
    if (cycles) o << " (the frame took " << cycles << " cycles)";
    return o.str();
}

std::optional<Mismatch> compare_records(const FrameRecord& a, const FrameRecord& b) {
    Diff d(a.frame);
    d.field("frame", "number", a.frame, b.frame);
    hardware(d, a.hw, b.hw);
    hover(d, a.hover, b.hover);
    track(d, a.track, b.track);
    d.field("mode", "mode", std::string(to_string(a.mode)), std::string(to_string(b.mode)));
    d.field("mode", "switched", a.switched, b.switched);
    d.field("setpoint", "valid", a.setpoint.valid, b.setpoint.valid);
    d.field("setpoint", "pitch", a.setpoint.pitch, b.setpoint.pitch);
    d.field("setpoint", "roll", a.setpoint.roll, b.setpoint.roll);
    d.field("setpoint", "yaw", a.setpoint.yaw, b.setpoint.yaw);
    d.field("setpoint", "altitude", a.setpoint.altitude_m, b.setpoint.altitude_m);
    d.list("packet", "byte", a.packet_bytes, b.packet_bytes,
           [&](const std::string& i, uint8_t x, uint8_t y) {
               d.field("packet", i, uint32_t{x}, uint32_t{y});
           });
    if (!d.found()) return std::nullopt;
    Mismatch m = d.mismatch();
    m.cycles = a.hw.cycles ? a.hw.cycles : b.hw.cycles;
    return m;
}

std::optional<Mismatch> LinkComparison::push(const FrameRecord& a, const FrameRecord& b) {
    expected_.insert(expected_.end(), a.link_received.begin(), a.link_received.end());
    actual_.insert(actual_.end(), b.link_received.begin(), b.link_received.end());
    const std::size_t n = std::min(expected_.size(), actual_.size());
    for (; checked_ < n; ++checked_)
        if (expected_[checked_] != actual_[checked_]) {
            Mismatch m;
            m.frame = a.frame;
            m.block = "link";
            m.item = "received byte " + std::to_string(checked_);
            m.expected = std::to_string(expected_[checked_]);
            m.actual = std::to_string(actual_[checked_]);
            m.cycles = a.hw.cycles ? a.hw.cycles : b.hw.cycles;
            return m;
        }
    return std::nullopt;
}

}  // namespace helios::sw::system
