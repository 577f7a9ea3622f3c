// SPDX-License-Identifier: Apache-2.0
// Frame generation of the built-in scenarios: a moving view of a photograph (helios::
// experiments::Scene), target dots, an occluder, lens distortion.
#include "run_scenario.hpp"

#include <cmath>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "helios/experiments/motion.hpp"
#include "helios/experiments/scene.hpp"

namespace helios::app {

namespace {

using sw::Point2;
using sw::Similarity;

constexpr double kDeg = std::numbers::pi / 180.0;
const cv::Size kFrame{320, 240};

cv::Mat load_vector(const std::string& name) {
    const std::string path = std::string(HELIOS_VECTORS_DIR) + "/" + name;
    cv::Mat m = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (m.empty()) throw InputError("'" + path + "' (a built-in scenario's photograph) is missing");
    return m;
}

// Frame 0 -> frame k for every k; every pose is checked against the photograph's border. The
// photograph is rendered `margin` pixels larger than the frame on every side, so that a lens
// can bend pixels from outside the frame into it; pose k is given in frame pixels.
class GeneratedSource : public FrameSource {
public:
    GeneratedSource(std::string name, const cv::Mat& photo, std::vector<Similarity> poses,
                    double view_scale, cv::Size margin)
        : name_(std::move(name)),
          margin_(margin),
          scene_(photo, {kFrame.width + 2 * margin.width, kFrame.height + 2 * margin.height},
                 view_scale),
          poses_(std::move(poses)) {
        for (std::size_t k = 0; k < poses_.size(); ++k)
            if (!scene_.covers(rendered(k)))
                throw std::logic_error("scenario " + name_ + ": frame " + std::to_string(k) +
                                       " would show the photograph's border");
    }
    std::string describe() const override {
        return "built-in scenario '" + name_ + "' (" + std::to_string(poses_.size()) +
               " frames of " + std::to_string(kFrame.width) + "x" + std::to_string(kFrame.height) +
               ")";
    }
    std::string kind() const override { return "scenario"; }
    std::size_t size_hint() const override { return poses_.size(); }
    std::optional<InputFrame> next() override {
        if (k_ >= poses_.size()) return std::nullopt;
        const std::size_t k = k_++;
        cv::Mat big;
        cv::cvtColor(scene_.render(rendered(k)), big, cv::COLOR_GRAY2BGR);
        decorate(k, big);
        return to_camera_frame(finish(big), name_ + " frame " + std::to_string(k));
    }
    std::optional<GroundTruth> truth(std::size_t k) const override {
        if (k >= poses_.size()) return std::nullopt;
        GroundTruth t;
        t.cumulative = poses_[k];
        if (k > 0) t.step = poses_[k].compose(poses_[k - 1].inverse());
        dots(k, t);
        return t;
    }

protected:
    // Draws on the enlarged rendering; frame pixel p is at p + margin there.
    virtual void decorate(std::size_t, cv::Mat&) const {}
    // The camera's frame from the enlarged rendering.
    virtual cv::Mat finish(const cv::Mat& big) const {
        return big(cv::Rect(margin_.width, margin_.height, kFrame.width, kFrame.height)).clone();
    }
    virtual void dots(std::size_t, GroundTruth&) const {}
    const std::vector<Similarity>& poses() const { return poses_; }
    cv::Size margin() const { return margin_; }

private:
    // Pose k in the enlarged rendering's pixels: shift to frame pixels, move, shift back.
    Similarity rendered(std::size_t k) const {
        const Similarity to_big{0.0, 1.0, static_cast<double>(margin_.width),
                                static_cast<double>(margin_.height)};
        return to_big.compose(poses_[k].compose(to_big.inverse()));
    }

    std::string name_;
    cv::Size margin_;
    experiments::Scene scene_;
    std::vector<Similarity> poses_;
    std::size_t k_ = 0;
};

std::vector<Similarity> cumulate(const std::vector<Similarity>& steps) {
    std::vector<Similarity> poses{Similarity::identity()};
    for (const Similarity& s : steps) poses.push_back(s.compose(poses.back()));
    return poses;
}

std::unique_ptr<FrameSource> hover() {
    // Three legs with smooth starts and stops (experiments::speed_profile): drift right and up
    // while turning clockwise and descending (the scene grows), then back past the start, then
    // a last turn; peak steps of about 0.3 degrees, 0.4 % and 0.8 px per frame.
    const std::vector<experiments::Leg> legs{{30, 6.0 * kDeg, +0.08, 14.0, -9.0},
                                             {30, -4.0 * kDeg, -0.06, -18.0, 12.0},
                                             {29, 3.0 * kDeg, +0.04, 9.0, 5.0}};
    const Point2 centre{(kFrame.width - 1) / 2.0, (kFrame.height - 1) / 2.0};
    const experiments::Motion m = experiments::build_motion(centre, legs);
    return std::make_unique<GeneratedSource>("hover", load_vector("aero1_640x480.png"),
                                             cumulate(m.steps), 1.0, cv::Size(0, 0));
}

// The target: dots fixed on the ground, seen through the moving view and the lens.
class TrackSource : public GeneratedSource {
public:
    static constexpr std::size_t kFrames = 120;
    static constexpr int kRadius = 7;
    // The background at 1.5x (its detail is not what this scenario is about) leaves room for
    // the circle and a lens margin; 48 x 36 px cover what the lens bends into the corners.
    TrackSource(const cv::Mat& photo, std::vector<Similarity> poses)
        : GeneratedSource("track", photo, std::move(poses), 1.5, cv::Size(48, 36)),
          lens_(scenario_lens()) {
        // The distorted frame at pixel p shows the undistorted one at lens.undistort(p).
        map_x_.create(kFrame, CV_32FC1);
        map_y_.create(kFrame, CV_32FC1);
        for (int y = 0; y < kFrame.height; ++y)
            for (int x = 0; x < kFrame.width; ++x) {
                const Point2 u = lens_.undistort({static_cast<double>(x), static_cast<double>(y)});
                map_x_.at<float>(y, x) = static_cast<float>(u.x + margin().width);
                map_y_.at<float>(y, x) = static_cast<float>(u.y + margin().height);
            }
    }

