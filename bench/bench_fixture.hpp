#pragma once
// The one shared fixture of the benchmarks: the default robot, loaded once.
#include <memory>

#include "slender/io/robot_file.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/scene.hpp"

namespace slender::bench {

inline const model::RobotModel& default_robot() {
  static const model::RobotModel model = io::load_robot(std::string(SLENDER_SOURCE_DIR) + "/robots/aeroengine-16dof.yaml");
  return model;
}

/// The default scene's insertion planned to `final_feed` [m] with statics at every step: what the
/// closed-loop benchmarks play (the planner keeps references to the scene and the checker).
struct PlannedInsertion {
  planning::Scene scene;
  std::unique_ptr<planning::SceneDistanceChecker> checker;
  std::unique_ptr<planning::InsertionPlanner> planner;
  planning::InsertionResult plan;
};
inline std::unique_ptr<PlannedInsertion> plan_default_insertion(double final_feed) {
  const auto& robot = default_robot();
  auto p = std::make_unique<PlannedInsertion>();
  p->scene = planning::default_scene(robot.sections()[0].length);
  p->checker = std::make_unique<planning::SceneDistanceChecker>(p->scene, robot);
  planning::InsertionOptions o;
  o.final_feed = final_feed;
  p->planner = std::make_unique<planning::InsertionPlanner>(
      robot, p->scene, planning::path_from_scene(p->scene, robot.total_length()), *p->checker, o);
  p->plan = p->planner->insert();
  return p;
}

}  // namespace slender::bench
