// SPDX-License-Identifier: Apache-2.0
// Kalman filter for one dot: state (x, y), H = I, velocity as a known input (thesis 5.6).
#pragma once

#include <Eigen/Core>

#include "helios/sw/estimation/types.hpp"

namespace helios::sw {

// x_k|k-1 = x_k-1 + v (eqs 5.14/5.15 supply v), P_k|k-1 = P_k-1 + Q; update with H = I
// (eqs 5.12). The covariance update is the Joseph form, symmetrised, so that the very large R
// given to an outlier cannot leave P asymmetric or indefinite through cancellation.
class DotKalman {
public:
    DotKalman(const Eigen::Matrix2d& process_noise, const Eigen::Matrix2d& initial_covariance)
        : Q_(process_noise), P0_(initial_covariance) {}

    void init(Point2 z);
    void predict(Point2 velocity);
    void update(Point2 z, const Eigen::Matrix2d& R);

    bool initialized() const { return initialized_; }
    Point2 state() const { return {x_(0), x_(1)}; }
    const Eigen::Matrix2d& covariance() const { return P_; }

private:
    Eigen::Matrix2d Q_, P0_;
    Eigen::Vector2d x_ = Eigen::Vector2d::Zero();
    Eigen::Matrix2d P_ = Eigen::Matrix2d::Zero();
    bool initialized_ = false;
};

}  // namespace helios::sw
