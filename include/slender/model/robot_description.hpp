#pragma once
/// RobotDescription: the plain data of a tendon-driven continuum robot, in SI units.
/// It is what a robot file holds after parsing; RobotModel::compile() validates it and
/// precomputes everything the solvers need (model-notes §1–4).
#include <array>
#include <map>
#include <string>
#include <vector>

#include "slender/core/types.hpp"

namespace slender::model {

/// How the disks of a section are joined (model-notes §1–2).
enum class JointKind {
  /// 1-DoF revolute joint about the disk's x axis (the pivot line), bending towards ±y,
  /// with bevelled faces that interlock (body sections).
  Bevelled,
  /// 1-DoF twin-pivot joints alternating y, x, y, x, ... (tip sections): a y-joint bends
  /// towards ±x, an x-joint towards ±y. Each has bevelled faces that interlock.
  TwinPivot,
  /// Constant-curvature piece of a continuous elastic backbone between two spacer disks:
  /// bending about x and about y and, unless its torsion is rigid, twist about its axis
  /// (3 coordinates). Cable pieces are chords between the (twisted) disks' holes.
  Continuous,
};

/// Whether a continuous backbone twists about its axis (docs/statics.md, "Torsion").
enum class Torsion {
  Free,   ///< a twist coordinate per joint with stiffness G·J/Δℓ (the default: it is physics)
  Rigid,  ///< no twist coordinate (the model before issue 17, for comparison)
};

/// The default Poisson ratio of a backbone rod (NiTi and spring steel are near 0.3).
inline constexpr double kDefaultPoissonRatio = 0.3;
/// The default recoverable strain of a backbone rod: NiTi's superelastic ~6 % (model-notes §7),
/// and the most a file may claim (no backbone material recovers from more than about 10 %).
inline constexpr double kDefaultRodStrainLimit = 0.06;
inline constexpr double kMaxRodStrainLimit = 0.10;

/// Backbone rods through a joint [SI].
struct BackboneDescription {
  double youngs_modulus = 0.0;  ///< E of the rod material [Pa]
  double rod_diameter = 0.0;    ///< diameter of one rod [m]
  int rod_count = 0;            ///< rods per joint (on the pivot line, or on the axis when offset is 0)
  double rod_offset = 0.0;      ///< distance of each rod from the section axis [m]
  std::string material;         ///< the rod material's name, for reports (e.g. "NiTi"); empty: not given
  /// Continuous backbones only: ν, from which G = E/(2(1 + ν)) unless shear_modulus is given.
  double poisson_ratio = kDefaultPoissonRatio;
  double shear_modulus = 0.0;   ///< G [Pa]; 0: from E and ν (continuous backbones only)
  Torsion torsion = Torsion::Free;  ///< continuous backbones only; bevelled and twin-pivot joints are rigid
  /// Bevelled and twin-pivot joints only (model-notes §7): the rods bend over this free length
  /// between two disks, not over the pitch [m]; 0 (not given): the pitch less the disk's thickness,
  /// since a rod held in a rigid disk bends only in the gap.
  double free_length = 0.0;
  /// Bevelled and twin-pivot joints only: NiTi's plateau stress σ_p [Pa]. Each rod's moment
  /// saturates at M_p = σ_p·d³/6: per joint M(θ) = n·M_p·tanh(E·I₁·θ/(ℓ_f·M_p)); 0: linear, K·θ.
  double plateau_stress = 0.0;
  /// The rods' recoverable bending strain [-]: a solution whose peak rod strain exceeds it is
  /// flagged (statics::peak_rod_strain); NiTi recovers about 6 %.
  double strain_limit = kDefaultRodStrainLimit;
};

/// G of a backbone: shear_modulus when given, else E/(2(1 + ν)) [Pa].
double shear_modulus(const BackboneDescription& backbone);

/// One disk of a section [SI]. Every joint ends at one such disk.
struct DiskDescription {
  double outer_diameter = 0.0;  ///< [m]
  double inner_diameter = 0.0;  ///< working channel diameter [m]; 0 for a solid disk
  double thickness = 0.0;       ///< [m]
  double mass = 0.0;            ///< [kg], lumped at the disk frame origin
};

/// One section: `joint_count` joints of equal segment length length/joint_count.
struct SectionDescription {
  std::string stage;  ///< stage name ("body", "tip", ...), used for holes and Table I masses
  JointKind joint_kind = JointKind::Bevelled;
  double length = 0.0;  ///< arc length of the section's backbone [m]
  int joint_count = 0;
  DiskDescription disk;
  /// Interlock angle of one joint towards the positive / negative side [rad], both > 0.
  /// For Bevelled and TwinPivot joints these are the bevel angles (the face slope is half).
  /// For Continuous joints they are plain limits on each bending coordinate; has_limits
  /// false means the file gave none.
  double interlock_positive = 0.0;
  double interlock_negative = 0.0;
  bool has_limits = true;
  /// Bevelled and twin-pivot joints only (model-notes §7, a hypothesis): the width w of a flat land
  /// on the pivot ridge [m]. The joint then rests at 0 while its moment stays within C·w/2, C the
  /// sum of the tensions of the cables crossing it, and rocks about the land's edge beyond
  /// (docs/statics.md, "The pivot land"); 0: a ridge line, no land (the model of notes §3).
  double joint_land = 0.0;
  BackboneDescription backbone;
};

/// The length over which a section's rods bend in one joint [m]: the free length given, else the
/// pitch less the disk's thickness (bevelled and twin-pivot joints), or the pitch (a continuous
/// backbone, which bends along its whole length).
double rod_free_length(const SectionDescription& section);

/// A cable's hole through a disk, in the disk frame [SI].
struct HoleDescription {
  double pitch_radius = 0.0;  ///< distance of the hole's centre from the axis [m]
  double phase = 0.0;         ///< angle from +x towards +y [rad]
  double diameter = 0.0;      ///< [m]
};

/// A cable: routed from the motor through every disk up to the last disk of `section`.
struct CableDescription {
  std::string name;
  int section = 0;  ///< 0-based index of the section it actuates (anchored at its last disk)
  HoleDescription hole;  ///< hole used in every disk, unless stage_holes names the stage
  std::map<std::string, HoleDescription> stage_holes;  ///< per-stage override
  double diameter = 0.0;         ///< [m]
  double axial_stiffness = 0.0;  ///< EA [N]
  double breaking_load = 0.0;    ///< [N]
  double rated_load = 0.0;       ///< largest admissible working tension [N]
  double pretension = 0.0;       ///< least working tension [N]
  double outside_length = 0.0;   ///< cable length from the base disk to the motor unit [m]
};

/// μ(ψ) = c0 + c1·ψ + c2·ψ², ψ the cable's turn angle at a hole [rad] (model-notes §3).
struct FrictionDescription {
  std::array<double, 3> coefficients{0.0, 0.0, 0.0};
  /// μ(ψ), ψ the turn angle [rad]; a template for the derivatives of the friction law.
  template <typename S>
  S mu(const S& psi) const {
    return coefficients[0] + psi * (coefficients[1] + psi * coefficients[2]);
  }
};

/// Base pose in the world, or tool pose in the last disk's frame: R_X(α)·R_Y(β)·R_Z(γ), p.
struct PoseDescription {
  Vector3 position = Vector3::Zero();        ///< [m]
  Vector3 rotation_xyz = Vector3::Zero();    ///< α, β, γ [rad]
};

struct RobotDescription {
  int format_version = 1;
  std::string name;
  std::string summary;
  std::vector<SectionDescription> sections;
  std::vector<CableDescription> cables;
  FrictionDescription friction;
  PoseDescription base;  ///< X_WB: base disk {O_1,1} in the world W
  PoseDescription tool;  ///< X_LT: tool frame in the last disk's frame
  double tool_mass = 0.0;  ///< [kg] at the tool frame origin
  Vector3 gravity_W{0.0, 0.0, -9.81};  ///< [m/s²]
};

const char* to_string(JointKind kind);

/// R_X(α)·R_Y(β)·R_Z(γ) with translation p (paper eq. 11).
Isometry3 pose_to_isometry(const PoseDescription& pose);

}  // namespace slender::model
