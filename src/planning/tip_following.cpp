#include "slender/planning/tip_following.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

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
  x = x.cwiseMax(lower).cwiseMin(upper);
  double cost = cost_of(x);
  double lambda = 1e-3;
  MatrixX JtJ(m, m);
  VectorX Jtr(m);
  // Prefix sums per configuration number, walking out from the base.
  Eigen::Matrix<double, 3, Eigen::Dynamic> V(3, m), W(3, m), Z(3, m);
  for (int it = 0; it < options_.max_iterations; ++it) {
    const VectorX q = joints_at(x);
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
    // Active bounds: numbers on a limit whose descent direction points out.
    std::vector<int> free;
    for (int v = 0; v < m; ++v) {
      const bool at_lo = x[v] <= lower[v] + 1e-12 && Jtr[v] > 0;
      const bool at_hi = x[v] >= upper[v] - 1e-12 && Jtr[v] < 0;
      if (!(at_lo || at_hi)) free.push_back(v);
    }
    if (free.empty()) break;
    const int nf = static_cast<int>(free.size());
    bool improved = false;
    double max_step = 0;
    for (int attempt = 0; attempt < 8 && !improved; ++attempt) {
      MatrixX A(nf, nf);
      VectorX b(nf);
      for (int a = 0; a < nf; ++a) {
        b[a] = -Jtr[free[a]];
        for (int c = 0; c < nf; ++c) A(a, c) = JtJ(free[a], free[c]);
        A(a, a) += lambda * (JtJ(free[a], free[a]) + 1e-9);
      }
      const VectorX delta = A.ldlt().solve(b);
      VectorX x_new = x;
      for (int a = 0; a < nf; ++a) x_new[free[a]] += delta[a];
      x_new = x_new.cwiseMax(lower).cwiseMin(upper);
      max_step = (x_new - x).cwiseAbs().maxCoeff();
      const double cost_new = cost_of(x_new);
      if (cost_new <= cost) {
        x = x_new;
        improved = cost_new < cost || max_step == 0;
        cost = cost_new;
        lambda = std::max(lambda / 4, 1e-9);
        improved = true;
      } else {
        lambda *= 8;
      }
    }
    if (!improved || max_step < options_.step_tolerance) break;
  }
  return cost;
}

}  // namespace slender::planning
