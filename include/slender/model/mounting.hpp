#pragma once
/// Mounting a robot differently from its file: the same robot with another base pose.
#include "slender/model/robot_model.hpp"

namespace slender::model {

/// The validation rigs' default pose (model-notes §5): base axis horizontal along world +Y, the
/// bending plane vertical (world Y–Z) with +y of the base upwards, so gravity acts in the bending
/// plane and a positive bend lifts the arm: R_X(−90°)·R_Y(0)·R_Z(180°).
PoseDescription test_rig_base();

/// The robot with base pose X_WB given by `base` (RobotModel::with_base).
RobotModel remount(const RobotModel& model, const PoseDescription& base);

}  // namespace slender::model
