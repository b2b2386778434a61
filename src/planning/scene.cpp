#include "slender/planning/scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"

namespace slender::planning {

namespace {

void require_positive(double value, const char* field) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw InvalidArgument(fmt::format("scene: {} must be a positive number, got {}", field, value));
}

void normalise(Vector3& v, const std::string& field) {
  const double n = v.norm();
  if (!(n > 1e-12) || !std::isfinite(n)) throw InvalidArgument(fmt::format("scene: {} must be a non-zero direction", field));
  v /= n;
}

/// Radial distance of p from the engine axis [m].
double radial(const Combustor& c, const Vector3& p) {
  const Vector3 w = p - c.axis_point_W;
  return (w - c.axis_direction_W.dot(w) * c.axis_direction_W).norm();
}

}  // namespace

Scene default_scene(double first_section_length) {
  Scene s;
  const double r_c = first_section_length / (std::numbers::pi / 2);
  const double z_pierce = std::sqrt(s.combustor.outer_radius() * s.combustor.outer_radius() - r_c * r_c);
  s.port.entry_W = Vector3(0.0, r_c, z_pierce + s.port.length);
  return s;
}

double port_offset(const Scene& scene) {
  const Combustor& c = scene.combustor;
  const Vector3 w = scene.port.entry_W - c.axis_point_W;
  // The two axes are perpendicular (validated): the offset is the part of w along neither.
  const Vector3 n = c.axis_direction_W.cross(scene.port.direction_W);
  return std::abs(n.normalized().dot(w));
}

double port_mouth_reach(const Scene& scene) {
  const Combustor& c = scene.combustor;
  const Port& port = scene.port;
  const Vector3& a = c.axis_direction_W;
  const Vector3& d = port.direction_W;  // square to a (validated): it keeps its length under P = I − a·aᵀ
  const Vector3 side = d.cross(a);
  const Vector3 e = port.entry_W - c.axis_point_W;
  const Vector3 e_perp = e - e.dot(a) * a;
  const double R_p = 0.5 * port.diameter, R_o = c.outer_radius();
  // The bore's line at angle ψ around the axis, e + t·d + R_p·(cos ψ·a + sin ψ·side), leaves the
  // outer liner where |w₀ + t·d| = R_o with w₀ its point at t = 0 off the engine axis (the part
  // along a does not count): the smaller root of t² + 2(w₀·d)t + |w₀|² − R_o² = 0.
  constexpr int kSamples = 720;
  double deepest = port.length;
  for (int k = 0; k < kSamples; ++k) {
    const Vector3 w0 = e_perp + R_p * std::sin(2 * std::numbers::pi * k / kSamples) * side;
    const double b = w0.dot(d), disc = b * b - w0.squaredNorm() + R_o * R_o;
    if (disc >= 0) deepest = std::max(deepest, -b - std::sqrt(disc));
  }
  return deepest - port.length;
}

