#include "slender/statics/walls.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "slender/core/error.hpp"

namespace slender::statics {

namespace {

// Below this |sin| of the angle between a rim's plane and the wall's direction the rim's reach
// √(1 − (n·e)²) is held at its value there: a face flat against the wall (n·e = ±1) has a reach
// with a cone point, and its gradient would be unbounded.
constexpr double kLeastReach = 1e-6;

// Central-difference step of the pose gradient's derivative [m, rad]: the gradient's third
// derivatives scale as 1/ρ² (ρ ~ 1 mm in the port), so truncation and round-off both stay near
// 1e-9 of the derivative.
constexpr double kPoseStep = 1e-7;

// The thickness' share of the reach, (t/2)·|σ| with σ = n·e, is rounded off at σ = 0 (a disk
// square to the wall, where which face's rim reaches further swaps) as (t/2)·(√(σ² + ε²) − ε):
// smooth, and at most (t/2)·ε short of the corner's reach (0.6 µm on the default disks).
constexpr double kFaceRounding = 1e-3;

// The disk's gap and its pose gradient (∂g/∂p, n × ∂g/∂n) for a disk at (p, n):
//   g = base(p) − r·√(1 − σ²) − h·(√(σ² + ε²) − ε),  σ = n·e(p),
// base the centre's distance from the wall and e the direction it reaches into the wall.
double disk_gap_at(const Wall& wall, double r, double h, const Vector3& p, const Vector3& n, Vector6* W) {
  Vector3 e, base_p;
  double base;
  Matrix3 de_dp = Matrix3::Zero();
  if (wall.shape == WallShape::Plane) {
    e = -wall.direction_W;
    base = wall.direction_W.dot(p - wall.point_W);
    base_p = wall.direction_W;
  } else {
    const Vector3& a = wall.direction_W;
    const Vector3 w = p - wall.point_W;
    const Vector3 radial = w - w.dot(a) * a;
    const double rho = radial.norm();
    const Vector3 e_rho = rho > 0 ? Vector3(radial / rho) : Vector3(a.unitOrthogonal());
    const Matrix3 de_rho = rho > 0 ? Matrix3((Matrix3::Identity() - a * a.transpose() - e_rho * e_rho.transpose()) / rho)
                                   : Matrix3::Zero();
    const bool inside = wall.shape == WallShape::InsideCylinder;
    e = inside ? e_rho : Vector3(-e_rho);
    de_dp = inside ? de_rho : Matrix3(-de_rho);
    base = inside ? wall.radius - rho : rho - wall.radius;
    base_p = inside ? Vector3(-e_rho) : e_rho;
  }
  const double s = n.dot(e);
  const bool floored = 1.0 - s * s < kLeastReach * kLeastReach;
  const double reach = floored ? kLeastReach : std::sqrt(1.0 - s * s);
  const double corner = std::sqrt(s * s + kFaceRounding * kFaceRounding);
  const double g = base - r * reach - h * (corner - kFaceRounding);
  if (W) {
    // ∂g/∂σ = r·σ/√(1 − σ²) − h·σ/√(σ² + ε²); ∂σ/∂p = (∂e/∂p)ᵀ·n, ∂σ/∂n = e.
    const double dg_ds = (floored ? 0.0 : r * s / reach) - h * s / corner;
    W->head<3>() = base_p + dg_ds * (de_dp.transpose() * n);
    W->tail<3>() = n.cross(Vector3(dg_ds * e));
  }
  return g;
}

}  // namespace

int wall_candidate_count(const model::RobotModel& model, const Load& load) {
  return static_cast<int>(load.walls.size()) * model.joint_count();
}

WallCandidate wall_candidate(const model::RobotModel& model, int index) {
  return {index / model.joint_count(), index % model.joint_count() + 1};
}

bool wall_holds(const Wall& wall, const Vector3& p_W) {
  if (wall.shape != WallShape::Plane) {
    const double t = (p_W - wall.point_W).dot(wall.direction_W);
    if (t < wall.axial_begin || t > wall.axial_end) return false;
  }
  if (wall.hole_radius > 0) {
    const Vector3 w = p_W - wall.hole_point_W;
    if ((w - w.dot(wall.hole_direction_W) * wall.hole_direction_W).norm() < wall.hole_radius) return false;
  }
  return true;
}

double disk_gap(const Wall& wall, double radius, double half_thickness, const Isometry3& X_WD, Vector6* gradient,
                Matrix6* hessian) {
  const Vector3 p = X_WD.translation(), n = X_WD.linear().col(2);
  const double g = disk_gap_at(wall, radius, half_thickness, p, n, gradient);
  if (hessian) {
    for (int k = 0; k < 6; ++k) {
      Vector6 plus, minus;
      if (k < 3) {
        const Vector3 d = kPoseStep * Vector3::Unit(k);
        disk_gap_at(wall, radius, half_thickness, p + d, n, &plus);
        disk_gap_at(wall, radius, half_thickness, p - d, n, &minus);
      } else {
        const Vector3 axis = Vector3::Unit(k - 3);
        const Vector3 n_plus = Eigen::AngleAxisd(kPoseStep, axis) * n, n_minus = Eigen::AngleAxisd(-kPoseStep, axis) * n;
        disk_gap_at(wall, radius, half_thickness, p, n_plus, &plus);
        disk_gap_at(wall, radius, half_thickness, p, n_minus, &minus);
      }
      hessian->col(k) = (plus - minus) / (2 * kPoseStep);
    }
  }
  return g;
}

double disk_radius(const model::RobotModel& model, int disk) {
  return 0.5 * model.sections()[model.joints()[disk - 1].section].disk.outer_diameter;
}

double disk_half_thickness(const model::RobotModel& model, int disk) {
  return 0.5 * model.sections()[model.joints()[disk - 1].section].disk.thickness;
}

void evaluate_wall_gaps(const model::RobotModel& model, const Load& load, const ConfigurationTerms& terms,
                        VectorX& gaps) {
  const int count = wall_candidate_count(model, load);
  gaps.resize(count);
  const auto& X_WD = terms.kinematics.X_WD;
  for (int i = 0; i < count; ++i) {
    const WallCandidate c = wall_candidate(model, i);
    const Wall& wall = load.walls[c.wall];
    gaps[i] = wall_holds(wall, X_WD[c.disk].translation())
                  ? disk_gap(wall, disk_radius(model, c.disk), disk_half_thickness(model, c.disk), X_WD[c.disk])
                  : std::numeric_limits<double>::infinity();
  }
}

void wall_gap_gradient(const model::RobotModel& model, const Load& load, const ConfigurationTerms& terms,
                       int candidate, Eigen::Ref<VectorX> gradient, Vector6* pose_gradient, Matrix6* pose_hessian) {
  const WallCandidate c = wall_candidate(model, candidate);
  const auto& X_WD = terms.kinematics.X_WD;
  Vector6 W;
  disk_gap(load.walls[c.wall], disk_radius(model, c.disk), disk_half_thickness(model, c.disk), X_WD[c.disk], &W,
           pose_hessian);
  if (pose_gradient) *pose_gradient = W;
  gradient.setZero();
  // ∂g/∂q_c = ∂g/∂p·(v_c + w_c × (p − o_{j(c)+1})) + (n × ∂g/∂n)·w_c, for the joints proximal of the disk.
  const Vector3& p = X_WD[c.disk].translation();
  const auto& v = terms.twists.v_W;
  const auto& w = terms.twists.w_W;
  for (int ji = 0; ji < c.disk; ++ji) {
    const model::Joint& j = model.joints()[ji];
    const Vector3 lever = p - X_WD[ji + 1].translation();
    for (int k = j.coordinate; k < j.coordinate + j.dof; ++k)
      gradient[k] = W.head<3>().dot(v.col(k) + w.col(k).cross(lever)) + W.tail<3>().dot(w.col(k));
  }
}

void add_wall_hessian(const model::RobotModel& model, const VectorX& q, const ConfigurationTerms& terms,
                      int candidate, double lambda, const Vector6& pose_gradient, const Matrix6& pose_hessian,
                      MatrixX& dQ) {
  const WallCandidate cand = wall_candidate(model, candidate);
  const auto& X_WD = terms.kinematics.X_WD;
  const auto& v = terms.twists.v_W;
  const auto& w = terms.twists.w_W;
  const Vector3& p = X_WD[cand.disk].translation();
  const Vector3 W_p = lambda * pose_gradient.head<3>(), W_phi = lambda * pose_gradient.tail<3>();
  const model::Joint& last = model.joints()[cand.disk - 1];
  const int moved = last.coordinate + last.dof;
  // ξ_c = (∂p/∂q_c, w_c): the disk's motion per unit q̇_c; joint_of for the order of the chain.
  Matrix6X xi(6, moved);
  std::vector<int> joint_of(moved);
  std::vector<Vector3> lever(moved);
  for (int ji = 0; ji < cand.disk; ++ji) {
    const model::Joint& j = model.joints()[ji];
    for (int k = j.coordinate; k < j.coordinate + j.dof; ++k) {
      joint_of[k] = ji;
      lever[k] = p - X_WD[ji + 1].translation();
      xi.col(k).head<3>() = v.col(k) + w.col(k).cross(lever[k]);
      xi.col(k).tail<3>() = w.col(k);
    }
  }
  // The wrench's change with the pose: ξ_cᵀ·λH·ξ_d.
  dQ.topLeftCorner(moved, moved).noalias() += xi.transpose() * (lambda * pose_hessian) * xi;
  // The motion's change at a fixed wrench, W·∂ξ_c/∂q_d:
  //   d distal of c: ∂ξ_c/∂q_d = (w_c × ξ_d^p, 0);
  //   d proximal of c: the chain distal of d turns with w_d, ∂ξ_c/∂q_d = (w_d × ξ_c^p, w_d × w_c);
  //   the same joint: its own step's second derivatives.
  for (int c = 0; c < moved; ++c) {
    const Vector3 a_c = W_p.cross(w.col(c));                                       // W_p·(w_c × x) = a_c·x
    const Vector3 b_c = Vector3(xi.col(c).head<3>()).cross(W_p) + Vector3(w.col(c)).cross(W_phi);  // ·w_d
    for (int d = 0; d < moved; ++d) {
      if (joint_of[d] > joint_of[c]) {
        dQ(c, d) += a_c.dot(xi.col(d).head<3>());
      } else if (joint_of[d] < joint_of[c]) {
        dQ(c, d) += b_c.dot(w.col(d));
      } else {
        const model::Joint& j = model.joints()[joint_of[c]];
        Vector3 P_cd, Omega_cd;
        joint_step_second_derivatives(j, q, c - j.coordinate, d - j.coordinate, P_cd, Omega_cd);
        const Matrix3& R_WP = X_WD[joint_of[c]].linear();
        const Vector3 v_cd = R_WP * P_cd, w_cd = R_WP * Omega_cd;
        dQ(c, d) += W_p.dot(v_cd + w_cd.cross(lever[c]) + Vector3(w.col(c)).cross(Vector3(w.col(d)).cross(lever[c]))) +
                    W_phi.dot(w_cd);
      }
    }
  }
}

void validate_walls(const std::vector<Wall>& walls) {
  for (const Wall& wall : walls) {
    const std::string which = fmt::format("wall '{}'", wall.name);
    if (!wall.point_W.allFinite()) throw InvalidArgument(which + ": its point must be finite");
    if (!wall.direction_W.allFinite() || std::abs(wall.direction_W.norm() - 1.0) > 1e-9)
      throw InvalidArgument(fmt::format("{}: its direction must be a unit vector, got length {}", which, wall.direction_W.norm()));
    if (wall.shape != WallShape::Plane && (!(wall.radius > 0) || !std::isfinite(wall.radius)))
      throw InvalidArgument(fmt::format("{}: its radius must be positive, got {} m", which, wall.radius));
    if (std::isnan(wall.axial_begin) || std::isnan(wall.axial_end) || !(wall.axial_begin < wall.axial_end))
      throw InvalidArgument(fmt::format("{}: its axial range [{}, {}] m is empty", which, wall.axial_begin, wall.axial_end));
    if (!(wall.hole_radius >= 0) || !std::isfinite(wall.hole_radius))
      throw InvalidArgument(fmt::format("{}: its hole radius must be zero or positive, got {} m", which, wall.hole_radius));
    if (wall.hole_radius > 0 && (!wall.hole_point_W.allFinite() || !wall.hole_direction_W.allFinite() ||
                                 std::abs(wall.hole_direction_W.norm() - 1.0) > 1e-9))
      throw InvalidArgument(which + ": its hole's axis must be a finite point and a unit direction");
  }
}

}  // namespace slender::statics
