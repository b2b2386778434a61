#include "slender/model/mounting.hpp"

#include "slender/core/units.hpp"

namespace slender::model {

PoseDescription test_rig_base() {
  PoseDescription pose;
  pose.rotation_xyz = Vector3(units::deg_to_rad(-90), 0, units::deg_to_rad(180));
  return pose;
}

RobotModel remount(const RobotModel& model, const PoseDescription& base) { return model.with_base(base); }

}  // namespace slender::model
