// slender experiment: the paper's validation tests (Sec. IV), one sub-subcommand each.
//   friction   test i: μ per cable angle and the quadratic μ(ψ) (cmd_experiment_friction.cpp)
//   section    test ii: one body section bent 0°→90° (cmd_experiment_section.cpp)
//   cc         test iii: the C-c shape and its radius (cmd_experiment_cc.cpp)
//   stiffness  test iv: tool deflection per payload (cmd_experiment_stiffness.cpp)
//   all        the four, filed into a directory with an index page (cmd_experiment_all.cpp)
// Each experiment: load → call the library → table or --json to stdout, plots to --out,
// messages about written files to stderr. This file holds what they share.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "experiment_common.hpp"

namespace slender::cli {

namespace experiment {

void add_common_options(CLI::App& cmd, CommonOptions& options, bool base_option) {
  add_robot_options(cmd, options.robot);
  cmd.add_option("--out", options.out_dir, "Directory for the experiment's plots (created if missing)")
      ->capture_default_str();
  if (base_option) add_rig_option(cmd, options.rig_name);
}

void say_written(const Report& report, std::ostream& err) {
  for (const auto& file : report.written) err << "slender: wrote " << file << "\n";
}

void write_plots(Report& report, const fs::path& dir, std::ostream& err) {
  const auto paths = io::write_plots(report, dir);
  if (!paths.empty()) err << "slender: wrote " << fmt::format("{}", fmt::join(paths, ", ")) << "\n";
}

int finish(const Report& report, bool json, std::ostream& out, std::ostream& err) {
  if (json) write_json(out, report.json);
  else out << report.text;
  if (!report.is_complete()) {
    err << "slender: " << report.message << "\n";
    return kExitAnswerNo;
  }
  return kExitDone;
}

void add_synthetic_options(CLI::App& cmd, io::SyntheticOptions& options, bool heading_noise) {
  auto* file = cmd.add_option("--write-synthetic", options.file,
                              "Instead of running the experiment, write a SYNTHETIC measurement file made by the model "
                              "(with --perturb and --noise-mm) to this CSV file");
  cmd.add_option("--noise-mm", options.noise_mm, "Synthetic data: Gaussian noise σ on every position/deflection [mm]")
      ->check(non_negative())
      ->needs(file)
      ->capture_default_str();
  if (heading_noise)
    cmd.add_option("--noise-deg", options.noise_deg, "Synthetic data: Gaussian noise σ on every heading [°]")
        ->check(non_negative())
        ->needs(file)
        ->capture_default_str();
  cmd.add_option("--seed", options.seed, "Synthetic data: seed of the noise generator")->needs(file)->capture_default_str();
  cmd.add_option("--perturb", options.perturb,
                 "Synthetic data: the 'true' robot, as scales on fit parameters, e.g. cable_EA=0.8,mu=1.3 "
                 "(names as for `slender fit --params`)")
      ->needs(file);
}

}  // namespace experiment

void register_experiment_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("experiment", "Reproduce the paper's validation tests (Sec. IV)");
  cmd->require_subcommand(1);
  experiment::register_friction(*cmd, action);
  experiment::register_section(*cmd, action);
  experiment::register_cc(*cmd, action);
  experiment::register_stiffness(*cmd, action);
  experiment::register_all(*cmd, action);
}

}  // namespace slender::cli
