#pragma once
/// Text and JSON of the robot and of its forward kinematics, as `slender robot show` and
/// `slender fk` print them (docs/cli.md). The robot's JSON is robot_to_json (json_output.hpp).
#include <string>

#include <nlohmann/json.hpp>

#include "slender/core/types.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::io {

/// The resolved robot in SI: a summary line, every joint, every cable (the hole in the cable's
/// own section; the JSON lists it at every gap), friction, base, tool and gravity, then the hole
/// layout's stiffness (layout_stiffness_to_text).
std::string robot_to_text(const model::RobotModel& model);

/// The hole layout's figure of merit (statics::layout_stiffness, model-notes §7): a table of every
/// section's cable bending stiffness per pivot axis and direction, and the weakest; the tail of
/// robot_to_text.
std::string layout_stiffness_to_text(const model::RobotModel& model);
/// The same as JSON, robot_to_json's "layout_stiffness": definition, sections (per section and axis:
/// own_/crossing_ positive/negative_nm_per_rad, min_own_lever_m, every crossing cable's lever_m and
/// axial_stiffness_n_per_m) and weakest (its direction "positive", "negative" or "both" for a
/// symmetric pair).
nlohmann::json layout_stiffness_to_json(const model::RobotModel& model);

/// The tool pose of `kin`, and every disk frame unless
/// `tool_only`: the tool's position, rotation and z axis, then a table of the disk frames.
std::string fk_to_text(const model::RobotModel& model, const kinematics::KinematicsResult& kin, bool tool_only);
/// The same as JSON: robot, joint_angles_rad, configuration, X_WT and (unless `tool_only`) X_WD.
nlohmann::json fk_to_json(const model::RobotModel& model, const VectorX& q, const kinematics::KinematicsResult& kin,
                          bool tool_only);

/// Every cable's length change dL at configuration q and its motor displacement −dL: a table
/// with what the columns mean.
std::string cables_to_text(const model::RobotModel& model, const VectorX& dL);
/// The same as JSON ("slender.cables/1"): robot, configuration, per cable its name, section,
/// length_change_m and displacement_m.
nlohmann::json cables_to_json(const model::RobotModel& model, const VectorX& q, const VectorX& dL);

}  // namespace slender::io
