// slender fit: least-squares identification of robot parameters (scales on cable EA, friction, backbone
// modulus, disk mass) from the measurement files of tests ii–iv.
#include <fmt/format.h>

#include "experiment_common.hpp"
#include "slender/core/units.hpp"

namespace slender::cli {

namespace {

int run_fit(const experiment::Request<io::FitExperiment>& o, std::ostream& out, std::ostream& err) {
  io::FitExperiment fit = o.experiment;
  fit.progress = [&err](int iteration, double rms) {
    err << fmt::format("slender: fit step {}: RMS residual {:.4f} mm\n", iteration, units::m_to_mm(rms));
  };
  const auto report = io::run_fit_experiment(o.common.rig(), fit);
  experiment::say_written(report, err);
  return experiment::finish(report, o.common.robot.json, out, err);
}

}  // namespace

void register_fit_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<experiment::Request<io::FitExperiment>>();
  auto* cmd = app.add_subcommand(
      "fit",
      "Fit robot parameters (scales on cable EA, friction μ, backbone E, disk mass) to measurement files of tests "
      "ii–iv by Levenberg–Marquardt; report values, standard errors, residuals; optionally write the robot");
  add_robot_options(*cmd, o->common.robot);
  cmd->add_option("--measured", o->experiment.measured,
                  "Measurement files of tests ii, iii, iv (CSV, told apart by their columns), comma-separated")
      ->delimiter(',')
      ->required();
  cmd->add_option("--params", o->experiment.params, "Parameters to fit: cable_EA, mu, E_backbone, disk_mass, land (the pivot land's width; comma-separated)")
      ->capture_default_str();
  cmd->add_option("--write-robot", o->experiment.write_robot, "Write the robot with the fitted identifiable parameters (YAML)");
  cmd->add_option("--radius-mm", o->experiment.radius_mm, "C radius of the C-c shape of tests iii and iv [mm]")
      ->check(positive())
      ->capture_default_str();
  cmd->add_option("--max-iterations", o->experiment.max_iterations, "Levenberg–Marquardt step limit")
      ->check(in_range(1, 1000))
      ->capture_default_str();
  add_rig_option(*cmd, o->common.rig_name);
  on_chosen(*cmd, action, o, run_fit);
}

}  // namespace slender::cli
