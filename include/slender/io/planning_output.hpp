#pragma once
/// Text, CSV, JSON and SVG forms of plans (docs/planning.md, docs/cli.md). Lengths in mm in CSV
/// column names (`feed_mm`), SI in JSON keys that carry a unit suffix (`feed_m`).
#include <string>

#include "slender/io/csv_metadata.hpp"
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "slender/model/robot_model.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/reach.hpp"
#include "slender/planning/trajectory.hpp"

namespace slender::io {

/// Summary of a plan: status, message, worst deviation, least clearance, peak tensions (schema "slender.plan/1").
nlohmann::json plan_summary_to_json(const model::RobotModel& model, const planning::InsertionResult& plan,
                                    const planning::PlanSummary& summary);
/// Every step: feed, configuration, deviation, clearance, tensions, displacements, friction directions.
nlohmann::json plan_steps_to_json(const model::RobotModel& model, const planning::InsertionResult& plan);
/// One row per step: feed_mm, the 16 numbers (deg), deviation and clearance with where, tensions (N), displacements (mm).
std::string plan_steps_csv(const model::RobotModel& model, const planning::InsertionResult& plan);
/// One row per sample: time_s, feed_mm, feed_speed_mm_s, then <cable>_mm and <cable>_mm_s per cable.
std::string trajectory_csv(const model::RobotModel& model, const planning::Trajectory& trajectory);
/// The knots (time, feed, displacements) and the limits used (schema "slender.trajectory/1").
nlohmann::json trajectory_to_json(const model::RobotModel& model, const planning::InsertionResult& plan,
                                  const planning::Trajectory& trajectory, const planning::TrajectoryOptions& options);
/// The human table of a plan's summary.
/// A table of the plan's steps, one row every `every_mm` of travel and the last: feed, the largest
/// deviation and where, the clearance and to what, the peak tension.
std::string plan_steps_table(const planning::InsertionResult& plan, double every_mm);
std::string plan_summary_text(const model::RobotModel& model, const planning::InsertionResult& plan,
                              const planning::PlanSummary& summary);
nlohmann::json reach_to_json(const planning::ReachResult& r);

/// SVG plots against feed: max deviation, least clearance, peak tension per stage.
std::string plot_plan_svg(const model::RobotModel& model, const planning::InsertionResult& plan, const std::string& what);
/// The final shape in the scene seen along the engine axis (the Y–Z plane of W).
std::string plot_scene_svg(const planning::Scene& scene, const planning::InsertionPlanner& planner,
                           const planning::InsertionStep& step, const planning::Path& path);

/// A plan as one document (slender.plan/1): its summary and every step (`step_details`), as
/// `navigate --out` writes NAME.json and `mission` writes insertion.json; `export frames --plan`
/// reads it.
nlohmann::json plan_to_json(const model::RobotModel& model, const planning::InsertionResult& plan,
                            const planning::PlanSummary& summary);

/// A plan's CSVs' sidecar metadata (csv_metadata.hpp): "slender insertion plan, `what`", partial
/// when the plan is not complete (the steps CSV's comment line, moved into the sidecar, says why).
CsvMetadata plan_csv_metadata(const planning::InsertionResult& plan, const std::string& what);

/// What `navigate --out DIR` writes of one plan `name` ("insertion", "retraction"): file name →
/// contents (NAME-steps.csv, NAME.json with the summary and every step, and, when the plan can be
/// timed with `trajectory`, NAME-trajectory.csv and NAME-trajectory.json).
std::vector<std::pair<std::string, std::string>> plan_files(const model::RobotModel& model, const std::string& name,
                                                            const planning::InsertionResult& plan,
                                                            const planning::PlanSummary& summary,
                                                            const planning::TrajectoryOptions& trajectory);

}  // namespace slender::io
