#pragma once
/// Tool placement at the work site (model-notes §6, docs/planning.md "Tool placement"): with the
/// body held as at full insertion, the tip sections (on the default robot its three 2-DoF sections,
/// 6 numbers: each one's x- and y-bending sums; any number of sections of 1 or 2 numbers each)
/// place the tool so that its nozzle — nozzle_offset ahead of the tool frame along its z — is
/// stand_off from a target point on a liner, pointing along the surface normal at it.
///
/// The search, per start: damped least squares (Levenberg–Marquardt) on
///   r = [p_nozzle − (p_target + stand_off·n);  w·(z_tool + n);  soft clearance],
/// n the unit surface normal into the annulus, w = orientation_weight, within the joint limits (a
/// box on the tip's numbers; a number on a bound whose descent points out of the box is held there).
/// The soft clearance rows keep every tip disk a margin off the liners and the axial walls. Its
/// kinematics: the body in its shape under the tool's load (the statics' joint split, solved once
/// per work site), the tip sections split evenly plus a redistribution (zero at first).
///
/// The verdict is on the loaded arm: the inverse statics with the tool's mass gives the real joint
/// split, whose nozzle can lie centimetres from the even split's; the search is repeated with that
/// split as its redistribution until the loaded nozzle is well inside the tolerances (a few
/// rounds). A target counts as reached only when the *loaded* nozzle is within both tolerances,
/// the statics holds the pose within the rated loads, and the loaded arm is clear of the scene by
/// the planner's DistanceChecker. Starts, in turn until one succeeds: a solved neighbour's
/// configuration, the body's tip entries, a few S-shapes, a Halton sequence over the box. An
/// unreachable target is reported with the nearest pose found.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "slender/kinematics/configuration.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::planning {

struct ReachTarget {
  Vector3 point_W = Vector3::Zero();   ///< on the liner surface [m]
  Vector3 normal_W = Vector3::UnitZ(); ///< unit surface normal, pointing into the annulus
};

struct ReachOptions {
  int max_iterations = 100;             ///< Levenberg–Marquardt iterations per start and round
  int max_starts = 16;                  ///< starts tried at most (neighbour, body, S-shapes, Halton points)
  int max_corrections = 4;              ///< rounds of search on the statics' split after the first, per start
  double damping = 1e-4;                ///< λ of the damped least squares at the start [m²]
  double orientation_weight = 0.05;     ///< w: metres per unit of direction error [m]
  double position_tolerance = 0.5e-3;   ///< reached when the nozzle is this close [m]
  double angle_tolerance = 0.0175;      ///< and points within this of the normal [rad] (1°)
  /// Solve the inverse statics with the tool's mass: judge the loaded pose and check it is held.
  /// Off: the even split on the unloaded body alone is judged and `held` is not checked (true).
  bool with_statics = true;
  /// The soft clearance term in the search, and the verdict by the planner's DistanceChecker.
  bool with_clearance = true;
  double min_clearance = 0.0;           ///< a clearance below this is a collision [m]
  /// How many sections, the last ones, place the tool (the rest is the body, held); 0: the last
  /// section and those before it of the same stage (the default robot's three "tip" sections).
  int tip_sections = 0;
  /// Stability not checked; residual 1e-8 N·m (a joint to about 1e-7 rad, the nozzle to well
  /// under a micrometre), section sums to 1e-10 rad.
  statics::Options statics;
  ReachOptions() {
    statics.stability = statics::StabilityCheck::None;
    statics.residual_tolerance = 1e-8;
    statics.constraint_tolerance = 1e-10;
  }
  /// @throws InvalidArgument.
  void validate() const;
};

enum class ReachStatus {
  Reached,     ///< within both tolerances (loaded), held, clear
  OutOfReach,  ///< no start brought the nozzle within tolerance: the nearest pose is reported
  NotHeld,     ///< reached, but the statics does not hold it within the rated loads
  Collision,   ///< reached only by poses that touch the scene
};
const char* to_string(ReachStatus status);

struct ReachResult {
  ReachStatus status = ReachStatus::OutOfReach;
  bool reached = false;        ///< within both tolerances (the loaded pose, with statics)
  bool held = false;           ///< statics converged within the rated loads (true when not asked for)
  bool clear = false;          ///< the arm's clearance is at least min_clearance (true when not checked)
  double position_error = 0.0; ///< nozzle to its goal [m] (loaded pose, with statics)
  double angle_error = 0.0;    ///< tool z to −n [rad]
  /// How far the statics' real joint split moves the nozzle from the even split of the same
  /// configuration on the loaded body (what the search's rounds on the statics' split take out) [m].
  double statics_offset = 0.0;
  kinematics::SectionConfiguration configuration;  ///< all sections; the tip's are the answer
  Isometry3 X_WT = Isometry3::Identity();          ///< tool frame (loaded pose, with statics) in W
  Vector3 p_nozzle_W = Vector3::Zero();            ///< [m]
  std::optional<Clearance> clearance;              ///< of the arm at that pose; nothing when not checked
  double peak_tension = 0.0;   ///< [N]
  std::string peak_cable;
  statics::StaticsResult statics;  ///< the last inverse statics solved (a warm start for a neighbour)
  bool has_statics = false;
  int starts = 0;              ///< starts tried
  int iterations = 0;          ///< Levenberg–Marquardt iterations over all starts and rounds
  int statics_solves = 0;
  int statics_iterations = 0;  ///< Newton steps over all statics solves
  std::string message;         ///< why not, when not
  bool is_success() const { return status == ReachStatus::Reached; }
};

/// Tool placement with the body fixed: built once per work site, then one solve per target.
/// Holds a statics workspace, so one solver must not be used from two threads at once.
class ReachSolver {
 public:
  /// @param mount the arm on its feed stage; `checker` its clearance to the scene, whose combustor
  ///        the search's soft clearance keeps the tip off; both kept by reference, they must
  ///        outlive the solver.
  /// @param feed the body's feed (full insertion), `body` its configuration; its tip sections'
  ///        entries are a start of every solve (the first, unless a neighbour is given).
  /// Solves the statics of `body` once (cold) for the loaded body shape and as a warm start.
  /// @throws InvalidArgument for bad options, more tip sections than the robot has, a tip section
  ///         whose joints cannot bend, or a body configuration beyond an interlock.
  ReachSolver(const FeedMount& mount, const Combustor& combustor, const DistanceChecker& checker, double feed,
              const kinematics::SectionConfiguration& body, const ToolGeometry& tool, ReachOptions options = {});
  /// The same on the planner's mount, scene and checker (kept by reference through the planner).
  ReachSolver(const InsertionPlanner& planner, double feed, const kinematics::SectionConfiguration& body,
              const ToolGeometry& tool, ReachOptions options = {});
  ~ReachSolver();
  ReachSolver(const ReachSolver&) = delete;
  ReachSolver& operator=(const ReachSolver&) = delete;

  /// @param near a solved neighbour (e.g. the last patch point): its configuration is tried first
  ///        and its statics is the warm start.
  ReachResult solve(const ReachTarget& target, const ReachResult* near = nullptr) const;

  /// The statics of the work site's own shape (when solved) and whether it converged.
  const statics::StaticsResult& site_statics() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One placement: ReachSolver(planner, feed, body, tool, options).solve(target).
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
