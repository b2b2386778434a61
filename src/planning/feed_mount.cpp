#include "slender/planning/feed_mount.hpp"

#include <algorithm>
#include <cmath>

#include "slender/kinematics/forward_kinematics.hpp"

namespace slender::planning {

namespace {

/// R = R_X(α)·R_Y(β)·R_Z(γ) → (α, β, γ).
Vector3 xyz_angles(const Matrix3& R) {
  const double beta = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
  return {std::atan2(-R(1, 2), R(2, 2)), beta, std::atan2(-R(0, 1), R(0, 0))};
}

/// The base's y: towards the path's first turn.
Vector3 first_turn_direction(const Path& path, const Vector3& z) {
  for (const PathPiece& p : path.pieces()) {
    Vector3 n = p.radius > 0 ? p.normal_W : p.tangent_W;
    n -= n.dot(z) * z;
    if (n.norm() > 1e-9) return n.normalized();
  }
  Vector3 n = Vector3::UnitX().cross(z);
  if (n.norm() < 1e-6) n = Vector3::UnitY().cross(z);
  return n.normalized();
}

}  // namespace

FeedMount::FeedMount(const model::RobotModel& robot, const Path& path) {
  // Base at path(0), z along the port axis, y towards the first turn.
  const Vector3 z = path.tangent(0.0);
  const Vector3 y = first_turn_direction(path, z);
  Matrix3 R;
  R.col(0) = y.cross(z);
  R.col(1) = y;
  R.col(2) = z;
  // The base as a robot file's pose (XYZ angles), as `slender export` writes the mounted robot;
  // its rotation, rebuilt from the angles, is the one every plan's numbers were made with.
  model::PoseDescription base;
  base.position = path.point(0.0);
  base.rotation_xyz = xyz_angles(R);
  model_ = robot.with_base(base);
  direction_W_ = z;
}

Isometry3 FeedMount::X_WB(double feed) const {
  Isometry3 X = model_.X_WB();
  X.translation() += feed * direction_W_;
  return X;
}

Isometry3 FeedMount::to_W(Isometry3 X_F, double feed) const {
  X_F.translation() += feed * direction_W_;
  return X_F;
}

void FeedMount::to_W(std::vector<Isometry3>& X_FD, double feed) const {
  for (Isometry3& X : X_FD) X.translation() += feed * direction_W_;
}

std::vector<Isometry3> FeedMount::disk_frames_F(const VectorX& q) const {
  kinematics::KinematicsResult kin;
  kinematics::forward(model_, model_.X_WB(), q, kin);
  return std::move(kin.X_WD);
}

std::vector<Isometry3> FeedMount::disk_frames(double feed, const VectorX& q) const {
  std::vector<Isometry3> X_WD = disk_frames_F(q);
  to_W(X_WD, feed);
  return X_WD;
}

}  // namespace slender::planning
