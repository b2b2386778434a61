// slender experiment cc: test iii (paper Sec. IV.B) — the C-c shape, its section frames and its radius.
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

/// --write-synthetic: the model's frames of the perturbed robot, with noise, into a test-iii file.
Report write_cc_synthetic(const CcRequest& r, model::RobotDescription truth, const std::string& robot_path,
                          const calibration::CcTestOptions& o, std::ostream& err) {
  const auto [parameters, scales] = io::parse_parameter_scales(r.synthetic.perturb, "--perturb");
  truth = calibration::scale_robot(truth, parameters, scales);
  const auto p = calibration::predict_cc_test(model::RobotModel::compile(truth), o);
  if (!p.ok) return io::failed_report("cc", "Test iii: C-c shape", p.message);
  std::mt19937_64 rng(r.synthetic.seed);
  auto m = calibration::synthetic_cc_measurement(p, units::mm_to_m(r.synthetic.noise_mm),
                                                 units::deg_to_rad(r.synthetic.noise_deg), rng);
  m.comments = io::synthetic_comments(
      "test-iii", robot_path, parameters, scales,
      fmt::format("Gaussian, sigma {:g} mm on y and z, {:g} deg on the heading of every frame", r.synthetic.noise_mm,
                  r.synthetic.noise_deg),
      r.synthetic.seed,
      synthetic_command(fmt::format("cc --radius-mm {:g}{}", r.radius_mm,
                                    r.payload_g > 0 ? fmt::format(" --payload-g {:g}", r.payload_g) : ""),
                        r.common, r.synthetic, true));
  m.comments.push_back(
      "Columns: pose (0 straight, 1 C-c), frame (0 base disk, i = distal disk of section i), y_mm, z_mm, heading_deg "
      "(direction of the frame's z axis from +y towards +z)");
  write_synthetic(r.synthetic, io::format_cc_csv(m), m.samples.size(), "frames", err);
  return io::synthetic_report("cc", "Test iii: C-c shape", r.synthetic.file, m.samples.size(), m.comments,
                              fmt::format("Wrote SYNTHETIC test-iii data: {} ({} section frames, straight and C-c)\n",
                                          r.synthetic.file, m.samples.size()));
}

}  // namespace

Report run_cc(const CcRequest& r, std::ostream& err) {
  std::string robot_path;
  auto robot = load_description(r.common.robot, &robot_path);
  calibration::CcTestOptions o;
  o.radius = units::mm_to_m(r.radius_mm);
  o.payload_mass = units::g_to_kg(r.payload_g);
  robot.base = rig_base(r.common, robot);
  if (!r.synthetic.file.empty()) return write_cc_synthetic(r, robot, robot_path, o, err);
  std::optional<calibration::CcMeasurement> measured;
  if (!r.measured.empty()) measured = io::load_cc_csv(r.measured);
  const auto model = model::RobotModel::compile(robot);
  const auto p = calibration::predict_cc_test(model, o);
  std::optional<calibration::CcComparison> cmp;
  if (measured && p.ok) cmp = calibration::compare_cc_test(p, *measured);
  return io::cc_report(setting_of(r.common, robot, robot_path), model, r.radius_mm, r.payload_g, p,
                       measured ? &*measured : nullptr, cmp ? &*cmp : nullptr);
}

void register_cc(CLI::App& experiment, Action& action) {
  auto o = std::make_shared<CcRequest>();
  auto* cmd = experiment.add_subcommand(
      "cc",
      "Test iii: the whole robot in the C-c shape (section 1 at +90°, the rest along a C) by the inverse statics: "
      "every section frame, the radius from the intersection of the frames' normals, per-section curvature; "
      "radius and position errors against --measured");
  add_common_options(*cmd, o->common, true);
  cmd->add_option("--measured", o->measured,
                  "Measured section frames (CSV: pose, frame, y_mm, z_mm, heading_deg; docs/experiments.md)");
  cmd->add_option("--radius-mm", o->radius_mm, "Radius of the C [mm]")->check(positive())->capture_default_str();
  cmd->add_option("--payload-g", o->payload_g, "Payload on the tool [g]")->check(non_negative())->capture_default_str();
  add_synthetic_options(*cmd, o->synthetic, true);
  cmd->callback([&action, o] {
    action = experiment_action(o, run_cc);
  });
}

}  // namespace slender::cli::experiment
