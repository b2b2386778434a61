#pragma once
/// Tool placement at the work site (model-notes §6): with the body held as at full insertion, the
/// three tip sections (6 numbers: each one's y- and x-bending sums) place the tool so that its
/// nozzle — nozzle_offset ahead of the tool frame along its z — is stand_off from a target point
/// on a liner, pointing along the surface normal at it. Damped least squares on
///   r = [p_nozzle − (p_target + stand_off·n);  w·(z_tool + n)],
/// n the unit surface normal into the annulus, w = orientation_weight, within the joint limits
/// (a box on the 6 numbers), then the inverse statics with the tool's mass checks that the pose is
/// held within the rated loads. An unreachable target is reported with the nearest pose found.
#include <string>
#include <vector>

#include "slender/kinematics/configuration.hpp"
#include "slender/planning/insertion.hpp"

namespace slender::planning {

struct ReachTarget {
  Vector3 point_W = Vector3::Zero();   ///< on the liner surface [m]
  Vector3 normal_W = Vector3::UnitZ(); ///< unit surface normal, pointing into the annulus
};

struct ReachOptions {
  int max_iterations = 200;
  double damping = 1e-4;                ///< λ of the damped least squares [m²]
  double orientation_weight = 0.05;     ///< w: metres per unit of direction error [m]
  double position_tolerance = 0.5e-3;   ///< reached when the nozzle is this close [m]
  double angle_tolerance = 0.0175;      ///< and points within this of the normal [rad] (1°)
  bool with_statics = true;
  statics::Options statics;
  ReachOptions() { statics.stability = statics::StabilityCheck::None; }
};

struct ReachResult {
  bool reached = false;        ///< within both tolerances
  bool held = false;           ///< statics converged within the rated loads (when solved)
  double position_error = 0.0; ///< nozzle to its goal [m]
  double angle_error = 0.0;    ///< tool z to −n [rad]
  kinematics::SectionConfiguration configuration;
  Isometry3 X_WT = Isometry3::Identity();
  Vector3 p_nozzle_W = Vector3::Zero();
  double peak_tension = 0.0;   ///< [N]
  std::string peak_cable;
  std::string message;         ///< why not, when not
  bool is_success() const { return reached && held; }
};

/// @param feed the body's feed (full insertion), `body` its configuration (the tip sections' entries
///        are the start of the search).
ReachResult reach(const InsertionPlanner& planner, double feed, const kinematics::SectionConfiguration& body,
                  const ReachTarget& target, const ToolGeometry& tool, const ReachOptions& options = {});

/// A grid of targets on the outer liner, `size` square (axial × circumferential), `n` points a
/// side (row-major: axial outer, circumferential inner), centred radially outward of the point
/// `p_W` moved `offset` along the liner's circumference. Circumferential coordinates are
/// positive the way `heading_W` turns about the engine axis (the arm's heading at the tool: from
/// the port towards the tip); with a zero heading, right-handed about the engine axis.
std::vector<ReachTarget> liner_patch(const Scene& scene, const Vector3& p_W, double size = 0.040, int n = 5,
                                     double offset = 0.0, const Vector3& heading_W = Vector3::Zero());

}  // namespace slender::planning
