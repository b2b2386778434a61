// slender export urdf | frames: the robot and its frames in the field's interchange formats
// (docs/interop.md).
#include <random>

#include <fmt/format.h>

#include "cli.hpp"
#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/frame_export.hpp"
#include "slender/io/urdf.hpp"
#include "slender/kinematics/hinge_chain.hpp"

namespace slender::cli {

namespace {

struct UrdfOptions {
  RobotOptions robot;
  std::string out_path;
  bool report = false;
  int samples = 1000;
  unsigned seed = 1;
  double unlimited_deg = 5.0;
};

struct FramesOptions {
  RobotOptions robot;
  ConfigurationOptions configuration;
  std::string statics_path;
  std::string plan_path;
  bool loaded = false;
  int step = -1;
  bool with_tool = false;
  std::string out_path;
};

int export_urdf(const UrdfOptions& o, std::ostream& out, std::ostream& err) {
  const auto model = load_model(o.robot);
  const std::string urdf = io::robot_to_urdf(model);
  if (!o.out_path.empty()) {
    write_text_file(o.out_path, urdf);
    err << "slender: wrote " << o.out_path << "\n";
  }
  if (!o.report) {
    if (o.out_path.empty()) out << urdf;
    return kExitDone;
  }
  // How far the URDF's hinge chain puts the tool from the model's arc chain.
  std::mt19937_64 rng(o.seed);
  const auto d = kinematics::hinge_arc_difference(model, o.samples, rng, units::deg_to_rad(o.unlimited_deg));
  if (o.robot.json)
    write_json(out, io::hinge_arc_report_json(model, d, o.seed, units::deg_to_rad(o.unlimited_deg), o.out_path));
  else
    out << io::hinge_arc_report_text(model, d, o.seed, o.unlimited_deg);
  return kExitDone;
}

int export_frames(const FramesOptions& o, std::ostream& out, std::ostream& err) {
  const auto model = load_model(o.robot);
  const io::FramesExport e =
      !o.plan_path.empty() ? io::plan_frames_export(model, o.plan_path, o.loaded, o.with_tool, o.step)
      : io::configuration_frames_export(model,
                                        o.statics_path.empty() ? resolve_configuration(model, o.configuration)
                                                               : io::joint_angles_from_result_file(model, o.statics_path),
                                        o.with_tool);
  if (o.robot.json) {
    write_json(out, e.json);
  } else if (o.out_path.empty()) {
    out << e.csv;
  } else {
    io::write_csv_with_sidecar(o.out_path, e.csv, e.metadata);
    err << fmt::format("slender: wrote {} ({})\n", o.out_path, e.summary);
  }
  return kExitDone;
}

}  // namespace

void register_export_command(CLI::App& app, Action& action) {
  auto* group = app.add_subcommand("export", "The robot and its frames in the field's interchange formats");
  group->require_subcommand(1);

  auto urdf = std::make_shared<UrdfOptions>();
  auto* u = group->add_subcommand(
      "urdf", "The robot as a URDF: every joint a revolute about its pivot line at the middle of its segment, "
              "limits from the interlocks, disk masses and inertias, the tool frame (docs/interop.md). "
              "Written to stdout, or to --out");
  add_robot_options(*u, urdf->robot);
  u->add_option("--out", urdf->out_path, "Write the URDF to this file");
  u->add_flag("--report", urdf->report,
              "Report how far the URDF's hinge chain puts the tool from the model's arc chain over random "
              "admissible shapes (table, or JSON with --json); the URDF goes only to --out");
  u->add_option("--samples", urdf->samples, "Random shapes for --report (1 to 1000000)")->check(in_range(1, 1000000));
  u->add_option("--seed", urdf->seed, "Seed of the random shapes for --report");
  u->add_option("--unlimited-deg", urdf->unlimited_deg,
                "For --report: each coordinate without interlocks (a continuous-backbone piece) within ± this "
                "[deg] (0 < value <= 90; default 5)")
      ->check(in_range(1e-6, 90.0));
  u->callback([&action, urdf] {
    if (urdf->robot.json && !urdf->report)
      throw CLI::ValidationError("--json", "applies to --report only (the URDF itself is XML)");
    action = [urdf](std::ostream& out, std::ostream& err) { return export_urdf(*urdf, out, err); };
  });

  auto frames = std::make_shared<FramesOptions>();
  auto* f = group->add_subcommand(
      "frames", "The backbone's disk frames of a configuration, a statics result or every step of a plan, as n×16 "
                "CSV: one row per frame, the 4×4 matrix in W flattened column by column (CRVisToolkit's layout), "
                "metres");
  add_robot_options(*f, frames->robot);
  add_configuration_options(*f, frames->configuration);
  auto* statics = f->add_option("--statics", frames->statics_path,
                                "A statics result (`slender statics … --json` written to a file): its joint angles");
  auto* plan = f->add_option("--plan", frames->plan_path,
                             "A plan (`slender navigate --out DIR` writes DIR/insertion.json): every step's frames at "
                             "its feed, after a `step` column (or --step N alone)");
  for (const char* name : {"--sections-deg", "--joints-deg", "--config", "--shape"}) {
    statics->excludes(name);
    plan->excludes(name);
  }
  plan->excludes(statics);
  f->add_flag("--loaded", frames->loaded, "With --plan: the statics' loaded shape of each step that has one, not the planned even split")
      ->needs(plan);
  f->add_option("--step", frames->step, "With --plan: only this step, as a plain n×16 block")->check(non_negative())->needs(plan);
  f->add_flag("--with-tool", frames->with_tool, "Add the tool frame as the last row");
  f->add_option("--out", frames->out_path, "Write the CSV to this file instead of stdout");
  on_chosen(*f, action, frames, export_frames);
}

}  // namespace slender::cli
