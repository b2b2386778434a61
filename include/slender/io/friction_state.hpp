#pragma once
/// The friction state of a hold in JSON (statics/stick_slip.hpp), and a hold's start read back from
/// a statics result (`statics forward --friction stick --state FILE`).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "slender/model/robot_model.hpp"
#include "slender/statics/stick_slip.hpp"

namespace slender::io {

/// {"cables": [{"name", "rest_lengths_m" (outside, then each piece), "slips_m" (per hole),
///  "piece_tensions_n", "hole_friction_n" (T_out − T_in), "hole_limit_n" (μ(ψ)·F_N)}],
///  "holes", "holes_slipped" (moved in the increment), "holes_at_limit" (|T_out − T_in| within
///  1e-9 N of μF_N), "largest_friction_excess_n" (max over the holes of |T_out − T_in| − μF_N: ≤ 0 to round-off)} at joint angles q.
nlohmann::json friction_state_to_json(const model::RobotModel& model, const VectorX& q,
                                      const statics::FrictionState& state);

/// The state in `j` (as friction_state_to_json writes it). `file` and the field are named in errors.
/// @throws ParseError for a state of another robot (a cable name or count that differs) or a
///         missing or malformed field.
statics::FrictionState friction_state_from_json(const model::RobotModel& model, const nlohmann::json& j,
                                                const std::string& file, const std::string& where = "friction_state");

/// A hold's start from a statics result (`slender statics … --json`): its joint angles, tensions,
/// displacements and friction_state (absent for a sliding solve's result: an inverse answer), and
/// each cable's friction direction, for its sliding state.
struct HoldStart {
  statics::StaticsResult start;
  std::vector<statics::FrictionDirection> directions;
};
/// @throws ParseError naming `file` and the field for a result of another robot, a wrong cable
///         count, a result that did not converge, or a missing or malformed field.
HoldStart hold_start_from_json(const model::RobotModel& model, const nlohmann::json& j, const std::string& file);
HoldStart hold_start_from_file(const model::RobotModel& model, const std::string& file);

}  // namespace slender::io
