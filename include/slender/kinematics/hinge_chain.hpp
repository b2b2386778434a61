#pragma once
/// The hinge chain: the robot as fixed-axis revolute joints, as a URDF describes it.
///
/// Each joint of length Δℓ becomes a hinge at its middle: from the proximal disk frame,
///   X = Trans(0, 0, Δℓ/2) · R_hinge(q) · Trans(0, 0, Δℓ/2),
/// with R_hinge = R_x(−θ) for an X joint, R_y(θ) for a Y joint and R_y(β_x)·R_x(−β_y) for a
/// continuous piece (two hinges at one point), followed by R_z(ψ) when it twists (a third). The model's own step is the arc of
/// forward_kinematics.hpp; the two agree to first order and differ at second: the arc's
/// translation along the proximal z is Δℓ·sin θ/θ, the hinge's Δℓ·(1 + cos θ)/2, a difference
/// of about Δℓ·θ²/12 per joint (docs/interop.md reports it on the tool).
#include <random>
#include <vector>

#include "slender/core/types.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::kinematics {

/// Disk frames and tool frame of the hinge chain, as forward() gives them for the arc chain.
struct HingeChainFrames {
  std::vector<Isometry3> X_WD;  ///< [0] base disk, [i+1] distal disk of joint i, in W
  Isometry3 X_WT = Isometry3::Identity();
};

/// The hinge chain's frames at joint coordinates q (size model.coordinate_count()).
HingeChainFrames hinge_forward(const model::RobotModel& model, const VectorX& q);

/// The hinge rotation of joint `joint` at its bend vector β and twist ψ (see above).
Matrix3 hinge_rotation(const model::Joint& joint, const Eigen::Vector2d& beta, double twist = 0.0);

/// How far the hinge chain's tool is from the arc chain's over random admissible shapes.
struct HingeArcDifference {
  int samples = 0;
  double worst_tool_distance = 0;  ///< [m]
  double mean_tool_distance = 0;   ///< [m]
  double worst_tool_angle = 0;     ///< angle between the two tools' rotations [rad]
  VectorX worst_q;                 ///< the shape where the worst distance was found
};

/// Draws `samples` shapes, every coordinate uniform within its interlocks (a coordinate without
/// limits — a continuous-backbone piece — within ±max_unlimited_angle, 5° by default: a piece of
/// the two-segment TDCR bent by 5° each way is a section bent by about 70°), from the seeded
/// generator `rng`.
/// @throws InvalidArgument if samples < 1 or max_unlimited_angle <= 0.
HingeArcDifference hinge_arc_difference(const model::RobotModel& model, int samples, std::mt19937_64& rng,
                                        double max_unlimited_angle = 0.0872664625997164788);  // 5°

}  // namespace slender::kinematics
