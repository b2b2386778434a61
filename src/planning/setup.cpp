#include "slender/planning/setup.hpp"

#include <utility>

namespace slender::planning {

std::unique_ptr<PlanningSetup> make_planning(model::RobotModel robot, Scene scene, std::optional<Path> path,
                                             const InsertionOptions& options) {
  auto s = std::make_unique<PlanningSetup>(PlanningSetup{std::move(robot), std::move(scene), {}, nullptr, nullptr});
  check_robot_fits(s->scene, s->robot);
  if (!path && s->scene.c_path.auto_offset) {
    s->c_offset_choice = choose_c_offset(s->robot, s->scene, options);
    s->scene.c_path.offset = s->c_offset_choice->offset;
    validate_scene(s->scene);
  }
  s->path = path ? std::move(*path) : path_from_scene(s->scene, s->robot.total_length());
  s->checker = std::make_unique<SceneDistanceChecker>(s->scene, s->robot);
  s->planner = std::make_unique<InsertionPlanner>(s->robot, s->scene, s->path, *s->checker, options);
  return s;
}

}  // namespace slender::planning
