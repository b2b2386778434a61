#include "slender/planning/tip_following.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "slender/core/bounded_least_squares.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "planning/detail/follow_objective.hpp"

namespace slender::planning {

TipFollower::TipFollower(FeedMount mount, Path path, Port port, TipFollowingOptions options)
    : mount_(std::move(mount)), path_(std::move(path)), port_(std::move(port)), options_(options) {
  const model::RobotModel& model = mount_.model();
  // Arc length of every disk from the base.
  disk_arc_.assign(model.joint_count() + 1, 0.0);
  for (int j = 0; j < model.joint_count(); ++j) {
    disk_arc_[j + 1] = disk_arc_[j] + model.joints()[j].segment_length;
    longest_segment_ = std::max(longest_segment_, model.joints()[j].segment_length);
  }
  split_ = kinematics::even_split_map(model);
}

double TipFollower::cost(double feed, const std::vector<Isometry3>& X_FD) const {
  return detail::FollowObjective(*this, feed).cost(X_FD);
}

double TipFollower::follow(double feed, VectorX& x, const JointModel* joint_model, double trust_radius) const {
  const model::RobotModel& model = mount_.model();
  const int n = model.joint_count();  // disks 1..n are free
  // The even split's joints each depend on one number (split_); a joint model's on any.
  auto joints_at = [&](const VectorX& xx) { return joint_model ? joint_model->joints(xx) : split_.joints(xx); };
  const int m = model.dof();
  const detail::FollowObjective objective(*this, feed);
  const std::vector<Vector3>& targets = objective.targets;
  kinematics::KinematicsResult kin;
  kinematics::JointTwists tw;
  auto port_excess = [&](const Isometry3& X, Vector3& e_rho) { return objective.port_excess(X, e_rho); };
  auto cost_of = [&](const VectorX& xx) {
    kinematics::forward(model, joints_at(xx), kin);
    return objective.cost(kin.X_WD);
  };
  // Within the trust region around the model's own point (the loaded model is linear there).
  VectorX lower = split_.lower, upper = split_.upper;
  if (joint_model && trust_radius > 0.0) {
    lower = lower.cwiseMax((joint_model->x0.array() - trust_radius).matrix());
    upper = upper.cwiseMin((joint_model->x0.array() + trust_radius).matrix());
  }
  // Prefix sums per configuration number, walking out from the base.
  Eigen::Matrix<double, 3, Eigen::Dynamic> V(3, m), W(3, m), Z(3, m);
  auto normal_equations = [&](const VectorX& xx, MatrixX& JtJ, VectorX& Jtr) {
    const VectorX q = joints_at(xx);
    kinematics::forward(model, q, kin);
    kinematics::joint_twists(model, q, kin, tw);
    JtJ.setZero();
    Jtr.setZero();
    V.setZero();
    W.setZero();
    Z.setZero();
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, m);
    int last = 0;  // the numbers that move disk i: 0 … last − 1
    for (int i = 1; i <= n; ++i) {
      // Coordinates of joint i−1 move disk i and everything distal.
      const model::Joint& j = model.joints()[i - 1];
      const Vector3 o = kin.X_WD[i].translation();
      for (int d = 0; d < j.dof; ++d) {
        const int c = j.coordinate + d;
        const Vector3 wo = tw.w_W.col(c).cross(o);
        auto add = [&](int v, double f) {
          V.col(v) += f * tw.v_W.col(c);
          W.col(v) += f * tw.w_W.col(c);
          Z.col(v) += f * wo;
          last = std::max(last, v + 1);
        };
        if (!joint_model) {
          add(split_.number[c], split_.factor[c]);
          continue;
        }
        for (int v = 0; v < m; ++v)
          if (const double f = joint_model->S(c, v); f != 0.0) add(v, f);
      }
      const Vector3 r = o - targets[i];
      for (int v = 0; v < last; ++v) J.col(v) = V.col(v) + W.col(v).cross(o) - Z.col(v);
      JtJ.topLeftCorner(last, last).noalias() += J.leftCols(last).transpose() * J.leftCols(last);
      Jtr.head(last).noalias() += J.leftCols(last).transpose() * r;
      Vector3 e;
      if (const double ex = port_excess(kin.X_WD[i], e); ex > 0.0) {
        const Eigen::RowVectorXd Je = detail::kPortWeight * (e.transpose() * J.leftCols(last));
        JtJ.topLeftCorner(last, last).noalias() += Je.transpose() * Je;
        Jtr.head(last).noalias() += Je.transpose() * (detail::kPortWeight * ex);
      }
    }
  };
  // Levenberg–Marquardt with Marquardt's scaling, λ from 1e-3 (÷4 after a step taken, ×8 after one
  // refused, 8 tries an iteration), a number on a bound its gradient pushes out held.
  BoundedLeastSquaresOptions lm;
  lm.max_iterations = options_.max_iterations;
  lm.initial_damping = 1e-3;
  lm.damping_decrease = 4.0;
  lm.damping_increase = 8.0;
  lm.least_damping = 1e-9;
  lm.most_damping = std::numeric_limits<double>::infinity();
  lm.max_trials = 8;
  lm.diagonal_floor = 1e-9;
  lm.hold_active_bounds = true;
  lm.accept_equal_cost = true;
  lm.step_tolerance = options_.step_tolerance;
  lm.done_cost = -std::numeric_limits<double>::infinity();
  return solve_bounded_least_squares(cost_of, normal_equations, lower, upper, x, lm).cost;
}

}  // namespace slender::planning
