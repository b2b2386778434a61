#pragma once
/// A stiffness sweep (statics/stiffness.hpp) as a table and as JSON: per payload the tool's
/// deflection, its displacement in W, the largest tension, the solve's start and status.
#include <string>

#include <nlohmann/json.hpp>

#include "slender/model/mounting.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/statics/stiffness.hpp"

namespace slender::io {

/// How the sweep was set up, as the report states it.
struct StiffnessSweepSetting {
  std::string shape;     ///< "straight" or "cc"
  std::string friction;  ///< as given ("pull", ...)
  statics::Hold hold = statics::Hold::Displacement;
  model::Rig rig = model::Rig::Vertical;  ///< the rig's pose, or the robot file's base
  /// (displacement hold) the share of each cable's pretension its motor keeps it at or above; 0: none.
  double tension_floor = statics::kDefaultTensionFloor;
};

/// Whether every converged point is a stable equilibrium.
bool is_all_stable(const statics::StiffnessSweep& sweep);
std::string stiffness_sweep_text(const StiffnessSweepSetting& setting, const statics::StiffnessSweep& sweep);
nlohmann::json stiffness_sweep_to_json(const model::RobotModel& model, const StiffnessSweepSetting& setting,
                                       const statics::StiffnessSweep& sweep);

}  // namespace slender::io
