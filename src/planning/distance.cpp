#include "slender/planning/distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace slender::planning {

namespace {

constexpr int kRimSamples = 16;

/// Radial distance of p from the axis through c along unit a.
inline double radial(const Vector3& p, const Vector3& c, const Vector3& a) {
  const Vector3 w = p - c;
  return (w - a.dot(w) * a).norm();
}

/// Max (sign = +1) or min (sign = −1) of samples f[0..n) on a circle, refined by a parabola.
double refined_extreme(const std::array<double, kRimSamples>& f, double sign) {
  int k = 0;
  for (int i = 1; i < kRimSamples; ++i)
    if (sign * f[i] > sign * f[k]) k = i;
  const double fm = f[(k + kRimSamples - 1) % kRimSamples], f0 = f[k], fp = f[(k + 1) % kRimSamples];
  if (std::abs(fm) > 1e8 || std::abs(fp) > 1e8 || std::abs(f0) > 1e8) return f0;  // a masked neighbour
  const double denom = fm - 2 * f0 + fp;
  if (std::abs(denom) < 1e-18) return f0;
  const double delta = std::clamp(0.5 * (fm - fp) / denom, -0.5, 0.5);
  return f0 - 0.25 * (fm - fp) * delta;
}

/// Closest distance between segments p1q1 and p2q2 (Ericson, Real-Time Collision Detection 5.1.9).
double segment_distance(const Vector3& p1, const Vector3& q1, const Vector3& p2, const Vector3& q2) {
  const Vector3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 1e-18 && e <= 1e-18) return r.norm();
  if (a <= 1e-18) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-18) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-18 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

/// Signed distance from p to a box (negative inside).
double box_distance(const Obstacle& o, const Vector3& p) {
  const Vector3 local = o.R_WB.transpose() * (p - o.point_W);
  const Vector3 q = local.cwiseAbs() - o.half_extents;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

struct Tracker {
  Clearance best;
  void offer(double distance, const char* surface, int disk, bool backbone, int section) {
    if (distance < best.distance) best = {distance, surface, disk, backbone, section};
  }
  void offer(double distance, const std::string& surface, int disk, bool backbone, int section) {
    if (distance < best.distance) best = {distance, surface, disk, backbone, section};
  }
};

}  // namespace

std::string Clearance::robot_part() const {
  if (disk < 0) return "feed tube";
  if (is_backbone) return fmt::format("backbone between disks {} and {} (section {})", disk - 1, disk, section + 1);
  if (disk == 0) return "base disk (section 1)";
  return fmt::format("disk {} (section {})", disk, section + 1);
}

SceneDistanceChecker::SceneDistanceChecker(const Scene& scene, const model::RobotModel& model, double feed_tube_length)
    : scene_(scene), feed_length_(feed_tube_length) {
  const auto& joints = model.joints();
  disk_section_.push_back(0);
  disk_radius_.push_back(0.5 * model.sections().front().disk.outer_diameter);
  disk_half_thickness_.push_back(0.5 * model.sections().front().disk.thickness);
  for (const model::Joint& j : joints) {
    const model::Section& s = model.sections()[j.section];
    disk_section_.push_back(j.section);
    disk_radius_.push_back(0.5 * s.disk.outer_diameter);
    disk_half_thickness_.push_back(0.5 * s.disk.thickness);
  }
  tube_radius_ = 0.5 * model.outer_diameter();
  feed_radius_ = 0.5 * scene.feed.tube_diameter;
  port_mouth_reach_ = port_mouth_reach(scene);
}

