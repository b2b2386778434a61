// slender experiment friction: test i (paper Sec. IV.A) — μ per cable angle and the quadratic μ(ψ).
#include "experiment_common.hpp"

namespace slender::cli::experiment {

void register_friction(CLI::App& experiment, Action& action) {
  auto options = std::make_shared<Request<io::FrictionExperiment>>();
  auto* cmd = experiment.add_subcommand(
      "friction",
      "Test i: fit μ per cable angle (F_f = μ·F_N through the origin) and the quadratic μ(ψ) through them; "
      "write plots, optionally a robot file with the fitted μ");
  add_common_options(*cmd, options->common, false);
  cmd->add_option("--data", options->experiment.data_path,
                  "Test-i CSV: cable_angle_deg, weight_kg (or weight_n), load_cell_n; "
                  "default: data/friction-test-i-synthetic.csv in the data directory");
  cmd->add_option("--write-robot", options->experiment.write_robot,
                  "Write the robot (--robot, or the default robot) with the fitted μ(ψ) to this YAML file");
  cmd->callback([&action, options] {
    action = experiment_action(options, io::run_friction_experiment);
  });
}

}  // namespace slender::cli::experiment
