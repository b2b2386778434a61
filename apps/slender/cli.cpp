#include "cli.hpp"

#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/io/statics_input.hpp"
#include "slender/kinematics/configuration.hpp"
#include "version.hpp"

namespace slender::cli {

void add_robot_options(CLI::App& app, RobotOptions& options) {
  app.add_option("--robot", options.robot_path, "Robot file (YAML); default: robots/aeroengine-16dof.yaml");
  app.add_flag("--json", options.json, "Write JSON to stdout instead of a table");
}

model::RobotModel load_model(const RobotOptions& options) {
  return io::load_robot(options.robot_path.empty() ? io::default_robot_path() : options.robot_path);
}

void add_configuration_options(CLI::App& app, ConfigurationOptions& options) {
  auto* sections = app.add_option("--sections-deg", options.sections_deg,
                                  "Section configuration in degrees, in section order: one angle for a 1-DoF "
                                  "section, bend:direction for a 2-DoF section (e.g. 90,-5.6,...,5.6:270)");
  auto* joints = app.add_option("--joints-deg", options.joints_deg, "Every joint angle in degrees, from the base");
  auto* file = app.add_option("--config", options.config_file,
                              "Configuration file (YAML/JSON) with sections_deg or joints_deg");
  auto* shape = app.add_option("--shape", options.shape, "A named configuration: straight or cc (model-notes §5)")
                    ->check(CLI::IsMember({"straight", "cc"}));
  app.add_option("--cc-radius-mm", options.cc_radius_mm, "Radius of the C in the cc shape [mm]")
      ->check(CLI::PositiveNumber);
  sections->excludes(joints)->excludes(file)->excludes(shape);
  joints->excludes(file)->excludes(shape);
  file->excludes(shape);
}

VectorX resolve_configuration(const model::RobotModel& model, const ConfigurationOptions& options) {
  if (!options.sections_deg.empty())
    return kinematics::joints_from_sections(model, io::parse_sections_deg(model, options.sections_deg));
  if (!options.joints_deg.empty()) return io::parse_joints_deg(model, options.joints_deg);
  if (!options.config_file.empty()) return io::load_configuration_file(model, options.config_file);
  if (options.shape == "cc")
    return kinematics::joints_from_sections(model,
                                            kinematics::cc_configuration(model, units::mm_to_m(options.cc_radius_mm)));
  return VectorX::Zero(model.coordinate_count());
}

void add_load_options(CLI::App& app, LoadOptions& options) {
  app.add_option("--payload-g", options.payload_g, "Payload at the tool frame origin [g]")->check(CLI::NonNegativeNumber);
  app.add_option("--tool-force-n", options.tool_force_n, "External force at the tool, world frame: FX,FY,FZ [N]");
  app.add_option("--tool-moment-nm", options.tool_moment_nm, "External moment on the tool, world frame: MX,MY,MZ [N·m]");
  app.add_option("--friction", options.friction,
                 "Friction direction: pull, release or none for every cable, or a list like "
                 "release,s1+=pull (a bare word sets the default; default pull)");
}

statics::Load resolve_load(const LoadOptions& options) {
  statics::Load load;
  load.payload_mass = units::g_to_kg(options.payload_g);
  if (!options.tool_force_n.empty()) load.tool_force_W = io::parse_vector3(options.tool_force_n, "--tool-force-n");
  if (!options.tool_moment_nm.empty()) load.tool_moment_W = io::parse_vector3(options.tool_moment_nm, "--tool-moment-nm");
  return load;
}

std::vector<statics::FrictionDirection> resolve_friction(const model::RobotModel& model, const LoadOptions& options) {
  return io::parse_friction_directions(model, options.friction);
}

void write_json(std::ostream& out, const nlohmann::json& j) { out << j.dump(2) << "\n"; }

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  std::ofstream file(path, std::ios::binary);
  file << text;
  file.close();
  if (!file) throw InvalidArgument(fmt::format("cannot write '{}'", path.string()));
}

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"slender: models, plans and controls extra-slender tendon-driven continuum robots.\n"
               "SI inside; flags and files name their units. Exit codes: 0 done, 1 the answer is no\n"
               "(failed check, no convergence, infeasible, collision), 2 malformed request.",
               "slender"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("slender ") + kVersion + " (" + kGitRevision + ")",
                       "The project's version and the git revision it was built from");
  app.set_help_all_flag("--help-all", "Help for every subcommand");
  Action action;
  register_robot_command(app, action);
  register_check_command(app, action);
  register_fk_command(app, action);
  register_cables_command(app, action);
  register_statics_command(app, action);
  register_stiffness_command(app, action);
  register_experiment_command(app, action);
  register_navigate_command(app, action);
  register_reach_command(app, action);
  register_mission_command(app, action);
  register_control_command(app, action);
  register_fit_command(app, action);
  register_export_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return kExitDone;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return kExitDone;
  } catch (const CLI::ParseError& e) {
    // Help on a subcommand arrives here too, as CallForHelp from that subcommand.
    if (e.get_exit_code() == 0) {
      std::ostringstream help_out, help_err;
      app.exit(e, help_out, help_err);
      out << help_out.str();
      return kExitDone;
    }
    err << "slender: " << e.what() << "\n";
    const auto* chosen = app.get_subcommands().empty() ? nullptr : app.get_subcommands().back();
    err << "Run 'slender " << (chosen ? chosen->get_name() + " " : std::string()) << "--help' for usage.\n";
    return kExitBadRequest;
  }
  if (!action) {
    err << "slender: no command given; run 'slender --help'\n";
    return kExitBadRequest;
  }
  try {
    return action(out, err);
  } catch (const slender::Error& e) {
    err << "slender: error: " << e.what() << "\n";
    return kExitBadRequest;
  } catch (const std::exception& e) {
    err << "slender: error: " << e.what() << "\n";
    return kExitBadRequest;
  }
}

}  // namespace slender::cli
