#pragma once
/// Configuration–cable kinematics (paper eq. 3–5, model-notes §2).
///
/// A cable's length change is the sum over every gap it crosses, from the base to its anchor.
/// On a bevelled or twin-pivot joint, a hole at signed lever d (positive on the side the joint
/// bends towards) with face slope θ_s changes its gap by
///   Δl = 2|d|·[sin(θ_s − sgn(d)·θ/2) − sin θ_s] / cos θ_s,
/// which closes the rest gap 2|d|·tan θ_s exactly at the interlock θ = 2θ_s.
/// On a continuous joint the piece is the chord between the hole points of the two disks:
/// Δl = |P + R·h − h| − Δℓ, with h the hole point in the disk frame; R includes the joint's
/// twist, which turns the distal hole about the axis and so lengthens the chord (a helix).
#include <cmath>

#include "slender/core/types.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::kinematics {

/// Length change of one piece and its derivative with respect to the joint's coordinates.
struct PieceLength {
  double delta = 0.0;                              ///< Δl [m]
  Eigen::Vector3d d_dq = Eigen::Vector3d::Zero();  ///< ∂Δl/∂q for the joint's 1 to 3 coordinates [m/rad]
};

/// Gap-length change of a hole at lever d, face slope θ_s, joint angle θ (eq. 3–5, general form).
double bevel_gap_change(double lever, double face_slope, double theta);
/// Its derivative with respect to θ.
double bevel_gap_change_derivative(double lever, double face_slope, double theta);

/// The gap formula's dependence on θ for each side of a bevelled joint, so that a piece at lever d
/// on that side has Δl = |d|·gap, ∂Δl/∂θ = |d|·slope, ∂²Δl/∂θ² = |d|·curvature. Side 0 holds the
/// holes with d > 0, side 1 those with d < 0. Computed once per joint and shared by all its pieces.
struct BevelFactors {
  double gap[2];
  double slope[2];
  double curvature[2];
};
BevelFactors bevel_factors(const model::Joint& joint, double theta);
inline int bevel_side(double lever) { return lever > 0 ? 0 : 1; }

/// Length change of one cable piece across joint piece.joint at coordinates q.
PieceLength piece_length(const model::RobotModel& model, const model::CablePiece& piece, const VectorX& q);

/// Length change and derivative of a piece on a 1-DoF joint from its joint's factors.
inline PieceLength piece_length(const model::CablePiece& piece, const BevelFactors& f) {
  const int side = bevel_side(piece.lever);
  const double d = std::abs(piece.lever);
  return {d * f.gap[side], Eigen::Vector3d(d * f.slope[side], 0.0, 0.0)};
}

/// ΔL_k for every cable (m), positive when the cable's path through the arm gets longer.
void cable_length_changes(const model::RobotModel& model, const VectorX& q, VectorX& delta_L);
VectorX cable_length_changes(const model::RobotModel& model, const VectorX& q);

/// J_L_q (cables × coordinates): ∂ΔL_k/∂q.
void cable_jacobian(const model::RobotModel& model, const VectorX& q, MatrixX& J_L_q);
MatrixX cable_jacobian(const model::RobotModel& model, const VectorX& q);

/// The even split whose cables' length changes are nearest `delta_L` [m] in least squares, every
/// joint within its interlocks: the kinematic shape of a set of cable displacements u (taut,
/// barely stretched cables have ΔL ≈ −u). A cable of weight 0 does not count (one held on
/// tension, whose length the hold leaves free); `weights` empty: every cable counts. Gauss–Newton
/// with Levenberg–Marquardt damping on the configuration numbers (configuration_numbers), bounded
/// by the even split's box; it stops where no bounded step lowers the sum of squares.
/// @return the joint coordinates q of that even split.
/// @throws InvalidArgument when delta_L or weights has not one entry per cable, or one is not finite.
VectorX even_split_nearest_length_changes(const model::RobotModel& model, const VectorX& delta_L,
                                          const VectorX& weights = {});

}  // namespace slender::kinematics
