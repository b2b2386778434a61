#include "planning/detail/follow_objective.hpp"

namespace slender::planning::detail {

namespace {

/// Margin of the port clearance in the tip-following objective [m], for the disks' tilt and the
/// tube between them.
constexpr double kPortMargin = 0.00015;

}  // namespace

FollowObjective::FollowObjective(const TipFollower& follower, double feed) : port(follower.port()) {
  const FeedMount& mount = follower.mount();
  const model::RobotModel& model = mount.model();
  const int n = model.joint_count();
  targets.resize(n + 1);
  for (int i = 0; i <= n; ++i) targets[i] = mount.to_F(follower.path().point(feed + follower.disk_arcs()[i]), feed);
  entry = mount.to_F(port.entry_W, feed);
  rho_allow = 0.5 * port.diameter - 0.5 * model.outer_diameter() - kPortMargin;
  half_thickness = 0.5 * model.sections().back().disk.thickness;
  past_mouth = follower.longest_segment();
}

double FollowObjective::port_excess(const Isometry3& X, Vector3& e_rho) const {
  // The port's clearance as a penalty: a disk centre inside the channel more than rho_allow off
  // its axis adds w·(ρ − rho_allow) along the radial direction (zero while it keeps clear).
  const Vector3 w = X.translation() - entry;
  const double t_axial = w.dot(port.direction_W);
  // Also one segment past the mouth: the tube from there to the last disk inside passes the edge.
  if (t_axial < -half_thickness || t_axial > port.length + past_mouth) return 0.0;
  const Vector3 radial_W = w - t_axial * port.direction_W;
  // The rim of a tilted disk reaches h·sin(tilt) further out.
  const double rho = radial_W.norm() + half_thickness * X.linear().col(2).cross(port.direction_W).norm();
  if (rho <= rho_allow || radial_W.norm() < 1e-12) return 0.0;
  e_rho = radial_W / radial_W.norm();
  return rho - rho_allow;
}

double FollowObjective::cost(const std::vector<Isometry3>& X_FD) const {
  double c = 0;
  Vector3 e;
  for (size_t i = 1; i < X_FD.size(); ++i) {
    c += (X_FD[i].translation() - targets[i]).squaredNorm();
    const double ex = port_excess(X_FD[i], e);
    c += kPortWeight * kPortWeight * ex * ex;
  }
  return c;
}

}  // namespace slender::planning::detail
