#include "slender/io/mission_output.hpp"

#include <sstream>

#include <fmt/format.h>

#include "slender/core/units.hpp"
#include "slender/io/patch_output.hpp"
#include "slender/io/planning_output.hpp"

namespace slender::io {

using units::m_to_mm;

std::string mission_text(const model::RobotModel& model, double tool_mass, const planning::MissionOptions& options,
                         const planning::MissionResult& r) {
  std::ostringstream text;
  text << "Mission: default insertion to full C-c with the " << fmt::format("{:.0f} g", units::kg_to_g(tool_mass))
       << " tool, then the tool over the repair patch\n\n";
  text << plan_summary_text(model, r.plan, r.summary);
  if (r.trajectory)
    text << fmt::format("  trajectory       {:.1f} s at {:.1f} mm/s feed, {} stretches slowed by the {:.1f} mm/s cable limit, "
                        "peak cable speed {:.2f} mm/s\n",
                        r.trajectory->duration, m_to_mm(options.trajectory.feed_speed), r.trajectory->slowed_stretches,
                        m_to_mm(options.trajectory.max_cable_speed), m_to_mm(r.trajectory->peak_cable_speed));
  text << fmt::format("  planning time    {:.2f} s\n\n", r.planning_time);
  if (!r.patch) return text.str();
  const auto& map = *r.patch;
  text << fmt::format("Tool placement over the repair patch (outer liner, centred {:.0f} mm along it from above the tool "
                      "at full insertion; docs/planning.md):\n",
                      m_to_mm(map.offset))
       << patch_table(map)
       << fmt::format("  placement time   {:.2f} s for {} targets\n", r.placement_time, map.points.size());
  if (map.reachable == 0) {
    // The nearest pose for the patch centre says how far off it is.
    const auto& centre = map.points[map.points.size() / 2].result;
    text << fmt::format("  nearest pose to the patch centre: nozzle {:.1f} mm from its goal, {:.1f}° off the normal\n",
                        m_to_mm(centre.position_error), units::rad_to_deg(centre.angle_error));
  }
  return text.str();
}

nlohmann::json mission_to_json(const model::RobotModel& model, const planning::MissionResult& r) {
  nlohmann::json j;
  j["schema"] = "slender.mission/1";
  j["insertion"] = plan_summary_to_json(model, r.plan, r.summary);
  if (r.trajectory)
    j["trajectory"] = {{"duration_s", r.trajectory->duration}, {"slowed_stretches", r.trajectory->slowed_stretches},
                       {"peak_cable_speed_m_s", r.trajectory->peak_cable_speed}, {"samples", r.trajectory->time.size()}};
  if (r.patch) j["reach"] = patch_to_json(*r.patch);
  return j;
}

std::vector<std::pair<std::string, std::string>> mission_files(const planning::PlanningSetup& s,
                                                               const planning::MissionOptions& options,
                                                               const planning::MissionResult& r) {
  const auto& model = s.planner->model();
  std::vector<std::pair<std::string, std::string>> files;
  add_csv_with_sidecar(files, "insertion-steps.csv", plan_steps_csv(model, r.plan), plan_csv_metadata(r.plan, "steps"));
  files.emplace_back("insertion.json", plan_to_json(model, r.plan, r.summary).dump(1) + "\n");
  if (r.trajectory) {
    add_csv_with_sidecar(files, "trajectory.csv", trajectory_csv(model, *r.trajectory),
                         plan_csv_metadata(r.plan, "trajectory (motor positions in time)"));
    files.emplace_back("trajectory.json",
                       trajectory_to_json(model, r.plan, *r.trajectory, options.trajectory).dump(1) + "\n");
  }
  for (const char* plot : {"deviation", "clearance", "tension"})
    files.emplace_back(std::string(plot) + ".svg", plot_plan_svg(model, r.plan, plot));
  if (!r.plan.steps.empty())
    files.emplace_back("shape.svg", plot_scene_svg(s.scene, *s.planner, r.plan.steps.back(), s.path));
  if (r.patch) {
    add_csv_with_sidecar(files, "reach-patch.csv", patch_csv(*r.patch), patch_csv_metadata(*r.patch));
    files.emplace_back("reach-patch.svg", patch_svg(*r.patch));
  }
  return files;
}

}  // namespace slender::io
