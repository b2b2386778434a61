// slender reach: tool placement at the work site with the body fixed at full insertion (docs/planning.md).
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "planning_support.hpp"
#include "slender/io/statics_input.hpp"
#include "slender/io/patch_output.hpp"
#include "slender/io/planning_output.hpp"
#include "slender/io/text_table.hpp"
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

/// A target is a point on a liner (the spray lands there, the nozzle stands off along its normal):
/// a point off both liners (on the engine axis, behind the port, in the casing) is a malformed
/// request, refused before any search. `r`, `axial`: its distance from the engine axis and its
/// coordinate along it from the axis point [m].
void check_on_liner(const planning::Combustor& c, const std::string& text, double r, double axial) {
  const double off = std::min(std::abs(r - c.inner_radius()), std::abs(r - c.outer_radius()));
  const double half_depth = 0.5 * c.axial_depth;
  if (off > kOnLinerTolerance || std::abs(axial) > half_depth + kOnLinerTolerance)
    throw InvalidArgument(fmt::format(
        "--target-mm {}: not a point on a liner: it is {:.1f} mm from the engine axis and {:.1f} mm along it, the "
        "liners are at {:.1f} mm (inner) and {:.1f} mm (outer) from the axis, between {:.1f} and {:.1f} mm along it "
        "(within {:.0f} mm)",
        text, units::m_to_mm(r), units::m_to_mm(axial), units::m_to_mm(c.inner_radius()),
        units::m_to_mm(c.outer_radius()), -units::m_to_mm(half_depth), units::m_to_mm(half_depth),
        units::m_to_mm(kOnLinerTolerance)));
}

int reach_command(const ReachCommandOptions& o, std::ostream& out, std::ostream& err) {
  PlanningOptions po = o.planning;
  po.no_statics = true;  // the insertion's shapes only; the reach solves the loaded work site itself
  const auto s = make_planning(po, err);
  const double offset = patch_offset(s->scene, o.patch_offset_mm);
  // A given target is checked before the work site is planned (a malformed one costs nothing).
  planning::ReachTarget target;
  if (!o.target_mm.empty()) {
    target.point_W = io::parse_vector3(o.target_mm, "--target-mm") * 1e-3;
    // The normal of the nearer liner, into the annulus.
    const auto& c = s->scene.combustor;
    const Vector3 w = target.point_W - c.axis_point_W;
    const Vector3 radial = (w - c.axis_direction_W.dot(w) * c.axis_direction_W).normalized();
    const double r = (w - c.axis_direction_W.dot(w) * c.axis_direction_W).norm();
    check_on_liner(c, o.target_mm, r, c.axis_direction_W.dot(w));
    target.normal_W = std::abs(r - c.outer_radius()) < std::abs(r - c.inner_radius()) ? Vector3(-radial) : radial;
  }
  const auto site = planning::work_site(*s->planner);
  planning::PatchOptions patch{units::mm_to_m(o.patch_size_mm), o.patch_points, offset, {}};
  if (o.patch) {
    const auto map = planning::map_patch(*s->planner, s->scene, site, patch);
    if (o.planning.robot.json) {
      write_json(out, io::patch_to_json(map));
    } else {
      out << io::patch_table(map);
    }
    if (!o.out_dir.empty()) {
      write_text_file(std::filesystem::path(o.out_dir) / "reach-patch.svg", io::patch_svg(map));
      write_text_file(std::filesystem::path(o.out_dir) / "reach-patch.csv", io::patch_csv(map));
    }
    return map.reachable > 0 ? kExitDone : kExitAnswerNo;
  }
  if (o.target_mm.empty()) target = planning::patch_targets(s->scene, site, {0.0, 1, offset, {}}).front();
  const auto r = planning::reach(*s->planner, site.feed, site.configuration, target, s->scene.tool);
  if (o.planning.robot.json) {
    write_json(out, io::reach_to_json(r));
  } else {
    out << fmt::format("Target {:.1f}, {:.1f}, {:.1f} mm (normal {:.3f}, {:.3f}, {:.3f}), stand-off {:.0f} mm\n",
                       units::m_to_mm(target.point_W.x()), units::m_to_mm(target.point_W.y()),
                       units::m_to_mm(target.point_W.z()), target.normal_W.x(), target.normal_W.y(), target.normal_W.z(),
                       units::m_to_mm(s->scene.tool.stand_off));
    const bool loaded = r.has_statics && r.statics.is_converged();
    out << fmt::format("{}: nozzle {:.2f} mm from its goal, {:.2f}° off the normal{}",
                       r.is_success() ? "REACHED" : fmt::format("NOT REACHED ({})", planning::to_string(r.status)),
                       units::m_to_mm(r.position_error), units::rad_to_deg(r.angle_error),
                       loaded ? fmt::format(" under load (the statics moves it {:.1f} mm from the even split)",
                                            units::m_to_mm(r.statics_offset))
                              : "");
    if (r.reached && r.held) out << fmt::format("; held, peak tension {:.1f} N ({})", r.peak_tension, r.peak_cable);
    if (r.reached && r.clearance.distance < 1e8)
      out << fmt::format("; clearance {:.2f} mm ({} to the {})", units::m_to_mm(r.clearance.distance),
                         r.clearance.robot_part(), r.clearance.surface);
    out << fmt::format("; {} start(s), {} statics solve(s)\n", r.starts, r.statics_solves);
    io::TextTable t({"section", "θ deg", "φ deg"});
    for (size_t k = 10; k < r.configuration.size(); ++k)
      t.add_row({std::to_string(k + 1), io::fixed(units::rad_to_deg(r.configuration[k].theta), 2),
                 io::fixed(units::rad_to_deg(r.configuration[k].phi), 1)});
    out << t.render();
  }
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
      "reach", "Tool placement with the body fixed at full insertion: the three tip sections put the nozzle at the "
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
  cmd->callback([&action, o] { action = [o](std::ostream& out, std::ostream& err) { return reach_command(*o, out, err); }; });
}

}  // namespace slender::cli
