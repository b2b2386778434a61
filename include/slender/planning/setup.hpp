#pragma once
/// A planning run's pieces built once and kept together: the robot, the scene, the path, the
/// scene's distance checker and the insertion planner on them. The CLI's navigate, reach, mission
/// and control insert build one from their flags; a Python module or the viewer can do the same.
#include <memory>
#include <optional>

#include "slender/model/robot_model.hpp"
#include "slender/planning/c_offset.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/scene.hpp"

namespace slender::planning {

/// The checker and the planner refer to the robot, the scene and the path held beside them: a
/// setup is made by make_planning() and kept where it was made (it is neither copied nor moved).
struct PlanningSetup {
  model::RobotModel robot;
  Scene scene;
  Path path;
  std::unique_ptr<SceneDistanceChecker> checker;
  std::unique_ptr<InsertionPlanner> planner;
  /// When the scene's c_path.offset_mm is auto: how the offset (in scene.c_path.offset) was chosen.
  std::optional<COffsetChoice> c_offset_choice;
};

/// Checks that `robot` fits `scene`, chooses the C's offset when the scene says auto (and no `path`
/// is given: choose_c_offset, a plan on the mid-line first), takes `path` (nullopt: the scene's own
/// path for the robot's length, path_from_scene()), and builds the scene's distance checker and the insertion planner
/// with `options` on them.
/// @throws InvalidArgument when the robot does not fit the scene or the options are bad.
std::unique_ptr<PlanningSetup> make_planning(model::RobotModel robot, Scene scene, std::optional<Path> path,
                                             const InsertionOptions& options);

}  // namespace slender::planning
