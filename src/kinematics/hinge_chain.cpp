#include "slender/kinematics/hinge_chain.hpp"

#include <cmath>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/kinematics/forward_kinematics.hpp"

namespace slender::kinematics {

Matrix3 hinge_rotation(const model::Joint& joint, const Eigen::Vector2d& beta, double twist) {
  using Eigen::AngleAxisd;
  switch (joint.axis) {
    case model::JointAxis::X: return AngleAxisd(-beta.y(), Vector3::UnitX()).toRotationMatrix();
    case model::JointAxis::Y: return AngleAxisd(beta.x(), Vector3::UnitY()).toRotationMatrix();
    case model::JointAxis::XY:
      if (twist != 0.0)
        return (AngleAxisd(beta.x(), Vector3::UnitY()) * AngleAxisd(-beta.y(), Vector3::UnitX()) *
                AngleAxisd(twist, Vector3::UnitZ()))
            .toRotationMatrix();
      return (AngleAxisd(beta.x(), Vector3::UnitY()) * AngleAxisd(-beta.y(), Vector3::UnitX())).toRotationMatrix();
  }
  return Matrix3::Identity();
}

HingeChainFrames hinge_forward(const model::RobotModel& model, const VectorX& q) {
  SLENDER_DEMAND(q.size() == model.coordinate_count(), "joint vector has the wrong size");
  HingeChainFrames frames;
  frames.X_WD.reserve(model.joint_count() + 1);
  frames.X_WD.push_back(model.X_WB());
  for (const auto& joint : model.joints()) {
    const Vector3 half(0, 0, joint.segment_length / 2);
    const Isometry3& X_WP = frames.X_WD.back();
    Isometry3 X_WC = Isometry3::Identity();
    X_WC.linear() = X_WP.linear() * hinge_rotation(joint, bend_vector(joint, q), twist_angle(joint, q));
    X_WC.translation() = X_WP.translation() + X_WP.linear() * half + X_WC.linear() * half;
    frames.X_WD.push_back(X_WC);
  }
  frames.X_WT = frames.X_WD.back() * model.X_LT();
  return frames;
}

HingeArcDifference hinge_arc_difference(const model::RobotModel& model, int samples, std::mt19937_64& rng,
                                        double max_unlimited_angle) {
  if (samples < 1) throw InvalidArgument(fmt::format("hinge/arc comparison: samples must be at least 1, got {}", samples));
  if (!(max_unlimited_angle > 0))
    throw InvalidArgument(fmt::format("hinge/arc comparison: the angle bound of unlimited coordinates must be positive, got {} rad",
                                      max_unlimited_angle));
  HingeArcDifference out;
  out.samples = samples;
  VectorX q(model.coordinate_count());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double sum = 0;
  for (int s = 0; s < samples; ++s) {
    for (const auto& joint : model.joints()) {
      for (int k = 0; k < joint.dof; ++k) {
        const double lo = std::isfinite(joint.lower_of(k)) ? joint.lower_of(k) : -max_unlimited_angle;
        const double hi = std::isfinite(joint.upper_of(k)) ? joint.upper_of(k) : max_unlimited_angle;
        q[joint.coordinate + k] = lo + (hi - lo) * unit(rng);
      }
    }
    const auto arc = forward(model, q);
    const auto hinge = hinge_forward(model, q);
    const double d = (arc.X_WT.translation() - hinge.X_WT.translation()).norm();
    const double angle = Eigen::AngleAxisd(arc.X_WT.linear().transpose() * hinge.X_WT.linear()).angle();
    sum += d;
    out.worst_tool_angle = std::max(out.worst_tool_angle, angle);
    if (d >= out.worst_tool_distance) {
      out.worst_tool_distance = d;
      out.worst_q = q;
    }
  }
  out.mean_tool_distance = sum / samples;
  return out;
}

}  // namespace slender::kinematics
