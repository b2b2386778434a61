#include "cli.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/io/statics_input.hpp"
#include "slender/io/text_table.hpp"
#include "slender/kinematics/configuration.hpp"
#include "version.hpp"

namespace slender::cli {

namespace {

// The value of a numeric flag, or the message that refuses it.
std::string check_number(const std::string& input, double lo, bool lo_open, double hi, const std::string& range) {
  char* end = nullptr;
  const double v = std::strtod(input.c_str(), &end);
  if (input.empty() || end != input.c_str() + input.size()) return fmt::format("'{}' is not a number", input);
  if (!std::isfinite(v)) return fmt::format("{} is not a finite number (must be {})", input, range);
  if (v < lo || (lo_open && v == lo) || v > hi) return fmt::format("{} is out of range (must be {})", input, range);
  return {};
}

CLI::Validator range_validator(double lo, bool lo_open, double hi) {
  const double kNone = std::numeric_limits<double>::max();
  const std::string range = hi >= kNone ? fmt::format("{} {}", lo_open ? ">" : "≥", io::readable_number(lo))
                                        : fmt::format("{} to {}", io::readable_number(lo), io::readable_number(hi));
  // --help gets ">=": CLI11 aligns its columns by bytes, and "≥" is three of them in one column.
  std::string help_range = range;
  if (const auto at = help_range.find("≥"); at != std::string::npos) help_range.replace(at, std::string("≥").size(), ">=");
  return CLI::Validator([=](std::string& input) { return check_number(input, lo, lo_open, hi, range); }, help_range);
}

// Every floating-point flag of every command refuses nan and ±inf, whatever range it has, and
// every flag that takes a value refuses an empty one (`--sections-deg ''` is no configuration,
// not the straight one; `--robot ''` is no robot file, not the default one).
void check_every_value(CLI::App& app) {
  const double kAll = std::numeric_limits<double>::max();
  for (CLI::Option* opt : app.get_options()) {
    if (opt->get_type_size() == 0) continue;  // a flag without a value
    opt->check(CLI::Validator([](std::string& input) { return input.empty() ? std::string("an empty value") : std::string(); },
                              ""));
    if (opt->get_type_name().rfind("FLOAT", 0) == 0)
      opt->check(CLI::Validator([=](std::string& input) { return check_number(input, -kAll, false, kAll, "finite"); }, ""));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) check_every_value(*sub);
}

// The unit a flag's name ends in (--step-mm: mm), or empty.
std::string unit_of_flag(const std::string& flag) {
  static const std::vector<std::pair<std::string, std::string>> kSuffixes{
      {"-mm-s", "mm/s"}, {"-mm", "mm"}, {"-deg", "°"}, {"-nm", "N·m"}, {"-n", "N"}, {"-g", "g"},
      {"-kg", "kg"},     {"-hz", "Hz"}, {"-s", "s"}};
  for (const auto& [suffix, unit] : kSuffixes)
    if (flag.size() > suffix.size() && flag.compare(flag.size() - suffix.size(), suffix.size(), suffix) == 0) return unit;
  return {};
}

// The chosen command path: the app, then each parsed subcommand in turn.
std::vector<const CLI::App*> command_chain(const CLI::App& app) {
  std::vector<const CLI::App*> chain{&app};
  while (!chain.back()->get_subcommands().empty()) chain.push_back(chain.back()->get_subcommands().front());
  return chain;
}

std::string command_path(const std::vector<const CLI::App*>& chain) {
  std::string path = "slender";
  for (size_t i = 1; i < chain.size(); ++i) path += " " + chain[i]->get_name();
  return path;
}

// For a command that takes subcommands and got none: which word was given instead (if any),
// and the subcommands it takes. Empty when the error is about something else.
std::string subcommand_message(const std::vector<const CLI::App*>& chain) {
  const CLI::App& last = *chain.back();
  const auto subs = last.get_subcommands([](const CLI::App*) { return true; });
  if (subs.empty() || !last.get_subcommands().empty()) return {};
  std::string names;
  for (const CLI::App* sub : subs) names += (names.empty() ? "" : ", ") + sub->get_name();
  std::string flags;
  for (const std::string& word : last.remaining()) {
    if (!word.empty() && word[0] != '-')
      return fmt::format("'{}' is not a subcommand of '{}'; it takes one of: {}", word, command_path(chain), names);
    flags += (flags.empty() ? "" : " ") + word;
  }
  return fmt::format("'{}' needs a subcommand: one of {}{}", command_path(chain), names,
                     flags.empty() ? "" : fmt::format(" (and it takes no '{}')", flags));
}

}  // namespace

CLI::Validator positive() { return range_validator(0.0, true, std::numeric_limits<double>::max()); }
CLI::Validator non_negative() { return range_validator(0.0, false, std::numeric_limits<double>::max()); }
CLI::Validator at_least(double lo) { return range_validator(lo, false, std::numeric_limits<double>::max()); }
CLI::Validator in_range(double lo, double hi) { return range_validator(lo, false, hi); }

void add_robot_options(CLI::App& app, RobotOptions& options) {
  app.add_option("--robot", options.robot_path, "Robot file (YAML); default: robots/aeroengine-16dof.yaml");
  app.add_flag("--json", options.json, "Write JSON to stdout instead of a table");
}

void add_tension_floor_option(CLI::App& app, double& tension_floor) {
  app.add_option("--tension-floor", tension_floor,
                 "Motors holding displacement keep each cable at or above this share of its pretension (a cable "
                 "that would drop below is held there on tension, by its load cell); 0: cables may go slack")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
}

void add_rig_option(CLI::App& app, std::string& rig) {
  app.add_option("--rig", rig,
                 "How the test rig holds the robot: vertical (base axis horizontal along world +Y, bending plane "
                 "vertical, bending upwards), horizontal (the same axis, bending plane horizontal, gravity across it) "
                 "or file (the robot file's base pose)")
      ->check(CLI::IsMember({"vertical", "horizontal", "file"}))
      ->capture_default_str();
  // Refused rather than kept as an alias: one way to say it, and a script that says --file-base learns
  // the new name instead of silently depending on an old one.
  app.add_flag_callback(
         "--file-base",
         [] { throw CLI::ValidationError("--file-base", "replaced by --rig file (the robot file's base pose)"); },
         "Replaced by --rig file")
      ->group("");
}

model::RobotModel load_model(const RobotOptions& options) {
  return io::load_robot(options.robot_path.empty() ? io::default_robot_path() : options.robot_path);
}

void add_configuration_options(CLI::App& app, ConfigurationOptions& options) {
  auto* sections = app.add_option("--sections-deg", options.sections_deg,
                                  "Section configuration in degrees, in section order: one angle for a 1-DoF "
                                  "section, bend:direction for a 2-DoF section (e.g. 90,-5.6,...,5.6:270)");
  auto* joints = app.add_option("--joints-deg", options.joints_deg,
                                "Every joint coordinate in degrees, from the base: one per bevelled or twin-pivot "
                                "joint, three (bend_x, bend_y, twist) per continuous one");
  auto* file = app.add_option("--config", options.config_file,
                              "Configuration file (YAML/JSON) with sections_deg or joints_deg");
  auto* shape = app.add_option("--shape", options.shape, "A named configuration: straight or cc (model-notes §5)")
                    ->check(CLI::IsMember({"straight", "cc"}));
  app.add_option("--cc-radius-mm", options.cc_radius_mm, "Radius of the C in the cc shape [mm]")
      ->check(positive());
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
  app.add_option("--payload-g", options.payload_g, "Payload at the tool frame origin [g]")->check(non_negative());
  app.add_option("--tool-force-n", options.tool_force_n, "External force at the tool, world frame: FX,FY,FZ [N]");
  app.add_option("--tool-moment-nm", options.tool_moment_nm, "External moment on the tool, world frame: MX,MY,MZ [N·m]");
  app.add_option("--friction", options.friction,
                 "Friction direction: pull, release or none for every cable, or a list like "
                 "release,s1+=pull (a bare word sets the default; default pull). `statics forward` also takes "
                 "stick: each hole sticks until its friction reaches mu*F_N (a hold; with --state)");
}

void warn_if_weightless(const model::RobotModel& model, double payload_mass, const std::string& what,
                        const std::string& remedy, std::ostream& err) {
  if (payload_mass > 0 && model.gravity_W().norm() == 0.0)
    err << fmt::format("slender: warning: {} has no effect: the robot file's gravity_m_s2 is zero, so the payload "
                       "weighs nothing{}\n",
                       what, remedy.empty() ? "" : "; " + remedy);
}

statics::Load resolve_load(const model::RobotModel& model, const LoadOptions& options, std::ostream& err) {
  statics::Load load;
  load.payload_mass = units::g_to_kg(options.payload_g);
  warn_if_weightless(model, load.payload_mass, fmt::format("--payload-g {:g}", options.payload_g),
                     "give its load as --tool-force-n", err);
  if (!options.tool_force_n.empty()) load.tool_force_W = io::parse_vector3(options.tool_force_n, "--tool-force-n");
  if (!options.tool_moment_nm.empty()) load.tool_moment_W = io::parse_vector3(options.tool_moment_nm, "--tool-moment-nm");
  return load;
}

std::vector<statics::FrictionDirection> resolve_friction(const model::RobotModel& model, const LoadOptions& options) {
  return io::parse_friction_directions(model, options.friction);
}

void write_json(std::ostream& out, const nlohmann::json& j) { out << j.dump(2) << "\n"; }

void add_progress_options(CLI::App& app, io::ProgressOptions& options) {
  auto* on = app.add_flag("--progress", options.progress,
                          "Progress on stderr (steps done of the total, time taken, estimate of the rest) also when "
                          "stderr is not a terminal; on a terminal it is shown anyway");
  auto* quiet = app.add_flag("--quiet", options.quiet, "No progress on stderr");
  on->excludes(quiet);
}

namespace {

/// What a parse error says: about the subcommand chain when that is what went wrong, the
/// unexpected arguments in the order they were typed, a range with its flag's unit.
std::string parse_error_message(CLI::App& app, const CLI::ParseError& e, const std::vector<const CLI::App*>& chain,
                                int argc, const char* const* argv) {
  const std::string about_subcommand = subcommand_message(chain);
  std::string message = about_subcommand.empty() ? e.what() : about_subcommand;
  // CLI11 lists the unexpected arguments last first; in the order they were typed instead.
  if (dynamic_cast<const CLI::ExtrasError*>(&e) && about_subcommand.empty()) {
    std::vector<std::string> extras = app.remaining(true);
    std::vector<std::string> in_order;
    for (int i = 1; i < argc; ++i) {
      const auto it = std::find(extras.begin(), extras.end(), argv[i]);
      if (it == extras.end()) continue;
      in_order.push_back(*it);
      extras.erase(it);
    }
    in_order.insert(in_order.end(), extras.begin(), extras.end());
    if (!in_order.empty()) {
      message = in_order.size() == 1 ? "an argument was not expected:" : "these arguments were not expected:";
      for (const auto& a : in_order) message += " " + a;
    }
  }
  // A flag's value out of range: its unit, from the flag's name.
  if (dynamic_cast<const CLI::ValidationError*>(&e) && message.rfind("--", 0) == 0) {
    const std::string unit = unit_of_flag(message.substr(0, message.find(':')));
    if (!unit.empty()) message += " [" + unit + "]";
  }
  return message;
}

}  // namespace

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
  // In the order `slender --help` lists them.
  for (auto* add : {register_robot_command, register_check_command, register_fk_command, register_cables_command,
                    register_statics_command, register_stiffness_command, register_experiment_command,
                    register_navigate_command, register_reach_command, register_mission_command,
                    register_control_command, register_fit_command, register_export_command, register_view_command, register_doctor_command})
    add(app, action);
  check_every_value(app);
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
    const auto chain = command_chain(app);
    const std::string message = parse_error_message(app, e, chain, argc, argv);
    err << "slender: " << message << "\n";
    err << "Run '" << command_path(chain) << " --help' for usage.\n";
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
