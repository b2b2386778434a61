// slender experiment stiffness: test iv (paper Sec. IV.C) — tool deflection per payload, straight and C-c,
// with the motors holding displacements and holding tensions.
#include "experiment_common.hpp"

namespace slender::cli::experiment {

void register_stiffness(CLI::App& experiment, Action& action) {
  auto o = std::make_shared<Request<io::StiffnessExperiment>>();
  auto* cmd = experiment.add_subcommand(
      "stiffness",
      "Test iv: tool deflection per payload (0 to 136.2 g) for the straight and the C-c shape, the motors holding "
      "displacements and holding tensions; against --measured (displacement hold)");
  add_common_options(*cmd, o->common, true);
  cmd->add_option("--measured", o->experiment.measured,
                  "Measured deflections (CSV: pose, payload_g, deflection_mm; docs/experiments.md)");
  cmd->add_option("--radius-mm", o->experiment.radius_mm, "Radius of the C of the C-c shape [mm]")
      ->check(positive())
      ->capture_default_str();
  cmd->add_option("--payloads-g", o->experiment.payloads_g, "Payloads on the tool [g], comma-separated")->capture_default_str();
  add_tension_floor_option(*cmd, o->experiment.tension_floor);
  add_synthetic_options(*cmd, o->experiment.synthetic, false);
  cmd->callback([&action, o] {
    action = experiment_action(o, io::run_stiffness_experiment);
  });
}

}  // namespace slender::cli::experiment
