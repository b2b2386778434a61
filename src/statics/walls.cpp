#include "slender/statics/walls.hpp"

#include <cmath>
#include <limits>
#include <numbers>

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

// Whether a disk (centre p, axis n) reaches across an end of a cylinder's axial range: its
// axial extent r·√(1 − c²) + h·|c| about its centre (c the axis' cosine to the cylinder's) spans
// axial_begin or axial_end.
bool straddles_range_end(const Wall& wall, double r, double h, const Vector3& p, const Vector3& n) {
  if (wall.shape == WallShape::Plane) return false;
  const double t = (p - wall.point_W).dot(wall.direction_W);
  const double c = std::min(1.0, std::abs(n.dot(wall.direction_W)));
  const double extent = r * std::sqrt(1.0 - c * c) + h * c;
  auto spans = [&](double end) { return std::isfinite(end) && t - extent < end && t + extent > end; };
  return spans(wall.axial_begin) || spans(wall.axial_end);
}

// Rim samples of the clipped gap's search, and the golden-section steps that refine the best.
constexpr int kClipSamples = 48;
constexpr int kClipRefinements = 48;

// The gap of the part of a disk inside a cylinder's axial range, for a disk across an end of it
// (the port's bore at its mouth): only that part bears on the wall. The disk is the union of its
// side's generators x(ψ, s) = p + s·h·n + r·u(ψ), s ∈ [−1, 1]; each is clipped to the range, and
// the radial distance, convex along a line, is largest at a clipped end. So with φ = ρ inside the
// cylinder (−ρ outside it)
//   g = ±R − max_ψ max(φ(x(ψ, s_lo)), φ(x(ψ, s_hi))),
// the max over ψ found on kClipSamples rim samples and refined by golden sections. Continuous as
// the disk enters: the first part in is one corner, at the mouth. Its pose gradient, by the
// envelope theorem at the extreme point x: ∂g/∂p = −k, n × ∂g/∂n = −(x − p) × k with k = ∂φ/∂x,
// and where x is where a generator crosses the range's end (s follows the pose to stay on it)
// k − (k·n)/(a·n)·a in place of k. +inf if no part of the disk is in the range.
double clipped_disk_gap_at(const Wall& wall, double r, double h, const Vector3& p, const Vector3& n, Vector6* W) {
  const Vector3& a = wall.direction_W;
  const bool inside = wall.shape == WallShape::InsideCylinder;
  const Vector3 u0 = n.unitOrthogonal(), v0 = n.cross(u0);
  const double an = a.dot(n), t_p = (p - wall.point_W).dot(a);
  struct Extreme {
    double phi = -std::numeric_limits<double>::infinity();
    double s = 0;
    bool crossing = false;
  };
  auto phi_at = [&](const Vector3& x) {
    const Vector3 w = x - wall.point_W;
    const double rho = (w - w.dot(a) * a).norm();
    return inside ? rho : -rho;
  };
  auto generator = [&](double psi) {
    const Vector3 ru = r * (std::cos(psi) * u0 + std::sin(psi) * v0);
    const double t0 = t_p + ru.dot(a), dt = h * an;  // t(s) = t0 + s·dt
    double lo = -1, hi = 1;
    bool lo_crossing = false, hi_crossing = false;
    if (std::abs(dt) < 1e-15) {
      if (t0 < wall.axial_begin || t0 > wall.axial_end) return Extreme{};
    } else {
      // s where the generator meets each end, ordered along s.
      double s_begin = (wall.axial_begin - t0) / dt, s_end = (wall.axial_end - t0) / dt;
      if (s_begin > s_end) std::swap(s_begin, s_end);
      if (s_begin > lo) lo = s_begin, lo_crossing = true;
      if (s_end < hi) hi = s_end, hi_crossing = true;
      if (lo > hi) return Extreme{};
    }
    const Extreme at_lo{phi_at(p + lo * h * n + ru), lo, lo_crossing};
    const Extreme at_hi{phi_at(p + hi * h * n + ru), hi, hi_crossing};
    return at_lo.phi >= at_hi.phi ? at_lo : at_hi;
  };
  int best = -1;
  double best_phi = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < kClipSamples; ++k) {
    const double phi = generator(2 * std::numbers::pi * k / kClipSamples).phi;
    if (phi > best_phi) best_phi = phi, best = k;
  }
  if (best < 0) return std::numeric_limits<double>::infinity();
  // Golden sections over the samples either side of the best.
  const double step = 2 * std::numbers::pi / kClipSamples, golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double x0 = (best - 1) * step, x1 = (best + 1) * step;
  double c = x1 - golden * (x1 - x0), d = x0 + golden * (x1 - x0);
  double fc = generator(c).phi, fd = generator(d).phi;
  for (int i = 0; i < kClipRefinements; ++i) {
    if (fc >= fd) {
      x1 = d, d = c, fd = fc, c = x1 - golden * (x1 - x0), fc = generator(c).phi;
    } else {
      x0 = c, c = d, fc = fd, d = x0 + golden * (x1 - x0), fd = generator(d).phi;
    }
  }
  double psi = fc >= fd ? c : d;
  Extreme e = generator(psi);
  if (e.phi < best_phi) psi = best * step, e = generator(psi);  // never worse than the best sample
  const Vector3 x = p + e.s * h * n + r * (std::cos(psi) * u0 + std::sin(psi) * v0);
  if (W) {
    const Vector3 w = x - wall.point_W;
    const Vector3 radial = w - w.dot(a) * a;
    const double rho = radial.norm();
    const Vector3 e_rho = rho > 0 ? Vector3(radial / rho) : Vector3(a.unitOrthogonal());
    Vector3 k = inside ? e_rho : Vector3(-e_rho);
    if (e.crossing) k -= (k.dot(n) / an) * a;
    W->head<3>() = -k;
    W->tail<3>() = -(x - p).cross(k);
  }
  return (inside ? wall.radius : -wall.radius) - e.phi;
}

