#pragma once
/// Motor-limits files (YAML, units in every key): each motor unit's largest speed and acceleration,
/// its cable's tension floor and rated load, and the largest drift of its encoder from its commands,
/// the safety supervisor's envelope (control/safety.hpp, docs/safety.md). A key left out keeps its
/// default: the rated load from the robot file, the floor at 20 % of the cable's pretension, the
/// simulated drive's speed and acceleration.
///
///     format_version: 1
///     defaults: {max_speed_mm_s: 30, max_acceleration_m_s2: 2, following_error_mm: 0.5}
///     cables:
///       s1+: {rated_load_n: 150, tension_floor_n: 1.5}
#include <string>

#include "slender/control/safety.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::io {

/// @throws ParseError naming file, line and key (a negative limit, an unknown cable or key).
control::MotorLimits parse_motor_limits(const std::string& yaml_text, const std::string& file_name,
                                        const model::RobotModel& model);
control::MotorLimits load_motor_limits(const std::string& path, const model::RobotModel& model);

}  // namespace slender::io
