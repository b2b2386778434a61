#pragma once
/// The mission's summary (planning/mission.hpp) as text and JSON.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "slender/planning/mission.hpp"
#include "slender/planning/setup.hpp"

namespace slender::io {

/// The human summary: the insertion's, its trajectory and planning time, then the repair patch's
/// table and placement time (and the nearest pose to its centre when no point is reachable).
/// `tool_mass` [kg]: the tool carried, for the title.
std::string mission_text(const model::RobotModel& model, double tool_mass, const planning::MissionOptions& options,
                         const planning::MissionResult& result);
/// "slender.mission/1": "insertion", "trajectory" (when timed), "reach" (when mapped); the caller
/// adds where the files went.
nlohmann::json mission_to_json(const model::RobotModel& model, const planning::MissionResult& result);

/// The mission's files, in order: file name → contents (the steps CSV, the trajectory CSV and JSON
/// when timed, the deviation, clearance and tension plots, the final shape in the scene, the
/// repair patch's CSV and SVG when mapped); the tables and plots also for a partial plan. The
/// caller adds summary.json (mission_to_json()).
std::vector<std::pair<std::string, std::string>> mission_files(const planning::PlanningSetup& setup,
                                                               const planning::MissionOptions& options,
                                                               const planning::MissionResult& result);

}  // namespace slender::io
