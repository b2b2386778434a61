#pragma once
// Shared test fixtures: the project's robot files, loaded once.
#include <string>

#include "slender/io/robot_file.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::test {

inline std::string source_path(const std::string& relative) { return std::string(SLENDER_SOURCE_DIR) + "/" + relative; }

inline const model::RobotModel& default_robot() {
  static const model::RobotModel model = io::load_robot(source_path("robots/aeroengine-16dof.yaml"));
  return model;
}

inline const model::RobotModel& tdcr_robot() {
  static const model::RobotModel model = io::load_robot(source_path("robots/tdcr-two-segment.yaml"));
  return model;
}

}  // namespace slender::test
