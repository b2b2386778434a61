#pragma once
/// The main job (model-notes §6): the insertion to full C-c with the tool, its checks and its
/// trajectory, then the tool placed over the repair patch from the work site it reached.
/// `slender mission` is this function, its files and its summary.
#include <functional>
#include <optional>

#include "slender/planning/insertion.hpp"
#include "slender/planning/plan_check.hpp"
#include "slender/planning/trajectory.hpp"
#include "slender/planning/work_site.hpp"

namespace slender::planning {

enum class MissionStage { Insertion, RepairPatch };

struct MissionOptions {
  TrajectoryOptions trajectory;
  PatchOptions patch;  ///< the repair patch's grid; its progress is the patch's
  /// Called as a stage begins and (with `finished` true) as it ends; optional. The insertion's
  /// own progress is the planner's (InsertionOptions::progress).
  std::function<void(MissionStage stage, bool finished)> on_stage;
};

struct MissionResult {
  InsertionResult plan;
  PlanSummary summary;
  PlanCheck check;                       ///< check_plan() of the insertion
  std::optional<Trajectory> trajectory;  ///< when the plan has two or more steps with statics
  std::optional<PatchMap> patch;         ///< when the insertion is complete
  double planning_time = 0.0;            ///< wall-clock time of the insertion and its summary [s]
  double placement_time = 0.0;           ///< wall-clock time of the patch map [s]
  /// Done: the insertion passed its checks and a point of the patch is reachable.
  bool is_done() const { return check.passed && patch && patch->reachable > 0; }
};

/// Plans the insertion with `planner`, checks and time-parametrises it, and, when it is complete,
/// maps the patch over `scene`'s outer liner from its last step.
MissionResult run_mission(const InsertionPlanner& planner, const Scene& scene, const MissionOptions& options);

}  // namespace slender::planning
