// slender mission: the main job — insertion to full C-c with the tool, then the tool over the repair patch.
#include <chrono>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "planning_support.hpp"
#include "progress.hpp"
#include "staged_directory.hpp"
#include "reach_support.hpp"
#include "slender/io/planning_output.hpp"
#include "slender/planning/plan_check.hpp"

namespace slender::cli {

namespace {

struct MissionOptions {
  PlanningOptions planning;
  ProgressOptions progress;
  std::string out_dir = "out/mission";
  double patch_size_mm = 40.0;
  int patch_points = 5;
  std::optional<double> patch_offset_mm;  ///< default: the scene's repair_patch
};

int mission(const MissionOptions& o_in, std::ostream& out, std::ostream& err) {
  MissionOptions o = o_in;
  Progress progress(err, o.progress);
  o.planning.progress = progress.step_callback();
  // The human summary; with --json the summary's JSON goes to stdout instead.
  std::ostringstream text;
  const auto t0 = std::chrono::steady_clock::now();
  const auto s = make_planning(o.planning, err);
  const double offset = patch_offset(*s, o.patch_offset_mm);  // a bad flag fails before the planning
  const auto& model = s->planner->model();
  // Written whole into place on success, or kept as DIR.partial.
  StagedDirectory staged(o.out_dir, "summary.json");
  const std::filesystem::path& dir = staged.path();
  // What is written, in order, for the closing "Wrote" line: only the files this run made.
  std::vector<std::string> files;
  const auto write = [&](const std::string& name, const std::string& content) {
    write_text_file(dir / name, content);
    files.push_back(name);
  };
  progress.start("insertion");
  const auto plan = s->planner->insert();
  progress.finish();
  const auto summary = planning::summarize(model, plan);
  const auto t1 = std::chrono::steady_clock::now();
  // Trajectory, tables and plots (also for a partial plan).
  write("insertion-steps.csv", io::plan_steps_csv(model, plan));
  nlohmann::json j;
  j["schema"] = "slender.mission/1";
  j["insertion"] = io::plan_summary_to_json(model, plan, summary);
  planning::Trajectory traj;
  const auto topt = trajectory_options(o.planning);
  int knots = 0;
  for (const auto& st : plan.steps) knots += st.has_statics;
  if (knots >= 2) {
    traj = planning::time_parametrise(plan, topt);
    write("trajectory.csv", io::trajectory_csv(model, traj));
    write("trajectory.json", io::trajectory_to_json(model, plan, traj, topt).dump(1) + "\n");
    j["trajectory"] = {{"duration_s", traj.duration}, {"slowed_stretches", traj.slowed_stretches},
                       {"peak_cable_speed_m_s", traj.peak_cable_speed}, {"samples", traj.time.size()}};
  }
  write("deviation.svg", io::plot_plan_svg(model, plan, "deviation"));
  write("clearance.svg", io::plot_plan_svg(model, plan, "clearance"));
  write("tension.svg", io::plot_plan_svg(model, plan, "tension"));
  if (!plan.steps.empty()) write("shape.svg", io::plot_scene_svg(s->scene, *s->planner, plan.steps.back(), s->path));
  text << "Mission: default insertion to full C-c with the " << fmt::format("{:.0f} g", units::kg_to_g(s->scene.tool.mass))
      << " tool, then the tool over the repair patch\n\n";
  text << io::plan_summary_text(model, plan, summary);
  if (knots >= 2)
    text << fmt::format("  trajectory       {:.1f} s at {:.1f} mm/s feed, {} stretches slowed by the {:.1f} mm/s cable limit, "
                       "peak cable speed {:.2f} mm/s\n",
                       traj.duration, o.planning.feed_speed_mm_s, traj.slowed_stretches, o.planning.max_cable_speed_mm_s,
                       units::m_to_mm(traj.peak_cable_speed));
  text << fmt::format("  planning time    {:.2f} s\n\n", std::chrono::duration<double>(t1 - t0).count());
  int code = kExitDone;
  const auto check = planning::check_plan(model, plan, summary);
  if (!check.passed) {
    // A check of the insertion failed: the mission is not done, whether or not the plan went on.
    err << "slender: mission " << (plan.is_complete() ? "failed a check of the " : "stopped during the ")
        << "insertion: " << check.message << "\n";
    code = kExitAnswerNo;
  }
  if (plan.is_complete()) {
    const WorkSite site = work_site(*s, &plan);
    const auto t2 = std::chrono::steady_clock::now();
    progress.start("repair patch", "targets");
    const auto map =
        map_patch(*s, site, units::mm_to_m(o.patch_size_mm), o.patch_points, offset, progress.step_callback());
    progress.finish();
    const auto t3 = std::chrono::steady_clock::now();
    text << fmt::format("Tool placement over the repair patch (outer liner, centred {:.0f} mm along it from above the tool "
                       "at full insertion; docs/planning.md):\n",
                       units::m_to_mm(offset))
        << patch_table(map)
        << fmt::format("  placement time   {:.2f} s for {} targets\n", std::chrono::duration<double>(t3 - t2).count(),
                       map.points.size());
    write("reach-patch.csv", patch_csv(map));
    write("reach-patch.svg", patch_svg(map));
    j["reach"] = patch_to_json(map);
    if (map.reachable == 0) {
      err << "slender: mission failed: no point of the repair patch is reachable\n";
      code = kExitAnswerNo;
      // The nearest pose for the patch centre says how far off it is.
      const auto& centre = map.points[map.points.size() / 2].result;
      text << fmt::format("  nearest pose to the patch centre: nozzle {:.1f} mm from its goal, {:.1f}° off the normal\n",
                         units::m_to_mm(centre.position_error), units::rad_to_deg(centre.angle_error));
    }
  }
  j["complete"] = code == kExitDone;
  write("summary.json", j.dump(1) + "\n");
  std::filesystem::path written;
  if (code == kExitDone) {
    staged.commit();
    written = staged.target();
  } else {
    written = staged.keep_partial();
    err << "slender: " << staged.partial_message() << "\n";
  }
  j["out_dir"] = written.string();
  j["planning_time_s"] = std::chrono::duration<double>(t1 - t0).count();
  text << "\nWrote " << written.string() << "/ (" << fmt::format("{}", fmt::join(files, ", ")) << ")"
       << (code == kExitDone ? "" : " — PARTIAL") << "\n";
  if (o.planning.robot.json) {
    write_json(out, j);
  } else {
    out << text.str();
  }
  return code;
}

}  // namespace

void register_mission_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<MissionOptions>();
  // The main job models the arm as it is: pressing on the port's wall, which carries it.
  o->planning.port_contact = true;
  auto* cmd = app.add_subcommand(
      "mission", "The main job: the default insertion to full C-c with the 125 g tool, then the tool placed over the "
                 "default repair patch; prints a summary and writes out/mission/; exit 1 when the insertion stops "
                 "or fails a check or no point of the patch is reachable (the outputs then go to DIR.partial)");
  add_planning_options(*cmd, o->planning);
  add_progress_options(*cmd, o->progress);
  cmd->add_option("--out", o->out_dir, "Output directory (default out/mission): written to a temporary folder beside it and renamed into place "
                  "on success; on failure kept as DIR.partial");
  cmd->add_option("--patch-size-mm", o->patch_size_mm, "Side of the square repair patch [mm]")->check(positive());
  cmd->add_option("--patch-points", o->patch_points, "Grid points a side of the patch")->check(in_range(1, 41));
  cmd->add_option("--patch-offset-mm", o->patch_offset_mm,
                  "Arc along the outer liner from above the tool at full insertion to the patch centre, + towards the "
                  "tip [mm]; default the scene's repair_patch.circumferential_offset_mm");
  cmd->callback([&action, o] { action = [o](std::ostream& out, std::ostream& err) { return mission(*o, out, err); }; });
}

}  // namespace slender::cli
