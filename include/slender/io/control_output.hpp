#pragma once
/// Text, CSV, JSON and SVG forms of the closed loops (docs/control.md, docs/cli.md). Lengths in mm
/// in text and CSV column names (`error_mm`), SI in JSON keys that carry a unit suffix (`error_m`).
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "slender/control/closed_loop.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/planning/insertion.hpp"

namespace slender::io {

/// A held shape: open-loop and final error, every cycle's error, the section configuration the arm
/// took against the one asked for, tensions (schema "slender.control-hold/1").
nlohmann::json hold_to_json(const model::RobotModel& model, const control::HoldResult& hold);
std::string hold_to_text(const model::RobotModel& model, const control::HoldResult& hold);
/// The markers' largest error against the control cycle.
std::string hold_to_svg(const control::HoldResult& hold);

/// A closed-loop insertion against its open-loop plan (schema "slender.control-insert/1").
nlohmann::json closed_loop_to_json(const model::RobotModel& model, const planning::InsertionResult& plan,
                                   const planning::PlanSummary& open_loop, const control::ClosedLoopResult& result,
                                   const control::ClosedLoopSummary& summary);
std::string closed_loop_text(const planning::InsertionResult& plan, const planning::PlanSummary& open_loop,
                             const control::ClosedLoopResult& result, const control::ClosedLoopSummary& summary);
/// One row per step: feed, tracking error (first move, end), cycles, reversals, deviation and
/// clearance of the closed loop and of the open loop's loaded arm, motor displacements.
std::string closed_loop_steps_csv(const model::RobotModel& model, const planning::InsertionResult& plan,
                                  const control::ClosedLoopResult& result);
/// Deviation from the path and least clearance against feed, open-loop loaded arm and closed loop.
std::string closed_loop_svg(const planning::InsertionResult& plan, const control::ClosedLoopResult& result,
                            const std::string& what);

/// Every closed-loop step as a plan's step (schema "slender.closed-loop-steps/1"): `step`,
/// `feed_m`, the base pose `X_WB` (the plan step's, at its feed), `joint_angles_rad` (the arm's,
/// where the loop left it at the end of the step), `planned_joint_angles_rad` (the plan's even
/// split it tracked), its least `clearance` over the step's moves, the `cables`' tensions and motor
/// displacements, the tracking error and the deviation from the path. io::plan_frames_from_json
/// reads it as it reads a plan (`slender view --plan`, `export frames --plan`).
nlohmann::json closed_loop_steps_to_json(const model::RobotModel& model, const planning::InsertionResult& plan,
                                         const control::ClosedLoopResult& result);

/// The step table of `control insert`: a row every `every_mm` of feed and the last step; a step
/// whose first move found no equilibrium says so instead of errors.
std::string closed_loop_steps_table(const control::ClosedLoopResult& result, double every_mm);
/// What `control insert --out DIR` writes: file name → contents (the steps CSV, the JSON, the
/// steps as a plan, closed-loop-steps.json, the deviation and clearance plots), so that every front end writes the same set.
std::vector<std::pair<std::string, std::string>> closed_loop_files(const model::RobotModel& model,
                                                                   const planning::InsertionResult& plan,
                                                                   const planning::PlanSummary& open_loop,
                                                                   const control::ClosedLoopResult& result,
                                                                   const control::ClosedLoopSummary& summary);

}  // namespace slender::io
