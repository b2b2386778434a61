// slender stiffness: tool deflection per payload with the motors holding displacements or tensions.
#include <fmt/format.h>

#include "cli.hpp"
#include "slender/core/units.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/experiment_run.hpp"
#include "slender/io/stiffness_output.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/model/mounting.hpp"
#include "slender/statics/stiffness.hpp"

namespace slender::cli {

namespace {

struct StiffnessOptions {
  RobotOptions robot;
  std::string shape = "straight";
  double cc_radius_mm = units::m_to_mm(paper::kCcRadius);
  std::string payloads_g = io::stiffness_test_payloads_text();
  std::string hold = "displacement";
  std::string friction = "pull";
  std::string rig = "vertical";
  double tension_floor = statics::kDefaultTensionFloor;
};

int stiffness(const StiffnessOptions& o, std::ostream& out, std::ostream& err) {
  const auto file_model = load_model(o.robot);
  const model::Rig rig = io::parse_rig(o.rig, "--rig");
  const auto model = model::remount(file_model, model::rig_base(rig, file_model.description().base));
  const auto configuration = o.shape == "cc" ? kinematics::cc_configuration(model, units::mm_to_m(o.cc_radius_mm))
                                             : kinematics::straight_configuration(model);
  const auto payloads = io::parse_payloads_g(o.payloads_g);
  LoadOptions lo;
  lo.friction = o.friction;
  const auto directions = resolve_friction(model, lo);
  const io::StiffnessSweepSetting setting{o.shape, o.friction,
                                          o.hold == "tension" ? statics::Hold::Tension : statics::Hold::Displacement,
                                          rig, o.tension_floor};
  err << fmt::format("slender: {} shape, motors holding {}, {} payloads\n", o.shape, statics::to_string(setting.hold),
                     payloads.size());
  const auto sweep =
      statics::stiffness_sweep(model, configuration, payloads, setting.hold, directions, {}, o.tension_floor);
  if (o.robot.json) write_json(out, io::stiffness_sweep_to_json(model, setting, sweep));
  else out << io::stiffness_sweep_text(setting, sweep);
  if (!sweep.is_complete()) {
    err << "slender: " << sweep.message << "\n";
    return kExitAnswerNo;
  }
  return kExitDone;
}

}  // namespace

void register_stiffness_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<StiffnessOptions>();
  auto* cmd = app.add_subcommand("stiffness",
                                 "Tool deflection per payload (paper test iv in model form): the shape is set unloaded "
                                 "by the inverse statics, then held by the motors' displacements or tensions");
  add_robot_options(*cmd, o->robot);
  cmd->add_option("--shape", o->shape, "straight or cc")->check(CLI::IsMember({"straight", "cc"}));
  cmd->add_option("--cc-radius-mm", o->cc_radius_mm, "Radius of the C in the cc shape [mm]")->check(positive());
  cmd->add_option("--payloads-g", o->payloads_g, "Payloads at the tool [g], comma-separated");
  cmd->add_option("--hold", o->hold, "What the motors hold: displacement or tension")
      ->check(CLI::IsMember({"displacement", "tension"}));
  cmd->add_option("--friction", o->friction, "Friction direction while the shape was set (see statics)");
  add_rig_option(*cmd, o->rig);
  add_tension_floor_option(*cmd, o->tension_floor);
  on_chosen(*cmd, action, o, stiffness);
}

}  // namespace slender::cli