// The gap of the segment from a to b (radius r) to a ring's edge (WallShape::Ring), where the
// segment crosses the ring's plane at p_m = a + s·(b − a), s = −t_a/(t_b − t_a) with t the axial
// position from the ring's centre:  g = R − ρ(p_m) − r;  +inf where the segment does not cross the
// plane (t_a < 0 ≤ t_b, or t_b < 0 ≤ t_a: at a disk on the plane, the segment that ends there),
// or crosses it further than R + r from the axis (not through the opening: let go). With (Ga, Gb)
// = (∂g/∂a, ∂g/∂b): with Δ = t_b − t_a, d = b − a and e the radial direction at p_m,
//   ∂g/∂a = −(1 − s)·e + (t_b/Δ²)·(e·d)·ν,   ∂g/∂b = −s·e − (t_a/Δ²)·(e·d)·ν   (ν the axis);
// their sum, the contact's force per unit λ, is perpendicular to the segment.
double ring_gap_at(const Wall& ring, double r, const Vector3& a, const Vector3& b, Vector3* Ga, Vector3* Gb) {
  const Vector3& axis = ring.direction_W;
  const double ta = (a - ring.point_W).dot(axis), tb = (b - ring.point_W).dot(axis);
  if (!((ta < 0 && tb >= 0) || (tb < 0 && ta >= 0))) return std::numeric_limits<double>::infinity();
  const double delta = tb - ta, s = -ta / delta;
  const Vector3 d = b - a;
  const Vector3 w = a + s * d - ring.point_W;
  const Vector3 radial = w - w.dot(axis) * axis;
  const double rho = radial.norm();
  if (rho > ring.radius + r) return std::numeric_limits<double>::infinity();
  if (Ga && Gb) {
    const Vector3 e = rho > 0 ? Vector3(radial / rho) : Vector3(axis.unitOrthogonal());
    const double ed = e.dot(d);
    *Ga = -(1 - s) * e + (tb / (delta * delta)) * ed * axis;
    *Gb = -s * e - (ta / (delta * delta)) * ed * axis;
  }
  return ring.radius - rho - r;
}

