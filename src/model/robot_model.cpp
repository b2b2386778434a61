#include "slender/model/robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include <fmt/format.h>

#include "slender/core/units.hpp"

namespace slender::model {

const char* to_string(JointKind kind) {
  switch (kind) {
    case JointKind::Bevelled: return "bevelled";
    case JointKind::TwinPivot: return "twin_pivot";
    case JointKind::Continuous: return "continuous";
  }
  return "?";
}

Isometry3 pose_to_isometry(const PoseDescription& pose) {
  Isometry3 X = Isometry3::Identity();
  X.linear() = (Eigen::AngleAxisd(pose.rotation_xyz.x(), Vector3::UnitX()) *
                Eigen::AngleAxisd(pose.rotation_xyz.y(), Vector3::UnitY()) *
                Eigen::AngleAxisd(pose.rotation_xyz.z(), Vector3::UnitZ()))
                   .toRotationMatrix();
  X.translation() = pose.position;
  return X;
}

const char* to_string(CoordinateKind kind) {
  switch (kind) {
    case CoordinateKind::Bend: return "bend";
    case CoordinateKind::BendX: return "bend_x";
    case CoordinateKind::BendY: return "bend_y";
    case CoordinateKind::Twist: return "twist";
  }
  return "?";
}

double shear_modulus(const BackboneDescription& b) {
  return b.shear_modulus > 0.0 ? b.shear_modulus : b.youngs_modulus / (2.0 * (1.0 + b.poisson_ratio));
}

double rod_free_length(const SectionDescription& s) {
  const double pitch = s.length / s.joint_count;
  if (s.joint_kind == JointKind::Continuous) return pitch;
  return s.backbone.free_length > 0.0 ? s.backbone.free_length : pitch - s.disk.thickness;
}

double bevel_rest_gap(double lever, double face_slope) { return 2.0 * std::abs(lever) * std::tan(face_slope); }

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw DescriptionError(path, what); }

void require_positive(double value, const std::string& path, const char* unit_hint) {
  if (!std::isfinite(value) || value <= 0.0) fail(path, fmt::format("must be positive ({}), got {}", unit_hint, value));
}

void require_non_negative(double value, const std::string& path) {
  if (!std::isfinite(value) || value < 0.0) fail(path, fmt::format("must be zero or positive, got {}", value));
}

void require_finite(const Vector3& v, const std::string& path) {
  if (!v.allFinite()) fail(path, "must be finite");
}

// A rod of the backbone in a disk's plane, for overlap checks.
struct Circle {
  Eigen::Vector2d centre;
  double radius;
  std::string what;
};

// Rods of one joint sit on its pivot line: the x axis for an X joint, the y axis for a Y joint.
void add_rods(const BackboneDescription& backbone, JointAxis axis, const std::string& what, std::vector<Circle>& rods) {
  const Eigen::Vector2d dir = axis == JointAxis::Y ? Eigen::Vector2d(0, 1) : Eigen::Vector2d(1, 0);
  const double r = backbone.rod_diameter / 2;
  if (backbone.rod_count == 1) {
    rods.push_back({Eigen::Vector2d::Zero(), r, what});
  } else {
    rods.push_back({dir * backbone.rod_offset, r, what});
    rods.push_back({-dir * backbone.rod_offset, r, what});
  }
}

const HoleDescription& hole_in_stage(const CableDescription& cable, const std::string& stage) {
  const auto it = cable.stage_holes.find(stage);
  return it == cable.stage_holes.end() ? cable.hole : it->second;
}

std::string hole_path(const CableDescription& cable, int cable_index, const std::string& stage) {
  return cable.stage_holes.count(stage) ? fmt::format("cables[{}].holes.{}", cable_index, stage)
                                        : fmt::format("cables[{}].hole", cable_index);
}

