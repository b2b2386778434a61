#pragma once
// Shared test fixtures: the project's robot files, loaded once; files and scratch directories.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "slender/io/robot_file.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::test {

inline std::string source_path(const std::string& relative) { return std::string(SLENDER_SOURCE_DIR) + "/" + relative; }

inline const model::RobotModel& default_robot() {
  static const model::RobotModel model = io::load_robot(source_path("robots/aeroengine-16dof.yaml"));
  return model;
}

/// The default robot with its rods linear over the pitch, the model before issue 16: for the
/// tests of a solver's fallbacks whose hard case it was (its softer redistribution mode stalls
/// where the default robot's rods over their free length do not).
inline model::RobotDescription rods_over_the_pitch_description() {
  auto d = io::load_robot_description(source_path("robots/aeroengine-16dof.yaml"));
  for (auto& s : d.sections) s.backbone.free_length = s.length / s.joint_count;
  return d;
}
inline const model::RobotModel& robot_with_rods_over_the_pitch() {
  static const model::RobotModel model = model::RobotModel::compile(rods_over_the_pitch_description());
  return model;
}

inline const model::RobotModel& tdcr_robot() {
  static const model::RobotModel model = io::load_robot(source_path("robots/tdcr-two-segment.yaml"));
  return model;
}

/// A whole file's text ("" if it cannot be read).
inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Writes `text` to `path`; returns the path.
inline std::string write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

/// A fresh, empty directory `slender-<name>-<pid>` under the system's temporary one.
inline std::filesystem::path scratch_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("slender-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// robot_with_rods_over_the_pitch() as a robot file (flat, SI), for the tests that run the command line.
inline std::string rods_over_the_pitch_robot_file() {
  static const std::string path = write_file(scratch_directory("rods-over-the-pitch") / "robot.yaml",
                                             io::format_robot_yaml(rods_over_the_pitch_description()));
  return path;
}

}  // namespace slender::test