Clearance SceneDistanceChecker::clearance(const std::vector<Isometry3>& X_WD) const {
  const Combustor& cb = scene_.combustor;
  const Port& port = scene_.port;
  const Vector3& a = cb.axis_direction_W;
  const Vector3& c0 = cb.axis_point_W;
  const double R_o = cb.outer_radius(), R_i = cb.inner_radius(), R_p = 0.5 * port.diameter;
  const double half_depth = 0.5 * cb.axial_depth;
  const double casing = R_o + port.length;  // beyond this radius: outside the engine
  auto axial_port = [&](const Vector3& p) { return (p - port.entry_W).dot(port.direction_W); };
  // In the port's channel, above it, or just below its mouth in the hole's footprint: there the
  // outer liner and the casing have their hole, and the port wall is what binds.
  auto in_channel = [&](const Vector3& p) {
    const double t_axial = axial_port(p), r_port = radial(p, port.entry_W, port.direction_W);
    return (t_axial <= port.length && r_port < R_p + 0.002) || (t_axial <= port.length + 0.02 && r_port < R_p);
  };
  Tracker t;

  // Disks: cylinders, on their rim circles.
  std::array<double, kRimSamples> f_engine{}, f_out{}, f_port{};
  for (size_t i = 0; i < X_WD.size(); ++i) {
    const int section = disk_section_[std::min(i, disk_section_.size() - 1)];
    const double r = disk_radius_[std::min(i, disk_radius_.size() - 1)];
    const double h = disk_half_thickness_[std::min(i, disk_half_thickness_.size() - 1)];
    const Vector3 c = X_WD[i].translation();
    const Matrix3& R = X_WD[i].linear();
    const Vector3 u = R.col(0), v = R.col(1), n = R.col(2);
    const double r_engine = radial(c, c0, a);
    if (r_engine > casing + r) continue;  // outside the casing: free space
    const double t_port = axial_port(c);
    const bool near_port = t_port >= -(r + h) && t_port <= port.length + port_mouth_reach_ + r + h &&
                           radial(c, port.entry_W, port.direction_W) < R_p + r;
    const bool near_hole = radial(c, port.entry_W, port.direction_W) < R_p + r;  // some rim point may be in the hole
    double max_engine = -1e9, min_engine = 1e9, max_port = -1e9;
    for (int side = -1; side <= 1; side += 2) {
      for (int k = 0; k < kRimSamples; ++k) {
        const double psi = 2 * std::numbers::pi * k / kRimSamples;
        const Vector3 p = c + side * h * n + r * (std::cos(psi) * u + std::sin(psi) * v);
        f_engine[k] = radial(p, c0, a);
        f_out[k] = near_hole && in_channel(p) ? -1e9 : f_engine[k];
        // A rim point bears on the port's wall where it is in the bore: past the entry and outside
        // the outer liner, which the bore meets obliquely (port_mouth_reach); past that it is in the
        // combustor, where a disk across the mouth has its far side.
        if (near_port)
          f_port[k] = axial_port(p) >= 0 && f_engine[k] >= R_o ? radial(p, port.entry_W, port.direction_W) : -1e9;
      }
      max_engine = std::max(max_engine, refined_extreme(f_out, 1));
      min_engine = std::min(min_engine, refined_extreme(f_engine, -1));
      if (near_port) max_port = std::max(max_port, refined_extreme(f_port, 1));
    }
    const int disk = static_cast<int>(i);
    if (near_port && max_port > -1e8) t.offer(R_p - max_port, "port wall", disk, false, section);
    if (max_engine > -1e8) t.offer(R_o - max_engine, "outer liner", disk, false, section);
    t.offer(min_engine - R_i, "inner liner", disk, false, section);
    const double an = std::min(1.0, std::abs(a.dot(n)));
    const double extent = r * std::sqrt(1 - an * an) + h * an;
    const double x = a.dot(c - c0);
    t.offer(half_depth - (x + extent), "front axial wall", disk, false, section);
    t.offer(half_depth + (x - extent), "rear axial wall", disk, false, section);
  }

  // Capsules between adjacent disk centres, and the feed tube.
  auto capsule = [&](const Vector3& p, const Vector3& q, double r, int disk, bool backbone, int section) {
    const bool feed = disk < 0;
    // Port wall: the part of the segment inside the channel's axial range.
    const double tp = axial_port(p), tq = axial_port(q);
    const double lo = std::max(0.0, std::min(tp, tq)), hi = std::min(port.length, std::max(tp, tq));
    if (lo <= hi && (radial(p, port.entry_W, port.direction_W) < R_p + r || radial(q, port.entry_W, port.direction_W) < R_p + r)) {
      auto at = [&](double tt) {
        if (std::abs(tq - tp) < 1e-15) return p;
        return Vector3(p + (q - p) * ((tt - tp) / (tq - tp)));
      };
      const double m = std::max(radial(at(lo), port.entry_W, port.direction_W), radial(at(hi), port.entry_W, port.direction_W));
      t.offer(R_p - m - r, "port wall", disk, backbone, section);
    }
    if (!feed) {
      const bool p_out = radial(p, c0, a) > casing + r, q_out = radial(q, c0, a) > casing + r;
      if (!(p_out && q_out)) {
        // Outer liner: max radial at an end (convex), skipping ends in the port's channel.
        double m = -1e9;
        if (!in_channel(p) && !p_out) m = std::max(m, radial(p, c0, a));
        if (!in_channel(q) && !q_out) m = std::max(m, radial(q, c0, a));
        if (m > -1e9) t.offer(R_o - m - r, "outer liner", disk, backbone, section);
        // Inner liner: the least radial distance along the segment.
        const Vector3 pp = (p - c0) - a.dot(p - c0) * a, qq = (q - c0) - a.dot(q - c0) * a;
        const Vector3 dd = qq - pp;
        const double s = dd.squaredNorm() > 1e-18 ? std::clamp(-pp.dot(dd) / dd.squaredNorm(), 0.0, 1.0) : 0.0;
        t.offer((pp + s * dd).norm() - R_i - r, "inner liner", disk, backbone, section);
        const double xp = a.dot(p - c0), xq = a.dot(q - c0);
        t.offer(half_depth - std::max(xp, xq) - r, "front axial wall", disk, backbone, section);
        t.offer(half_depth + std::min(xp, xq) - r, "rear axial wall", disk, backbone, section);
      }
    }
    for (const Obstacle& o : scene_.obstacles) {
      double dist = 0;
      switch (o.kind) {
        case ObstacleKind::Cylinder: dist = segment_distance(p, q, o.point_W, o.point2_W) - o.radius - r; break;
        case ObstacleKind::Plane:
          dist = std::min(o.normal_W.dot(p - o.point_W), o.normal_W.dot(q - o.point_W)) - r;
          break;
        case ObstacleKind::Box:
          dist = std::min({box_distance(o, p), box_distance(o, q), box_distance(o, 0.5 * (p + q))}) - r;
          break;
      }
      t.offer(dist, o.name, disk, backbone, section);
    }
  };
  for (size_t i = 1; i < X_WD.size(); ++i) {
    const int section = disk_section_[std::min(i, disk_section_.size() - 1)];
    capsule(X_WD[i - 1].translation(), X_WD[i].translation(), tube_radius_, static_cast<int>(i), true, section);
  }
  if (!X_WD.empty() && feed_length_ > 0) {
    const Vector3 base = X_WD[0].translation();
    capsule(base, base - feed_length_ * X_WD[0].linear().col(2), feed_radius_, -1, false, -1);
  }
  return t.best;
}

}  // namespace slender::planning
