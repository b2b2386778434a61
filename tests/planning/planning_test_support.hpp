#pragma once
// Shared planning fixtures: the default scene for the default robot, as default_scene() builds it
// in code (it differs from scenes/combustor.yaml in the last digits of the port's position).
#include "slender/planning/scene.hpp"
#include "test_support.hpp"

namespace slender::test {

inline planning::Scene default_robot_scene() {
  planning::Scene s = planning::default_scene(default_robot().sections()[0].length);
  planning::validate_scene(s);
  return s;
}

/// The default scene with its C offset `offset` [m] outwards from the liner's mid-line.
inline planning::Scene default_robot_scene_with_c_offset(double offset) {
  planning::Scene s = planning::default_scene(default_robot().sections()[0].length);
  s.c_path.offset = offset;
  planning::validate_scene(s);
  return s;
}

}  // namespace slender::test