void validate_section(const SectionDescription& s, int i) {
  const std::string p = fmt::format("sections[{}]", i);
  if (s.stage.empty()) fail(p + ".stage", "must name a stage");
  require_positive(s.length, p + ".length_mm", "mm");
  if (s.joint_count < 1) fail(p + ".joints", fmt::format("must be at least 1, got {}", s.joint_count));
  if (s.joint_kind == JointKind::TwinPivot && s.joint_count % 2 != 0)
    fail(p + ".joints", fmt::format("a twin-pivot section alternates y and x joints and needs an even count, got {}",
                                    s.joint_count));
  require_positive(s.disk.outer_diameter, p + ".disk.outer_diameter_mm", "mm");
  require_non_negative(s.disk.inner_diameter, p + ".disk.inner_diameter_mm");
  if (s.disk.inner_diameter >= s.disk.outer_diameter)
    fail(p + ".disk.inner_diameter_mm", "the working channel must be narrower than the disk");
  require_positive(s.disk.thickness, p + ".disk.thickness_mm", "mm");
  require_non_negative(s.disk.mass, p + ".disk.mass_g");
  const double pitch = s.length / s.joint_count;
  if (s.joint_kind != JointKind::Continuous && s.disk.thickness >= pitch)
    fail(p + ".disk.thickness_mm", fmt::format("disk thickness {:.3f} mm leaves no gap in a pitch of {:.3f} mm",
                                               units::m_to_mm(s.disk.thickness), units::m_to_mm(pitch)));
  if (s.has_limits) {
    const double max_limit = units::deg_to_rad(90.0);
    for (auto [value, key] : {std::pair{s.interlock_positive, "positive"}, std::pair{s.interlock_negative, "negative"}}) {
      if (!std::isfinite(value) || value <= 0.0 || value >= max_limit)
        fail(fmt::format("{}.interlock_deg.{}", p, key),
             fmt::format("interlock angle must lie in (0°, 90°), got {:.4g}°", units::rad_to_deg(value)));
    }
  } else if (s.joint_kind != JointKind::Continuous) {
    fail(p + ".interlock_deg", "a bevelled or twin-pivot section needs its interlock angles");
  }
  const auto& b = s.backbone;
  require_positive(b.youngs_modulus, p + ".backbone.youngs_modulus_gpa", "GPa");
  require_positive(b.rod_diameter, p + ".backbone.rod_diameter_mm", "mm");
  if (b.rod_count != 1 && b.rod_count != 2)
    fail(p + ".backbone.rod_count", fmt::format("must be 1 (on the axis) or 2 (on the pivot line), got {}", b.rod_count));
  require_non_negative(b.rod_offset, p + ".backbone.rod_offset_mm");
  if (b.rod_count == 1 && b.rod_offset != 0.0)
    fail(p + ".backbone.rod_offset_mm", "a single rod lies on the axis: its offset must be 0");
  if (b.rod_count == 2 && b.rod_offset < b.rod_diameter / 2)
    fail(p + ".backbone.rod_offset_mm", "two rods on the pivot line must not overlap each other");
  if (s.joint_kind == JointKind::Continuous && b.rod_offset != 0.0)
    fail(p + ".backbone.rod_offset_mm", "a continuous backbone must lie on the axis (offset 0)");
  if (s.joint_kind == JointKind::Continuous) {
    // ν of an isotropic material lies in (−1, 0.5); G follows from it unless given.
    if (!std::isfinite(b.poisson_ratio) || b.poisson_ratio <= -1.0 || b.poisson_ratio >= 0.5)
      fail(p + ".backbone.poisson_ratio", fmt::format("must lie in (−1, 0.5), got {}", b.poisson_ratio));
    if (b.free_length != 0.0 || b.plateau_stress != 0.0)
      fail(p + ".backbone", "free_length_mm and plateau_stress_mpa belong to the rods between pivot disks: a "
                            "continuous backbone bends over its whole length");
    if (b.shear_modulus != 0.0) {
      require_positive(b.shear_modulus, p + ".backbone.shear_modulus_gpa", "GPa");
      if (b.poisson_ratio != kDefaultPoissonRatio)
        fail(p + ".backbone.shear_modulus_gpa",
             "give poisson_ratio (G = E/(2(1 + ν))) or shear_modulus_gpa (G itself), not both");
    }
  } else {
    if (b.poisson_ratio != kDefaultPoissonRatio || b.shear_modulus != 0.0 || b.torsion != Torsion::Free)
      fail(p + ".backbone", "poisson_ratio, shear_modulus_gpa and torsion belong to continuous backbones: "
                            "bevelled and twin-pivot joints are torsion-rigid (their rod pairs resist it)");
  }
  if (b.free_length < 0.0 || !std::isfinite(b.free_length))
    fail(p + ".backbone.free_length_mm", "must be positive (not given: the pitch less the disk's thickness)");
  if (b.plateau_stress < 0.0 || !std::isfinite(b.plateau_stress))
    fail(p + ".backbone.plateau_stress_mpa", "must be positive (not given: linear rods)");
  if (!(b.strain_limit > 0.0 && b.strain_limit <= kMaxRodStrainLimit))
    fail(p + ".backbone.strain_limit_pct",
         fmt::format("must lie in (0, {}] %: no backbone rod recovers from more, got {} %", 100.0 * kMaxRodStrainLimit,
                     100.0 * b.strain_limit));
  if (b.free_length > pitch + 1e-12)
    fail(p + ".backbone.free_length_mm",
         fmt::format("the rods' free length must not exceed the pitch, {} mm", units::m_to_mm(pitch)));
  if (s.joint_land < 0.0 || !std::isfinite(s.joint_land))
    fail(p + ".joint_land_mm", "must be zero (no land) or positive");
  if (s.joint_land != 0.0 && s.joint_kind == JointKind::Continuous)
    fail(p + ".joint_land_mm", "a pivot land belongs to bevelled and twin-pivot joints: a continuous backbone has no "
                               "pivot ridge");
  if (s.joint_land > s.disk.outer_diameter)
    fail(p + ".joint_land_mm", fmt::format("the land ({} mm) must not be wider than the disk ({} mm)",
                                           units::m_to_mm(s.joint_land), units::m_to_mm(s.disk.outer_diameter)));
  if (b.rod_count == 2 && b.rod_offset + b.rod_diameter / 2 > s.disk.outer_diameter / 2)
    fail(p + ".backbone.rod_offset_mm", "the rods lie outside the disk");
  if (b.rod_count == 2 && b.rod_offset - b.rod_diameter / 2 < s.disk.inner_diameter / 2)
    fail(p + ".backbone.rod_offset_mm", "the rods cut into the working channel");
}

