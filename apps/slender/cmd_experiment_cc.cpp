// slender experiment cc: test iii (paper Sec. IV.B) — the C-c shape, its section frames and its radius.
#include "experiment_common.hpp"

namespace slender::cli::experiment {

void register_cc(CLI::App& experiment, Action& action) {
  auto o = std::make_shared<Request<io::CcExperiment>>();
  auto* cmd = experiment.add_subcommand(
      "cc",
      "Test iii: the whole robot in the C-c shape (section 1 at +90°, the rest along a C) by the inverse statics: "
      "every section frame, the radius from the intersection of the frames' normals, per-section curvature; "
      "radius and position errors against --measured");
  add_common_options(*cmd, o->common, true);
  cmd->add_option("--measured", o->experiment.measured,
                  "Measured section frames (CSV: pose, frame, y_mm, z_mm, heading_deg; docs/experiments.md)");
  cmd->add_option("--radius-mm", o->experiment.radius_mm, "Radius of the C [mm]")->check(positive())->capture_default_str();
  cmd->add_option("--payload-g", o->experiment.payload_g, "Payload on the tool [g]")->check(non_negative())->capture_default_str();
  add_synthetic_options(*cmd, o->experiment.synthetic, true);
  cmd->callback([&action, o] {
    action = experiment_action(o, io::run_cc_experiment);
  });
}

}  // namespace slender::cli::experiment
