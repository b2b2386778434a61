// slender robot show: the resolved robot in SI.
#include "cli.hpp"
#include "slender/io/json_output.hpp"
#include "slender/io/robot_output.hpp"

namespace slender::cli {

namespace {

struct RobotShowOptions {
  RobotOptions robot;
};

int robot_show(const RobotShowOptions& o, std::ostream& out) {
  const auto model = load_model(o.robot);
  if (o.robot.json) {
    write_json(out, io::robot_to_json(model));
    return kExitDone;
  }
  out << io::robot_to_text(model);
  return kExitDone;
}

}  // namespace

void register_robot_command(CLI::App& app, Action& action) {
  auto* robot = app.add_subcommand("robot", "Inspect a robot description");
  robot->require_subcommand(1);
  auto options = std::make_shared<RobotShowOptions>();
  auto* show = robot->add_subcommand(
      "show", "Print the resolved robot in SI: every joint (section, axis, Δℓ, stiffness E·I/Δℓ, limits, face slopes, "
              "disk mass), every cable (section, anchor, holes, EA, loads), friction, base and tool");
  add_robot_options(*show, options->robot);
  on_chosen(*show, action, options, robot_show);
}

}  // namespace slender::cli
