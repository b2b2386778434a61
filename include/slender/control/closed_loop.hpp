#pragma once
/// Closed loops on the simulated arm: a shape held under a load (hold_shape), and a planned
/// insertion played through the loop (run_closed_loop).
///
/// hold_shape: the inverse statics of a configuration gives the open-loop motor displacements and
/// the arm's open-loop equilibrium (the section sums held, split as the statics splits them); from
/// there the controller corrects until the markers are on the configuration's even-split
/// shape, or its cycles run out.
///
/// run_closed_loop:
///
/// The plan (planning::InsertionPlanner) gives, per feed step, the configuration to follow and the
/// inverse statics' motor displacements for it (the feedforward). Open loop the arm takes the
/// statics' loaded shape, which with the 125 g tool sags up to centimetres off the plan
/// (docs/planning.md). Here every step's feedforward goes through a ShapeController onto an
/// ArmPlant: the arm settles with its own friction history, the markers (by default the
/// tracked tool: tool_markers) are compared with the plan's shape, and the tip sections'
/// commands are corrected, for up to ControllerOptions::max_cycles plant moves per step, the
/// correction carried from step to step. Every plant move's shape is checked against the scene;
/// a collision, a cable over its rated load or an arm that finds no equilibrium stops the run with
/// the steps up to there kept (partial).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "slender/control/arm_plant.hpp"
#include "slender/control/shape_controller.hpp"
#include "slender/core/extreme.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/insertion.hpp"

namespace slender::control {

struct ClosedLoopOptions {
  /// Defaults here: the tool tracked (tool_markers), the 2-DoF (tip) sections corrected.
  ControllerOptions controller;
  PlantOptions plant;
  /// A clearance below this is a collision [m].
  double collision_clearance = 0.0;
  /// Start the loop at the first plan step at or past this feed [m], the arm at rest in that step's
  /// open-loop equilibrium (0: from the plan's first step). To study a stretch of the insertion —
  /// the C along the liner, say — without the c-turn before it.
  double from_feed = 0.0;
  /// Progress: (step, step count).
  std::function<void(int, int)> progress;
};

/// One plan step in closed loop.
struct ClosedLoopStep {
  int index = 0;      ///< the plan step's index
  double feed = 0.0;  ///< [m]
  TrackingResult tracking;
  VectorX displacements;  ///< the motors' last command [m], + pulling in
  VectorX tensions;       ///< the arm's input tensions there [N]
  VectorX joint_angles;   ///< the arm's joint angles there [rad]
  double deviation = 0.0;  ///< the arm's largest disk distance from the path [m]
  int deviation_disk = 0;
  planning::Clearance clearance;  ///< the least over every plant move of the step
  Vector3 p_WT = Vector3::Zero();  ///< tool position [m]
  int reversals = 0;  ///< friction reversals during the step
};

enum class ClosedLoopStatus { Complete, Collision, RatedLoadExceeded, PlantFailed };
const char* to_string(ClosedLoopStatus status);

struct ClosedLoopResult {
  ClosedLoopStatus status = ClosedLoopStatus::Complete;
  std::string message;  ///< names step, feed and part when not complete
  std::vector<ClosedLoopStep> steps;
  std::vector<Marker> markers;
  bool is_complete() const { return status == ClosedLoopStatus::Complete; }
};

/// The largest values over a closed-loop run.
struct ClosedLoopSummary {
  int steps = 0;
  double worst_tracking_error = 0.0;  ///< at the end of a step [m]
  int worst_tracking_step = 0;
  /// After a step's first move (the feedforward with the correction carried from the step before) [m].
  double worst_first_move_error = 0.0;
  int steps_not_met = 0;  ///< steps whose markers stayed beyond tolerance
  int saturated_steps = 0;
  int cycles = 0;
  int reversals = 0;
  Extreme<double> worst_deviation;  ///< the largest disk distance from the path [m], its step and disk
  /// The least clearance, its step and the pair that has it; nothing for a run without steps.
  std::optional<Extreme<planning::Clearance>> least_clearance;
  double peak_tension = 0.0;
  int peak_tension_step = 0;
  std::string peak_tension_cable;
};

ClosedLoopSummary summarize(const model::RobotModel& model, const ClosedLoopResult& result);

/// A shape held in closed loop.
struct HoldResult {
  kinematics::SectionConfiguration configuration;  ///< the shape asked for
  statics::StaticsResult open_loop;  ///< the inverse: the arm before the loop acts
  TrackingResult tracking;           ///< the loop's cycles (the first: the open-loop arm itself)
  statics::StaticsResult arm;        ///< the arm at the end
  VectorX motors;                    ///< the motors at the end [m]
  std::vector<Marker> markers;
  std::vector<Vector3> targets;      ///< where the markers should be [m]
  int reversals = 0;                 ///< friction reversals the loop caused
  bool is_met() const { return tracking.is_met(); }
};

/// Holds `configuration` under `load` in closed loop (see the header). Without markers in the
/// options, the tool is tracked (tool_markers).
/// @throws InvalidArgument for a bad configuration, load or options; an open loop whose inverse
///         does not converge is returned with the tracking status PlantFailed and the inverse's message.
HoldResult hold_shape(const model::RobotModel& model, const kinematics::SectionConfiguration& configuration,
                      const statics::Load& load, const std::vector<statics::FrictionDirection>& directions,
                      ClosedLoopOptions options = {});

/// Plays `plan` (made by `planner`, with statics at every step) in closed loop.
/// @throws InvalidArgument for a plan without statics at every step, or bad options.
ClosedLoopResult run_closed_loop(const planning::InsertionPlanner& planner, const planning::InsertionResult& plan,
                                 ClosedLoopOptions options = {});

}  // namespace slender::control