void validate_cable(const CableDescription& c, int i, int section_count) {
  const std::string p = fmt::format("cables[{}]", i);
  if (c.name.empty()) fail(p + ".name", "must not be empty");
  if (c.section < 0 || c.section >= section_count)
    fail(p + ".section", fmt::format("cable '{}' is anchored at section {}, but the robot has sections 1 to {}", c.name,
                                     c.section + 1, section_count));
  auto check_hole = [&](const HoleDescription& h, const std::string& hp) {
    require_positive(h.pitch_radius, hp + ".pitch_radius_mm", "mm");
    require_positive(h.diameter, hp + ".diameter_mm", "mm");
    if (!std::isfinite(h.phase)) fail(hp + ".phase_deg", "must be finite");
    if (h.diameter < c.diameter)
      fail(hp + ".diameter_mm", fmt::format("hole ø{:.3f} mm is narrower than the cable ø{:.3f} mm",
                                            units::m_to_mm(h.diameter), units::m_to_mm(c.diameter)));
  };
  require_positive(c.diameter, p + ".diameter_mm", "mm");
  check_hole(c.hole, p + ".hole");
  for (const auto& [stage, h] : c.stage_holes) check_hole(h, p + ".holes." + stage);
  require_positive(c.axial_stiffness, p + ".axial_stiffness_n", "N");
  require_positive(c.breaking_load, p + ".breaking_load_n", "N");
  require_positive(c.rated_load, p + ".rated_load_n", "N");
  if (c.rated_load > c.breaking_load)
    fail(p + ".rated_load_n", fmt::format("rated load {} N exceeds the breaking load {} N", c.rated_load, c.breaking_load));
  require_non_negative(c.pretension, p + ".pretension_n");
  if (c.pretension >= c.rated_load)
    fail(p + ".pretension_n", fmt::format("pretension {} N must be below the rated load {} N", c.pretension, c.rated_load));
  require_non_negative(c.outside_length, p + ".outside_length_mm");
}

/// The largest turn ψ a cable can make at a hole: a piece leans by half its joint's angle, so the
/// turn between two pieces is at most the larger joint angle; a 2-DoF joint bends up to √2 times
/// its per-coordinate limit, and one without limits up to 180°.
double largest_turn(const RobotDescription& d) {
  double psi = 0.0;
  for (const auto& s : d.sections) {
    const double limit = std::max(s.interlock_positive, s.interlock_negative);
    if (s.joint_kind != JointKind::Continuous) psi = std::max(psi, limit);
    else psi = std::max(psi, s.has_limits ? std::min(std::sqrt(2.0) * limit, units::kPi) : units::kPi);
  }
  return psi;
}

