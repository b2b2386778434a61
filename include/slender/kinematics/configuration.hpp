#pragma once
/// Section configuration ↔ joint coordinates (model-notes §1).
///
/// A 1-DoF section's configuration is θ, the sum of its joint angles. A 2-DoF section's is
/// (θ, φ), θ ≥ 0 and φ ∈ [0, 2π) from +x towards +y: its y-bending coordinates sum to θ·cos φ
/// and its x-bending coordinates to θ·sin φ. The kinematic default splits these evenly over
/// the section's joints; statics computes the real split. A continuous joint's twist is no part of
/// the section configuration: the even split leaves it at 0, and statics finds it from the loads.
#include <optional>
#include <string>
#include <vector>

#include "slender/core/types.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::kinematics {

/// One section's configuration. `phi` is used by 2-DoF sections only.
struct SectionBend {
  double theta = 0.0;  ///< [rad]
  double phi = 0.0;    ///< [rad]
};

using SectionConfiguration = std::vector<SectionBend>;

/// Per-section sums of the bending coordinates towards +x and towards +y [rad].
struct SectionSums {
  double towards_x = 0.0;
  double towards_y = 0.0;
};

/// The straight configuration.
SectionConfiguration straight_configuration(const model::RobotModel& model);

/// The C-c configuration of model-notes §5: section 1 at +90°, every other section along a C
/// of radius `radius` [m], bent towards −y.
/// @throws InvalidArgument when section 1's interlocks stop it short of 90° (never clamped), or
///         for a radius that is not positive and finite.
SectionConfiguration cc_configuration(const model::RobotModel& model, double radius);

/// Why the robot cannot make the C-c configuration of `radius` (the message cc_configuration
/// throws), or nothing when it can.
std::optional<std::string> cc_configuration_error(const model::RobotModel& model, double radius);

/// Splits each section's configuration evenly over its joints.
/// @throws InvalidArgument naming section and joint when a joint would pass its interlock,
///         unless `clamp` is true, in which case each coordinate is clamped to its limits.
VectorX joints_from_sections(const model::RobotModel& model, const SectionConfiguration& configuration,
                             bool clamp = false);

/// The configuration as its model.dof() numbers, in section order: θ of a 1-DoF section; the
/// bending sums towards x and towards y (θ·cos φ, θ·sin φ) of a 2-DoF section. Unlike (θ, φ) they
/// are smooth through the straight shape, which is why optimisers and controllers work on them.
VectorX configuration_numbers(const model::RobotModel& model, const SectionConfiguration& configuration);

/// The configuration of model.dof() numbers (the inverse of configuration_numbers).
SectionConfiguration configuration_from_numbers(const model::RobotModel& model, const VectorX& numbers);

/// The even split as a map from the configuration numbers (configuration_numbers) to the joint
/// coordinates, q_c = x[number[c]]·factor[c], with the box on the numbers inside which every
/// joint stays within its limits.
struct EvenSplitMap {
  std::vector<int> number;     ///< per coordinate: the configuration number it follows
  std::vector<double> factor;  ///< per coordinate: its share of that number
  VectorX lower, upper;        ///< per number [rad]
  std::vector<int> section;    ///< per number: its section (0-based)
  /// The even split's joint coordinates of the numbers x.
  VectorX joints(const VectorX& x) const;
};

EvenSplitMap even_split_map(const model::RobotModel& model);

/// Sums the joints of each section back into its configuration (θ, φ); φ is 0 when θ = 0.
SectionConfiguration sections_from_joints(const model::RobotModel& model, const VectorX& q);

/// The bending-coordinate sums of section `section` at joint coordinates q.
SectionSums section_sums(const model::RobotModel& model, const VectorX& q, int section);

/// The total twist Σψ of section `section`'s joints at q [rad] (0 for a section that does not twist).
double section_twist(const model::RobotModel& model, const VectorX& q, int section);
/// Whether section `section`'s joints twist.
bool section_twists(const model::RobotModel& model, int section);

/// The first coordinate outside its joint's limits (or not finite), and what is wrong with it.
struct LimitViolation {
  int coordinate = 0;  ///< index into q
  int section = 0;     ///< 0-based
  int joint = 0;       ///< 0-based, into model.joints()
  std::string message;  ///< "section 3, joint 5: angle … is beyond its interlock […]" (check_joint_limits's)
};

/// The non-throwing limit query: the first coordinate of q outside its joint's limits, or nothing.
std::optional<LimitViolation> first_beyond_limit(const model::RobotModel& model, const VectorX& q);

/// The same for the even split of a configuration (what joints_from_sections would throw for):
/// nothing when every joint of the split is within its limits.
/// @throws InvalidArgument for a configuration that is not one (wrong size, not finite, θ < 0 of
///         a 2-DoF section), as joints_from_sections does.
std::optional<LimitViolation> first_beyond_limit(const model::RobotModel& model,
                                                 const SectionConfiguration& configuration);

/// Checks every coordinate against its joint's limits.
/// @throws InvalidArgument naming the section and joint of the first one outside (first_beyond_limit).
void check_joint_limits(const model::RobotModel& model, const VectorX& q);

/// "section 3, joint 5" (1-based, as the paper counts).
std::string joint_label(const model::RobotModel& model, int joint);

/// The name of coordinate c of q: "s2j7" for a 1-DoF joint's angle; "s1j3.bend_x", "s1j3.bend_y"
/// and, when it twists, "s1j3.twist" for a continuous joint's (1-based section and joint).
std::string coordinate_name(const model::RobotModel& model, int c);
std::vector<std::string> coordinate_names(const model::RobotModel& model);
/// Whether some joint has more than one coordinate (a continuous backbone's): then a joint vector
/// is not one angle per joint, and outputs name its coordinates.
bool has_multi_coordinate_joints(const model::RobotModel& model);
/// How q is laid out, for messages: "1 per joint", or e.g. "3 per continuous joint: bend_x,
/// bend_y, twist" (every kind of joint the robot has).
std::string coordinate_layout(const model::RobotModel& model);

}  // namespace slender::kinematics