    // Where dot d is in frame k (undistorted pixels), in view or not.
    Point2 dot(std::size_t k, int d) const { return poses()[k].apply(kDots[d]); }
    // The cyan dot is hidden by a dark object passing over it in these frames.
    static bool occluded(std::size_t k) { return k >= 20 && k < 28; }

protected:
    void decorate(std::size_t k, cv::Mat& big) const override {
        // Thesis colours: red and cyan, well inside the default HSV boxes (docs/color.md).
        static const cv::Scalar kBgr[2] = {cv::Scalar(40, 40, 220), cv::Scalar(220, 210, 40)};
        const double mx = margin().width, my = margin().height;
        for (int d = 0; d < 2; ++d) {
            const Point2 p = dot(k, d);
            // Sub-pixel centres: 4 fractional bits.
            cv::circle(big,
                       {static_cast<int>(std::lround((p.x + mx) * 16)),
                        static_cast<int>(std::lround((p.y + my) * 16))},
                       kRadius * 16, kBgr[d], cv::FILLED, cv::LINE_AA, 4);
        }
        if (occluded(k)) {
            const Point2 c = dot(k, 1);
            cv::rectangle(
                big,
                cv::Rect(static_cast<int>(c.x + mx) - 16, static_cast<int>(c.y + my) - 40, 32, 80),
                cv::Scalar(35, 35, 35), cv::FILLED);
        }
    }
    cv::Mat finish(const cv::Mat& big) const override {
        cv::Mat out;
        cv::remap(big, out, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        return out;
    }
    void dots(std::size_t k, GroundTruth& t) const override {
        for (int d = 0; d < 2; ++d) t.dots[static_cast<std::size_t>(d)] = dot(k, d);
    }

private:
    static constexpr Point2 kDots[2] = {{100.0, 125.0}, {160.0, 115.0}};
    sw::BrownConrady lens_;
    cv::Mat map_x_, map_y_;
};

std::unique_ptr<FrameSource> track() {
    // The view goes round a circle of radius 75 px once, the target with it in the image
    // (3.9 px per frame; the thesis's Fig. 5.6 test had 3.1); at the far left the red dot is out
    // of the image for about 25 frames. The view also turns by up to 8 degrees and changes
    // altitude by up to 5 %.
    std::vector<Similarity> poses;
    const Point2 centre{(kFrame.width - 1) / 2.0, (kFrame.height - 1) / 2.0};
    for (std::size_t k = 0; k < TrackSource::kFrames; ++k) {
        const double phi = 2.0 * std::numbers::pi * static_cast<double>(k) /
                           static_cast<double>(TrackSource::kFrames);
        constexpr double R = 75.0;
        poses.push_back(Similarity::about(centre, 8.0 * kDeg * std::sin(phi),
                                          1.0 + 0.05 * std::sin(2.0 * phi),
                                          R * (std::cos(phi) - 1.0), R * std::sin(phi)));
    }
    return std::make_unique<TrackSource>(load_vector("aero3_640x480.png"), std::move(poses));
}

}  // namespace

sw::BrownConrady scenario_lens() {
    sw::BrownConrady b;
    b.fx = b.fy = 260.0;
    b.cx = 160.0;
    b.cy = 120.0;
    b.k1 = -0.30;
    b.k2 = 0.09;
    b.image_width = kFrame.width;
    b.image_height = kFrame.height;
    return b;
}

std::vector<std::string> scenario_names() {
    return {"hover", "track"};
}

bool is_scenario(const std::string& name) {
    return name == "hover" || name == "track";
}

std::unique_ptr<FrameSource> open_scenario(const std::string& name) {
    if (name == "hover") return hover();
    if (name == "track") return track();
    throw InputError("unknown scenario '" + name + "' (built in: hover, track)");
}

}  // namespace helios::app