// The radius of the segment that ends at disk b: the larger of its two disks' (the base disk as
// the first joint's).
double segment_radius(const model::RobotModel& model, int b) {
  return std::max(disk_radius(model, std::max(1, b - 1)), disk_radius(model, b));
}

// How each coordinate moves a disk: ξ_c = (∂p/∂q_c, w_c) for the coordinates proximal of it, with
// the joint of each (for the chain's order) and its lever p − o_{j+1}.
struct DiskMotion {
  int moved = 0;
  Matrix6X xi;
  std::vector<int> joint_of;
  std::vector<Vector3> lever;
};

DiskMotion disk_motion(const model::RobotModel& model, const ConfigurationTerms& terms, int disk) {
  const auto& X_WD = terms.kinematics.X_WD;
  const auto& v = terms.twists.v_W;
  const auto& w = terms.twists.w_W;
  const Vector3& p = X_WD[disk].translation();
  DiskMotion m;
  if (disk == 0) return m;
  const model::Joint& last = model.joints()[disk - 1];
  m.moved = last.coordinate + last.dof;
  m.xi.resize(6, m.moved);
  m.joint_of.resize(m.moved);
  m.lever.resize(m.moved);
  for (int ji = 0; ji < disk; ++ji) {
    const model::Joint& j = model.joints()[ji];
    for (int k = j.coordinate; k < j.coordinate + j.dof; ++k) {
      m.joint_of[k] = ji;
      m.lever[k] = p - X_WD[ji + 1].translation();
      m.xi.col(k).head<3>() = v.col(k) + w.col(k).cross(m.lever[k]);
      m.xi.col(k).tail<3>() = w.col(k);
    }
  }
  return m;
}

// The change of a disk's motion at a fixed wrench (W_p at its centre, W_phi), W·∂ξ_c/∂q_d, added to dQ:
//   d distal of c: ∂ξ_c/∂q_d = (w_c × ξ_d^p, 0);
//   d proximal of c: the chain distal of d turns with w_d, ∂ξ_c/∂q_d = (w_d × ξ_c^p, w_d × w_c);
//   the same joint: its own step's second derivatives.
void add_motion_change(const model::RobotModel& model, const VectorX& q, const ConfigurationTerms& terms,
                       const DiskMotion& m, const Vector3& W_p, const Vector3& W_phi, MatrixX& dQ) {
  const auto& X_WD = terms.kinematics.X_WD;
  const auto& w = terms.twists.w_W;
  for (int c = 0; c < m.moved; ++c) {
    const Vector3 a_c = W_p.cross(w.col(c));                                         // W_p·(w_c × x) = a_c·x
    const Vector3 b_c = Vector3(m.xi.col(c).head<3>()).cross(W_p) + Vector3(w.col(c)).cross(W_phi);  // ·w_d
    for (int d = 0; d < m.moved; ++d) {
      if (m.joint_of[d] > m.joint_of[c]) {
        dQ(c, d) += a_c.dot(m.xi.col(d).head<3>());
      } else if (m.joint_of[d] < m.joint_of[c]) {
        dQ(c, d) += b_c.dot(w.col(d));
      } else {
        const model::Joint& j = model.joints()[m.joint_of[c]];
        Vector3 P_cd, Omega_cd;
        joint_step_second_derivatives(j, q, c - j.coordinate, d - j.coordinate, P_cd, Omega_cd);
        const Matrix3& R_WP = X_WD[m.joint_of[c]].linear();
        const Vector3 v_cd = R_WP * P_cd, w_cd = R_WP * Omega_cd;
        dQ(c, d) += W_p.dot(v_cd + w_cd.cross(m.lever[c]) +
                            Vector3(w.col(c)).cross(Vector3(w.col(d)).cross(m.lever[c]))) +
                    W_phi.dot(w_cd);
      }
    }
  }
}

}  // namespace

int wall_candidate_count(const model::RobotModel& model, const Load& load) {
  return static_cast<int>(load.walls.size()) * model.joint_count();
}

WallCandidate wall_candidate(const model::RobotModel& model, int index) {
  return {index / model.joint_count(), index % model.joint_count() + 1};
}

