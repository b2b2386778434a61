#include "slender/kinematics/cable_kinematics.hpp"

#include <cmath>

#include <fmt/format.h>

#include "slender/core/bounded_least_squares.hpp"
#include "slender/core/error.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"

namespace slender::kinematics {

namespace {
// One side of the gap formula (s = +1 for holes with d > 0, −1 for d < 0), with
// sin(θ_s − s·θ/2) expanded so that a joint needs one sincos of θ/2 for all its pieces.
void side_factors(double sin_slope, double cos_slope, double s, double sin_half, double cos_half, BevelFactors& f,
                  int side) {
  const double sn = sin_slope * cos_half - s * cos_slope * sin_half;  // sin(θ_s − s·θ/2)
  const double cs = cos_slope * cos_half + s * sin_slope * sin_half;  // cos(θ_s − s·θ/2)
  f.gap[side] = 2.0 * (sn - sin_slope) / cos_slope;
  f.slope[side] = -s * cs / cos_slope;
  f.curvature[side] = -sn / (2.0 * cos_slope);
}
}  // namespace

BevelFactors bevel_factors(const model::Joint& joint, double theta) {
  BevelFactors f{};
  const double sin_half = std::sin(theta / 2), cos_half = std::cos(theta / 2);
  side_factors(joint.face_slope_sin[0], joint.face_slope_cos[0], 1.0, sin_half, cos_half, f, 0);
  side_factors(joint.face_slope_sin[1], joint.face_slope_cos[1], -1.0, sin_half, cos_half, f, 1);
  return f;
}

double bevel_gap_change(double lever, double face_slope, double theta) {
  if (lever == 0.0) return 0.0;
  BevelFactors f{};
  side_factors(std::sin(face_slope), std::cos(face_slope), lever > 0 ? 1.0 : -1.0, std::sin(theta / 2),
               std::cos(theta / 2), f, 0);
  return std::abs(lever) * f.gap[0];
}

double bevel_gap_change_derivative(double lever, double face_slope, double theta) {
  if (lever == 0.0) return 0.0;
  BevelFactors f{};
  side_factors(std::sin(face_slope), std::cos(face_slope), lever > 0 ? 1.0 : -1.0, std::sin(theta / 2),
               std::cos(theta / 2), f, 0);
  return std::abs(lever) * f.slope[0];
}

PieceLength piece_length(const model::RobotModel& model, const model::CablePiece& piece, const VectorX& q) {
  const model::Joint& j = model.joints()[piece.joint];
  PieceLength out;
  if (j.axis != model::JointAxis::XY) return piece_length(piece, bevel_factors(j, q[j.coordinate]));
  JointStep step;
  joint_step(j, q, step);
  const Vector3 h(piece.hole_xy.x(), piece.hole_xy.y(), 0.0);
  const Vector3 Rh = step.R * h;
  const Vector3 chord = step.P + Rh - h;
  const double length = chord.norm();
  out.delta = length - piece.rest_length;
  const Vector3 u = chord / length;
  for (int k = 0; k < j.dof; ++k) {
    const Vector3 dchord = step_linear(j, step, k) + step_angular(j, step, k).cross(Rh);
    out.d_dq[k] = u.dot(dchord);
  }
  return out;
}

namespace {
// Calls visit(cable, piece, length) for every piece, joint by joint, so that the gap formula's
// trigonometry is done once per joint rather than once per piece (a cable's pieces are indexed
// by joint: piece j crosses joint j).
template <typename Visit>
void for_each_piece_length(const model::RobotModel& model, const VectorX& q, Visit&& visit) {
  for (int j = 0; j < model.joint_count(); ++j) {
    const auto& joint = model.joints()[j];
    const bool chord = joint.axis == model::JointAxis::XY;
    const BevelFactors factors = chord ? BevelFactors{} : bevel_factors(joint, q[joint.coordinate]);
    for (int k = 0; k < model.cable_count(); ++k) {
      const auto& cable = model.cables()[k];
      if (cable.anchor_joint < j) continue;
      const auto& piece = cable.pieces[j];
      visit(k, piece, chord ? piece_length(model, piece, q) : piece_length(piece, factors));
    }
  }
}
}  // namespace

void cable_length_changes(const model::RobotModel& model, const VectorX& q, VectorX& delta_L) {
  delta_L.setZero(model.cable_count());
  for_each_piece_length(model, q, [&](int k, const model::CablePiece&, const PieceLength& pl) { delta_L[k] += pl.delta; });
}

VectorX cable_length_changes(const model::RobotModel& model, const VectorX& q) {
  VectorX delta_L;
  cable_length_changes(model, q, delta_L);
  return delta_L;
}

void cable_jacobian(const model::RobotModel& model, const VectorX& q, MatrixX& J_L_q) {
  J_L_q.setZero(model.cable_count(), model.coordinate_count());
  for_each_piece_length(model, q, [&](int k, const model::CablePiece& piece, const PieceLength& pl) {
    const model::Joint& j = model.joints()[piece.joint];
    for (int c = 0; c < j.dof; ++c) J_L_q(k, j.coordinate + c) = pl.d_dq[c];
  });
}

MatrixX cable_jacobian(const model::RobotModel& model, const VectorX& q) {
  MatrixX J;
  cable_jacobian(model, q, J);
  return J;
}

VectorX even_split_nearest_length_changes(const model::RobotModel& model, const VectorX& delta_L,
                                          const VectorX& weights) {
  const int m = model.cable_count();
  if (delta_L.size() != m)
    throw InvalidArgument(fmt::format("expected {} cable length changes, got {}", m, delta_L.size()));
  if (weights.size() != 0 && weights.size() != m)
    throw InvalidArgument(fmt::format("expected {} cable weights, got {}", m, weights.size()));
  if (!delta_L.allFinite() || !weights.allFinite())
    throw InvalidArgument("cable length changes and weights must be finite numbers");
  const VectorX w = weights.size() == 0 ? VectorX::Ones(m) : weights;
  const EvenSplitMap split = even_split_map(model);
  const int n = static_cast<int>(split.lower.size());
  VectorX x = VectorX::Zero(n);
  auto residual = [&](const VectorX& xx) {
    return VectorX(w.cwiseProduct(cable_length_changes(model, split.joints(xx)) - delta_L));
  };
  MatrixX J_L_q;
  MatrixX J(m, n);
  auto normal_equations = [&](const VectorX& xx, MatrixX& JtJ, VectorX& Jtr) {
    // ∂ΔL/∂x: each coordinate follows one number with its share of it.
    cable_jacobian(model, split.joints(xx), J_L_q);
    J.setZero();
    for (int c = 0; c < model.coordinate_count(); ++c) J.col(split.number[c]) += split.factor[c] * J_L_q.col(c);
    J = w.asDiagonal() * J;
    JtJ = J.transpose() * J;
    Jtr = J.transpose() * residual(xx);
  };
  // Damping from 1e-3 (÷8 after a step taken, ×4 after one refused) grows until a bounded step
  // lowers the cost; none below 1e12: a minimum on the box. It stops too after a step that moves
  // no number by more than 1e-13.
  BoundedLeastSquaresOptions lm;
  lm.max_iterations = 100;
  lm.initial_damping = 1e-3;
  lm.damping_decrease = 8.0;
  lm.damping_increase = 4.0;
  lm.least_damping = 1e-9;
  lm.most_damping = 1e12;
  lm.max_trials = 0;
  lm.diagonal_floor = 1e-12;
  lm.step_tolerance = std::nextafter(1e-13, 1.0);  // moves of 1e-13 and less
  lm.done_cost = 0.0;
  solve_bounded_least_squares([&](const VectorX& xx) { return residual(xx).squaredNorm(); }, normal_equations,
                              split.lower, split.upper, x, lm);
  return split.joints(x);
}

}  // namespace slender::kinematics
