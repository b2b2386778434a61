#pragma once
/// The design check (calibration/requirements.hpp) and the paper's Table I of a robot, as text
/// and JSON: one row per requirement (required, actual, pass or FAIL), one column per stage.
#include <string>

#include <nlohmann/json.hpp>

#include "slender/calibration/requirements.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::io {

/// The requirements' table, Table I and the totals line.
std::string requirements_text(const model::RobotModel& model, const calibration::Requirements& requirements,
                              const calibration::RequirementsCheck& check);
/// {robot, passed, requirements[], stages[], dof, cables}.
nlohmann::json requirements_to_json(const model::RobotModel& model, const calibration::Requirements& requirements,
                                    const calibration::RequirementsCheck& check);

}  // namespace slender::io
