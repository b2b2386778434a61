#pragma once
/// Generalized forces of the static model (paper eq. 13–21 as virtual work; model-notes §3):
///
///   Q_c(q, T) = Q_c^cable + Q_c^gravity + Q_c^external − K_c·q_c  (+ Q_c^contact at a limit)
///
/// for every joint coordinate c of joint j = j(c), where
///   Q_c^cable    = −Σ_k T_k·Π_{i≤j} x_i^{δ_k} · ∂L_{k,j}/∂q_c      (friction ratios x, friction.hpp)
///   Q_c^gravity  + Q_c^external = Σ_{points distal of j} f·∂p/∂q_c + M·ω_c,
///                  the points being every disk (f = m·g, plus the push of a channel's wall,
///                  Channel) and the tool (f = (m_tool + payload)·g + F)
///   K_c          = E·I/Δℓ (eq. 19).
/// This file evaluates Q and its exact Jacobians ∂Q/∂q and ∂Q/∂T, which the solvers use.
#include <array>

#include "slender/core/types.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::statics {

/// Everything that depends on the joint coordinates alone, with derivatives when asked.
struct ConfigurationTerms {
  kinematics::KinematicsResult kinematics;
  kinematics::JointTwists twists;
  VectorX delta_L;         ///< geometric length change of every cable [m]
  MatrixX J_L;             ///< ∂L_{k,j(c)}/∂q_c (cables × coordinates) [m/rad]
  MatrixX piece_lengths;   ///< current length of every piece, disk centre to disk centre (cables × joints) [m]
  VectorX Q_passive;       ///< gravity + external + elastic [N·m]
  bool has_derivatives = false;
  MatrixX dQ_passive;      ///< ∂Q_passive/∂q (coordinates × coordinates)
  /// Per joint, over the points distal of it: force F, Σ p×f, Σ p·fᵀ (values; the derivatives reuse them).
  struct DistalLoads {
    std::vector<Vector3> F, N;
    std::vector<Matrix3> S;
  } distal;
  /// The disks a channel's wall pushes: disk index, force [N] and ∂f/∂p [N/m].
  struct WallContact {
    int disk = 0;
    Vector3 force = Vector3::Zero();
    Matrix3 df_dp = Matrix3::Zero();
  };
  std::vector<WallContact> wall_contacts;
  MatrixX H_L_diagonal;    ///< ∂²L_{k,j(c)}/∂q_c² (cables × coordinates)
  MatrixX H_L_cross;       ///< ∂²L/∂q_c∂q_{c+1} where q_c and q_{c+1} are of one joint, else 0
  MatrixX H_L_skip;        ///< ∂²L/∂q_c∂q_{c+2} at the first coordinate c of a 3-DoF (twisting) joint, else 0
  /// Per friction direction (index = FrictionDirection): the cumulative tension factor of the
  /// piece across joint j, Π_{i≤j} x_i, and ∂ln x_{j(d)}/∂q_d, ∂ln x_{j(d)+1}/∂q_d per coordinate d.
  std::array<VectorX, 3> factor;
  std::array<VectorX, 3> dlog_own;
  std::array<VectorX, 3> dlog_next;
};

/// Which friction directions the cables use (to skip work for the others).
using DirectionMask = std::array<bool, 3>;
DirectionMask direction_mask(const std::vector<FrictionDirection>& directions);

/// Evaluates the configuration terms at q.
void evaluate_terms(const model::RobotModel& model, const VectorX& q, const Load& load, const DirectionMask& used,
                    bool with_derivatives, ConfigurationTerms& terms);
/// Adds the derivatives to terms evaluated at the same q, load and directions without them (a
/// line search evaluates values only, and the derivatives at the point it accepts).
void add_derivatives(const model::RobotModel& model, const VectorX& q, const Load& load, const DirectionMask& used,
                     ConfigurationTerms& terms);

/// Adds Q^cable(q, T) to Q.
void add_cable_forces(const model::RobotModel& model, const ConfigurationTerms& terms, const VectorX& tensions,
                      const std::vector<FrictionDirection>& directions, VectorX& Q);

/// Adds ∂Q^cable/∂q at fixed input tensions to dQ (coordinates × coordinates).
void add_cable_force_jacobian(const model::RobotModel& model, const ConfigurationTerms& terms, const VectorX& tensions,
                              const std::vector<FrictionDirection>& directions, MatrixX& dQ);

/// ∂Q/∂T_k: column k (coordinates × cables).
void cable_force_tension_jacobian(const model::RobotModel& model, const ConfigurationTerms& terms,
                                  const std::vector<FrictionDirection>& directions, MatrixX& dQ_dT);

/// Elastic stretch per unit input tension of cable k, inside and outside the arm [m/N]:
/// c_k = (Σ_g Π_{i≤g}x_i·L_{k,g} + L_outside)/EA.
double stretch_compliance(const model::RobotModel& model, const ConfigurationTerms& terms, int cable,
                          FrictionDirection direction);
/// ∂c_k/∂q (coordinates).
void stretch_compliance_gradient(const model::RobotModel& model, const ConfigurationTerms& terms, int cable,
                                 FrictionDirection direction, Eigen::Ref<VectorX> gradient);

/// Second derivatives of one joint's step, for coordinate pair (a, b) of that joint (0 … dof − 1), in the
/// proximal disk frame: ∂²P/∂q_a∂q_b of the distal disk's origin and ∂Ω_a/∂q_b of its rotation
/// axis (central differences of the analytic first derivatives, h = 1e-6 rad).
void joint_step_second_derivatives(const model::Joint& joint, const VectorX& q, int a, int b, Vector3& P_ab,
                                   Vector3& Omega_ab);

/// The two steps of the central differences above for coordinate b of the joint (β ± h·e_b, or ψ ± h),
/// shared by every a: second_derivatives_from(steps, a) is joint_step_second_derivatives(a, b).
struct SecondDerivativeSteps {
  kinematics::JointStep plus, minus;
};
void second_derivative_steps(const model::Joint& joint, const VectorX& q, int b, SecondDerivativeSteps& steps);
void second_derivatives_from(const model::Joint& joint, const SecondDerivativeSteps& steps, int a, Vector3& P_ab,
                             Vector3& Omega_ab);

}  // namespace slender::statics
