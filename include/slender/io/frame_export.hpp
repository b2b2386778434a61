#pragma once
/// Frames in the n×16 layout of the continuum-robot visualisation toolkits (CRVisToolkit):
/// one row per frame, the 4×4 homogeneous matrix flattened column by column
/// (g11, g21, g31, g41, g12, …, g44), lengths in metres.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "slender/core/types.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::io {

/// CSV with a header row naming each of the 16 columns (g<row><column>, 1-based).
std::string frames_n16_csv(const std::vector<Isometry3>& frames);

/// The joint coordinates of a statics result written by `slender statics … --json`
/// (its `joint_angles_rad`).
/// @throws ParseError naming the file and key when it cannot be read, is another robot's
/// (its `robot` differs from the model's name) or has the wrong number of coordinates.
VectorX joint_angles_from_result_file(const model::RobotModel& model, const std::string& path);

/// The same rows as frames_n16_csv, as JSON: one array of 16 numbers (column by column) per
/// frame, with the joint coordinates `q` they are of (schema "slender.export-frames/1").
nlohmann::json frames_to_json(const model::RobotModel& model, const VectorX& q, const std::vector<Isometry3>& frames,
                              bool with_tool);

}  // namespace slender::io
