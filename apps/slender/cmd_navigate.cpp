// slender navigate: tip-following insertion (and retraction) through the port (docs/planning.md).
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "planning_support.hpp"
#include "slender/io/planning_output.hpp"
#include "slender/planning/plan_check.hpp"

namespace slender::cli {

namespace {

struct NavigateOptions {
  PlanningOptions planning;
  io::ProgressOptions progress;
  bool retract = false;
  std::string out_dir;
  double table_every_mm = 50.0;
};

int navigate(const NavigateOptions& o_in, std::ostream& out, std::ostream& err) {
  NavigateOptions o = o_in;
  io::Progress progress(err, o.progress);
  o.planning.progress = progress.step_callback();
  const auto s = make_planning(o.planning, err);
  const auto& model = s->planner->model();
  // Written whole into place when every plan is complete, else kept as DIR.partial.
  std::optional<io::StagedDirectory> staged;
  if (!o.out_dir.empty()) staged.emplace(o.out_dir, "insertion.json");
  progress.start("insertion");
  planning::InsertionResult plan = s->planner->insert();
  progress.finish();
  std::vector<std::pair<std::string, planning::InsertionResult>> plans;
  plans.emplace_back("insertion", plan);
  if (o.retract && plan.is_complete()) {
    progress.start("retraction");
    plans.emplace_back("retraction", s->planner->retract(plan));
    progress.finish();
  }
  nlohmann::json j;
  j["schema"] = "slender.navigate/1";
  std::vector<std::string> failures;
  for (const auto& [name, p] : plans) {
    const auto summary = planning::summarize(model, p);
    // A plan whose own summary reports a failed check (the loaded arm in collision, a rated load
    // exceeded) is not complete, whatever the planner's status.
    const auto check = planning::check_plan(model, p, summary);
    if (!check.passed) failures.push_back(p.is_complete() ? check.message : name + " stopped: " + check.message);
    if (o.planning.robot.json) {
      j[name] = io::plan_summary_to_json(model, p, summary);
    } else {
      out << io::plan_summary_text(model, p, summary) << "\n" << io::plan_steps_table(p, o.table_every_mm) << "\n";
    }
    if (staged)
      for (const auto& [file, text] : io::plan_files(model, name, p, summary, trajectory_options(o.planning)))
        write_text_file(staged->path() / file, text);
  }
  std::filesystem::path written;
  if (staged && failures.empty()) {
    staged->commit();
    written = staged->target();
  } else if (staged) {
    written = staged->keep_partial();
  }
  if (staged) j["out_dir"] = written.string();
  if (o.planning.robot.json) write_json(out, j);
  if (staged && !o.planning.robot.json) out << "Wrote " << written.string() << "/" << (failures.empty() ? "" : " — PARTIAL") << "\n";
  for (const auto& f : failures) err << "slender: " << f << "\n";
  if (staged && !failures.empty()) err << "slender: " << staged->partial_message() << "\n";
  return failures.empty() ? kExitDone : kExitAnswerNo;
}

}  // namespace

void register_navigate_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<NavigateOptions>();
  auto* cmd = app.add_subcommand(
      "navigate", "Tip-following insertion through the port: per feed step the section configuration, deviation "
                  "from the path, clearance to the scene, tensions and displacements; exit 1 on a collision (also of "
                  "the loaded arm), a rated load exceeded, a joint beyond its interlock or a statics solve that does "
                  "not converge (the partial plan is still written)");
  add_planning_options(*cmd, o->planning);
  add_progress_options(*cmd, o->progress);
  cmd->add_flag("--retract", o->retract, "Also plan the retraction (the same shapes in reverse, friction reversed)");
  cmd->add_option("--out", o->out_dir, "Write steps CSV, summary JSON and the time-parametrised trajectory (CSV, JSON) here: to a temporary "
                  "folder beside it, renamed into place when the plans are complete, else kept as DIR.partial");
  cmd->add_option("--table-every-mm", o->table_every_mm, "Rows of the step table every this many mm")
      ->check(positive());
  on_chosen(*cmd, action, o, navigate);
}

}  // namespace slender::cli
