#pragma once
/// The keys of a robot file, each listed once (Drake's Serialize(Archive*) idea): a visitor per
/// description struct calls the archive once per field with its key, unit, physical range and
/// meaning. The reader, the writer, the description part of `robot show --json` and the key table
/// of docs/robot-file.md are archives over these visitors, so a new key is one line here.
///
/// An archive provides:
///   text(key, std::string&, required, meaning)
///   number(key, double&, Unit, Range, meaning, Check)
///   integer(key, int&, IntRange, meaning)
///   index(key, int& zero_based, meaning)                 a 1-based number in the file
///   vector3(key, Vector3&, Unit, Range, meaning)
///   choice(key, E&, const std::vector<Choice<E>>&, meaning)
///   optional_number(key, applies, double&, default, Unit, Range, meaning)   absent: the default
///   optional_choice(key, applies, E&, default, choices, meaning)             absent: the default
///   map(key, applies, visit, meaning)                    a sub-map whose keys are all required
///   optional_map(key, applies, bool& present, visit, meaning)
///   either(key, double&, Unit, Range, meaning, other_key, Unit, Range, other_meaning, from_other)
///   map_of(key, std::map<std::string, T>&, visit, meaning) stage name → sub-map
/// `applies` false means the key does not belong to this entry (a continuous section has no
/// interlock_deg); the key table and the stage check ignore it.
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "io/detail/unit_text.hpp"
#include "io/detail/yaml_reader.hpp"
#include "slender/core/units.hpp"
#include "slender/model/robot_description.hpp"