void validate_scene(Scene& scene) {
  Combustor& c = scene.combustor;
  normalise(c.axis_direction_W, "combustor.engine_axis.direction");
  require_positive(c.midline_radius, "combustor.midline_radius_mm");
  require_positive(c.annulus_height, "combustor.annulus_height_mm");
  require_positive(c.axial_depth, "combustor.axial_depth_mm");
  if (c.annulus_height >= 2 * c.midline_radius)
    throw InvalidArgument(fmt::format("scene: combustor.annulus_height_mm ({:.1f}) must be less than twice the mid-line "
                                      "radius ({:.1f})", units::m_to_mm(c.annulus_height), units::m_to_mm(c.midline_radius)));
  Port& p = scene.port;
  normalise(p.direction_W, "port.direction");
  require_positive(p.diameter, "port.diameter_mm");
  require_positive(p.length, "port.length_mm");
  if (std::abs(p.direction_W.dot(c.axis_direction_W)) > 1e-9)
    throw InvalidArgument("scene: port.direction must be perpendicular to the engine axis (the robot works in the "
                          "plane perpendicular to it, model-notes §6)");
  const double r_entry = radial(c, p.entry_W), r_inner = radial(c, p.inner_end_W());
  if (!(r_entry > c.outer_radius()))
    throw InvalidArgument(fmt::format("scene: port.entry_mm lies {:.1f} mm from the engine axis, inside the outer liner "
                                      "({:.1f} mm); the entry is outside the casing", units::m_to_mm(r_entry),
                                      units::m_to_mm(c.outer_radius())));
  if (std::abs(r_inner - c.outer_radius()) > 1e-3)
    throw InvalidArgument(fmt::format("scene: the port's inner end (entry + length along its axis) is {:.2f} mm from "
                                      "the engine axis; it must pierce the outer liner ({:.2f} mm) within 1 mm",
                                      units::m_to_mm(r_inner), units::m_to_mm(c.outer_radius())));
  if (!(port_offset(scene) < c.midline_radius))
    throw InvalidArgument("scene: the port axis must pass within the mid-line radius of the engine axis");
  require_positive(scene.feed.tube_diameter, "feed.tube_diameter_mm");
  require_positive(scene.feed.travel, "feed.travel_mm");
  if (scene.feed.tube_diameter >= p.diameter)
    throw InvalidArgument(fmt::format("scene: the feed tube (ø{:.2f} mm) is not narrower than the port (ø{:.2f} mm)",
                                      units::m_to_mm(scene.feed.tube_diameter), units::m_to_mm(p.diameter)));
  require_positive(scene.tool.nozzle_offset, "tool.nozzle_offset_mm");
  require_positive(scene.tool.stand_off, "tool.stand_off_mm");
  if (!(scene.tool.mass >= 0.0)) throw InvalidArgument("scene: tool.mass_g must not be negative");
  const double half_round = std::numbers::pi * c.outer_radius();
  if (!(std::abs(scene.repair_patch.circumferential_offset) <= half_round))
    throw InvalidArgument(fmt::format("scene: repair_patch.circumferential_offset_mm ({:.1f}) must be a finite arc within "
                                      "half the outer liner's circumference (±{:.1f} mm)",
                                      units::m_to_mm(scene.repair_patch.circumferential_offset),
                                      units::m_to_mm(half_round)));
  // The offset C must stay inside the annulus with room for the arm's radius (checked against the
  // robot in check_robot_fits); here: finite, and less than half the annulus.
  const CPath& cp = scene.c_path;
  if (!std::isfinite(cp.offset) || std::abs(cp.offset) >= 0.5 * c.annulus_height)
    throw InvalidArgument(fmt::format("scene: c_path.offset_mm ({:.1f}) must lie within the annulus (|offset| < {:.1f} mm)",
                                      units::m_to_mm(cp.offset), units::m_to_mm(0.5 * c.annulus_height)));
  if (!(cp.start >= 0.0) || !std::isfinite(cp.start))
    throw InvalidArgument(fmt::format("scene: c_path.start_mm ({:.1f}) must be ≥ 0", units::m_to_mm(cp.start)));
  if (!(cp.ramp > 0.0) || !std::isfinite(cp.ramp))
    throw InvalidArgument(fmt::format("scene: c_path.ramp_mm ({:.1f}) must be > 0", units::m_to_mm(cp.ramp)));
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    Obstacle& o = scene.obstacles[i];
    const std::string field = fmt::format("obstacles[{}] ('{}')", i, o.name);
    switch (o.kind) {
      case ObstacleKind::Cylinder:
        require_positive(o.radius, (field + ".radius_mm").c_str());
        if ((o.point2_W - o.point_W).norm() < 1e-9)
          throw InvalidArgument(fmt::format("scene: {}: the cylinder's two axis points coincide", field));
        break;
      case ObstacleKind::Plane: normalise(o.normal_W, field + ".normal"); break;
      case ObstacleKind::Box:
        for (int k = 0; k < 3; ++k) require_positive(o.half_extents[k], (field + ".size_mm").c_str());
        break;
    }
  }
}

void check_robot_fits(const Scene& scene, const model::RobotModel& model) {
  const double arm = model.outer_diameter();
  if (!(scene.port.diameter > arm))
    throw InvalidArgument(fmt::format("scene '{}': the port (ø{:.2f} mm) is not wider than the arm (ø{:.2f} mm); the "
                                      "robot cannot enter", scene.name, units::m_to_mm(scene.port.diameter),
                                      units::m_to_mm(arm)));
  if (!(scene.port.diameter > scene.feed.tube_diameter))
    throw InvalidArgument(fmt::format("scene '{}': the port (ø{:.2f} mm) is not wider than the feed tube (ø{:.2f} mm)",
                                      scene.name, units::m_to_mm(scene.port.diameter),
                                      units::m_to_mm(scene.feed.tube_diameter)));
}

}  // namespace slender::planning
