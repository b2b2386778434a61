#include "slender/planning/mission.hpp"

#include <chrono>

namespace slender::planning {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

MissionResult run_mission(const InsertionPlanner& planner, const Scene& scene, const MissionOptions& options) {
  const auto stage = [&](MissionStage s, bool finished) {
    if (options.on_stage) options.on_stage(s, finished);
  };
  MissionResult r;
  const auto t0 = std::chrono::steady_clock::now();
  stage(MissionStage::Insertion, false);
  r.plan = planner.insert();
  stage(MissionStage::Insertion, true);
  r.summary = summarize(planner.model(), r.plan);
  r.planning_time = seconds_since(t0);
  if (can_time_parametrise(r.plan)) r.trajectory = time_parametrise(r.plan, options.trajectory);
  r.check = check_plan(planner.model(), r.plan, r.summary);
  if (!r.plan.is_complete()) return r;
  const auto site = work_site(planner, r.plan);
  const auto t1 = std::chrono::steady_clock::now();
  stage(MissionStage::RepairPatch, false);
  r.patch = map_patch(planner, scene, site, options.patch);
  stage(MissionStage::RepairPatch, true);
  r.placement_time = seconds_since(t1);
  return r;
}

}  // namespace slender::planning
