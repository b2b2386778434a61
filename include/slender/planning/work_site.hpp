#pragma once
/// The work site and the repair patch's reach map (docs/planning.md "Tool placement"): the body
/// at full insertion, and every point of a square grid on the outer liner tried by one
/// ReachSolver. Shared by `slender reach --patch` and the mission.
#include <functional>
#include <string>
#include <vector>

#include "slender/kinematics/configuration.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/reach.hpp"

namespace slender::planning {

/// The body at full insertion (tip-following, kinematic): where the tool is placed from.
struct WorkSite {
  double feed = 0.0;  ///< [m]
  kinematics::SectionConfiguration configuration;
  Vector3 p_WT = Vector3::Zero();       ///< the tool in W [m]
  Vector3 heading_W = Vector3::Zero();  ///< the arm's heading at the tool (the path's end tangent)
};

/// The work site at the last step of `plan`. @pre plan has a step.
WorkSite work_site(const InsertionPlanner& planner, const InsertionResult& plan);
/// The work site of a fresh insertion by `planner` (planner.insert()).
WorkSite work_site(const InsertionPlanner& planner);

/// A target at a point on a liner (the spray lands there, the nozzle stands off along its normal):
/// the normal of the nearer liner, into the annulus. A point farther than `tolerance` [m] off both
/// liners or beyond the axial walls (on the engine axis, behind the port, in the casing) is a
/// malformed request. @throws InvalidArgument, its message starting with `what`.
ReachTarget liner_target(const Combustor& combustor, const Vector3& point_W, double tolerance, const std::string& what);

/// The patch as a grid: `size` square, `points` a side, its centre `offset` along the outer liner
/// from radially above the tool at the work site (the scene's repair_patch by default).
struct PatchOptions {
  double size = 0.040;  ///< side of the square [m]
  int points = 5;       ///< grid points a side
  double offset = 0.0;  ///< of the centre, along the liner [m]
  /// Called after each point with (index from 0, point count); optional.
  std::function<void(int, int)> progress;
};

/// One grid point and its placement.
struct PatchPoint {
  ReachTarget target;
  ReachResult result;
  double axial = 0, circumferential = 0;  ///< the point's place in the grid, from its centre [m]
};

struct PatchMap {
  std::vector<PatchPoint> points;  ///< row-major: axial outer, circumferential inner
  int reachable = 0;               ///< points reached and held
  double size = 0;                 ///< [m]
  double offset = 0;               ///< of the centre, along the liner [m]
};

/// The patch's targets (liner_patch about the work site's tool and heading).
std::vector<ReachTarget> patch_targets(const Scene& scene, const WorkSite& site, const PatchOptions& options);

/// Every grid point, through one ReachSolver; each point starts from a solved neighbour (the one
/// before it in its row, else the one above), whose statics is also its warm start.
PatchMap map_patch(const InsertionPlanner& planner, const Scene& scene, const WorkSite& site,
                   const PatchOptions& options);

}  // namespace slender::planning