bool wall_holds(const Wall& wall, double radius, double half_thickness, const Isometry3& X_WD) {
  const Vector3& p_W = X_WD.translation();
  if (wall.shape != WallShape::Plane) {
    // Any part of the disk in the range: its centre within its half extent along the axis,
    // r·√(1 − c²) + h·|c| with c the cosine of its tilt from the axis.
    const double t = (p_W - wall.point_W).dot(wall.direction_W);
    const double c = std::min(1.0, std::abs(X_WD.linear().col(2).dot(wall.direction_W)));
    const double extent = radius * std::sqrt(1.0 - c * c) + half_thickness * c;
    if (t + extent < wall.axial_begin || t - extent > wall.axial_end) return false;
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
  // Across an end of the range only the part inside bears (clipped_disk_gap_at); the central
  // differences below stay with the form the disk has at its pose.
  const bool clipped = straddles_range_end(wall, radius, half_thickness, p, n);
  auto gap_at = [&](const Vector3& p_at, const Vector3& n_at, Vector6* W) {
    return clipped ? clipped_disk_gap_at(wall, radius, half_thickness, p_at, n_at, W)
                   : disk_gap_at(wall, radius, half_thickness, p_at, n_at, W);
  };
  const double g = gap_at(p, n, gradient);
  if (hessian) {
    for (int k = 0; k < 6; ++k) {
      Vector6 plus, minus;
      if (k < 3) {
        const Vector3 d = kPoseStep * Vector3::Unit(k);
        gap_at(p + d, n, &plus);
        gap_at(p - d, n, &minus);
      } else {
        const Vector3 axis = Vector3::Unit(k - 3);
        const Vector3 n_plus = Eigen::AngleAxisd(kPoseStep, axis) * n, n_minus = Eigen::AngleAxisd(-kPoseStep, axis) * n;
        gap_at(p, n_plus, &plus);
        gap_at(p, n_minus, &minus);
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
    if (wall.shape == WallShape::Ring) {
      gaps[i] = ring_gap_at(wall, segment_radius(model, c.disk), X_WD[c.disk - 1].translation(),
                            X_WD[c.disk].translation(), nullptr, nullptr);
      continue;
    }
    const double r = disk_radius(model, c.disk), h = disk_half_thickness(model, c.disk);
    gaps[i] = wall_holds(wall, r, h, X_WD[c.disk]) ? disk_gap(wall, r, h, X_WD[c.disk])
                                                  : std::numeric_limits<double>::infinity();
  }
}

void wall_gap_gradient(const model::RobotModel& model, const Load& load, const ConfigurationTerms& terms,
                       int candidate, Eigen::Ref<VectorX> gradient, Vector6* pose_gradient, Matrix6* pose_hessian) {
  const WallCandidate c = wall_candidate(model, candidate);
  const Wall& wall = load.walls[c.wall];
  const auto& X_WD = terms.kinematics.X_WD;
  const auto& v = terms.twists.v_W;
  const auto& w = terms.twists.w_W;
  gradient.setZero();
  if (wall.shape == WallShape::Ring) {
    // g(a, b) of the segment's two ends: ∂g/∂q_c = Ga·∂a/∂q_c + Gb·∂b/∂q_c.
    const double r = segment_radius(model, c.disk);
    const Vector3 &a = X_WD[c.disk - 1].translation(), &b = X_WD[c.disk].translation();
    Vector3 Ga, Gb;
    ring_gap_at(wall, r, a, b, &Ga, &Gb);
    if (pose_gradient) *pose_gradient << Ga, Gb;
    if (pose_hessian) {
      // Central differences of the analytic (Ga, Gb) in the six coordinates of (a, b).
      for (int k = 0; k < 6; ++k) {
        const Vector3 step = kPoseStep * Vector3::Unit(k % 3);
        Vector3 Ga_p, Gb_p, Ga_m, Gb_m;
        ring_gap_at(wall, r, k < 3 ? Vector3(a + step) : a, k < 3 ? b : Vector3(b + step), &Ga_p, &Gb_p);
        ring_gap_at(wall, r, k < 3 ? Vector3(a - step) : a, k < 3 ? b : Vector3(b - step), &Ga_m, &Gb_m);
        pose_hessian->col(k) << (Ga_p - Ga_m) / (2 * kPoseStep), (Gb_p - Gb_m) / (2 * kPoseStep);
      }
    }
    for (int ji = 0; ji < c.disk; ++ji) {
      const model::Joint& j = model.joints()[ji];
      const Vector3& o = X_WD[ji + 1].translation();
      for (int k = j.coordinate; k < j.coordinate + j.dof; ++k) {
        gradient[k] = Gb.dot(v.col(k) + w.col(k).cross(b - o));
        if (ji < c.disk - 1) gradient[k] += Ga.dot(v.col(k) + w.col(k).cross(a - o));
      }
    }
    return;
  }
  Vector6 W;
  disk_gap(wall, disk_radius(model, c.disk), disk_half_thickness(model, c.disk), X_WD[c.disk], &W, pose_hessian);
  if (pose_gradient) *pose_gradient = W;
  // ∂g/∂q_c = ∂g/∂p·(v_c + w_c × (p − o_{j(c)+1})) + (n × ∂g/∂n)·w_c, for the joints proximal of the disk.
  const Vector3& p = X_WD[c.disk].translation();
  for (int ji = 0; ji < c.disk; ++ji) {
    const model::Joint& j = model.joints()[ji];
    const Vector3 lever = p - X_WD[ji + 1].translation();
    for (int k = j.coordinate; k < j.coordinate + j.dof; ++k)
      gradient[k] = W.head<3>().dot(v.col(k) + w.col(k).cross(lever)) + W.tail<3>().dot(w.col(k));
  }
}

Vector3 wall_contact_force(const Wall& wall, const Vector6& pose_gradient, double lambda) {
  return wall.shape == WallShape::Ring ? Vector3(lambda * (pose_gradient.head<3>() + pose_gradient.tail<3>()))
                                       : Vector3(lambda * pose_gradient.head<3>());
}

void add_wall_hessian(const model::RobotModel& model, const Load& load, const VectorX& q,
                      const ConfigurationTerms& terms, int candidate, double lambda, const Vector6& pose_gradient,
                      const Matrix6& pose_hessian, MatrixX& dQ) {
  const WallCandidate cand = wall_candidate(model, candidate);
  if (load.walls[cand.wall].shape == WallShape::Ring) {
    // Two points, a = disk − 1 and b = disk, each moved by its own chain: the gradient's change with
    // the points, Σ_xy J_xᵀ·λH_xy·J_y (J_x the position rows of ξ at x), and each point's motion's
    // change at its fixed force λ·G_x.
    const DiskMotion motion[2] = {disk_motion(model, terms, cand.disk - 1), disk_motion(model, terms, cand.disk)};
    for (int x = 0; x < 2; ++x)
      for (int y = 0; y < 2; ++y) {
        const DiskMotion &mx = motion[x], &my = motion[y];
        if (mx.moved == 0 || my.moved == 0) continue;
        dQ.topLeftCorner(mx.moved, my.moved).noalias() +=
            mx.xi.topRows<3>().transpose() * (lambda * pose_hessian.block<3, 3>(3 * x, 3 * y)) * my.xi.topRows<3>();
      }
    for (int x = 0; x < 2; ++x)
      add_motion_change(model, q, terms, motion[x], lambda * pose_gradient.segment<3>(3 * x), Vector3::Zero(), dQ);
    return;
  }
  // The wrench's change with the pose, ξ_cᵀ·λH·ξ_d, and the motion's change at a fixed wrench.
  const DiskMotion m = disk_motion(model, terms, cand.disk);
  dQ.topLeftCorner(m.moved, m.moved).noalias() += m.xi.transpose() * (lambda * pose_hessian) * m.xi;
  add_motion_change(model, q, terms, m, lambda * pose_gradient.head<3>(), lambda * pose_gradient.tail<3>(), dQ);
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