/// The largest friction coefficient a cable can have at a hole: steel on steel, dry, is below 1.
constexpr double kMaxFriction = 10.0;

/// 0 ≤ μ(ψ) ≤ kMaxFriction wherever a cable can turn: a negative μ would make friction push the
/// cable along, and a huge one is no material pair.
void validate_friction(const RobotDescription& d) {
  const auto& c = d.friction.coefficients;
  const double psi_max = largest_turn(d);
  std::vector<double> candidates = {0.0, psi_max};
  if (c[2] != 0.0) {
    const double vertex = -c[1] / (2.0 * c[2]);
    if (vertex > 0.0 && vertex < psi_max) candidates.push_back(vertex);
  }
  for (double psi : candidates) {
    const double mu = d.friction.mu(psi);
    if (!std::isfinite(mu) || mu < 0.0 || mu > kMaxFriction)
      fail("friction.mu_coefficients",
           fmt::format("μ(ψ) = c0 + c1·ψ + c2·ψ² is {:.4g} at ψ = {:.4g}°; it must lie in [0, {}] for every turn ψ "
                       "from 0° to {:.4g}° (the largest joint angle)",
                       mu, units::rad_to_deg(psi), kMaxFriction, units::rad_to_deg(psi_max)));
  }
}

}  // namespace

RobotModel RobotModel::with_base(const PoseDescription& base) const {
  require_finite(base.position, "base.position_mm");
  require_finite(base.rotation_xyz, "base.rotation_deg");
  RobotModel m = *this;
  m.description_.base = base;
  m.X_WB_ = pose_to_isometry(base);
  return m;
}

