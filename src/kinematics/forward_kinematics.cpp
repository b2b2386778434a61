#include "slender/kinematics/forward_kinematics.hpp"

#include <cmath>

namespace slender::kinematics {

namespace {

Matrix3 skew(const Vector3& v) {
  Matrix3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// The scalar functions of θ in the arc step, with their series below a small angle where the
// closed forms lose precision to cancellation.
struct ArcCoefficients {
  double f;  // (1 − cos θ)/θ²
  double g;  // sin θ/θ
  double c;  // (θ − sin θ)/θ³
  double F;  // f'(θ)/θ
  double G;  // g'(θ)/θ
};

ArcCoefficients arc_coefficients(double theta) {
  const double t2 = theta * theta;
  if (theta < 1e-2) {
    return {0.5 - t2 / 24.0 + t2 * t2 / 720.0, 1.0 - t2 / 6.0 + t2 * t2 / 120.0,
            1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0, -1.0 / 12.0 + t2 / 180.0, -1.0 / 3.0 + t2 / 30.0};
  }
  const double s = std::sin(theta), co = std::cos(theta);
  return {(1.0 - co) / t2, s / theta, (theta - s) / (t2 * theta), (theta * s - 2.0 * (1.0 - co)) / (t2 * t2),
          (theta * co - s) / (t2 * theta)};
}

}  // namespace

void joint_step(double segment_length, const Eigen::Vector2d& beta, double twist, JointStep& step) {
  joint_step(segment_length, beta, step);
  if (twist != 0.0) {
    const Matrix3 Z = Eigen::AngleAxisd(twist / 2, Vector3::UnitZ()).toRotationMatrix();
    step.R = Z * step.R * Z;
    step.P = Z * step.P;
    step.dP_dbeta = Z * step.dP_dbeta;
    step.omega_dbeta = Z * step.omega_dbeta;
  }
  step.dP_dtwist = 0.5 * Vector3::UnitZ().cross(step.P);
  step.omega_dtwist = 0.5 * (Vector3::UnitZ() + step.R.col(2));
}

void joint_step(const model::Joint& joint, const VectorX& q, JointStep& step) {
  if (joint.twists)
    joint_step(joint.segment_length, bend_vector(joint, q), q[joint.coordinate + model::Joint::kTwist], step);
  else
    joint_step(joint.segment_length, bend_vector(joint, q), step);
}

double twist_angle(const model::Joint& joint, const VectorX& q) {
  return joint.twists ? q[joint.coordinate + model::Joint::kTwist] : 0.0;
}

Vector3 step_linear(const model::Joint& joint, const JointStep& step, int k) {
  return joint.is_twist(k) ? step.dP_dtwist : Vector3(step.dP_dbeta * bend_direction(joint, k));
}

Vector3 step_angular(const model::Joint& joint, const JointStep& step, int k) {
  return joint.is_twist(k) ? step.omega_dtwist : Vector3(step.omega_dbeta * bend_direction(joint, k));
}

void joint_step(double segment_length, const Eigen::Vector2d& beta, JointStep& step) {
  const double bx = beta.x(), by = beta.y();
  const double theta = beta.norm();
  const ArcCoefficients a = arc_coefficients(theta);
  const Vector3 omega(-by, bx, 0.0);
  const Matrix3 W = skew(omega);
  const Matrix3 W2 = W * W;
  step.R = Matrix3::Identity() + a.g * W + a.f * W2;
  step.P = segment_length * Vector3(a.f * bx, a.f * by, a.g);
  step.dP_dbeta.col(0) = segment_length * Vector3(a.f + bx * bx * a.F, bx * by * a.F, bx * a.G);
  step.dP_dbeta.col(1) = segment_length * Vector3(bx * by * a.F, a.f + by * by * a.F, by * a.G);
  // Spatial angular velocity: the left Jacobian of SO(3) applied to ∂ω/∂β.
  const Matrix3 J_left = Matrix3::Identity() + a.f * W + a.c * W2;
  step.omega_dbeta.col(0) = J_left.col(1);   // ∂ω/∂β_x = +e_y
  step.omega_dbeta.col(1) = -J_left.col(0);  // ∂ω/∂β_y = −e_x
}

Eigen::Vector2d bend_vector(const model::Joint& joint, const VectorX& q) {
  switch (joint.axis) {
    case model::JointAxis::X: return {0.0, q[joint.coordinate]};
    case model::JointAxis::Y: return {q[joint.coordinate], 0.0};
    case model::JointAxis::XY: return {q[joint.coordinate], q[joint.coordinate + 1]};
  }
  return Eigen::Vector2d::Zero();
}

Eigen::Vector2d bend_direction(const model::Joint& joint, int k) {
  switch (joint.axis) {
    case model::JointAxis::X: return {0.0, 1.0};
    case model::JointAxis::Y: return {1.0, 0.0};
    case model::JointAxis::XY:
      return k == 0 ? Eigen::Vector2d(1.0, 0.0) : k == 1 ? Eigen::Vector2d(0.0, 1.0) : Eigen::Vector2d::Zero();
  }
  return Eigen::Vector2d::Zero();
}

void forward(const model::RobotModel& model, const VectorX& q, KinematicsResult& result, bool with_jacobian) {
  forward(model, model.X_WB(), q, result, with_jacobian);
}

void forward(const model::RobotModel& model, const Isometry3& X_WB, const VectorX& q, KinematicsResult& result,
             bool with_jacobian) {
  SLENDER_DEMAND(q.size() == model.coordinate_count(), "joint vector has the wrong size");
  const auto& joints = model.joints();
  const int n = model.joint_count();
  result.X_WD.resize(n + 1);
  result.X_WD[0] = X_WB;
  result.steps.resize(n);
  for (int i = 0; i < n; ++i) {
    JointStep& step = result.steps[i];
    joint_step(joints[i], q, step);
    const Isometry3& X_WP = result.X_WD[i];
    Isometry3& X_WC = result.X_WD[i + 1];
    X_WC.linear().noalias() = X_WP.linear() * step.R;
    X_WC.translation().noalias() = X_WP.translation() + X_WP.linear() * step.P;
    X_WC.makeAffine();
  }
  result.X_WT = result.X_WD[n] * model.X_LT();
  if (!with_jacobian) return;

  result.J_T_q.resize(6, model.coordinate_count());
  const Vector3 p_WT = result.X_WT.translation();
  for (int i = 0; i < n; ++i) {
    const model::Joint& j = joints[i];
    const JointStep& step = result.steps[i];
    const Matrix3& R_WP = result.X_WD[i].linear();
    const Vector3& o_WC = result.X_WD[i + 1].translation();
    for (int k = 0; k < j.dof; ++k) {
      const Vector3 w = R_WP * step_angular(j, step, k);
      const Vector3 v = R_WP * step_linear(j, step, k) + w.cross(p_WT - o_WC);
      result.J_T_q.block<3, 1>(0, j.coordinate + k) = v;
      result.J_T_q.block<3, 1>(3, j.coordinate + k) = w;
    }
  }
}

KinematicsResult forward(const model::RobotModel& model, const VectorX& q, bool with_jacobian) {
  KinematicsResult result;
  forward(model, q, result, with_jacobian);
  return result;
}

void joint_twists(const model::RobotModel& model, const VectorX& q, const KinematicsResult& kin, JointTwists& twists) {
  const int nq = model.coordinate_count();
  twists.w_W.resize(3, nq);
  twists.v_W.resize(3, nq);
  // The steps forward() kept at this q, or (a result filled otherwise) computed here.
  const bool kept = static_cast<int>(kin.steps.size()) == model.joint_count();
  JointStep computed;
  for (const model::Joint& j : model.joints()) {
    const int i = static_cast<int>(&j - model.joints().data());
    if (!kept) joint_step(j, q, computed);
    const JointStep& step = kept ? kin.steps[i] : computed;
    const Matrix3& R_WP = kin.X_WD[i].linear();
    for (int k = 0; k < j.dof; ++k) {
      twists.w_W.col(j.coordinate + k) = R_WP * step_angular(j, step, k);
      twists.v_W.col(j.coordinate + k) = R_WP * step_linear(j, step, k);
    }
  }
}

}  // namespace slender::kinematics
