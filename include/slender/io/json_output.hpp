#pragma once
/// JSON forms of models and results, in SI, for `--json` and for other tools. The schema of
/// robot_to_json is documented in docs/cli.md and kept stable (schema key "slender.robot/1").
#include <istream>
#include <string>

#include <nlohmann/json.hpp>

#include "slender/core/types.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::io {

nlohmann::json robot_to_json(const model::RobotModel& model);
/// {"position_m": [x,y,z], "rotation": [[...],[...],[...]], "rpy_xyz_rad": [α,β,γ]} (R = R_X(α)R_Y(β)R_Z(γ)).
nlohmann::json transform_to_json(const Isometry3& X);
/// Section configuration of q: [{"section":1,"theta_rad":..,"phi_rad":..}, ...]
nlohmann::json configuration_to_json(const model::RobotModel& model, const VectorX& q);
nlohmann::json vector_to_json(const VectorX& v);
/// Puts the names of the joint coordinates (kinematics::coordinate_names) under `key` when the robot
/// has a joint of more than one coordinate (a continuous backbone's), so that a reader of a joint
/// vector knows which number is which; a robot of 1-DoF joints (one angle per joint) gets none.
void add_coordinate_names(nlohmann::json& j, const model::RobotModel& model, const char* key = "joint_coordinates");

/// The JSON document of a stream read from `file`. @throws ParseError naming the file when it is
/// not JSON.
nlohmann::json parse_json(std::istream& in, const std::string& file);
/// R = R_X(α)·R_Y(β)·R_Z(γ) → (α, β, γ) [rad].
Vector3 rotation_to_xyz(const Matrix3& R);

}  // namespace slender::io
