// slender cables: every cable's length change for a configuration (configuration–cable kinematics).
#include "cli.hpp"
#include "slender/io/robot_output.hpp"
#include "slender/kinematics/cable_kinematics.hpp"

namespace slender::cli {

namespace {

struct CablesOptions {
  RobotOptions robot;
  ConfigurationOptions configuration;
};

int cables(const CablesOptions& o, std::ostream& out) {
  const auto model = load_model(o.robot);
  const VectorX q = resolve_configuration(model, o.configuration);
  const VectorX dL = kinematics::cable_length_changes(model, q);
  if (o.robot.json)
    write_json(out, io::cables_to_json(model, q, dL));
  else
    out << io::cables_to_text(model, dL);
  return kExitDone;
}

}  // namespace

void register_cables_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<CablesOptions>();
  auto* cmd = app.add_subcommand("cables", "Configuration–cable kinematics: every cable's length change and the "
                                           "matching motor displacement (geometric, eq. 3–5)");
  add_robot_options(*cmd, options->robot);
  add_configuration_options(*cmd, options->configuration);
  on_chosen(*cmd, action, options, cables);
}

}  // namespace slender::cli
