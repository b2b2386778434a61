// slender control hold | insert: the simulated arm in closed loop (docs/control.md).
#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "control_cycle.hpp"
#include "planning_support.hpp"
#include "slender/control/closed_loop.hpp"
#include "slender/io/control_output.hpp"
#include "slender/io/patch_output.hpp"
#include "slender/io/planning_output.hpp"
#include "slender/kinematics/configuration.hpp"

namespace slender::cli {

namespace {

/// The loop's settings as the user gives them; the defaults are the controller's.
struct LoopOptions {
  std::string measure = "tool";  ///< tool | tip | section-ends
  std::string correct = "all";   ///< all | tip
  int cycles = control::ControllerOptions{}.max_cycles;
  double tolerance_mm = units::m_to_mm(control::ControllerOptions{}.tolerance);
  double gain = control::ControllerOptions{}.gain;
  double posture_gain = control::ControllerOptions{}.posture_gain;
  double tension_floor = control::ControllerOptions{}.tension_floor;
  std::string plant = "flip";  ///< flip | stick: the simulated arm's friction (control::PlantOptions::stick_slip)
  std::string loop = "settled";  ///< settled (ShapeController::track) | cycle (CycleController on the simulated pack)
  CLI::Option* tension_floor_option = nullptr;  ///< whether --tension-floor was given (cycle: off unless it was)
  CycleFlags cycle;
};

void add_loop_options(CLI::App& app, LoopOptions& o, int default_cycles, bool play) {
  o.cycles = default_cycles;
  app.add_option("--loop", o.loop,
                 "settled: every correction waits for the arm to settle (a statics solve per cycle); cycle: the per-cycle "
                 "controller at a fixed period against the simulated motor pack (encoders, load cells, motor dynamics), "
                 "the correction in a slower loop (docs/control.md)")
      ->check(CLI::IsMember({"settled", "cycle"}))
      ->capture_default_str();
  add_cycle_flags(app, o.cycle, play);
  app.add_option("--measure", o.measure,
                 "What the loop measures: tool (a tracked tool: the last disk's centre and a point 50 mm ahead on "
                 "its axis), tip (the last disk's centre) or section-ends (the last disk of every tip section, a "
                 "shape sensor)")
      ->check(CLI::IsMember({"tool", "tip", "section-ends"}))
      ->capture_default_str();
  app.add_option("--correct", o.correct,
                 "Which sections' commands the loop corrects: all, or tip (the 2-DoF sections only; the body's sag "
                 "then has to be made up by the tip)")
      ->check(CLI::IsMember({"all", "tip"}))
      ->capture_default_str();
  app.add_option("--cycles", o.cycles,
                 "settled: plant moves per command, the feedforward move included; cycle: slow-loop updates per plan step "
                 "(insert: a step lasts cycles × --slow-every periods, which sets the feed speed) or in the whole hold")
      ->check(in_range(1, 1000))
      ->capture_default_str();
  app.add_option("--tolerance-mm", o.tolerance_mm,
                 "settled: a command is met when every measured disk is this close [mm]; cycle: the slow loop's dead band "
                 "(no correction while every marker is this close) and the hold's criterion at its end")
      ->check(positive())
      ->capture_default_str();
  app.add_option("--gain", o.gain, "Share of the least-squares correction applied per cycle (settled) or per slow-loop update (cycle) (0…1]")
      ->check(in_range(1e-6, 1.0))
      ->capture_default_str();
  app.add_option("--posture-gain", o.posture_gain,
                 "Share of the correction's part the measurement does not need, taken back per cycle (0…1)")
      ->check(in_range(0.0, 1.0))
      ->capture_default_str();
  o.tension_floor_option = app.add_option("--tension-floor", o.tension_floor,
                 "Keep every corrected section's cables at or above this share of their pretension, on the load cells "
                 "(0: off); cycle: at every slow-loop update, and off unless given (its pulls add up along an insertion "
                 "and raise the tensions: docs/control.md)")
      ->check(in_range(0.0, 10.0))
      ->capture_default_str();
  app.add_option("--plant", o.plant,
                 "The simulated arm's friction: flip (a cable's whole friction reverses after a stick phase when its "
                 "motor turns back) or stick (every hole sticks until its friction reaches mu*F_N, per move: "
                 "statics forward --friction stick; slower)")
      ->check(CLI::IsMember({"flip", "stick"}))
      ->capture_default_str();
}

control::ClosedLoopOptions loop_options(const model::RobotModel& model, const LoopOptions& o) {
  control::ClosedLoopOptions c;
  c.controller.max_cycles = o.cycles;
  c.controller.tolerance = units::mm_to_m(o.tolerance_mm);
  c.controller.gain = o.gain;
  c.controller.posture_gain = o.posture_gain;
  c.controller.tension_floor = o.tension_floor;
  c.plant.stick_slip = o.plant == "stick";
  if (o.loop == "cycle" && o.tension_floor_option && o.tension_floor_option->count() == 0) c.controller.tension_floor = 0.0;
  if (o.correct == "all") c.controller.sections = control::every_section(model);
  c.controller.markers = o.measure == "section-ends" ? control::section_end_markers(model)
                         : o.measure == "tip"        ? control::tip_markers(model)
                                                     : control::tool_markers(model);
  return c;
}

struct HoldOptions {
  RobotOptions robot;
  ConfigurationOptions configuration;
  LoadOptions load;
  LoopOptions loop;
  std::string plot;
  std::string out_dir;  ///< (--loop cycle) the cycle log, its sidecar, the report, the plot
};

int control_hold(const HoldOptions& o, std::ostream& out, std::ostream& err) {
  const auto model = load_model(o.robot);
  ConfigurationOptions configuration = o.configuration;
  if (configuration.sections_deg.empty() && configuration.joints_deg.empty() && configuration.config_file.empty() &&
      configuration.shape.empty())
    configuration.shape = "cc";
  const VectorX q = resolve_configuration(model, configuration);
  if (o.loop.loop == "cycle") {
    LoopOptions loop = o.loop;
    loop.cycle.out_dir = o.out_dir;
    return control_hold_cycle(model, kinematics::sections_from_joints(model, q), resolve_load(model, o.load, err),
                              resolve_friction(model, o.load), loop_options(model, o.loop), o.loop.cycles, loop.cycle,
                              o.robot.json, out, err);
  }
  const auto hold = control::hold_shape(model, kinematics::sections_from_joints(model, q), resolve_load(model, o.load, err),
                                        resolve_friction(model, o.load), loop_options(model, o.loop));
  if (o.robot.json)
    write_json(out, io::hold_to_json(model, hold));
  else
    out << io::hold_to_text(model, hold);
  if (!o.plot.empty() && hold.tracking.cycles > 0) {
    write_text_file(o.plot, io::hold_to_svg(hold));
    if (!o.robot.json) out << "Wrote " << o.plot << "\n";
  }
  if (hold.is_met()) return kExitDone;
  err << "slender: the loop did not hold the shape: " << hold.tracking.message << "\n";
  return kExitAnswerNo;
}

struct InsertOptions {
  PlanningOptions planning;
  LoopOptions loop;
  double from_feed_mm = 0.0;
  bool keep_c_offset = false;
  std::string out_dir;
  double table_every_mm = 50.0;
  bool retract = false;  ///< control retract: the plan played back from its end (per-cycle loop)
  bool place_at_patch = false;  ///< insert --loop cycle: the tool then placed over the patch's centre
  std::optional<double> patch_offset_mm;
};

int control_insert(const InsertOptions& o_in, std::ostream& out, std::ostream& err) {
  InsertOptions o = o_in;
  // Refused before the plan is made (seconds).
  if (o.retract && o.loop.loop != "cycle")
    throw InvalidArgument("--loop settled: control retract runs the per-cycle controller only (--loop cycle)");
  if (o.place_at_patch && o.loop.loop != "cycle")
    throw InvalidArgument("--place-at-patch: the tool is placed by the per-cycle controller only (--loop cycle)");
  // The loop's feedforward is the plan's statics at every step (no --no-statics or
  // --statics-every-mm are offered).
  o.planning.statics_every_mm = o.planning.step_mm;
  // The scene's C offset is the open loop's answer to the tool's sag. Steered to the plan's loaded
  // arm (--target loaded, per cycle) the loop keeps the arm the plan checked, on the scene's C;
  // steered to the plan's even-split shape it would lift the arm onto the offset C instead of the
  // line, so that plan is made on the mid-line.
  const bool loaded_target = (o.loop.loop == "cycle" || o.retract) && o.loop.cycle.target == "loaded";
  o.planning.midline_c = !o.keep_c_offset && !loaded_target;
  o.planning.progress = [&err](int step, int count) {
    if (step % 100 == 0 && step > 0) err << fmt::format("slender: planning, step {} of {}\n", step, count);
  };
  const auto s = make_planning(o.planning, err);
  const auto& model = s->planner->model();
  const planning::InsertionResult plan = s->planner->insert();
  const planning::PlanSummary open_loop = planning::summarize(model, plan);
  auto options = loop_options(model, o.loop);
  if (o.loop.loop == "cycle" || o.retract) {
    LoopOptions loop = o.loop;
    loop.cycle.out_dir = o.out_dir;
    if (o.retract) {
      // The retraction is played on its own plan: the insertion's shapes in reverse, its statics
      // (the feedforward) re-solved with the friction of retraction.
      if (!plan.is_complete()) {
        err << "slender: the insertion plan stopped early, there is no retraction to play: " << plan.message << "\n";
        return kExitAnswerNo;
      }
      const planning::InsertionResult retraction = s->planner->retract(plan);
      if (!retraction.is_complete()) err << "slender: the retraction plan stopped early, the loop plays it to there: " << retraction.message << "\n";
      const int code = control_play_cycle(*s->planner, retraction, control::PlayDirection::Retract, units::mm_to_m(o.from_feed_mm),
                                          options, o.loop.cycles, loop.cycle, o.planning.robot.json, out, err);
      return retraction.is_complete() ? code : kExitAnswerNo;
    }
    if (!plan.is_complete()) err << "slender: the plan stopped early, the loop plays it to there: " << plan.message << "\n";
    std::optional<planning::Placement> placement;
    if (o.place_at_patch) {
      if (!plan.is_complete()) {
        err << "slender: the insertion stopped early: no tool placement over the patch\n";
        return kExitAnswerNo;
      }
      planning::PatchOptions patch;
      patch.offset = patch_offset(s->scene, o.patch_offset_mm);
      placement = planning::place_tool(*s->planner, s->scene, plan, patch);
      if (!placement->is_complete()) {
        err << "slender: " << io::placement_to_text(*placement);
        return kExitAnswerNo;
      }
    }
    const int code = control_play_cycle(*s->planner, plan, control::PlayDirection::Insert, units::mm_to_m(o.from_feed_mm),
                                        options, o.loop.cycles, loop.cycle, o.planning.robot.json, out, err,
                                        placement ? &*placement : nullptr);
    return plan.is_complete() ? code : kExitAnswerNo;
  }
  options.from_feed = units::mm_to_m(o.from_feed_mm);
  options.progress = [&err](int step, int count) {
    if (step % 100 == 0 && step > 0 && step < count) err << fmt::format("slender: closed loop, step {} of {}\n", step, count);
  };
  const control::ClosedLoopResult result = control::run_closed_loop(*s->planner, plan, options);
  const control::ClosedLoopSummary summary = control::summarize(model, result);
  if (o.planning.robot.json) {
    nlohmann::json j = io::closed_loop_to_json(model, plan, open_loop, result, summary);
    write_json(out, j);
  } else {
    if (!plan.is_complete()) out << "The open-loop plan stopped early: " << plan.message << "\n";
    out << io::closed_loop_text(plan, open_loop, result, summary) << "\n" << io::closed_loop_steps_table(result, o.table_every_mm);
  }
  if (!o.out_dir.empty()) {
    for (const auto& [name, text] : io::closed_loop_files(model, plan, open_loop, result, summary))
      write_text_file(std::filesystem::path(o.out_dir) / name, text);
    if (!o.planning.robot.json) out << "Wrote " << o.out_dir << "/\n";
  }
  if (!plan.is_complete()) {
    err << "slender: the plan stopped early, the loop played it to there: " << plan.message << "\n";
    return kExitAnswerNo;
  }
  if (result.is_complete()) return kExitDone;
  err << "slender: closed-loop insertion stopped: " << result.message << "\n";
  return kExitAnswerNo;
}

}  // namespace

void register_control_command(CLI::App& app, Action& action) {
  auto* control = app.add_subcommand(
      "control", "The simulated arm in closed loop: the motors commanded from the statics' feedforward and corrected "
                 "from measured disks (docs/control.md)");
  control->require_subcommand(1);

  auto h = std::make_shared<HoldOptions>();
  h->load.payload_g = units::kg_to_g(paper::kToolMass);
  auto* hold = control->add_subcommand(
      "hold", "Hold a shape under a load in closed loop: the open-loop arm (the inverse statics' displacements), then "
              "control cycles until the measured disks are on the shape; exit 1 when the loop does not get there");
  add_robot_options(*hold, h->robot);
  add_configuration_options(*hold, h->configuration);
  add_load_options(*hold, h->load);
  add_loop_options(*hold, h->loop, 30, false);
  hold->add_option("--plot", h->plot, "Write the error against the control cycle as SVG here (--loop settled)");
  hold->add_option("--out", h->out_dir,
                   "(--loop cycle) Write the cycle log (cycle-log.csv, its sidecar cycle-log.json), the report "
                   "(control-cycle.json) and the tool's error against time (tool-error.svg) here");
  on_chosen(*hold, action, h, control_hold);

  auto i = std::make_shared<InsertOptions>();
  auto* insert = control->add_subcommand(
      "insert", "Plan the insertion (as navigate) and play it on the simulated arm in closed loop, every step's "
                "feedforward corrected from the measured disks; exit 1 on a collision, a rated load exceeded or an arm "
                "that finds no equilibrium (the steps up to there are still written)");
  add_planning_options(*insert, i->planning, PlanningFlags::ClosedLoop);
  add_loop_options(*insert, i->loop, control::ControllerOptions{}.max_cycles, true);
  insert->add_option("--from-feed-mm", i->from_feed_mm,
                     "Start the loop at this feed [mm], the arm at rest in the plan's open-loop equilibrium there (the "
                     "plan is still made from 0)")
      ->check(non_negative());
  insert->add_flag("--keep-c-offset", i->keep_c_offset,
                   "Plan on the scene's C offset (c_path) rather than on the liner mid-line; the loop then holds the "
                   "arm on the offset C");
  insert->add_option("--out", i->out_dir,
                     "Write the closed loop's steps CSV, summary JSON and SVG plots here (--loop settled); the cycle log, "
                     "its sidecar, the report and the plot (--loop cycle)");
  insert->add_flag("--place-at-patch", i->place_at_patch,
                   "(--loop cycle) After the insertion, place the tool over the repair patch's centre (the reach "
                   "solver on the loaded arm, the tip sections moved there in 20 steps with their statics) and hold it "
                   "there for --hold-s");
  insert->add_option("--patch-offset-mm", i->patch_offset_mm,
                     "(--place-at-patch) Arc along the outer liner from above the tool at full insertion to the patch "
                     "centre, + towards the tip [mm]; default the scene's repair_patch.circumferential_offset_mm");
  insert->add_option("--table-every-mm", i->table_every_mm, "Rows of the step table every this many mm")
      ->check(positive());
  on_chosen(*insert, action, i, control_insert);

  auto r = std::make_shared<InsertOptions>();
  r->retract = true;
  r->loop.loop = "cycle";
  auto* retract = control->add_subcommand(
      "retract", "Plan the insertion (as navigate) and play it backward from full insertion (or --to-feed-mm) to the port "
                 "with the per-cycle controller on the simulated motor pack, then hold; exit 1 when the tool leaves the "
                 "plan by more than --tool-limit-mm past the port, a cable goes over its rated load or slack, or the arm "
                 "finds no equilibrium");
  add_planning_options(*retract, r->planning, PlanningFlags::ClosedLoop);
  add_loop_options(*retract, r->loop, control::ControllerOptions{}.max_cycles, true);
  retract->add_option("--from-feed-mm", r->from_feed_mm, "Play back to this feed [mm] (the plan is still made from 0)")
      ->check(non_negative());
  retract->add_flag("--keep-c-offset", r->keep_c_offset, "Plan on the scene's C offset (c_path) rather than on the liner mid-line");
  retract->add_option("--out", r->out_dir, "Write the cycle log, its sidecar, the report and the plot here");
  on_chosen(*retract, action, r, control_insert);

  register_control_replay(*control, action);
}

}  // namespace slender::cli
