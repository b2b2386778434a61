#pragma once
/// RobotModel: a validated, compiled, immutable robot. Built once by compile(); every
/// solver takes it by const reference. It owns the joint table (one row per joint, in
/// order from the base), the section table, and each cable's routing through every gap
/// it crosses with the lever and face slope there (model-notes §1–2).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "slender/core/error.hpp"
#include "slender/core/types.hpp"
#include "slender/model/robot_description.hpp"

namespace slender::model {

/// Thrown by compile() for an inconsistent description. path() names the offending field
/// in the robot-file's terms (e.g. "cables[3].hole"), so io/ can point at a file line.
class DescriptionError : public InvalidArgument {
 public:
  DescriptionError(std::string path, const std::string& what)
      : InvalidArgument(path + ": " + what), path_(std::move(path)), what_(what) {}
  const std::string& path() const { return path_; }
  const std::string& reason() const { return what_; }

 private:
  std::string path_;
  std::string what_;
};

/// Which way a joint bends.
enum class JointAxis {
  X,   ///< 1 coordinate: rotation R_x(−θ), bends towards +y for θ > 0
  Y,   ///< 1 coordinate: rotation R_y(θ), bends towards +x for θ > 0
  XY,  ///< 2 coordinates (β_x, β_y): constant-curvature bend towards (β_x, β_y), and a third,
       ///< the twist ψ about the axis, when the joint twists (Joint::twists)
};

/// What one joint coordinate is, for names in outputs and inputs.
enum class CoordinateKind {
  Bend,       ///< the one angle of a 1-DoF joint
  BendX,      ///< β_x of a continuous joint (bends towards +x)
  BendY,      ///< β_y of a continuous joint (bends towards +y)
  Twist,      ///< ψ of a continuous joint (twist about its axis, right-handed about +z)
};
const char* to_string(CoordinateKind kind);

struct Joint {
  int section = 0;            ///< 0-based section index
  int index_in_section = 0;   ///< 0-based
  JointKind kind = JointKind::Bevelled;
  JointAxis axis = JointAxis::X;
  int coordinate = 0;         ///< index of its first coordinate in the joint vector q
  int dof = 1;                ///< 1, 2 (bending only) or 3 (bending and twist) coordinates
  double segment_length = 0;  ///< Δℓ [m]
  double stiffness = 0;       ///< E·I/ℓ_f per bending coordinate at 0 [N·m/rad] (ℓ_f the rods' free length)
  double lower = 0, upper = 0;  ///< limits of each bending coordinate [rad] (±inf without limits)
  bool twists = false;        ///< a continuous joint whose torsion is free: its coordinate 2 is the twist ψ
  double torsional_stiffness = 0;  ///< G·J/Δℓ of the twist [N·m/rad] (twists only)
  /// The twist's own coordinate index in the joint (2), when it twists.
  static constexpr int kTwist = 2;
  bool is_twist(int k) const { return twists && k == kTwist; }
  /// Stiffness, limits and kind of the joint's k-th coordinate: the twist has G·J/Δℓ and no limits
  /// (an elastic backbone has no torsion stop; a few degrees is what loads give it).
  double stiffness_of(int k) const { return is_twist(k) ? torsional_stiffness : stiffness; }
  /// The rods' outer-fibre bending strain per radian of the joint's bend, d/(2·ℓ_f) (d/(2·Δℓ) for
  /// a continuous backbone) [1/rad], and the strain they recover from [-] (model-notes §7).
  double rod_strain_per_rad = 0;
  double rod_strain_limit = 0;
  /// The rods' largest moment per bending coordinate, n·M_p (+inf: linear rods) [N·m].
  double moment_limit = std::numeric_limits<double>::infinity();
  /// The elastic moment of coordinate k at angle x: K·x, or on NiTi's plateau
  /// n·M_p·tanh(K·x/(n·M_p)) (model-notes §7) [N·m]; and its slope dM/dx [N·m/rad].
  double elastic_moment(int k, double x) const {
    if (is_twist(k) || !std::isfinite(moment_limit)) return stiffness_of(k) * x;
    return moment_limit * std::tanh(stiffness * x / moment_limit);
  }
  double elastic_slope(int k, double x) const {
    if (is_twist(k) || !std::isfinite(moment_limit)) return stiffness_of(k);
    const double t = std::tanh(stiffness * x / moment_limit);
    return stiffness * (1.0 - t * t);
  }
  double lower_of(int k) const { return is_twist(k) ? -std::numeric_limits<double>::infinity() : lower; }
  double upper_of(int k) const { return is_twist(k) ? std::numeric_limits<double>::infinity() : upper; }
  CoordinateKind coordinate_kind(int k) const {
    if (axis != JointAxis::XY) return CoordinateKind::Bend;
    return k == 0 ? CoordinateKind::BendX : k == 1 ? CoordinateKind::BendY : CoordinateKind::Twist;
  }
  double face_slope_positive = 0;  ///< θ_s on the side the joint bends towards for θ > 0 [rad]
  double face_slope_negative = 0;  ///< θ_s on the other side [rad]
  /// sin and cos of the face slopes, [0] the positive side, [1] the negative (for the gap formula).
  double face_slope_sin[2] = {0, 0};
  double face_slope_cos[2] = {1, 1};
  double disk_mass = 0;       ///< mass of the joint's distal disk [kg]
  /// Width w of the pivot's flat land [m] (1-DoF joints; 0: none). On its land the joint is held
  /// at 0 by a moment of at most C·w/2, C the sum of the tensions crossing it; off it the land
  /// resists with C·w/2 (docs/statics.md, "The pivot land").
  double land_width = 0;
  bool has_land() const { return land_width > 0; }
};

struct Section {
  std::string name;        ///< "1", "2", ... (1-based, as in the paper)
  std::string stage;
  JointKind kind = JointKind::Bevelled;
  int first_joint = 0;
  int joint_count = 0;
  int first_coordinate = 0;
  int coordinate_count = 0;
  int dof = 1;             ///< 1 (θ) or 2 (θ, φ) section-configuration numbers
  double length = 0;       ///< [m]
  DiskDescription disk;
};

/// One straight piece of a cable, across the gap of one joint.
struct CablePiece {
  int joint = 0;
  Eigen::Vector2d hole_xy = Eigen::Vector2d::Zero();  ///< hole centre in both disk frames [m]
  double lever = 0;       ///< signed distance from the pivot line, + on the θ>0 side [m] (1-DoF joints)
  double face_slope = 0;  ///< θ_s on the hole's side [rad] (1-DoF joints)
  double rest_length = 0; ///< length of the piece, disk centre to disk centre, straight [m]
  double rest_gap = 0;    ///< open gap at the hole when straight, 2|d|·tan θ_s [m] (1-DoF joints)
};

struct Cable {
  std::string name;
  int section = 0;
  int anchor_joint = 0;          ///< the last joint of its section; its distal disk holds the anchor
  std::vector<CablePiece> pieces;  ///< one per joint 0..anchor_joint, in order from the base
  double diameter = 0;
  double hole_diameter = 0;      ///< of its hole in the disks of its own section [m]
  double axial_stiffness = 0;    ///< EA [N]
  double breaking_load = 0;
  double rated_load = 0;
  double pretension = 0;
  double outside_length = 0;
};

class RobotModel {
 public:
  /// Validates the description and compiles it.
  /// @throws DescriptionError naming the field when the description is inconsistent.
  static RobotModel compile(const RobotDescription& description);
  /// The same compiled robot on another base pose (nothing else depends on the base, so nothing
  /// is compiled again); its description's base becomes `base`.
  /// @throws DescriptionError when the pose is not finite.
  RobotModel with_base(const PoseDescription& base) const;

