// slender reach: tool placement at the work site with the body fixed at full insertion (docs/planning.md).
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "planning_support.hpp"
#include "slender/io/statics_input.hpp"
#include "slender/io/patch_output.hpp"
#include "slender/io/planning_output.hpp"
#include "slender/planning/work_site.hpp"

namespace slender::cli {

namespace {

struct ReachCommandOptions {
  PlanningOptions planning;
  std::string target_mm;
  bool patch = false;
  double patch_size_mm = units::m_to_mm(planning::PatchOptions{}.size);
  int patch_points = planning::PatchOptions{}.points;
  std::optional<double> patch_offset_mm;  ///< default: the scene's repair_patch
  std::string out_dir;
};

// How far a --target-mm may lie off a liner's surface [m]: the rounding of coordinates typed in mm.
constexpr double kOnLinerTolerance = 0.001;

/// --patch: every point of the grid, as a table or JSON, and the CSV and SVG with --out.
int reach_patch(const PlanningSetup& s, const planning::WorkSite& site, const planning::PatchOptions& patch,
                const ReachCommandOptions& o, std::ostream& out) {
  const auto map = planning::map_patch(*s.planner, s.scene, site, patch);
  if (o.planning.robot.json) write_json(out, io::patch_to_json(map));
  else out << io::patch_table(map);
  if (!o.out_dir.empty()) {
    write_text_file(std::filesystem::path(o.out_dir) / "reach-patch.svg", io::patch_svg(map));
    io::write_csv_with_sidecar(std::filesystem::path(o.out_dir) / "reach-patch.csv", io::patch_csv(map),
                               io::patch_csv_metadata(map));
  }
  return map.reachable > 0 ? kExitDone : kExitAnswerNo;
}

int reach_command(const ReachCommandOptions& o, std::ostream& out, std::ostream& err) {
  PlanningOptions po = o.planning;
  po.no_statics = true;  // the insertion's shapes only; the reach solves the loaded work site itself
  const auto s = make_planning(po, err);
  const double offset = patch_offset(s->scene, o.patch_offset_mm);
  // A given target is checked before the work site is planned (a malformed one costs nothing).
  planning::ReachTarget target;
  if (!o.target_mm.empty())
    target = planning::liner_target(s->scene.combustor, io::parse_vector3(o.target_mm, "--target-mm") * 1e-3,
                                    kOnLinerTolerance, "--target-mm " + o.target_mm);
  const auto site = planning::work_site(*s->planner);
  planning::PatchOptions patch{units::mm_to_m(o.patch_size_mm), o.patch_points, offset, {}};
  if (o.patch) return reach_patch(*s, site, patch, o, out);
  if (o.target_mm.empty()) target = planning::patch_targets(s->scene, site, {0.0, 1, offset, {}}).front();
  const auto r = planning::reach(*s->planner, site.feed, site.configuration, target, s->scene.tool);
  if (o.planning.robot.json) write_json(out, io::reach_to_json(r));
  else out << io::reach_text(target, r, s->scene.tool.stand_off);
  if (!r.is_success()) {
    err << "slender: " << r.message << "\n";
    return kExitAnswerNo;
  }
  return kExitDone;
}

}  // namespace

void register_reach_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<ReachCommandOptions>();
  auto* cmd = app.add_subcommand(
      "reach", "Tool placement with the body fixed at full insertion: the tip sections (the last stage's, the default "
               "robot's three) put the nozzle at the "
               "stand-off from a liner point, along its normal; judged on the loaded arm (inverse statics with the "
               "tool's mass) and its clearance; exit 1 when out of reach (the nearest pose is reported), not held "
               "within the rated loads, or in collision");
  add_planning_options(*cmd, o->planning, PlanningFlags::Placement);
  auto* target = cmd->add_option("--target-mm", o->target_mm,
                                 "Target point on a liner (within 1 mm of its surface, between the axial walls), world "
                                 "frame: X,Y,Z [mm]; default the patch centre");
  auto* patch = cmd->add_flag("--patch", o->patch, "Map which part of the default repair patch is reachable (table; SVG with --out)")
      ->excludes(target);
  cmd->add_option("--patch-size-mm", o->patch_size_mm, "Side of the square patch [mm] (with --patch)")
      ->check(positive())
      ->needs(patch);
  cmd->add_option("--patch-points", o->patch_points, "Grid points a side (with --patch)")->check(in_range(1, 41))->needs(patch);
  cmd->add_option("--patch-offset-mm", o->patch_offset_mm,
                  "Arc along the outer liner from above the tool at full insertion to the patch centre, + towards the "
                  "tip [mm]; default the scene's repair_patch.circumferential_offset_mm");
  cmd->add_option("--out", o->out_dir, "Write reach-patch.csv and reach-patch.svg here (with --patch)")->needs(patch);
  on_chosen(*cmd, action, o, reach_command);
}

}  // namespace slender::cli
