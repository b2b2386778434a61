#include "slender/kinematics/cable_kinematics.hpp"

#include <cmath>

#include "slender/kinematics/forward_kinematics.hpp"

namespace slender::kinematics {

double bevel_gap_change(double lever, double face_slope, double theta) {
  if (lever == 0.0) return 0.0;
  const double s = lever > 0 ? 1.0 : -1.0;
  return 2.0 * std::abs(lever) * (std::sin(face_slope - s * theta / 2) - std::sin(face_slope)) / std::cos(face_slope);
}

double bevel_gap_change_derivative(double lever, double face_slope, double theta) {
  if (lever == 0.0) return 0.0;
  const double s = lever > 0 ? 1.0 : -1.0;
  return -lever * std::cos(face_slope - s * theta / 2) / std::cos(face_slope);
}

PieceLength piece_length(const model::RobotModel& model, const model::CablePiece& piece, const VectorX& q) {
  const model::Joint& j = model.joints()[piece.joint];
  PieceLength out;
  if (j.axis != model::JointAxis::XY) {
    const double theta = q[j.coordinate];
    out.delta = bevel_gap_change(piece.lever, piece.face_slope, theta);
    out.d_dq[0] = bevel_gap_change_derivative(piece.lever, piece.face_slope, theta);
    return out;
  }
  JointStep step;
  joint_step(j.segment_length, bend_vector(j, q), step);
  const Vector3 h(piece.hole_xy.x(), piece.hole_xy.y(), 0.0);
  const Vector3 Rh = step.R * h;
  const Vector3 chord = step.P + Rh - h;
  const double length = chord.norm();
  out.delta = length - piece.rest_length;
  const Vector3 u = chord / length;
  for (int k = 0; k < 2; ++k) {
    const Vector3 dchord = step.dP_dbeta.col(k) + step.omega_dbeta.col(k).cross(Rh);
    out.d_dq[k] = u.dot(dchord);
  }
  return out;
}

void cable_length_changes(const model::RobotModel& model, const VectorX& q, VectorX& delta_L) {
  delta_L.setZero(model.cable_count());
  for (int k = 0; k < model.cable_count(); ++k) {
    double sum = 0.0;
    for (const auto& piece : model.cables()[k].pieces) sum += piece_length(model, piece, q).delta;
    delta_L[k] = sum;
  }
}

VectorX cable_length_changes(const model::RobotModel& model, const VectorX& q) {
  VectorX delta_L;
  cable_length_changes(model, q, delta_L);
  return delta_L;
}

void cable_jacobian(const model::RobotModel& model, const VectorX& q, MatrixX& J_L_q) {
  J_L_q.setZero(model.cable_count(), model.coordinate_count());
  for (int k = 0; k < model.cable_count(); ++k) {
    for (const auto& piece : model.cables()[k].pieces) {
      const model::Joint& j = model.joints()[piece.joint];
      const PieceLength pl = piece_length(model, piece, q);
      for (int c = 0; c < j.dof; ++c) J_L_q(k, j.coordinate + c) = pl.d_dq[c];
    }
  }
}

MatrixX cable_jacobian(const model::RobotModel& model, const VectorX& q) {
  MatrixX J;
  cable_jacobian(model, q, J);
  return J;
}

}  // namespace slender::kinematics
