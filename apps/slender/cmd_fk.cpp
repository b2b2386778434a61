// slender fk: every disk frame and the tool pose of a configuration.
#include "cli.hpp"
#include "slender/io/robot_output.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"

namespace slender::cli {

namespace {

struct FkOptions {
  RobotOptions robot;
  ConfigurationOptions configuration;
  bool tool_only = false;
};

int fk(const FkOptions& o, std::ostream& out) {
  const auto model = load_model(o.robot);
  const VectorX q = resolve_configuration(model, o.configuration);
  const auto kin = kinematics::forward(model, q);
  if (o.robot.json)
    write_json(out, io::fk_to_json(model, q, kin, o.tool_only));
  else
    out << io::fk_to_text(model, kin, o.tool_only);
  return kExitDone;
}

}  // namespace

void register_fk_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<FkOptions>();
  auto* cmd = app.add_subcommand("fk", "Forward kinematics: every disk frame and the tool pose in the world frame W "
                                       "(even split of each section's bend over its joints unless --joints-deg)");
  add_robot_options(*cmd, options->robot);
  add_configuration_options(*cmd, options->configuration);
  cmd->add_flag("--tool-only", options->tool_only, "Print only the tool pose");
  on_chosen(*cmd, action, options, fk);
}

}  // namespace slender::cli
