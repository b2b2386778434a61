#pragma once
/// Scene files (YAML, schema in docs/scene-file.md): the combustor, the port, the feed stage, the
/// tool's geometry and obstacles. Units are explicit in every key (`diameter_mm`, `mass_g`); the
/// parsed scene is in SI and validated (planning::validate_scene). Every error names the file, the
/// line, the key and what was expected.
#include <string>
#include <vector>

#include "slender/planning/path.hpp"
#include "slender/planning/scene.hpp"

namespace slender::io {

/// @throws ParseError naming file, line and key.
planning::Scene parse_scene(const std::string& yaml_text, const std::string& file_name);
/// @throws ParseError (also when it cannot be read).
planning::Scene load_scene(const std::string& path);
/// scenes/combustor.yaml (same search as default_robot_path()).
std::string default_scene_path();

/// A path from a CSV of waypoints with columns x_mm, y_mm, z_mm (in W), in order from the base.
/// @throws ParseError.
planning::Path load_waypoint_path(const std::string& path);

}  // namespace slender::io
