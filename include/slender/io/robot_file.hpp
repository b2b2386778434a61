#pragma once
/// Robot description files (YAML, schema in docs/robot-file.md): parse, validate, write.
/// Units are explicit in every key (`length_mm`, `phase_deg`, `mass_g`, ...); the parsed
/// description is in SI. Every error names the file, the line, the key and what was expected;
/// a number outside its physical range (the key table) is an error naming the range and unit.
#include <string>

#include "slender/model/robot_description.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::io {

/// Parses YAML text into a description (each value against its own range; no cross-checks).
/// @throws ParseError naming file, line and key.
model::RobotDescription parse_robot_description(const std::string& yaml_text, const std::string& file_name);

/// Parses and compiles; a model::DescriptionError from compile() is re-thrown as a ParseError
/// pointing at the line of the offending key.
model::RobotModel parse_robot(const std::string& yaml_text, const std::string& file_name);

/// Reads a file and parses and compiles it. @throws ParseError (also when it cannot be read).
model::RobotModel load_robot(const std::string& path);
model::RobotDescription load_robot_description(const std::string& path);

/// The built-in default robot file robots/aeroengine-16dof.yaml: looked up in $SLENDER_DATA_DIR,
/// then the source tree this was built from, then the install prefix.
std::string default_robot_path();
/// Directory holding robots/, scenes/ and data/ (same search as default_robot_path()).
std::string data_directory();

/// Writes a description as a robot file (flat: every section and cable spelled out, no stages)
/// that parses back to the same description.
std::string format_robot_yaml(const model::RobotDescription& description);

/// The key table of docs/robot-file.md (Markdown): every key with its unit, range and meaning,
/// made from the same field list as the reader and the writer.
std::string robot_file_key_table();

}  // namespace slender::io
