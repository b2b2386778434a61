#pragma once
/// Forward kinematics of the segment-scaled PCC model (paper eq. 6–12, model-notes §1).
///
/// Each joint is a circular arc of length Δℓ with bend vector β = (β_x, β_y) in the frame of
/// its proximal disk (β_x bends towards +x, β_y towards +y; θ = |β|). The step from the
/// proximal to the distal disk frame is
///   R = exp([ω]×), ω = (−β_y, β_x, 0),   P = Δℓ·[(1−cos θ)/θ²·β_x, (1−cos θ)/θ²·β_y, sin θ/θ].
/// An X joint has β = (0, q) — R_x(−q), P = [0, (1−cos q)Δℓ/q, sin q·Δℓ/q] (eq. 7, with the
/// rotation corrected to match it); a Y joint has β = (q, 0) — R_y(q) (eq. 9); a Continuous
/// joint has β = (q₀, q₁).
///
/// A continuous joint that twists has a third coordinate, the twist ψ about the backbone's axis
/// (right-handed about +z). Its step splits the twist evenly around the arc (Strang splitting of
/// the constant-strain rod piece exp([(−β_y, β_x, ψ)]×), to which it agrees to second order):
///   R = Z·R_arc(β)·Z,   P = Z·P_arc(β),   Z = R_z(ψ/2),
/// so ∂P/∂ψ = ½ e_z × P and the angular velocity per unit ψ̇ is ½(e_z + R·e_z); β is measured in
/// the frame twisted by ψ/2. At ψ = 0 the step is the arc's exactly.
/// Disk frames: X_WD[0] = X_WB (base disk), X_WD[i+1] = X_WD[i]·step_i. Tool: X_WT = X_WD[n]·X_LT.
#include <vector>

#include "slender/core/types.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::kinematics {

/// The step of one joint and its derivatives with respect to the bend vector β.
struct JointStep {
  Matrix3 R;             ///< rotation, distal disk in proximal disk frame
  Vector3 P;             ///< translation [m], in the proximal disk frame
  Eigen::Matrix<double, 3, 2> dP_dbeta;   ///< ∂P/∂β [m/rad]
  Eigen::Matrix<double, 3, 2> omega_dbeta;  ///< angular velocity per unit β̇, in the proximal frame
  Vector3 dP_dtwist = Vector3::Zero();      ///< ∂P/∂ψ [m/rad]
  Vector3 omega_dtwist = Vector3::Zero();   ///< angular velocity per unit ψ̇, in the proximal frame
};

/// Computes one joint's step at bend vector beta (no twist).
void joint_step(double segment_length, const Eigen::Vector2d& beta, JointStep& step);
/// Computes one joint's step at bend vector beta and twist ψ [rad].
void joint_step(double segment_length, const Eigen::Vector2d& beta, double twist, JointStep& step);
/// The step of joint `joint` at coordinates q (its bend vector and, if it twists, its twist).
void joint_step(const model::Joint& joint, const VectorX& q, JointStep& step);

/// ∂P/∂q_k and the angular velocity per unit q̇_k of the joint's k-th coordinate, in the
/// proximal frame, from its step (k = 0 … joint.dof − 1).
Vector3 step_linear(const model::Joint& joint, const JointStep& step, int k);
Vector3 step_angular(const model::Joint& joint, const JointStep& step, int k);

/// Twist ψ of joint j at coordinates q (0 for a joint that does not twist).
double twist_angle(const model::Joint& joint, const VectorX& q);

/// Bend vector β of joint j at coordinates q.
Eigen::Vector2d bend_vector(const model::Joint& joint, const VectorX& q);
/// ∂β/∂q_k for the joint's k-th coordinate (k = 0 or 1; zero for the twist, k = 2).
Eigen::Vector2d bend_direction(const model::Joint& joint, int k);

struct KinematicsResult {
  std::vector<Isometry3> X_WD;  ///< disk frames in W: [0] base disk, [i+1] distal disk of joint i
  Isometry3 X_WT = Isometry3::Identity();  ///< tool frame in W
  /// Tool Jacobian (6 × coordinates): rows 0–2 ∂p_WT/∂q, rows 3–5 the angular velocity of
  /// the tool per unit q̇, both in W. Filled only when asked for.
  Matrix6X J_T_q;
  /// Each joint's step at q ([i]: joint i), kept so that the Jacobian and the twists
  /// (joint_twists) need not compute them again.
  std::vector<JointStep> steps;
};

/// Forward kinematics into a caller-owned result (no allocation after the first call).
void forward(const model::RobotModel& model, const VectorX& q, KinematicsResult& result, bool with_jacobian = false);
/// The same with the base disk at X_WB instead of the model's own base pose (an arm mounted on a
/// moving stage, planning::FeedMount): X_WD[0] = X_WB.
void forward(const model::RobotModel& model, const Isometry3& X_WB, const VectorX& q, KinematicsResult& result,
             bool with_jacobian = false);
KinematicsResult forward(const model::RobotModel& model, const VectorX& q, bool with_jacobian = false);

/// Per-coordinate motion data that statics needs: for coordinate c of joint j,
/// the world angular axis w_c (unit rotation per unit q̇, in W) and the world linear velocity
/// v_c of the joint's distal disk origin; a point p rigidly attached distally moves with
/// v_c + w_c × (p − o_{j+1}).
struct JointTwists {
  Eigen::Matrix<double, 3, Eigen::Dynamic> w_W;  ///< 3 × coordinates
  Eigen::Matrix<double, 3, Eigen::Dynamic> v_W;  ///< 3 × coordinates
};

/// Fills twists from a result of forward() at the same q.
void joint_twists(const model::RobotModel& model, const VectorX& q, const KinematicsResult& kin, JointTwists& twists);

}  // namespace slender::kinematics
