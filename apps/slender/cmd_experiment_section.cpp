// slender experiment section: test ii (paper Sec. IV.B) — one body section bent 0°→90° by one cable.
#include "experiment_common.hpp"

namespace slender::cli::experiment {

void register_section(CLI::App& experiment, Action& action) {
  auto o = std::make_shared<Request<io::SectionExperiment>>();
  auto* cmd = experiment.add_subcommand(
      "section",
      "Test ii: one body section (8 joints, 9 disks, 54 mm, one cable) bent 0°→90° by the inverse statics, with and "
      "without a payload on its end disk: disk centres, cable tension and displacement per step; errors against "
      "--measured");
  add_common_options(*cmd, o->common, true);
  cmd->add_option("--measured", o->experiment.measured,
                  "Measured disk centres (CSV: step, payload_g, disk, y_mm, z_mm [, bend_deg]; docs/experiments.md)");
  cmd->add_option("--steps", o->experiment.steps, "Equal steps from 0° to 90° (default 9, or the measured file's)")
      ->check(in_range(1, 1000));
  cmd->add_option("--payload-g", o->experiment.payload_g, "The payload of the second run, on the end disk [g]")
      ->check(non_negative())
      ->capture_default_str();
  add_synthetic_options(*cmd, o->experiment.synthetic, false);
  cmd->callback([&action, o, cmd] {
    o->experiment.steps_given = cmd->count("--steps") > 0;
    action = experiment_action(o, io::run_section_experiment);
  });
}

}  // namespace slender::cli::experiment
