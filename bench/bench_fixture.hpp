#pragma once
// The one shared fixture of the benchmarks: the default robot, loaded once.
#include "slender/io/robot_file.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::bench {

inline const model::RobotModel& default_robot() {
  static const model::RobotModel model = io::load_robot(std::string(SLENDER_SOURCE_DIR) + "/robots/aeroengine-16dof.yaml");
  return model;
}

}  // namespace slender::bench
