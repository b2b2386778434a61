#pragma once
/// Mounting a robot differently from its file: the same robot with another base pose.
#include "slender/model/robot_model.hpp"

namespace slender::model {

/// How a validation rig holds the robot (model-notes §5, §7). The paper does not say; both test
/// rigs hold the base axis horizontal along world +Y and differ by a quarter turn about it.
enum class Rig {
  /// Bending plane vertical (world Y–Z), +y of the base upwards: gravity acts in the bending plane
  /// and a positive bend lifts the arm (model-notes §5's assumption; the default).
  Vertical,
  /// Bending plane horizontal (world X–Y), +y of the base along world +X and its +x upwards: gravity
  /// is perpendicular to the bending plane (model-notes §7).
  Horizontal,
  /// The robot file's own base pose.
  File,
};
/// "vertical", "horizontal" or "file".
const char* to_string(Rig rig);

/// The vertical rig's base: R_X(−90°)·R_Y(0)·R_Z(180°).
PoseDescription test_rig_base();
/// The horizontal rig's base: the vertical one turned a quarter about the base axis,
/// R_X(−90°)·R_Y(0)·R_Z(−90°).
PoseDescription horizontal_rig_base();
/// The base pose of `rig`; `file_base` is the robot file's (Rig::File).
PoseDescription rig_base(Rig rig, const PoseDescription& file_base);

/// The robot with base pose X_WB given by `base` (RobotModel::with_base).
RobotModel remount(const RobotModel& model, const PoseDescription& base);

}  // namespace slender::model
