// SPDX-License-Identifier: Apache-2.0
// Predict/update of the per-dot Kalman filter.
#include "helios/sw/tracking/dot_kalman.hpp"

#include <Eigen/Dense>

namespace helios::sw {

void DotKalman::init(Point2 z) {
    x_ = {z.x, z.y};
    P_ = P0_;
    initialized_ = true;
}

void DotKalman::predict(Point2 v) {
    x_ += Eigen::Vector2d(v.x, v.y);
    P_ += Q_;  // F = I
}

void DotKalman::update(Point2 z, const Eigen::Matrix2d& R) {
    const Eigen::Matrix2d S = P_ + R;  // H = I
    const Eigen::Matrix2d K = P_ * S.inverse();
    x_ += K * (Eigen::Vector2d(z.x, z.y) - x_);
    const Eigen::Matrix2d IK = Eigen::Matrix2d::Identity() - K;
    const Eigen::Matrix2d P = IK * P_ * IK.transpose() + K * R * K.transpose();
    P_ = 0.5 * (P + P.transpose());
}

}  // namespace helios::sw