namespace slender::io::detail {

/// Where a range is enforced: by the reader where the value is written, or by
/// model::RobotModel::compile(), which reports it at the section that uses the value.
enum class Check { Reader, Compile };

/// One word of a choice key and the value it stands for.
template <class E>
struct Choice {
  const char* word;
  E value;
};

// Physical ranges, in SI.
inline constexpr double kMaxLength = 10.0;  ///< [m]: nothing of an arm or its cables is longer
inline constexpr Range kLength = Range::open(0.0, kMaxLength);
inline constexpr Range kLengthOrZero = Range::closed_open(0.0, kMaxLength);
inline constexpr Range kPosition = Range::open(-kMaxLength, kMaxLength);
inline constexpr Range kAngle = Range::symmetric(2.0 * units::kPi);           ///< ±360°
inline constexpr Range kInterlock = Range::open(0.0, units::kPi / 2.0);      ///< (0°, 90°)
inline constexpr Range kMass = Range::closed_open(0.0, 10.0);                 ///< [kg]
inline constexpr Range kModulus = {0.0, 1e12, true, false};                   ///< (0, 1000 GPa]
inline constexpr Range kAxialStiffness = {0.0, 1e8, true, false};             ///< (0, 1e8 N]
inline constexpr Range kLoad = {0.0, 1e5, true, false};                       ///< (0, 100 kN]
inline constexpr Range kPretension = Range::closed_open(0.0, 1e5);            ///< [0, 100 kN), < rated (compile)
inline constexpr Range kGravity = Range::symmetric(100.0);                    ///< [m/s²]
inline constexpr Range kStrainLimit = {0.0, model::kMaxRodStrainLimit, true, false};  ///< (0, 10 %]
inline constexpr Range kPoissonRatio = Range::open(-1.0, 0.5);                ///< isotropic materials
/// Only a guard against overflow: compile() holds μ(ψ) itself in [0, 10] over the turns a cable can
/// make, which bounds the coefficients far tighter, and in rad as well as in degrees (so that a file
/// in degrees writes back, in rad, to one that reads).
inline constexpr Range kMuCoefficient = Range::symmetric(1e6);
inline constexpr IntRange kJointsPerSection{1, 1000};
inline constexpr IntRange kRodCount{1, 2};

/// Friction as the file gives it: ψ's unit and the coefficients for ψ in that unit.
enum class PsiUnit { Deg, Rad };
struct FrictionText {
  PsiUnit psi_unit = PsiUnit::Rad;
  Vector3 coefficients = Vector3::Zero();
};

inline const std::vector<Choice<model::JointKind>> kJointKinds = {
    {"bevelled", model::JointKind::Bevelled},
    {"twin_pivot", model::JointKind::TwinPivot},
    {"continuous", model::JointKind::Continuous}};
inline const std::vector<Choice<model::Torsion>> kTorsions = {{"free", model::Torsion::Free},
                                                               {"rigid", model::Torsion::Rigid}};
inline const std::vector<Choice<PsiUnit>> kPsiUnits = {{"deg", PsiUnit::Deg}, {"rad", PsiUnit::Rad}};

template <class A>
void visit_pose(A& a, model::PoseDescription& p, const char* frame) {
  a.vector3("position_mm", p.position, kMm, kPosition, frame);
  a.vector3("rotation_deg", p.rotation_xyz, kDeg, kAngle, "(α, β, γ) of R = R_X(α)·R_Y(β)·R_Z(γ)");
}

template <class A>
void visit_friction(A& a, FrictionText& f) {
  a.choice("psi_unit", f.psi_unit, kPsiUnits, "unit of ψ, the cable's turn angle at a hole, in μ(ψ)");
  a.vector3("mu_coefficients", f.coefficients, kPlain, kMuCoefficient,
            "[c0, c1, c2] of μ(ψ) = c0 + c1·ψ + c2·ψ², ψ in psi_unit; compile() holds μ(ψ) in [0, 10] from ψ = 0 "
            "to the largest joint angle");
}

/// The top level, except format_version and the stages, sections and cables.
template <class A>
void visit_top(A& a, model::RobotDescription& d, FrictionText& friction) {
  a.text("name", d.name, true, "robot name (non-empty)");
  a.text("summary", d.summary, false, "one line of description");
  a.vector3("gravity_m_s2", d.gravity_W, kAcceleration, kGravity, "gravity in the world frame W, [gx, gy, gz]");
  a.map("base", true, [&](auto& m) { visit_pose(m, d.base, "base disk {O_1,1} in the world W"); },
        "pose of the base disk in W");
  a.map("tool", true,
        [&](auto& m) {
          visit_pose(m, d.tool, "tool frame in the last disk's frame");
          m.number("mass_g", d.tool_mass, kGram, kMass, "the tool's own mass at its origin (a payload is given per solve)",
                   Check::Reader);
        },
        "tool frame in the last disk's frame, and its mass");
  a.map("friction", true, [&](auto& m) { visit_friction(m, friction); }, "the friction law μ(ψ)");
}

template <class A>
void visit_disk(A& a, model::DiskDescription& d) {
  a.number("outer_diameter_mm", d.outer_diameter, kMm, kLength, "disk diameter", Check::Reader);
  a.number("inner_diameter_mm", d.inner_diameter, kMm, kLengthOrZero, "working channel diameter (0 for a solid disk)",
           Check::Reader);
  a.number("thickness_mm", d.thickness, kMm, kLength, "disk thickness; the rest of the pitch is the gap", Check::Reader);
  a.number("mass_g", d.mass, kGram, kMass, "mass of one disk, lumped at its frame origin", Check::Reader);
}

template <class A>
void visit_angle_pair(A& a, model::SectionDescription& s, const char* what) {
  a.number("positive", s.interlock_positive, kDeg, kInterlock, what, Check::Compile);
  a.number("negative", s.interlock_negative, kDeg, kInterlock, what, Check::Compile);
}

/// `continuous`: the keys of a continuous backbone's torsion apply (compile() refuses them elsewhere).
template <class A>
void visit_backbone(A& a, model::BackboneDescription& b, bool continuous) {
  a.number("youngs_modulus_gpa", b.youngs_modulus, kGpa, kModulus, "E of the rod material", Check::Reader);
  a.number("rod_diameter_mm", b.rod_diameter, kMm, kLength, "diameter of one rod", Check::Reader);
  a.integer("rod_count", b.rod_count, kRodCount, "1 (on the axis) or 2 (on the pivot line, ± offset)");
  a.number("rod_offset_mm", b.rod_offset, kMm, kLengthOrZero,
           "distance of each rod from the axis (0 for one rod and for a continuous backbone)", Check::Reader);
  a.text("material", b.material, false, "the rod material's name, for reports such as Table I of check (e.g. NiTi)");
  a.optional_number("poisson_ratio", continuous, b.poisson_ratio, model::kDefaultPoissonRatio, kPlain, kPoissonRatio,
                    "ν of the rod (continuous backbones): G = E/(2(1 + ν)) for the twist's stiffness G·J/Δℓ");
  a.optional_number("shear_modulus_gpa", continuous, b.shear_modulus, 0.0, kGpa, kModulus,
                    "G of the rod instead of poisson_ratio (continuous backbones)");
  a.optional_number("free_length_mm", !continuous, b.free_length, 0.0, kMm, kLength,
                    "length over which each rod bends between two disks (bevelled and twin-pivot joints; notes §7: "
                    "the pitch less the disk's thickness); absent: the pitch less the disk's thickness");
  a.optional_number("plateau_stress_mpa", !continuous, b.plateau_stress, 0.0, kMpa, kModulus,
                    "NiTi's plateau stress σ_p: each rod's moment saturates at σ_p·d³/6 (bevelled and twin-pivot "
                    "joints; notes §7: about 450 MPa); absent: linear rods");
  a.optional_number("strain_limit_pct", true, b.strain_limit, model::kDefaultRodStrainLimit, kPercent, kStrainLimit,
                    "the rods' recoverable bending strain: a solution whose peak rod strain exceeds it is flagged "
                    "(NiTi: about 6 %)");
  a.optional_choice("torsion", continuous, b.torsion, model::Torsion::Free, kTorsions,
                    "free: each continuous joint twists (a third coordinate ψ); rigid: no twist coordinate "
                    "(bevelled and twin-pivot joints are always rigid)");
}

template <class A>
void visit_hole(A& a, model::HoleDescription& h) {
  a.number("pitch_radius_mm", h.pitch_radius, kMm, kLength, "distance of the hole's centre from the axis", Check::Reader);
  a.number("phase_deg", h.phase, kDeg, kAngle, "angle of the hole's centre from +x towards +y", Check::Reader);
  a.number("diameter_mm", h.diameter, kMm, kLength, "hole diameter (not narrower than the cable)", Check::Reader);
}

/// The keys a section entry or its stage gives.
template <class A>
void visit_section_keys(A& a, model::SectionDescription& s) {
  a.choice("joint", s.joint_kind, kJointKinds,
           "bevelled (1-DoF, body), twin_pivot (1-DoF joints alternating y, x; even count) or continuous "
           "(a piece of an elastic backbone: 2 bends and, unless backbone.torsion is rigid, a twist)");
  a.number("length_mm", s.length, kMm, kLength, "arc length of the section; its joints share it equally", Check::Reader);
  a.integer("joints", s.joint_count, kJointsPerSection, "joints (= disks after the base disk) per section");
  a.map("disk", true, [&](auto& m) { visit_disk(m, s.disk); }, "the disk of every joint");
  const bool continuous = s.joint_kind == model::JointKind::Continuous;
  if (!continuous) s.has_limits = true;
  a.map("interlock_deg", !continuous, [&](auto& m) { visit_angle_pair(m, s, "interlock angle of one joint"); },
        "interlock angles of one joint towards θ > 0 and θ < 0 (bevelled and twin_pivot only)");
  a.optional_map("limits_deg", continuous, s.has_limits,
                 [&](auto& m) { visit_angle_pair(m, s, "bending limit of each coordinate"); },
                 "bending limits of a continuous joint (optional: none without it)");
  // Written (YAML, JSON) only when the section has a land: a robot without one is written as before.
  a.optional_number("joint_land_mm", !continuous && s.joint_land != 0.0, s.joint_land, 0.0, kMm, kLengthOrZero,
                    "width w of a flat land on the pivot ridge (bevelled and twin-pivot joints; notes §7's hypothesis): "
                    "the joint rests at 0 while its moment is within C·w/2, C the tensions crossing it; absent: 0, no land");
  a.map("backbone", true, [&](auto& m) { visit_backbone(m, s.backbone, continuous); }, "the backbone rods of every joint");
}

/// The cable properties a cable entry or its stage's cable defaults give.
template <class A>
void visit_cable_properties(A& a, model::CableDescription& c) {
  a.number("diameter_mm", c.diameter, kMm, kLength, "cable diameter", Check::Reader);
  a.either("axial_stiffness_n", c.axial_stiffness, kNewton, kAxialStiffness, "EA",  //
           "effective_modulus_gpa", kGpa, kModulus, "E on the nominal area: EA = E·π·d²/4",
           [&c](double modulus) { return modulus * units::kPi * c.diameter * c.diameter / 4.0; });
  a.number("breaking_load_n", c.breaking_load, kNewton, kLoad, "breaking load", Check::Reader);
  a.number("rated_load_n", c.rated_load, kNewton, kLoad, "largest working tension (≤ breaking load)", Check::Reader);
  a.number("pretension_n", c.pretension, kNewton, kPretension, "least working tension (< rated load)", Check::Reader);
  a.number("outside_length_mm", c.outside_length, kMm, kLengthOrZero, "cable length from the base disk to the motor unit",
           Check::Reader);
}

/// The keys only a cable entry gives.
template <class A>
void visit_cable_own(A& a, model::CableDescription& c) {
  a.text("name", c.name, true, "unique name");
  a.index("section", c.section, "section it actuates, from 1 at the base; anchored at its last disk");
  a.map("hole", true, [&](auto& m) { visit_hole(m, c.hole); }, "its hole in every disk it passes");
  a.map_of("holes", c.stage_holes, [](auto& m, model::HoleDescription& h) { visit_hole(m, h); },
           "optional map of stage name → hole: the hole in that stage's disks instead of hole");
}

}  // namespace slender::io::detail

