#include "slender/planning/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"

namespace slender::planning {

namespace {

Vector3 piece_point(const PathPiece& p, double u) {
  if (p.radius == 0.0) return p.origin_W + u * p.tangent_W;
  const double a = u / p.radius;
  return p.origin_W + p.radius * (std::sin(a) * p.tangent_W + (1.0 - std::cos(a)) * p.normal_W);
}

Vector3 piece_tangent(const PathPiece& p, double u) {
  if (p.radius == 0.0) return p.tangent_W;
  const double a = u / p.radius;
  return std::cos(a) * p.tangent_W + std::sin(a) * p.normal_W;
}

/// Closest point parameter u on a piece (clamped to the piece).
double piece_closest(const PathPiece& p, const Vector3& x) {
  if (p.radius == 0.0) return std::clamp((x - p.origin_W).dot(p.tangent_W), 0.0, p.length);
  const Vector3 centre = p.origin_W + p.radius * p.normal_W;
  const Vector3 w = x - centre;
  const double a = std::atan2(w.dot(p.tangent_W), -w.dot(p.normal_W));
  const double a_end = p.length / p.radius;
  if (a >= 0.0 && a <= a_end) return a * p.radius;
  // Outside the arc: the nearer end.
  return (x - piece_point(p, 0.0)).norm() <= (x - piece_point(p, p.length)).norm() ? 0.0 : p.length;
}

}  // namespace

Path::Path(std::vector<PathPiece> pieces) : pieces_(std::move(pieces)) {
  if (pieces_.empty()) throw InvalidArgument("path: no pieces");
  double s = 0.0;
  for (PathPiece& p : pieces_) {
    p.start = s;
    s += p.length;
  }
  length_ = s;
}

int Path::piece_at(double sigma) const {
  int i = 0;
  while (i + 1 < static_cast<int>(pieces_.size()) && sigma >= pieces_[i + 1].start) ++i;
  return i;
}

Vector3 Path::point(double sigma) const {
  if (sigma <= 0.0) return pieces_.front().origin_W + sigma * pieces_.front().tangent_W;
  if (sigma >= length_) {
    const PathPiece& p = pieces_.back();
    return piece_point(p, p.length) + (sigma - length_) * piece_tangent(p, p.length);
  }
  const PathPiece& p = pieces_[piece_at(sigma)];
  return piece_point(p, sigma - p.start);
}

Vector3 Path::tangent(double sigma) const {
  const PathPiece& p = pieces_[piece_at(std::clamp(sigma, 0.0, length_))];
  return piece_tangent(p, std::clamp(sigma - p.start, 0.0, p.length));
}

double Path::curvature(double sigma) const {
  if (sigma < 0.0 || sigma > length_) return 0.0;
  const PathPiece& p = pieces_[piece_at(sigma)];
  return p.radius == 0.0 ? 0.0 : 1.0 / p.radius;
}

double Path::distance(const Vector3& x, double hint, double window, double* sigma_found) const {
  double best = std::numeric_limits<double>::infinity();
  double best_sigma = hint;
  for (const PathPiece& p : pieces_) {
    if (p.start > hint + window || p.start + p.length < hint - window) continue;
    const double u = piece_closest(p, x);
    const double d = (x - piece_point(p, u)).norm();
    if (d < best) {
      best = d;
      best_sigma = p.start + u;
    }
  }
  // Beyond the ends the path continues straight (as point() does).
  if (hint - window < 0.0) {
    const PathPiece& p = pieces_.front();
    const double u = std::min(0.0, (x - p.origin_W).dot(p.tangent_W));
    const double d = (x - (p.origin_W + u * p.tangent_W)).norm();
    if (d < best) best = d, best_sigma = u;
  }
  if (hint + window > length_) {
    const PathPiece& p = pieces_.back();
    const Vector3 e = piece_point(p, p.length), t = piece_tangent(p, p.length);
    const double u = std::max(0.0, (x - e).dot(t));
    const double d = (x - (e + u * t)).norm();
    if (d < best) best = d, best_sigma = length_ + u;
  }
  if (sigma_found) *sigma_found = best_sigma;
  return best;
}

Path path_from_scene(const Scene& scene, double arm_length) {
  if (!(arm_length > 0.0)) throw InvalidArgument("path: the arm length must be positive");
  const Combustor& c = scene.combustor;
  const Vector3& a = c.axis_direction_W;
  const Vector3& d = scene.port.direction_W;
  const Vector3 w = scene.port.entry_W - c.axis_point_W;
  const Vector3 centre = c.axis_point_W + a.dot(w) * a;  // engine axis in the robot's plane
  const Vector3 w_perp = scene.port.entry_W - centre;
  const Vector3 lateral = w_perp - w_perp.dot(d) * d;      // from the plane through the axis to the port line
  const double r_c = lateral.norm();
  if (!(r_c > 1e-6)) throw InvalidArgument("path: the port axis passes through the engine axis; there is no c-turn");
  const Vector3 e_n = -lateral / r_c;                       // towards the engine axis' vertical plane
  const double height_entry = -w_perp.dot(d);                // entry above the engine axis, along −d
  const double R_m = c.midline_radius;
  const double straight_after_entry = height_entry - (R_m + r_c);
  if (!(straight_after_entry > 0.0))
    throw InvalidArgument("path: the port entry lies below the start of the c-turn (R_m + r_c)");
  const double c_turn = r_c * std::numbers::pi / 2;
  const double c_length = arm_length - c_turn;
  if (!(c_length > 0.0)) throw InvalidArgument("path: the arm is shorter than the c-turn");
  if (c_length >= std::numbers::pi * R_m) throw InvalidArgument("path: the arm is longer than half the mid-line circle");
  std::vector<PathPiece> pieces;
  PathPiece line;
  line.name = "port axis";
  line.origin_W = scene.port.entry_W - arm_length * d;
  line.tangent_W = d;
  line.length = arm_length + straight_after_entry;
  pieces.push_back(line);
  PathPiece turn;
  turn.name = "c-turn";
  turn.origin_W = line.origin_W + line.length * d;
  turn.tangent_W = d;
  turn.normal_W = e_n;
  turn.radius = r_c;
  turn.length = c_turn;
  pieces.push_back(turn);
  // The C around the engine axis: a point at angle φ from the top on a circle of radius R is
  // centre + R·(−d·cos φ + e_n·sin φ), its tangent d·sin φ + e_n·cos φ.
  const auto on_circle = [&](double R, double phi) { return Vector3(centre + R * (-d * std::cos(phi) + e_n * std::sin(phi))); };
  const auto circle_arc = [&](const std::string& name, double R, double phi, double length) {
    PathPiece arc;
    arc.name = name;
    arc.origin_W = on_circle(R, phi);
    arc.tangent_W = d * std::sin(phi) + e_n * std::cos(phi);
    arc.normal_W = d * std::cos(phi) - e_n * std::sin(phi);
    arc.radius = R;
    arc.length = length;
    return arc;
  };
  const CPath& cp = scene.c_path;
  if (cp.offset == 0.0) {
    pieces.push_back(circle_arc("mid-line C", R_m, 0.0, c_length));
  } else {
    // On the mid-line for `start`, then the radius ramps to R_m + offset (a smoothstep over `ramp`
    // of mid-line arc, as 1 mm chords), then the offset circle for the rest of the C's length.
    if (cp.start + cp.ramp >= c_length)
      throw InvalidArgument(fmt::format("path: the C's offset ramp ends {:.1f} mm along the C (c_path.start_mm + ramp_mm), "
                                        "past its end ({:.1f} mm)",
                                        units::m_to_mm(cp.start + cp.ramp), units::m_to_mm(c_length)));
    double used = 0.0;
    if (cp.start > 0.0) {
      pieces.push_back(circle_arc("mid-line C", R_m, 0.0, cp.start));
      used = cp.start;
    }
    const auto radius_at = [&](double t) { return R_m + cp.offset * t * t * (3 - 2 * t); };
    const double phi0 = cp.start / R_m, phi1 = (cp.start + cp.ramp) / R_m;
    const int chords = std::max(8, static_cast<int>(std::ceil(cp.ramp / 0.001)));
    Vector3 from = on_circle(R_m, phi0);
    for (int i = 1; i <= chords; ++i) {
      const double t = static_cast<double>(i) / chords;
      const Vector3 to = on_circle(radius_at(t), phi0 + t * (phi1 - phi0));
      PathPiece chord;
      chord.name = "C offset ramp";
      chord.origin_W = from;
      chord.tangent_W = (to - from).normalized();
      chord.length = (to - from).norm();
      used += chord.length;
      pieces.push_back(chord);
      from = to;
    }
    pieces.push_back(circle_arc("offset C", R_m + cp.offset, phi1, c_length - used));
  }
  Path path(std::move(pieces));
  const double full = path.length() - arm_length;
  if (full > scene.feed.travel)
    throw InvalidArgument(fmt::format("path: full insertion needs {:.1f} mm of feed; the feed stage travels {:.1f} mm",
                                      units::m_to_mm(full), units::m_to_mm(scene.feed.travel)));
  return path;
}

Path path_from_waypoints(const std::vector<Vector3>& waypoints_W) {
  if (waypoints_W.size() < 2) throw InvalidArgument("path: at least two waypoints are needed");
  std::vector<PathPiece> pieces;
  for (size_t i = 0; i + 1 < waypoints_W.size(); ++i) {
    const Vector3 step = waypoints_W[i + 1] - waypoints_W[i];
    if (!(step.norm() > 1e-9))
      throw InvalidArgument(fmt::format("path: waypoints {} and {} coincide", i + 1, i + 2));
    PathPiece p;
    p.name = "waypoints";
    p.origin_W = waypoints_W[i];
    p.tangent_W = step.normalized();
    p.length = step.norm();
    pieces.push_back(p);
  }
  return Path(std::move(pieces));
}

}  // namespace slender::planning