  const RobotDescription& description() const { return description_; }
  const std::vector<Joint>& joints() const { return joints_; }
  const std::vector<Section>& sections() const { return sections_; }
  const std::vector<Cable>& cables() const { return cables_; }

  int joint_count() const { return static_cast<int>(joints_.size()); }
  int coordinate_count() const { return coordinate_count_; }
  int cable_count() const { return static_cast<int>(cables_.size()); }
  int section_count() const { return static_cast<int>(sections_.size()); }
  /// Section-configuration numbers: 1 per 1-DoF section, 2 per 2-DoF section.
  int dof() const { return dof_; }
  /// Whether any joint twists (has a twist coordinate).
  bool has_twist() const { return has_twist_; }
  /// The joint whose coordinates include coordinate c of q, and c's index in that joint.
  int joint_of_coordinate(int c) const { return coordinate_joint_[c]; }
  int index_in_joint(int c) const { return c - joints_[coordinate_joint_[c]].coordinate; }

  /// Index of the cable with this name, or -1.
  int find_cable(const std::string& name) const;

  const Isometry3& X_WB() const { return X_WB_; }  ///< base disk in the world
  const Isometry3& X_LT() const { return X_LT_; }  ///< tool in the last disk's frame
  const Vector3& gravity_W() const { return description_.gravity_W; }
  double tool_mass() const { return description_.tool_mass; }
  const FrictionDescription& friction() const { return description_.friction; }
  double total_length() const { return total_length_; }
  double outer_diameter() const { return outer_diameter_; }

 private:
  RobotDescription description_;
  std::vector<Joint> joints_;
  std::vector<Section> sections_;
  std::vector<Cable> cables_;
  int coordinate_count_ = 0;
  int dof_ = 0;
  bool has_twist_ = false;
  std::vector<int> coordinate_joint_;
  Isometry3 X_WB_ = Isometry3::Identity();
  Isometry3 X_LT_ = Isometry3::Identity();
  double total_length_ = 0;
  double outer_diameter_ = 0;
};

/// Rest gap length at a hole on a bevelled joint: 2|d|·tan θ_s (model-notes §2).
double bevel_rest_gap(double lever, double face_slope);

}  // namespace slender::model