namespace slender::io::detail {

/// Collects the keys a visitor visits (every branch), for the unknown-key check and suggestions.
class KeyCollector {
 public:
  std::vector<std::string> keys;

  void text(const char* key, std::string&, bool, const char*) { keys.emplace_back(key); }
  void number(const char* key, double&, const Unit&, const Range&, const char*, Check) { keys.emplace_back(key); }
  void integer(const char* key, int&, const IntRange&, const char*) { keys.emplace_back(key); }
  void index(const char* key, int&, const char*) { keys.emplace_back(key); }
  void vector3(const char* key, Vector3&, const Unit&, const Range&, const char*) { keys.emplace_back(key); }
  template <class E>
  void choice(const char* key, E&, const std::vector<Choice<E>>&, const char*) {
    keys.emplace_back(key);
  }
  void optional_number(const char* key, bool, double&, double, const Unit&, const Range&, const char*) {
    keys.emplace_back(key);
  }
  template <class E>
  void optional_choice(const char* key, bool, E&, E, const std::vector<Choice<E>>&, const char*) {
    keys.emplace_back(key);
  }
  template <class F>
  void map(const char* key, bool, F&&, const char*) {
    keys.emplace_back(key);
  }
  template <class F>
  void optional_map(const char* key, bool, bool&, F&&, const char*) {
    keys.emplace_back(key);
  }
  template <class F>
  void either(const char* key, double&, const Unit&, const Range&, const char*, const char* other_key, const Unit&,
              const Range&, const char*, F&&) {
    keys.emplace_back(key);
    keys.emplace_back(other_key);
  }
  template <class T, class F>
  void map_of(const char* key, std::map<std::string, T>&, F&&, const char*) {
    keys.emplace_back(key);
  }
};

/// The keys `visit(archive, T&)` visits.
template <class T, class Visit>
std::vector<std::string> keys_of(Visit&& visit) {
  T target{};
  KeyCollector collector;
  visit(collector, target);
  return collector.keys;
}

}  // namespace slender::io::detail
