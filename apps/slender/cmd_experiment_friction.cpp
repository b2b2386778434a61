// slender experiment friction: test i (paper Sec. IV.A) — μ per cable angle and the quadratic μ(ψ).
#include <optional>

#include <fmt/format.h>

#include "experiment_common.hpp"
#include "slender/calibration/friction_fit.hpp"
#include "slender/io/experiment_report.hpp"
#include "slender/io/friction_csv.hpp"
#include "slender/io/robot_file.hpp"

namespace slender::cli::experiment {

Report run_friction(const FrictionRequest& o, std::ostream& err) {
  const std::string data_path = o.data_path.empty() ? default_data_path("friction-test-i.csv") : o.data_path;
  const io::FrictionCsv data = io::load_friction_csv(data_path);
  const calibration::FrictionFit fit = calibration::fit_friction(data.dataset);
  // The robot, when one is to be written or was named.
  std::optional<model::RobotDescription> robot;
  std::string robot_path;
  if (!o.write_robot.empty() || !o.common.robot.robot_path.empty()) {
    robot_path = o.common.robot.robot_path.empty() ? io::default_robot_path() : o.common.robot.robot_path;
    robot = io::load_robot_description(robot_path);
  }
  // A friction coefficient below zero would have friction push the cable along: no robot file is
  // written with one.
  const std::string non_physical = io::friction_non_physical(fit);
  const bool refused = !o.write_robot.empty() && !non_physical.empty();
  if (robot && !o.write_robot.empty() && !refused) {
    auto fitted = *robot;
    fitted.friction = fit.friction;
    const std::string yaml = io::format_robot_yaml(fitted);
    (void)io::parse_robot(yaml, o.write_robot);  // what is written must load back
    write_text_file(o.write_robot, yaml);
    err << "slender: wrote " << o.write_robot << " (" << robot_path << " with the fitted μ(ψ))\n";
  }
  auto report = io::friction_report(data_path, data, fit, robot_path,
                                    robot ? robot->friction : model::FrictionDescription{}, refused ? "" : o.write_robot,
                                    non_physical, o.common.out_dir);
  if (refused) {
    report.ok = false;
    report.message = fmt::format("not writing {}: {}; a friction coefficient must be ≥ 0", o.write_robot, non_physical);
  }
  return report;
}

void register_friction(CLI::App& experiment, Action& action) {
  auto options = std::make_shared<FrictionRequest>();
  auto* cmd = experiment.add_subcommand(
      "friction",
      "Test i: fit μ per cable angle (F_f = μ·F_N through the origin) and the quadratic μ(ψ) through them; "
      "write plots, optionally a robot file with the fitted μ");
  add_common_options(*cmd, options->common, false);
  cmd->add_option("--data", options->data_path,
                  "Test-i CSV: cable_angle_deg, weight_kg (or weight_n), load_cell_n; "
                  "default: data/friction-test-i.csv in the data directory");
  cmd->add_option("--write-robot", options->write_robot,
                  "Write the robot (--robot, or the default robot) with the fitted μ(ψ) to this YAML file");
  cmd->callback([&action, options] {
    action = [options](std::ostream& out, std::ostream& err) {
      Report report = run_friction(*options, err);
      write_plots(report, prepare_out_dir(options->common.out_dir), err);
      return finish(report, options->common.robot.json, out, err);
    };
  });
}

}  // namespace slender::cli::experiment
