#pragma once
/// Frames in the n×16 layout of the continuum-robot visualisation toolkits (CRVisToolkit):
/// one row per frame, the 4×4 homogeneous matrix flattened column by column
/// (g11, g21, g31, g41, g12, …, g44), lengths in metres.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "slender/core/types.hpp"
#include "slender/io/csv_metadata.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::io {

/// CSV with a header row naming each of the 16 columns (g<row><column>, 1-based).
std::string frames_n16_csv(const std::vector<Isometry3>& frames);

/// The joint coordinates of a statics result written by `slender statics … --json`
/// (its `joint_angles_rad`).
/// @throws ParseError naming the file and key when it cannot be read, is another robot's
/// (its `robot` differs from the model's name) or has the wrong number of coordinates.
VectorX joint_angles_from_result_file(const model::RobotModel& model, const std::string& path);

/// One step of a plan, its frames.
struct PlanStepFrames {
  int step = 0;
  double feed = 0.0;  ///< [m]
  VectorX joint_angles;  ///< [rad]
  std::vector<Isometry3> frames;  ///< the disks' (and the tool's) in W, at the step's base
};

/// The disk frames (and with `with_tool` the tool frame) of the steps of a plan written by
/// `slender navigate --out DIR` (DIR/insertion.json, schema slender.plan/1): of the planned shape
/// (each step's joint_angles_rad, the even split) or with `loaded` of the statics' (its
/// statics_joint_angles_rad; the steps between statics solves have none and are left out), each
/// at the step's base X_WB (the feed moves it). `step` ≥ 0: only that step.
/// @throws ParseError naming the file and key: not such a plan, another robot's, no such step, a
/// step without statics asked for with `loaded`, a value that is not a finite number.
std::vector<PlanStepFrames> plan_frames_from_file(const model::RobotModel& model, const std::string& path, bool loaded,
                                                  bool with_tool, int step = -1);

/// The same of a plan document already read (`path` names it in messages: a file, or where it came from).
/// @throws ParseError as plan_frames_from_file.
std::vector<PlanStepFrames> plan_frames_from_json(const model::RobotModel& model, const nlohmann::json& plan,
                                                  const std::string& path, bool loaded, bool with_tool, int step = -1);

/// The frames of several steps: frames_n16_csv's columns after a `step` column, each step's rows
/// in order (a step's rows are its n×16 block).
std::string plan_frames_csv(const std::vector<PlanStepFrames>& steps);

/// The same as JSON, per step its joint angles and frames (schema "slender.export-plan-frames/1").
nlohmann::json plan_frames_to_json(const model::RobotModel& model, const std::vector<PlanStepFrames>& steps, bool loaded,
                                   bool with_tool);

/// The same rows as frames_n16_csv, as JSON: one array of 16 numbers (column by column) per
/// frame, with the joint coordinates `q` they are of (schema "slender.export-frames/1").
nlohmann::json frames_to_json(const model::RobotModel& model, const VectorX& q, const std::vector<Isometry3>& frames,
                              bool with_tool);

/// What `slender export frames` writes: the CSV, its sidecar's metadata (with --out), the JSON
/// (with --json), and what the CSV holds ("111 frames × 16").
struct FramesExport {
  std::string csv;
  CsvMetadata metadata;
  nlohmann::json json;
  std::string summary;
};

/// Of one configuration q: the disks, and the tool with `with_tool`.
FramesExport configuration_frames_export(const model::RobotModel& model, const VectorX& q, bool with_tool);

/// Of the steps of a plan file (plan_frames_from_file); one step (step ≥ 0) as a plain n×16
/// block. @throws ParseError as plan_frames_from_file.
FramesExport plan_frames_export(const model::RobotModel& model, const std::string& path, bool loaded, bool with_tool,
                                int step);

}  // namespace slender::io
