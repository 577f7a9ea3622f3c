// SPDX-License-Identifier: Apache-2.0
// Rendering of SyntheticSequence frames with cv::warpAffine.
#include "helios/experiments/synthetic_sequence.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <opencv2/imgproc.hpp>

namespace helios::experiments {

SyntheticSequence::SyntheticSequence(cv::Mat base, std::vector<Similarity> steps, int interpolation,
                                     cv::Scalar border)
    : base_(std::move(base)),
      steps_(std::move(steps)),
      interpolation_(interpolation),
      border_(border) {
    if (base_.empty()) throw std::invalid_argument("SyntheticSequence: empty base image");
    cumulative_.reserve(steps_.size() + 1);
    cumulative_.push_back(Similarity::identity());
    for (const auto& s : steps_) {
        if (!(s.scale > 0.0))
            throw std::invalid_argument("SyntheticSequence: step with scale <= 0");
        cumulative_.push_back(s.compose(cumulative_.back()));
    }
}

cv::Mat SyntheticSequence::frame(std::size_t k) const {
    const Similarity& c = cumulative_.at(k);
    if (k == 0) return base_.clone();
    const double a = c.scale * std::cos(c.theta), b = c.scale * std::sin(c.theta);
    // warpAffine's M is the forward map (source -> destination); it inverts it itself.
    const cv::Matx23d M(a, -b, c.tx, b, a, c.ty);
    cv::Mat out;
    cv::warpAffine(base_, out, M, base_.size(), interpolation_, cv::BORDER_CONSTANT, border_);
    return out;
}

std::vector<Similarity> uniform_steps(Point2 centre, std::size_t n, double total_theta,
                                      double total_scale, double total_dx, double total_dy) {
    if (n == 0) return {};
    if (!(total_scale > 0.0)) throw std::invalid_argument("uniform_steps: total_scale <= 0");
    const double dn = static_cast<double>(n);
    // Translating the centre along with the shift keeps every step "about the same scene point":
    // step k turns and scales about where the original centre has moved to by then.
    std::vector<Similarity> steps;
    steps.reserve(n);
    Point2 c = centre;
    for (std::size_t k = 0; k < n; ++k) {
        const Similarity s = Similarity::about(c, total_theta / dn, std::pow(total_scale, 1.0 / dn),
                                               total_dx / dn, total_dy / dn);
        steps.push_back(s);
        c = {c.x + total_dx / dn, c.y + total_dy / dn};
    }
    return steps;
}

}  // namespace helios::experiments
