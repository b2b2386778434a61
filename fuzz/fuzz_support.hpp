#pragma once
/// Shared by the libFuzzer targets (docs/fuzzing.md): the input as text, the shipped robots.
#include <cstddef>
#include <cstdint>
#include <string>

#include "slender/io/robot_file.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// The two shipped robots (robots/aeroengine-16dof.yaml: 1- and 2-DoF sections, 29 cables;
/// robots/tdcr-two-segment.yaml), loaded once per process.
inline const model::RobotModel& shipped_robot(int which) {
  static const model::RobotModel aeroengine = io::load_robot(io::default_robot_path());
  static const model::RobotModel two_segment = io::load_robot(io::data_directory() + "/robots/tdcr-two-segment.yaml");
  return which == 0 ? aeroengine : two_segment;
}

}  // namespace slender::fuzz
