// slender experiment section: test ii (paper Sec. IV.B) — one body section bent 0°→90° by one cable.
#include <algorithm>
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

/// --write-synthetic: the model's disk centres of the perturbed robot, with noise, into a test-ii file.
Report write_section_synthetic(const SectionRequest& r, const model::RobotDescription& robot,
                               const std::string& robot_path, const calibration::SectionTestOptions& o,
                               const model::PoseDescription& base, std::ostream& err) {
  const auto [parameters, scales] = io::parse_parameter_scales(r.synthetic.perturb, "--perturb");
  const auto truth = calibration::scale_robot(robot, parameters, scales);
  const auto model = model::RobotModel::compile(calibration::section_test_robot(truth, o, base));
  const auto p = calibration::predict_section_test(model, o);
  if (!p.ok) return io::failed_report("section", "Test ii: one body section", p.message);
  std::mt19937_64 rng(r.synthetic.seed);
  auto m = calibration::synthetic_section_measurement(p, units::mm_to_m(r.synthetic.noise_mm), rng);
  m.comments = io::synthetic_comments(
      "test-ii", robot_path, parameters, scales,
      fmt::format("Gaussian, sigma {:g} mm on y and z of every disk", r.synthetic.noise_mm), r.synthetic.seed,
      synthetic_command(fmt::format("section --steps {} --payload-g {:g}", o.steps, r.payload_g), r.common, r.synthetic,
                        false));
  m.comments.push_back(fmt::format("Columns: step (0..{}, bend = 90 deg * step / {}), payload_g, bend_deg, disk (1..{}; 0 = base "
                                   "disk), y_mm, z_mm",
                                   o.steps, o.steps, p.disk_count - 1));
  write_synthetic(r.synthetic, io::format_section_csv(m), m.samples.size(), "disk centres", err);
  std::string payloads;
  for (double kg : o.payload_masses) payloads += (payloads.empty() ? "" : " and ") + io::grams_text(kg);
  return io::synthetic_report("section", "Test ii: one body section", r.synthetic.file, m.samples.size(), m.comments,
                              fmt::format("Wrote SYNTHETIC test-ii data: {} ({} disk centres, {} steps, payloads {} g)\n",
                                          r.synthetic.file, m.samples.size(), o.steps, payloads));
}

}  // namespace

Report run_section(const SectionRequest& r, std::ostream& err) {
  std::string robot_path;
  const auto robot = load_description(r.common.robot, &robot_path);
  calibration::SectionTestOptions o;
  o.payload_masses = {0.0};
  if (units::g_to_kg(r.payload_g) > 1e-7) o.payload_masses.push_back(units::g_to_kg(r.payload_g));
  std::optional<calibration::SectionMeasurement> measured;
  if (!r.measured.empty()) {
    measured = io::load_section_csv(r.measured);
    if (!r.steps_given) o.steps = std::max(1, calibration::measured_steps(*measured));
  }
  if (r.steps_given) o.steps = r.steps;
  const auto base = rig_base(r.common, robot);
  if (!r.synthetic.file.empty()) return write_section_synthetic(r, robot, robot_path, o, base, err);
  const auto model = model::RobotModel::compile(calibration::section_test_robot(robot, o, base));
  const auto p = calibration::predict_section_test(model, o);
  std::optional<calibration::SectionComparison> cmp;
  if (measured && p.ok) cmp = calibration::compare_section_test(p, *measured);
  return io::section_report(setting_of(r.common, robot, robot_path), model, o, p, measured ? &*measured : nullptr,
                            cmp ? &*cmp : nullptr);
}

void register_section(CLI::App& experiment, Action& action) {
  auto o = std::make_shared<SectionRequest>();
  auto* cmd = experiment.add_subcommand(
      "section",
      "Test ii: one body section (8 joints, 9 disks, 54 mm, one cable) bent 0°→90° by the inverse statics, with and "
      "without a payload on its end disk: disk centres, cable tension and displacement per step; errors against "
      "--measured");
  add_common_options(*cmd, o->common, true);
  cmd->add_option("--measured", o->measured,
                  "Measured disk centres (CSV: step, payload_g, disk, y_mm, z_mm [, bend_deg]; docs/experiments.md)");
  cmd->add_option("--steps", o->steps, "Equal steps from 0° to 90° (default 9, or the measured file's)")
      ->check(in_range(1, 1000));
  cmd->add_option("--payload-g", o->payload_g, "The payload of the second run, on the end disk [g]")
      ->check(non_negative())
      ->capture_default_str();
  add_synthetic_options(*cmd, o->synthetic, false);
  cmd->callback([&action, o, cmd] {
    o->steps_given = cmd->count("--steps") > 0;
    action = experiment_action(o, run_section);
  });
}

}  // namespace slender::cli::experiment
