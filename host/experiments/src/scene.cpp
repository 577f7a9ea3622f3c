// SPDX-License-Identifier: Apache-2.0
// Rendering of Scene frames with cv::warpAffine.
#include "helios/experiments/scene.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace helios::experiments {

Scene::Scene(const cv::Mat& source_gray, cv::Size frame_size, double view_scale)
    : source_(source_gray.clone()), frame_size_(frame_size) {
    if (source_.empty() || source_.type() != CV_8UC1)
        throw std::invalid_argument("Scene: source must be a non-empty CV_8UC1 image");
    if (!(view_scale > 0.0)) throw std::invalid_argument("Scene: view_scale must be > 0");
    const sw::Point2 sc{(source_.cols - 1) / 2.0, (source_.rows - 1) / 2.0};
    const sw::Point2 fc = frame_centre();
    view_ = {0.0, view_scale, fc.x - view_scale * sc.x, fc.y - view_scale * sc.y};
    if (!covers(sw::Similarity::identity()))
        throw std::invalid_argument("Scene: frame 0 does not fit in the source");
}

sw::Point2 Scene::frame_centre() const {
    return {(frame_size_.width - 1) / 2.0, (frame_size_.height - 1) / 2.0};
}

sw::Similarity Scene::source_to_frame(const sw::Similarity& motion) const {
    return motion.compose(view_);
}

bool Scene::covers(const sw::Similarity& motion) const {
    // A similarity maps the frame rectangle's corners to a rectangle's corners, so checking the
    // four corners checks every pixel.
    const sw::Similarity back = source_to_frame(motion).inverse();
    const double w = frame_size_.width - 1.0, h = frame_size_.height - 1.0;
    constexpr double kMargin = 2.0;
    for (const sw::Point2 p : std::array<sw::Point2, 4>{{{0, 0}, {w, 0}, {0, h}, {w, h}}}) {
        const sw::Point2 s = back.apply(p);
        if (s.x < kMargin || s.y < kMargin || s.x > source_.cols - 1 - kMargin ||
            s.y > source_.rows - 1 - kMargin)
            return false;
    }
    return true;
}

cv::Mat Scene::render(const sw::Similarity& motion) const {
    if (!covers(motion))
        throw std::domain_error("Scene: the source's border would enter the frame");
    const sw::Similarity m = source_to_frame(motion);
    const double reduction = 1.0 / m.scale;
    // A fresh Mat for the blur: assigning source_ would share its buffer and blur it in place.
    cv::Mat src;
    if (reduction > 1.0 + 1e-9)
        cv::GaussianBlur(source_, src, cv::Size(), 0.5 * std::sqrt(reduction * reduction - 1.0));
    else
        src = source_;
    const double a = m.scale * std::cos(m.theta), b = m.scale * std::sin(m.theta);
    const cv::Matx23d M(a, -b, m.tx, b, a, m.ty);
    cv::Mat out;
    cv::warpAffine(src, out, M, frame_size_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    return out;
}

}  // namespace helios::experiments
