// SPDX-License-Identifier: Apache-2.0
// The front ends of the controlled-motion experiments.
#include "helios/experiments/pipelines.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "helios/golden/harris.hpp"
#include "helios/golden/tm.hpp"

namespace helios::experiments {

std::vector<golden::TmFeature> helios_features(const cv::Mat& frame,
                                               const HeliosFrontEndConfig& cfg) {
    const golden::HarrisConfig hc{frame.cols, frame.rows, cfg.harris_threshold, cfg.harris_nms};
    const golden::HarrisFrame hf = golden::harris(frame, hc);
    std::vector<golden::TmFeature> feats;
    feats.reserve(hf.features.size());
    for (uint32_t w : hf.features) {
        const formats::Feature f = formats::harris::unpack(w);
        feats.push_back({static_cast<int>(f.x), static_cast<int>(f.y)});
    }
    return feats;
}

HeliosPairs helios_match(const cv::Mat& frame_f, const cv::Mat& frame_f1,
                         const std::vector<golden::TmFeature>& features,
                         const golden::TmConfig& search) {
    golden::TmFrame tf = golden::tm_match(frame_f, frame_f1, features, search);
    HeliosPairs out;
    out.features = features.size();
    out.dropped = tf.dropped;
    out.pairs = std::move(tf.pairs);
    return out;
}

HeliosPairs helios_pairs(const cv::Mat& frame_f, const cv::Mat& frame_f1,
                         const HeliosFrontEndConfig& cfg) {
    return helios_match(frame_f, frame_f1, helios_features(frame_f, cfg));
}

sw::GrayView gray_view(const cv::Mat& m) {
    if (m.empty() || m.type() != CV_8UC1 || !m.isContinuous())
        throw std::invalid_argument("gray_view: needs a continuous CV_8UC1 image");
    return {std::span<const uint8_t>(m.ptr<uint8_t>(0), m.total()), m.cols, m.rows};
}

std::vector<cv::Point2f> opencv_harris_corners(const cv::Mat& frame, int max_corners) {
    std::vector<cv::Point2f> corners;
    if (max_corners <= 0) return corners;
    // Quality 0.001 of the strongest response and 2 px apart: about what the core's 3x3
    // non-maximum suppression and low threshold let through, so the count is the only limit.
    cv::goodFeaturesToTrack(frame, corners, max_corners, 0.001, 2.0, cv::noArray(), 3, true, 0.04);
    return corners;
}

namespace {

OpenCvStep estimate(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to,
                    const OpenCvEstimatorConfig& cfg) {
    OpenCvStep s;
    s.matches = from.size();
    if (from.size() < 2) return s;
    std::vector<uchar> inl;
    const cv::Mat m = cv::estimateAffinePartial2D(from, to, inl, cv::RANSAC, cfg.ransac_threshold,
                                                  cfg.max_iters, cfg.confidence, cfg.refine_iters);
    s.estimate = similarity_from_affine(m);
    s.inliers = static_cast<std::size_t>(std::count(inl.begin(), inl.end(), uchar{1}));
    return s;
}

}  // namespace

OpenCvStep opencv_tm_step(const cv::Mat& frame_f, const cv::Mat& frame_f1,
                          const std::vector<cv::Point2f>& corners,
                          const OpenCvEstimatorConfig& cfg) {
    std::vector<cv::Point2f> from, to;
    const cv::Size tsz = frame_f.size(), ssz = frame_f1.size();
    cv::Mat result;
    for (const cv::Point2f& c : corners) {
        const golden::TmFeature f{static_cast<int>(std::lround(c.x)),
                                  static_cast<int>(std::lround(c.y))};
        // The TM core's geometry (docs/tm.md section 1), so both matchers search the same windows.
        const golden::TmArea a = golden::tm_area(f, {}, tsz, ssz);
        if (!a.matchable()) continue;
        const cv::Mat tmpl = frame_f(cv::Rect(f.x - golden::kTmAnchor, f.y - golden::kTmAnchor,
                                              golden::kTmTemplate, golden::kTmTemplate));
        const cv::Rect area(a.sx0 + a.u_lo, a.sy0 + a.v_lo, a.u_hi - a.u_lo + golden::kTmTemplate,
                            a.v_hi - a.v_lo + golden::kTmTemplate);
        cv::matchTemplate(frame_f1(area), tmpl, result, cv::TM_SQDIFF);
        cv::Point best;
        cv::minMaxLoc(result, nullptr, nullptr, &best, nullptr);
        from.emplace_back(static_cast<float>(f.x), static_cast<float>(f.y));
        to.emplace_back(static_cast<float>(area.x + best.x + golden::kTmAnchor),
                        static_cast<float>(area.y + best.y + golden::kTmAnchor));
    }
    return estimate(from, to, cfg);
}

OpenCvStep opencv_lk_step(const cv::Mat& frame_f, const cv::Mat& frame_f1,
                          const std::vector<cv::Point2f>& corners,
                          const OpenCvEstimatorConfig& cfg) {
    if (corners.empty()) return {};
    std::vector<cv::Point2f> next;
    std::vector<uchar> status;
    std::vector<float> err;
    cv::calcOpticalFlowPyrLK(frame_f, frame_f1, corners, next, status, err);
    std::vector<cv::Point2f> from, to;
    for (std::size_t i = 0; i < corners.size(); ++i)
        if (status[i] != 0) {
            from.push_back(corners[i]);
            to.push_back(next[i]);
        }
    return estimate(from, to, cfg);
}

std::optional<sw::Similarity> similarity_from_affine(const cv::Mat& m) {
    if (m.empty() || m.rows != 2 || m.cols != 3 || m.type() != CV_64F) return std::nullopt;
    const double a = m.at<double>(0, 0), b = m.at<double>(1, 0);
    return sw::Similarity{std::atan2(b, a), std::hypot(a, b), m.at<double>(0, 2),
                          m.at<double>(1, 2)};
}

}  // namespace helios::experiments
