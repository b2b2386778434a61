#pragma once
/// Tool deflection under payload (the paper's test iv in model form, Sec. IV.C).
///
/// The shape is first set without payload by the inverse solve; then each payload is hung on the
/// tool while the motors hold either their displacements (position control: the cables act as
/// springs) or their tensions (tension control), and the forward solve of that mode, started
/// from the unloaded shape, gives the loaded shape. Deflection = |p_WT(payload) − p_WT(0)|.
/// A loaded point where that solve fails — or, under tension hold, finds an unstable equilibrium
/// (it need not be unique there, model-notes §3) — is solved again from the previous payload's
/// loaded shape, then from the straight arm; the first good result is kept, else the first
/// converged one (reported unstable). Under displacement hold an unstable equilibrium is kept and
/// reported. `DeflectionPoint::start` names the start that gave the point.
#include <string>
#include <vector>

#include "slender/kinematics/configuration.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/statics/solvers.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::statics {

enum class Hold { Displacement, Tension };
const char* to_string(Hold hold);

struct DeflectionPoint {
  double payload_mass = 0;     ///< [kg]
  double deflection = 0;       ///< |Δp_WT| [m]
  Vector3 displacement_W = Vector3::Zero();  ///< p_WT(payload) − p_WT(0), in W [m]
  double max_tension = 0;      ///< [N]
  StaticsResult result;        ///< the loaded solve
  /// (displacement hold with its tension floor) the cables their motors held at their pretension.
  std::vector<std::string> floored;
  std::string start = "unloaded";  ///< where that solve started: "unloaded", "previous" or "straight"
};

/// A payload at or below this is the unloaded reference point [kg].
inline constexpr double kUnloadedPayload = 1e-7;

/// How a sweep ended.
enum class SweepStatus {
  Complete,        ///< every solve converged within the rated loads
  UnloadedFailed,  ///< the inverse that sets the shape did not converge: no points
  PointFailed,     ///< a loaded solve did not converge or exceeded a rating (the first named in message)
};

struct StiffnessSweep {
  StaticsResult unloaded;      ///< the inverse solve that set the shape
  std::vector<DeflectionPoint> points;
  SweepStatus status = SweepStatus::UnloadedFailed;
  std::string message;         ///< which solve failed, when one did
  bool is_complete() const { return status == SweepStatus::Complete; }
};

/// `tension_floor` (displacement hold): the motors keep every cable at or above this share of its
/// pretension (solve_forward_taut; the default: no cable goes slack); 0: a cable may go slack, as
/// a motor without a load cell's guard lets it.
/// @throws InvalidArgument for a negative payload or a configuration beyond an interlock.
StiffnessSweep stiffness_sweep(const model::RobotModel& model, const kinematics::SectionConfiguration& shape,
                               const std::vector<double>& payload_masses, Hold hold,
                               const std::vector<FrictionDirection>& directions, const Options& options = {},
                               double tension_floor = kDefaultTensionFloor);

}  // namespace slender::statics
