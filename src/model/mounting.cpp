#include "slender/model/mounting.hpp"

#include "slender/core/units.hpp"

namespace slender::model {

const char* to_string(Rig rig) {
  switch (rig) {
    case Rig::Vertical: return "vertical";
    case Rig::Horizontal: return "horizontal";
    case Rig::File: return "file";
  }
  return "?";
}

PoseDescription test_rig_base() {
  PoseDescription pose;
  pose.rotation_xyz = Vector3(units::deg_to_rad(-90), 0, units::deg_to_rad(180));
  return pose;
}

PoseDescription horizontal_rig_base() {
  // R_Z(−90°) instead of R_Z(180°): the base's +y goes to world +X instead of +Z (the bending plane
  // lies down) and its +x, the pivot line, stands up along world +Z.
  PoseDescription pose;
  pose.rotation_xyz = Vector3(units::deg_to_rad(-90), 0, units::deg_to_rad(-90));
  return pose;
}

PoseDescription rig_base(Rig rig, const PoseDescription& file_base) {
  switch (rig) {
    case Rig::Vertical: return test_rig_base();
    case Rig::Horizontal: return horizontal_rig_base();
    case Rig::File: return file_base;
  }
  return test_rig_base();
}

RobotModel remount(const RobotModel& model, const PoseDescription& base) { return model.with_base(base); }

}  // namespace slender::model
