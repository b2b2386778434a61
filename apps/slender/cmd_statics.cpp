// slender statics inverse | forward | reversal: the static model's solves (model-notes §3), and what
// reversing one cable's friction does to the loaded arm.
#include <algorithm>

#include <fmt/format.h>

#include "cli.hpp"
#include "slender/core/units.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/friction_state.hpp"
#include "slender/io/statics_input.hpp"
#include "slender/io/statics_output.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/statics/reversal.hpp"
#include "slender/statics/solvers.hpp"
#include "slender/statics/stick_slip.hpp"

namespace slender::cli {

namespace {

struct StaticsOptions {
  RobotOptions robot;
  ConfigurationOptions configuration;
  LoadOptions load;
  std::string tensions_n;
  std::string displacements_mm;
  std::string hold;  ///< forward: each cable on displacement or tension; empty: the given values' kind
  std::string plot;  ///< reversal: the bar chart's SVG file
  std::string state;  ///< forward --friction stick: the result whose friction state the hold starts from
  int max_iterations = statics::Options{}.max_iterations;
  bool accept_sticking = false;  ///< statics::Options::accept_sticking
  bool held = false;             ///< reversal: also each cable's turn on the held arm with stick–slip
};

statics::Options solver_options(const StaticsOptions& o, std::ostream& err) {
  statics::Options options;
  options.max_iterations = o.max_iterations;
  options.accept_sticking = o.accept_sticking;
  options.progress = [&err](int iteration, double residual) {
    if (iteration % 10 == 0) err << fmt::format("slender: iteration {}, residual {:.3e} N·m\n", iteration, residual);
  };
  return options;
}

int report(const model::RobotModel& model, const statics::StaticsResult& r,
           const std::vector<statics::FrictionDirection>& directions, bool json, std::ostream& out, std::ostream& err,
           const std::vector<bool>* stick = nullptr) {
  if (json)
    write_json(out, io::statics_to_json(model, r, directions, stick));
  else
    out << io::statics_to_text(model, r, directions, stick);
  if (r.status == statics::Status::Converged) return kExitDone;
  // The answer is no: say so on stderr too, so a script sees it.
  err << "slender: " << (r.is_converged() ? "" : "NOT A RESULT: ") << r.brief_report() << "\n";
  return kExitAnswerNo;
}

int statics_inverse(const StaticsOptions& o, std::ostream& out, std::ostream& err) {
  const auto model = load_model(o.robot);
  const VectorX q = resolve_configuration(model, o.configuration);
  const auto configuration = kinematics::sections_from_joints(model, q);
  const auto directions = resolve_friction(model, o.load);
  const auto r = statics::solve_inverse(model, configuration, resolve_load(model, o.load, err), directions, solver_options(o, err));
  return report(model, r, directions, o.robot.json, out, err);
}

// statics forward with a stick cable: one increment of a hold from a friction state (the given
// result's, or the pulled inverse's at the configuration), the motors where that state has them
// unless --displacements-mm moves them.
int statics_hold(const StaticsOptions& o, const model::RobotModel& model, statics::HoldFriction friction,
                 std::ostream& out, std::ostream& err) {
  if (!o.hold.empty() || !o.tensions_n.empty())
    throw InvalidArgument("statics forward --friction stick: the motors hold displacements; give --displacements-mm "
                          "(or none: the start's), not --hold or --tensions-n");
  const auto load = resolve_load(model, o.load, err);
  statics::StaticsResult start;
  if (!o.state.empty()) {
    auto from = io::hold_start_from_file(model, o.state);
    start = std::move(from.start);
    // A start without a state of its own (an inverse answer) slid as its file says.
    for (int k = 0; k < model.cable_count(); ++k)
      if (friction.stick[k]) friction.directions[k] = from.directions[k];
  } else {
    // The shape reached by pulling every cable, unloaded; the hold then takes the load.
    const VectorX q = resolve_configuration(model, o.configuration);
    start = statics::solve_inverse(model, kinematics::sections_from_joints(model, q), {},
                                   statics::uniform_directions(model, statics::FrictionDirection::Pulling),
                                   solver_options(o, err));
    if (!start.is_converged()) {
      err << "slender: NOT A RESULT: the inverse the hold starts from: " << start.brief_report() << "\n";
      return kExitAnswerNo;
    }
  }
  const VectorX u = o.displacements_mm.empty() ? start.displacements
                                               : io::parse_cable_values(model, o.displacements_mm, 1e-3, "--displacements-mm");
  const auto r = statics::solve_hold(model, u, load, friction, start, solver_options(o, err));
  return report(model, r, friction.directions, o.robot.json, out, err, &friction.stick);
}

int statics_forward(const StaticsOptions& o, std::ostream& out, std::ostream& err) {
  const auto model = load_model(o.robot);
  const auto friction = io::parse_hold_friction(model, o.load.friction);
  const bool any_stick = std::find(friction.stick.begin(), friction.stick.end(), true) != friction.stick.end();
  if (!o.state.empty() && !any_stick)
    throw InvalidArgument(fmt::format("--state {}: a friction state starts a hold with stick cables, and --friction {} "
                                      "has none (give --friction stick, or leave --state out)",
                                      o.state, o.load.friction));
  if (any_stick) return statics_hold(o, model, friction, out, err);
  if (o.hold.empty() && o.tensions_n.empty() == o.displacements_mm.empty())
    throw InvalidArgument("statics forward: give exactly one of --tensions-n or --displacements-mm (or both with --hold)");
  if (o.tensions_n.empty() && o.displacements_mm.empty())
    throw InvalidArgument("statics forward: --hold needs the held values: --displacements-mm and/or --tensions-n");
  const VectorX q_start = resolve_configuration(model, o.configuration);
  const auto directions = resolve_friction(model, o.load);
  const auto load = resolve_load(model, o.load, err);
  statics::StaticsResult r;
  if (!o.hold.empty()) {
    // Each cable on its hold, at the given value of its kind; the default the kind given.
    const auto hold = io::parse_mixed_hold(model, o.hold, o.displacements_mm, o.tensions_n);
    r = statics::solve_forward(model, hold, load, directions, q_start, solver_options(o, err));
  } else if (!o.tensions_n.empty()) {
    const VectorX T = io::parse_cable_values(model, o.tensions_n, 1.0, "--tensions-n");
    r = statics::solve_forward_tension(model, T, load, directions, q_start, solver_options(o, err));
    if (!o.robot.json && r.is_converged())
      out << "Tension control: the equilibrium reached by continuation from the start configuration\n";
  } else {
    const VectorX u = io::parse_cable_values(model, o.displacements_mm, 1e-3, "--displacements-mm");
    r = statics::solve_forward_displacement(model, u, load, directions, q_start, solver_options(o, err));
  }
  return report(model, r, directions, o.robot.json, out, err);
}

int statics_reversal(const StaticsOptions& o, std::ostream& out, std::ostream& err) {
  const auto model = load_model(o.robot);
  const VectorX q = resolve_configuration(model, o.configuration);
  const auto configuration = kinematics::sections_from_joints(model, q);
  const auto directions = resolve_friction(model, o.load);
  statics::Options options;
  options.max_iterations = o.max_iterations;
  options.stability = statics::StabilityCheck::None;
  err << fmt::format("slender: {} inverse solves (the base, each cable reversed, all reversed){}\n",
                     model.cable_count() + 2, o.held ? fmt::format(" and {} hold solves", model.cable_count()) : "");
  const auto report =
      statics::friction_reversals(model, configuration, resolve_load(model, o.load, err), directions, options, o.held);
  if (o.robot.json)
    write_json(out, io::reversal_to_json(model, report, directions));
  else
    out << io::reversal_to_text(model, report, directions);
  if (!report.base.is_converged()) {
    err << "slender: NOT A RESULT: the inverse at the given directions: " << report.base.brief_report() << "\n";
    return kExitAnswerNo;
  }
  if (!o.plot.empty()) {
    write_text_file(o.plot, io::reversal_to_svg(model, report));
    err << "slender: wrote " << o.plot << "\n";
  }
  return kExitDone;
}

void add_common(CLI::App& cmd, StaticsOptions& o) {
  add_robot_options(cmd, o.robot);
  add_load_options(cmd, o.load);
  cmd.add_option("--max-iterations", o.max_iterations, "Newton iteration limit")->check(positive());
  cmd.add_flag("--accept-sticking", o.accept_sticking,
               "Where the sliding equilibrium's branch ends short of mu, answer with the equilibrium the holes "
               "hold short of sliding (its friction_fraction below 1) instead of failing (docs/statics.md)");
}

}  // namespace

void register_statics_command(CLI::App& app, Action& action) {
  auto* statics = app.add_subcommand("statics", "Static model: friction, gravity, payload, interlocks, elastic cables");
  statics->require_subcommand(1);
  auto inv = std::make_shared<StaticsOptions>();
  auto* inverse = statics->add_subcommand(
      "inverse", "Section configuration + load → every input tension, motor displacement and joint angle. Spare "
                 "cables stay at their pretension; exit 1 when no admissible tension set holds the shape or the "
                 "solve does not converge");
  add_common(*inverse, *inv);
  add_configuration_options(*inverse, inv->configuration);
  on_chosen(*inverse, action, inv, statics_inverse);
  auto fwd = std::make_shared<StaticsOptions>();
  auto* forward = statics->add_subcommand(
      "forward", "Tensions or motor displacements + load → joint angles, tool pose (and tensions under displacement "
                 "control). The configuration flags give the start of the continuation (default straight). With "
                 "--friction stick: one increment of a hold, each hole sticking until its friction reaches mu*F_N");
  add_common(*forward, *fwd);
  add_configuration_options(*forward, fwd->configuration);
  forward->add_option("--tensions-n", fwd->tensions_n, "Input tension of every cable [N], in the robot file's order");
  forward->add_option("--displacements-mm", fwd->displacements_mm,
                      "Motor displacement of every cable [mm], + pulling in, in the robot file's order");
  forward->add_option("--hold", fwd->hold,
                      "Each cable on displacement or on tension, e.g. s1+=displacement,s3-=tension (a bare word sets "
                      "the rest); the held values from --displacements-mm and --tensions-n. Default: every cable on "
                      "the kind of value given");
  forward->add_option("--state", fwd->state,
                      "(--friction stick) The JSON result (`statics … --json`) whose friction state the hold starts "
                      "from: a hold's friction_state, or an inverse answer's sliding state. Default: the inverse of the "
                      "configuration, unloaded, every cable pulled");
  on_chosen(*forward, action, fwd, statics_forward);
  auto rev = std::make_shared<StaticsOptions>();
  auto* reversal = statics->add_subcommand(
      "reversal", "How far the loaded arm moves when one cable's friction reverses: the inverse at the configuration "
                  "with the given directions, then once per cable with that cable alone reversed and once with "
                  "every cable reversed (the section sums held); per cable the tool's and the disks' displacement "
                  "and the cable's tension. Exit 1 when the base solve does not converge");
  add_common(*reversal, *rev);
  add_configuration_options(*reversal, rev->configuration);
  reversal->add_option("--plot", rev->plot, "Also write a bar chart of the tool's displacement per cable (SVG)");
  reversal->add_flag("--held", rev->held,
                     "Also turn each cable's motor back past its stick travel on the held arm, every hole sticking or "
                     "slipping (statics forward --friction stick): the tool's motion and the holes that slip back");
  on_chosen(*reversal, action, rev, statics_reversal);
}

}  // namespace slender::cli
