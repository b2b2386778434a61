#include "slender/planning/reach.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Cholesky>
#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/statics/solvers.hpp"

namespace slender::planning {

namespace {

Matrix3 skew(const Vector3& v) {
  Matrix3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

}  // namespace

ReachResult reach(const InsertionPlanner& planner, double feed, const kinematics::SectionConfiguration& body,
                  const ReachTarget& target, const ToolGeometry& tool, const ReachOptions& options) {
  const model::RobotModel& model = planner.model();
  // The configuration numbers of `body`; the tip sections' (2-DoF) are the unknowns.
  VectorX x(model.dof());
  std::vector<int> tip;
  int k = 0;
  for (int s = 0; s < model.section_count(); ++s) {
    if (model.sections()[s].dof == 1) {
      x[k++] = body[s].theta;
    } else {
      x[k] = body[s].theta * std::cos(body[s].phi);
      x[k + 1] = body[s].theta * std::sin(body[s].phi);
      tip.push_back(k);
      tip.push_back(k + 1);
      k += 2;
    }
  }
  const int m = static_cast<int>(tip.size());
  // Bounds and ∂q/∂x from the planner's even split: probe each number.
  const VectorX q0 = planner.joints_of(VectorX::Zero(model.dof()));
  MatrixX dq_dx(model.coordinate_count(), m);
  for (int a = 0; a < m; ++a) {
    VectorX e = VectorX::Zero(model.dof());
    e[tip[a]] = 1.0;
    dq_dx.col(a) = planner.joints_of(e) - q0;
  }
  VectorX lo(m), hi(m);
  for (int a = 0; a < m; ++a) {
    lo[a] = -1e9, hi[a] = 1e9;
    for (int c = 0; c < model.coordinate_count(); ++c) {
      if (dq_dx(c, a) == 0.0) continue;
      const model::Joint* joint = nullptr;
      for (const model::Joint& j : model.joints())
        if (c >= j.coordinate && c < j.coordinate + j.dof) joint = &j;
      lo[a] = std::max(lo[a], joint->lower / dq_dx(c, a));
      hi[a] = std::min(hi[a], joint->upper / dq_dx(c, a));
    }
  }
  const Vector3 n = target.normal_W.normalized();
  const Vector3 goal = target.point_W + tool.stand_off * n;
  const Vector3 offset = feed * planner.X_WB(1.0).translation() - feed * planner.X_WB(0.0).translation();
  kinematics::KinematicsResult kin;
  ReachResult r;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, m);
  Vector6 e;
  auto evaluate = [&](const VectorX& xx, bool jac) {
    kinematics::forward(model, planner.joints_of(xx), kin, jac);
    const Vector3 z = kin.X_WT.linear().col(2);
    const Vector3 p = kin.X_WT.translation() + offset + tool.nozzle_offset * z;
    e.head<3>() = p - goal;
    e.tail<3>() = options.orientation_weight * (z + n);
    if (jac) {
      const auto Jp = kin.J_T_q.topRows<3>() * dq_dx;
      const auto Jw = kin.J_T_q.bottomRows<3>() * dq_dx;
      J.topRows<3>() = Jp - tool.nozzle_offset * skew(z) * Jw;
      J.bottomRows<3>() = -options.orientation_weight * skew(z) * Jw;
    }
    return e.squaredNorm();
  };
  double cost = evaluate(x, true);
  double lambda = options.damping;
  for (int it = 0; it < options.max_iterations; ++it) {
    const MatrixX A = J.transpose() * J + lambda * MatrixX::Identity(m, m);
    const VectorX delta = A.ldlt().solve(-J.transpose() * e);
    VectorX x_new = x;
    for (int a = 0; a < m; ++a) x_new[tip[a]] = std::clamp(x[tip[a]] + delta[a], lo[a], hi[a]);
    const Vector6 e_old = e;
    const double cost_new = evaluate(x_new, false);
    if (cost_new < cost) {
      const double moved = (x_new - x).cwiseAbs().maxCoeff();
      x = x_new;
      cost = evaluate(x, true);
      lambda = std::max(lambda / 3, 1e-9);
      if (moved < 1e-12 || cost < 1e-14) break;
    } else {
      e = e_old;
      lambda *= 5;
      if (lambda > 1e3) break;
    }
  }
  evaluate(x, false);
  r.X_WT = kin.X_WT;
  r.X_WT.translation() += offset;
  r.p_nozzle_W = r.X_WT.translation() + tool.nozzle_offset * r.X_WT.linear().col(2);
  r.position_error = (r.p_nozzle_W - goal).norm();
  r.angle_error = std::acos(std::clamp(-r.X_WT.linear().col(2).dot(n), -1.0, 1.0));
  r.configuration = planner.configuration_of(x);
  r.reached = r.position_error <= options.position_tolerance && r.angle_error <= options.angle_tolerance;
  if (!r.reached)
    r.message = fmt::format("out of reach: the nearest pose leaves the nozzle {:.1f} mm from its goal and {:.1f}° off the normal",
                            units::m_to_mm(r.position_error), units::rad_to_deg(r.angle_error));
  r.held = !options.with_statics;
  if (options.with_statics && r.reached) {
    statics::Load load;
    load.payload_mass = tool.mass;
    const auto st = statics::solve_inverse(model, r.configuration, load,
                                           statics::uniform_directions(model, statics::FrictionDirection::Pulling),
                                           options.statics);
    r.held = st.status == statics::Status::Converged;
    if (st.is_converged()) {
      int kmax = 0;
      st.tensions.maxCoeff(&kmax);
      r.peak_tension = st.tensions[kmax];
      r.peak_cable = model.cables()[kmax].name;
    }
    if (!r.held) r.message = fmt::format("reached, but not held: {}", st.brief_report());
  }
  return r;
}

std::vector<ReachTarget> liner_patch(const Scene& scene, const Vector3& p_W, double size, int n, double offset,
                                     const Vector3& heading_W) {
  if (n < 1) throw InvalidArgument("liner_patch: at least one point a side");
  if (!(size >= 0.0)) throw InvalidArgument("liner_patch: the size must not be negative");
  const Combustor& c = scene.combustor;
  const Vector3& a = c.axis_direction_W;
  const Vector3 w = p_W - c.axis_point_W;
  const double x0 = a.dot(w);
  const Vector3 radial = (w - x0 * a).normalized();
  Vector3 tangential = a.cross(radial);
  if (heading_W.dot(tangential) < 0) tangential = -tangential;
  const double R = c.outer_radius();
  std::vector<ReachTarget> targets;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double u = n == 1 ? 0.0 : size * (static_cast<double>(i) / (n - 1) - 0.5);  // axial
      const double v = n == 1 ? 0.0 : size * (static_cast<double>(j) / (n - 1) - 0.5);  // circumferential
      const double phi = (offset + v) / R;
      const Vector3 dir = std::cos(phi) * radial + std::sin(phi) * tangential;
      ReachTarget t;
      t.point_W = c.axis_point_W + (x0 + u) * a + R * dir;
      t.normal_W = -dir;
      targets.push_back(t);
    }
  }
  return targets;
}

}  // namespace slender::planning
