// slender cables: every cable's length change for a configuration (configuration–cable kinematics).
#include <fmt/format.h>

#include "cli.hpp"
#include "slender/core/units.hpp"
#include "slender/io/json_output.hpp"
#include "slender/io/text_table.hpp"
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
  if (o.robot.json) {
    nlohmann::json j;
    j["schema"] = "slender.cables/1";
    j["robot"] = model.description().name;
    j["configuration"] = io::configuration_to_json(model, q);
    for (int k = 0; k < model.cable_count(); ++k) {
      const auto& c = model.cables()[k];
      j["cables"].push_back({{"name", c.name}, {"section", c.section + 1}, {"length_change_m", dL[k]},
                             {"displacement_m", -dL[k]}});
    }
    write_json(out, j);
    return kExitDone;
  }
  io::TextTable t({"cable", "section", "ΔL [mm]", "displacement [mm]"});
  for (int k = 0; k < model.cable_count(); ++k) {
    const auto& c = model.cables()[k];
    t.add_row({c.name, std::to_string(c.section + 1), io::fixed(units::m_to_mm(dL[k]), 4),
               io::fixed(units::m_to_mm(-dL[k]), 4)});
  }
  out << "Cable length changes (geometric, summed over every gap each cable crosses);\n"
         "displacement = −ΔL, positive when the motor pulls cable in (no elastic stretch)\n"
      << t.render();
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
