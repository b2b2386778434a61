#pragma once
/// Eigen aliases used across slender. Fixed-size types for 3- and 6-vectors.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace slender {

using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix3 = Eigen::Matrix3d;
using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;
/// Rigid transform (rotation + translation), always named with its frames: X_AB.
using Isometry3 = Eigen::Isometry3d;
/// 6×n Jacobian: rows 0–2 linear velocity, rows 3–5 angular velocity, both in W.
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

}  // namespace slender
