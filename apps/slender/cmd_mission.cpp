// slender mission: the main job — insertion to full C-c with the tool, then the tool over the repair patch.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "planning_support.hpp"
#include "slender/io/mission_output.hpp"
#include "slender/io/mission_report.hpp"
#include "slender/net/viewer_api.hpp"
#include "slender/planning/mission.hpp"
#if SLENDER_HAS_VIEWER
#include "server.hpp"
#endif

namespace slender::cli {

namespace {

// The viewer's page with the mission's plan embedded, or empty when this build has none.
// With the repair patch placed where the mission mapped it (`site`: when the insertion is complete).
std::string report_viewer_page(const planning::PlanningSetup& s, const std::string& plan_json,
                               const std::optional<planning::WorkSite>& site, const planning::PatchOptions& patch) {
#if SLENDER_HAS_VIEWER
  if (!viewer::page_is_bundled()) return {};
  net::ViewerApi api(s.robot, s.scene);
  if (site) api.set_work_site(*site, patch);
  // At most 120 steps of the disks and the tool (the report stays a few MB).
  nlohmann::json data = {{"robot", api.robot()}, {"scene", api.scene()},
                         {"plan", api.plan_frames(nlohmann::json::parse(plan_json), "insertion.json", 120, false)}};
  return viewer::page(data);
#else
  (void)s;
  (void)plan_json;
  (void)site;
  (void)patch;
  return {};
#endif
}

struct MissionOptions {
  PlanningOptions planning;
  io::ProgressOptions progress;
  std::string out_dir = "out/mission";
  double patch_size_mm = units::m_to_mm(planning::PatchOptions{}.size);
  int patch_points = planning::PatchOptions{}.points;
  std::optional<double> patch_offset_mm;  ///< default: the scene's repair_patch
};

int mission(const MissionOptions& o_in, std::ostream& out, std::ostream& err) {
  MissionOptions o = o_in;
  io::Progress progress(err, o.progress);
  o.planning.progress = progress.step_callback();
  const auto s = make_planning(o.planning, err);
  planning::MissionOptions options;
  options.trajectory = trajectory_options(o.planning);
  // A bad flag fails before the planning.
  options.patch = {units::mm_to_m(o.patch_size_mm), o.patch_points, patch_offset(s->scene, o.patch_offset_mm),
                   progress.step_callback()};
  options.on_stage = [&progress](planning::MissionStage stage, bool finished) {
    if (finished) progress.finish();
    else if (stage == planning::MissionStage::Insertion) progress.start("insertion");
    else progress.start("repair patch", "targets");
  };
  // Written whole into place on success, or kept as DIR.partial.
  io::StagedDirectory staged(o.out_dir, "summary.json");
  const auto r = planning::run_mission(*s->planner, s->scene, options);
  const auto& model = s->planner->model();
  if (!r.check.passed)
    // A check of the insertion failed: the mission is not done, whether or not the plan went on.
    err << "slender: mission " << (r.plan.is_complete() ? "failed a check of the " : "stopped during the ")
        << "insertion: " << r.check.message << "\n";
  if (r.patch && r.patch->reachable == 0) err << "slender: mission failed: no point of the repair patch is reachable\n";
  auto files = io::mission_files(*s, options, r);
  auto j = io::mission_to_json(model, r);
  j["complete"] = r.is_done();
  files.emplace_back("summary.json", j.dump(1) + "\n");
  // index.html: the report of it all, with the 3D view when this build has the viewer.
  const std::string text = io::mission_text(model, s->scene.tool.mass, options, r);
  std::string viewer_page;
  // The work site the patch was mapped from (planning::run_mission's).
  std::optional<planning::WorkSite> site;
  if (r.patch) site = planning::work_site(*s->planner, r.plan);
  for (const auto& [name, content] : files)
    if (name == "insertion.json") viewer_page = report_viewer_page(*s, content, site, options.patch);
  files.emplace_back("index.html", io::mission_report_html("slender mission", r.is_done(), text, files, viewer_page));
  std::vector<std::string> names;
  for (const auto& [name, content] : files) {
    write_text_file(staged.path() / name, content);
    names.push_back(name);
  }
  std::filesystem::path written;
  if (r.is_done()) {
    staged.commit();
    written = staged.target();
  } else {
    written = staged.keep_partial();
    err << "slender: " << staged.partial_message() << "\n";
  }
  j["out_dir"] = written.string();
  j["planning_time_s"] = r.planning_time;
  if (o.planning.robot.json) {
    write_json(out, j);
  } else {
    out << text << "\nWrote " << written.string() << "/ ("
        << fmt::format("{}", fmt::join(names, ", ")) << ")" << (r.is_done() ? "" : " — PARTIAL") << "\n";
  }
  return r.is_done() ? kExitDone : kExitAnswerNo;
}

}  // namespace

void register_mission_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<MissionOptions>();
  // The main job models the arm as it is: pressing on the port's wall, which carries it.
  o->planning.port_contact = true;
  auto* cmd = app.add_subcommand(
      "mission", fmt::format("The main job: the default insertion to full C-c with the {:g} g tool, then the tool "
                             "placed over the default repair patch; prints a summary and writes out/mission/; exit 1 "
                             "when the insertion stops or fails a check or no point of the patch is reachable (the "
                             "outputs then go to DIR.partial)",
                             units::kg_to_g(paper::kToolMass)));
  add_planning_options(*cmd, o->planning);
  add_progress_options(*cmd, o->progress);
  cmd->add_option("--out", o->out_dir, "Output directory (default out/mission): written to a temporary folder beside it and renamed into place "
                  "on success; on failure kept as DIR.partial");
  cmd->add_option("--patch-size-mm", o->patch_size_mm, "Side of the square repair patch [mm]")->check(positive());
  cmd->add_option("--patch-points", o->patch_points, "Grid points a side of the patch")->check(in_range(1, 41));
  cmd->add_option("--patch-offset-mm", o->patch_offset_mm,
                  "Arc along the outer liner from above the tool at full insertion to the patch centre, + towards the "
                  "tip [mm]; default the scene's repair_patch.circumferential_offset_mm");
  on_chosen(*cmd, action, o, mission);
}

}  // namespace slender::cli