RobotModel RobotModel::compile(const RobotDescription& d) {
  if (d.format_version != 1) fail("format_version", fmt::format("unsupported format version {} (this build reads 1)", d.format_version));
  if (d.sections.empty()) fail("sections", "a robot needs at least one section");
  if (d.cables.empty()) fail("cables", "a robot needs at least one cable");
  require_finite(d.gravity_W, "gravity_m_s2");
  require_finite(d.base.position, "base.position_mm");
  require_finite(d.base.rotation_xyz, "base.rotation_deg");
  require_finite(d.tool.position, "tool.position_mm");
  require_finite(d.tool.rotation_xyz, "tool.rotation_deg");
  require_non_negative(d.tool_mass, "tool.mass_g");
  for (double c : d.friction.coefficients)
    if (!std::isfinite(c)) fail("friction.mu_coefficients", "must be finite");

  RobotModel m;
  m.description_ = d;
  m.X_WB_ = pose_to_isometry(d.base);
  m.X_LT_ = pose_to_isometry(d.tool);

  // Sections and joints.
  int coordinate = 0;
  for (int si = 0; si < static_cast<int>(d.sections.size()); ++si) {
    const SectionDescription& sd = d.sections[si];
    validate_section(sd, si);
    Section s;
    s.name = std::to_string(si + 1);
    s.stage = sd.stage;
    s.kind = sd.joint_kind;
    s.first_joint = static_cast<int>(m.joints_.size());
    s.joint_count = sd.joint_count;
    s.first_coordinate = coordinate;
    s.dof = sd.joint_kind == JointKind::Bevelled ? 1 : 2;
    s.length = sd.length;
    s.disk = sd.disk;
    const double pitch = sd.length / sd.joint_count;
    const double inertia =
        sd.backbone.rod_count * units::kPi * std::pow(sd.backbone.rod_diameter, 4) / 64.0;
    for (int k = 0; k < sd.joint_count; ++k) {
      Joint j;
      j.section = si;
      j.index_in_section = k;
      j.kind = sd.joint_kind;
      j.axis = sd.joint_kind == JointKind::Bevelled    ? JointAxis::X
               : sd.joint_kind == JointKind::Continuous ? JointAxis::XY
               : (k % 2 == 0)                           ? JointAxis::Y
                                                        : JointAxis::X;
      j.twists = j.axis == JointAxis::XY && sd.backbone.torsion == Torsion::Free;
      j.dof = j.axis == JointAxis::XY ? (j.twists ? 3 : 2) : 1;
      j.coordinate = coordinate;
      coordinate += j.dof;
      j.segment_length = pitch;
      const double free_length = rod_free_length(sd);
      j.stiffness = sd.backbone.youngs_modulus * inertia / free_length;
      j.rod_strain_per_rad = sd.backbone.rod_diameter / (2.0 * free_length);
      j.rod_strain_limit = sd.backbone.strain_limit;
      if (sd.backbone.plateau_stress > 0.0)
        j.moment_limit = sd.backbone.rod_count * sd.backbone.plateau_stress * std::pow(sd.backbone.rod_diameter, 3) / 6.0;
      // A round rod's polar moment is twice its bending moment: G·J/Δℓ = G·2I/Δℓ.
      if (j.twists) j.torsional_stiffness = shear_modulus(sd.backbone) * 2.0 * inertia / pitch;
      m.has_twist_ = m.has_twist_ || j.twists;
      for (int c = 0; c < j.dof; ++c) m.coordinate_joint_.push_back(static_cast<int>(m.joints_.size()));
      if (sd.has_limits) {
        j.upper = sd.interlock_positive;
        j.lower = -sd.interlock_negative;
      } else {
        j.upper = std::numeric_limits<double>::infinity();
        j.lower = -std::numeric_limits<double>::infinity();
      }
      if (sd.joint_kind != JointKind::Continuous) {
        j.face_slope_positive = sd.interlock_positive / 2;
        j.face_slope_negative = sd.interlock_negative / 2;
        j.face_slope_sin[0] = std::sin(j.face_slope_positive);
        j.face_slope_cos[0] = std::cos(j.face_slope_positive);
        j.face_slope_sin[1] = std::sin(j.face_slope_negative);
        j.face_slope_cos[1] = std::cos(j.face_slope_negative);
      }
      j.disk_mass = sd.disk.mass;
      j.land_width = sd.joint_land;
      m.joints_.push_back(j);
    }
    s.coordinate_count = coordinate - s.first_coordinate;
    m.dof_ += s.dof;
    m.total_length_ += sd.length;
    m.outer_diameter_ = std::max(m.outer_diameter_, sd.disk.outer_diameter);
    m.sections_.push_back(std::move(s));
  }
  m.coordinate_count_ = coordinate;
  validate_friction(d);

  // Cables.
  std::set<std::string> names;
  const int section_count = static_cast<int>(d.sections.size());
  for (int ci = 0; ci < static_cast<int>(d.cables.size()); ++ci) {
    const CableDescription& cd = d.cables[ci];
    validate_cable(cd, ci, section_count);
    if (!names.insert(cd.name).second) fail(fmt::format("cables[{}].name", ci), fmt::format("duplicate cable name '{}'", cd.name));
    for (const auto& [stage, h] : cd.stage_holes) {
      (void)h;
      bool used = false;
      for (const auto& s : d.sections) used = used || s.stage == stage;
      if (!used) fail(fmt::format("cables[{}].holes.{}", ci, stage), fmt::format("no section has stage '{}'", stage));
    }
    Cable c;
    c.name = cd.name;
    c.section = cd.section;
    c.anchor_joint = m.sections_[cd.section].first_joint + m.sections_[cd.section].joint_count - 1;
    c.diameter = cd.diameter;
    c.hole_diameter = hole_in_stage(cd, d.sections[cd.section].stage).diameter;
    c.axial_stiffness = cd.axial_stiffness;
    c.breaking_load = cd.breaking_load;
    c.rated_load = cd.rated_load;
    c.pretension = cd.pretension;
    c.outside_length = cd.outside_length;
    for (int ji = 0; ji <= c.anchor_joint; ++ji) {
      const Joint& j = m.joints_[ji];
      const HoleDescription& h = hole_in_stage(cd, d.sections[j.section].stage);
      CablePiece piece;
      piece.joint = ji;
      piece.hole_xy = h.pitch_radius * Eigen::Vector2d(std::cos(h.phase), std::sin(h.phase));
      piece.rest_length = j.segment_length;
      if (j.axis != JointAxis::XY) {
        // The lever is the hole's distance from the pivot line, positive on the side the joint
        // bends towards: y for an X joint (bends towards +y), x for a Y joint (towards +x).
        piece.lever = j.axis == JointAxis::X ? piece.hole_xy.y() : piece.hole_xy.x();
        piece.face_slope = piece.lever >= 0 ? j.face_slope_positive : j.face_slope_negative;
        piece.rest_gap = bevel_rest_gap(piece.lever, piece.face_slope);
      }
      c.pieces.push_back(piece);
    }
    m.cables_.push_back(std::move(c));
  }

  // Holes in every disk: inside the disk, outside the channel, clear of each other and of rods.
  for (int si = 0; si < section_count; ++si) {
    const SectionDescription& sd = d.sections[si];
    const Section& s = m.sections_[si];
    std::vector<Circle> rods;
    for (int k = 0; k < s.joint_count; ++k) {
      const Joint& j = m.joints_[s.first_joint + k];
      if (j.axis != JointAxis::XY || k == 0)
        add_rods(sd.backbone, j.axis == JointAxis::XY ? JointAxis::X : j.axis,
                 fmt::format("a backbone rod of section {}", si + 1), rods);
    }
    std::vector<Circle> holes;
    std::vector<double> cable_area;  // Σ d² of the cables through each of `holes` (a shared hole)
    for (int ci = 0; ci < static_cast<int>(d.cables.size()); ++ci) {
      const CableDescription& cd = d.cables[ci];
      if (cd.section < si) continue;
      const HoleDescription& h = hole_in_stage(cd, sd.stage);
      const std::string hp = hole_path(cd, ci, sd.stage);
      const Eigen::Vector2d centre = h.pitch_radius * Eigen::Vector2d(std::cos(h.phase), std::sin(h.phase));
      const double r = h.diameter / 2;
      if (h.pitch_radius + r > sd.disk.outer_diameter / 2 + 1e-12)
        fail(hp, fmt::format("hole of cable '{}' (pitch radius {:.3f} mm, ø{:.3f} mm) lies outside the ø{:.3f} mm disk of section {}",
                             cd.name, units::m_to_mm(h.pitch_radius), units::m_to_mm(h.diameter),
                             units::m_to_mm(sd.disk.outer_diameter), si + 1));
      if (h.pitch_radius - r < sd.disk.inner_diameter / 2 - 1e-12)
        fail(hp, fmt::format("hole of cable '{}' (pitch radius {:.3f} mm, ø{:.3f} mm) cuts into the ø{:.3f} mm working channel of section {}",
                             cd.name, units::m_to_mm(h.pitch_radius), units::m_to_mm(h.diameter),
                             units::m_to_mm(sd.disk.inner_diameter), si + 1));
      for (const Circle& rod : rods)
        if ((rod.centre - centre).norm() < rod.radius + r)
          fail(hp, fmt::format("hole of cable '{}' overlaps {}", cd.name, rod.what));
      bool shares = false;
      for (std::size_t k = 0; k < holes.size() && !shares; ++k) {
        const Circle& other = holes[k];
        // Holes at exactly the same place are one hole that cables share (the TDCR benchmark
        // routes its second segment's tendons so); a partial overlap is an error.
        shares = (other.centre - centre).norm() < 1e-9 && std::abs(other.radius - r) < 1e-9;
        if (shares) {
          // The cables' cross-sections must fit in the hole's (necessary, not sufficient, for a packing).
          cable_area[k] += cd.diameter * cd.diameter;
          if (cable_area[k] > h.diameter * h.diameter * (1 + 1e-12))
            fail(hp, fmt::format("hole of cable '{}' is the ø{:.3f} mm hole of {} in the disks of section {}, and the "
                                 "cables through it do not fit: the sum of their diameters squared, {:.4g} mm², exceeds "
                                 "the hole's {:.4g} mm²",
                                 cd.name, units::m_to_mm(h.diameter), other.what, si + 1, cable_area[k] * 1e6,
                                 h.diameter * h.diameter * 1e6));
        } else if ((other.centre - centre).norm() < other.radius + r) {
          fail(hp, fmt::format("hole of cable '{}' overlaps the hole of {} in the disks of section {}", cd.name, other.what, si + 1));
        }
      }
      if (shares) continue;
      holes.push_back({centre, r, fmt::format("cable '{}'", cd.name)});
      cable_area.push_back(cd.diameter * cd.diameter);
    }
  }
  return m;
}

int RobotModel::find_cable(const std::string& name) const {
  for (int i = 0; i < cable_count(); ++i)
    if (cables_[i].name == name) return i;
  return -1;
}

}  // namespace slender::model
