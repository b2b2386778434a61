// slender fit: least-squares identification of robot parameters (scales on cable EA, friction, backbone
// modulus, disk mass) from the measurement files of tests ii–iv.
#include <fmt/format.h>

#include "cli.hpp"
#include "experiment_common.hpp"
#include "slender/calibration/parameter_fit.hpp"
#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/experiment_csv.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/io/experiment_report.hpp"

namespace slender::cli {

namespace {

struct FitRequest {
  experiment::CommonOptions common;
  std::vector<std::string> measured;
  std::string params = "cable_EA,mu,E_backbone";
  std::string write_robot;
  double radius_mm = units::m_to_mm(calibration::CcTestOptions{}.radius);
  int max_iterations = calibration::ParameterFitOptions{}.max_iterations;
};

int run_fit(const FitRequest& o, std::ostream& out, std::ostream& err) {
  std::string robot_path;
  const auto robot = experiment::load_description(o.common.robot, &robot_path);
  const auto parameters = calibration::parse_fit_parameters(o.params);
  if (o.measured.empty()) throw InvalidArgument("--measured: give at least one measurement file");
  calibration::FitMeasurements data;
  data.base = experiment::rig_base(o.common, robot);
  data.cc_options.radius = units::mm_to_m(o.radius_mm);
  data.stiffness_options.cc_radius = units::mm_to_m(o.radius_mm);
  std::vector<io::FitFile> files;
  for (const auto& path : o.measured) {
    auto any = io::load_measurement_csv(path);
    auto& file = files.emplace_back(io::FitFile{path, any.kind, 0, {}});
    const auto take = [&file](auto& measurement, auto& into) {
      file.samples = measurement.samples.size();
      file.comments = measurement.comments;
      into.push_back(std::move(measurement));
    };
    switch (any.kind) {
      case io::MeasurementKind::Section: take(any.section, data.section); break;
      case io::MeasurementKind::Cc: take(any.cc, data.cc); break;
      case io::MeasurementKind::Stiffness: take(any.stiffness, data.stiffness); break;
    }
  }
  calibration::ParameterFitOptions options;
  options.max_iterations = o.max_iterations;
  options.progress = [&err](int iteration, double rms) {
    err << fmt::format("slender: fit step {}: RMS residual {:.4f} mm\n", iteration, units::m_to_mm(rms));
  };
  const auto fit = calibration::fit_parameters(robot, parameters, data, options);
  auto report = io::fit_report(robot_path, robot, o.common.file_base, files, fit);
  if (fit.ok && !o.write_robot.empty()) {
    const std::string yaml = io::format_robot_yaml(fit.fitted);
    (void)io::parse_robot(yaml, o.write_robot);  // what is written must load back
    write_text_file(o.write_robot, yaml);
    err << "slender: wrote " << o.write_robot << " (" << robot_path << " with the identifiable fitted parameters)\n";
    report.text += "Robot with the fitted (identifiable) parameters: " + o.write_robot + "\n";
    report.json["robot_written"] = o.write_robot;
  }
  return experiment::finish(report, o.common.robot.json, out, err);
}

}  // namespace

void register_fit_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<FitRequest>();
  auto* cmd = app.add_subcommand(
      "fit",
      "Fit robot parameters (scales on cable EA, friction μ, backbone E, disk mass) to measurement files of tests "
      "ii–iv by Levenberg–Marquardt; report values, standard errors, residuals; optionally write the robot");
  add_robot_options(*cmd, o->common.robot);
  cmd->add_option("--measured", o->measured,
                  "Measurement files of tests ii, iii, iv (CSV, told apart by their columns), comma-separated")
      ->delimiter(',')
      ->required();
  cmd->add_option("--params", o->params, "Parameters to fit: cable_EA, mu, E_backbone, disk_mass (comma-separated)")
      ->capture_default_str();
  cmd->add_option("--write-robot", o->write_robot, "Write the robot with the fitted identifiable parameters (YAML)");
  cmd->add_option("--radius-mm", o->radius_mm, "C radius of the C-c shape of tests iii and iv [mm]")
      ->check(positive())
      ->capture_default_str();
  cmd->add_option("--max-iterations", o->max_iterations, "Levenberg–Marquardt step limit")
      ->check(in_range(1, 1000))
      ->capture_default_str();
  cmd->add_flag("--file-base", o->common.file_base, "Keep the robot file's base pose instead of the test rig's");
  on_chosen(*cmd, action, o, run_fit);
}

}  // namespace slender::cli
