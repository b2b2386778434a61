// slender experiment stiffness: test iv (paper Sec. IV.C) — tool deflection per payload, straight and C-c,
// with the motors holding displacements and holding tensions.
#include <optional>
#include <random>

#include <fmt/format.h>

#include "experiment_common.hpp"
#include "slender/calibration/experiments.hpp"
#include "slender/calibration/parameter_fit.hpp"
#include "slender/core/units.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/experiment_csv.hpp"
#include "slender/io/experiment_report.hpp"

namespace slender::cli::experiment {

namespace {

/// --write-synthetic: the model's deflections of the perturbed robot (displacement hold), with
/// noise, into a test-iv file.
Report write_stiffness_synthetic(const StiffnessRequest& r, const model::RobotDescription& robot,
                                 const std::string& robot_path, calibration::StiffnessTestOptions o, std::ostream& err) {
  const auto [parameters, scales] = io::parse_parameter_scales(r.synthetic.perturb, "--perturb");
  o.holds = {statics::Hold::Displacement};
  const auto p = calibration::predict_stiffness_test(
      model::RobotModel::compile(calibration::scale_robot(robot, parameters, scales)), o);
  if (!p.ok) return io::failed_report("stiffness", "Test iv: stiffness", p.message);
  std::mt19937_64 rng(r.synthetic.seed);
  auto m = calibration::synthetic_stiffness_measurement(p, units::mm_to_m(r.synthetic.noise_mm), rng);
  m.comments = io::synthetic_comments(
      "test-iv", robot_path, parameters, scales,
      fmt::format("Gaussian, sigma {:g} mm on every deflection (then |.|)", r.synthetic.noise_mm),
      r.synthetic.seed,
      synthetic_command(fmt::format("stiffness --radius-mm {:g} --payloads-g {}", r.radius_mm, r.payloads_g), r.common,
                        r.synthetic, false));
  m.comments.push_back(
      "Columns: pose (0 straight, 1 C-c), payload_g (on the tool), deflection_mm (|tool displacement| from the "
      "unloaded pose, motors holding their displacements)");
  write_synthetic(r.synthetic, io::format_stiffness_csv(m), m.samples.size(), "deflections", err);
  return io::synthetic_report("stiffness", "Test iv: stiffness", r.synthetic.file, m.samples.size(), m.comments,
                              fmt::format("Wrote SYNTHETIC test-iv data: {} ({} deflections)\n", r.synthetic.file,
                                          m.samples.size()));
}

}  // namespace

Report run_stiffness(const StiffnessRequest& r, std::ostream& err) {
  std::string robot_path;
  auto robot = load_description(r.common.robot, &robot_path);
  calibration::StiffnessTestOptions o;
  o.cc_radius = units::mm_to_m(r.radius_mm);
  o.payload_masses = parse_payloads_g(r.payloads_g);
  robot.base = rig_base(r.common, robot);
  if (!r.synthetic.file.empty()) return write_stiffness_synthetic(r, robot, robot_path, o, err);
  std::optional<calibration::StiffnessMeasurement> measured;
  if (!r.measured.empty()) measured = io::load_stiffness_csv(r.measured);
  const auto model = model::RobotModel::compile(robot);
  const auto p = calibration::predict_stiffness_test(model, o);
  std::optional<calibration::StiffnessComparison> cmp;
  if (measured && p.ok) cmp = calibration::compare_stiffness_test(p, *measured);
  return io::stiffness_report(setting_of(r.common, robot, robot_path), r.radius_mm, o, p,
                              measured ? &*measured : nullptr, cmp ? &*cmp : nullptr);
}

void register_stiffness(CLI::App& experiment, Action& action) {
  auto o = std::make_shared<StiffnessRequest>();
  auto* cmd = experiment.add_subcommand(
      "stiffness",
      "Test iv: tool deflection per payload (0 to 136.2 g) for the straight and the C-c shape, the motors holding "
      "displacements and holding tensions; against --measured (displacement hold)");
  add_common_options(*cmd, o->common, true);
  cmd->add_option("--measured", o->measured,
                  "Measured deflections (CSV: pose, payload_g, deflection_mm; docs/experiments.md)");
  cmd->add_option("--radius-mm", o->radius_mm, "Radius of the C of the C-c shape [mm]")
      ->check(positive())
      ->capture_default_str();
  cmd->add_option("--payloads-g", o->payloads_g, "Payloads on the tool [g], comma-separated")->capture_default_str();
  add_synthetic_options(*cmd, o->synthetic, false);
  cmd->callback([&action, o] {
    action = experiment_action(o, run_stiffness);
  });
}

}  // namespace slender::cli::experiment
