#pragma once
/// What a plan's own checks say, beyond the status the planner stopped with.
///
/// The planner stops on a collision of the shape it plans on, a rated load exceeded, a joint
/// beyond its interlock or a statics solve that does not converge (InsertionResult::status). It
/// also reports checks it does not stop on: the loaded arm (the statics' joint split, measured
/// beside the planned even split) below zero clearance, and every cable's tension against its
/// rated load. A plan is complete only when its status is Complete and every one of these passed:
/// a plan that reports the loaded arm inside a liner is not a complete insertion.
#include <string>

#include "slender/model/robot_model.hpp"
#include "slender/planning/insertion.hpp"

namespace slender::planning {

/// The verdict of a plan: its status, then the checks it reports.
struct PlanCheck {
  bool passed = true;
  /// Empty when passed; else what failed, naming step, feed, disk (or cable) and clearance (or tension).
  std::string message;
};

/// @param summary summarize(model, result).
PlanCheck check_plan(const model::RobotModel& model, const InsertionResult& result, const PlanSummary& summary);

}  // namespace slender::planning
