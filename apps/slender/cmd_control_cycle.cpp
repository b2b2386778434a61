// slender control hold|insert --loop cycle, control retract, control replay: the per-cycle
// controller against the simulated motor pack (docs/control.md, "The cycle").
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "control_cycle.hpp"
#include "slender/control/cycle_controller.hpp"
#include "slender/io/cycle_log.hpp"
#include "slender/io/motor_limits_file.hpp"
#include "slender/io/patch_output.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/sim/faults.hpp"
#include "slender/sim/lockstep.hpp"
#include "slender/sim/simulated_pack.hpp"
#include "slender/statics/solvers.hpp"

namespace slender::cli {

void add_cycle_flags(CLI::App& app, CycleFlags& f, bool play) {
  app.add_option("--period-us", f.period_us, "The fast loop's period [µs] (--loop cycle); at least 50")
      ->check(at_least(control::kMinimumPeriod * 1e6))
      ->capture_default_str();
  app.add_option("--slow-every", f.slow_every,
                 "Fast cycles per slow-loop update, the shape correction from the markers (--loop cycle)")
      ->check(in_range(1, 100000))
      ->capture_default_str();
  app.add_option("--max-speed-mm-s", f.max_speed_mm_s, "The largest cable speed the controller commands [mm/s] (--loop cycle)")
      ->check(positive())
      ->capture_default_str();
  app.add_option("--seed", f.seed, "The simulated load cells' and tracker's noise seed (--loop cycle)")->capture_default_str();
  app.add_option("--marker-noise-mm", f.marker_noise_mm,
                 "The simulated tracker's noise, standard deviation per coordinate [mm] (--loop cycle)")
      ->check(non_negative())
      ->capture_default_str();
  app.add_option("--spares", f.spares,
                 "(--loop cycle) How each section's spare cable (the one the plan holds at its pretension) is commanded: "
                 "tension (on its load cell) or position (on its encoder, as the driving cables)")
      ->check(CLI::IsMember({"tension", "position"}))
      ->capture_default_str();
  app.add_option("--correction", f.correction,
                 "(--loop cycle) How the slow loop makes its correction into motor displacements: statics (the inverse "
                 "statics of the corrected and the reference shape under the payload, every cable kept at its "
                 "pretension or above) or kinematic (the even split's cable-length change, paper eq. 3-5, with the "
                 "tension floor's pulls)")
      ->check(CLI::IsMember({"statics", "kinematic"}))
      ->capture_default_str();
  app.add_option("--load-cell-floor", f.load_cell_floor,
                 "(--loop cycle) A cable whose load cell reads below this share of its pretension is pulled in on it, "
                 "whatever its position loop asks (0: off)")
      ->check(CLI::Range(0.0, 0.99))
      ->capture_default_str();
  app.add_option("--backoff-growth", f.backoff_growth,
                 "(--loop cycle) A slow-loop correction after which the marker error grew by more than this share is "
                 "taken back by half and the next ones shortened (0: off)")
      ->check(non_negative())
      ->capture_default_str();
  app.add_option("--log-every", f.log_every,
                 "With --out: a row of the cycle log every this many cycles (1: every cycle, what control replay needs)")
      ->check(in_range(1, 1000000))
      ->capture_default_str();
  app.add_flag("--safety", f.safety,
               "(--loop cycle) Run the safety supervisor between the controller and the motors: the watchdog, the "
               "envelope (speeds, accelerations, tensions) and the safe hold on a trip (docs/safety.md); implied by "
               "--motor-limits, --fault and --estop-at-s");
  app.add_option("--motor-limits", f.motor_limits,
                 "(--loop cycle) The motor-limits file (YAML, units in every key); by default the rated loads from the "
                 "robot file, the floor at 20 % of each pretension, 30 mm/s and 2 m/s² per motor");
  app.add_option("--fault", f.faults,
                 "(--loop cycle) A fault the simulated pack suffers, KIND@TIME_S[:key=value,...]: KIND one of "
                 "encoder-dropout, load-cell-spike, load-cell-bias, stuck-motor, cable-slack, cable-break, marker-lost, "
                 "stale-readings; keys cable=NAME|NUMBER, cycles=N, size_n=N (spike, bias), slack_mm=MM (slack, break); "
                 "repeatable")
      ->take_all();
  app.add_option("--estop-at-s", f.estop_at_s, "(--loop cycle) Press the e-stop at this simulated time [s]")
      ->check(non_negative());
  app.add_option("--stale-cycles", f.stale_cycles,
                 "(--loop cycle, supervised) A motor reading that has not advanced for more than this many cycles trips the "
                 "watchdog")
      ->check(in_range(1, 1000000))
      ->capture_default_str();
  app.add_option("--hold-after-trip-s", f.hold_after_trip_s,
                 "(--loop cycle, supervised) How long the safe hold runs after a trip before the run stops [s]")
      ->check(non_negative())
      ->capture_default_str();
  if (play) {
    app.add_option("--tool-limit-mm", f.tool_limit_mm,
                   "(--loop cycle) The run is met when the tool stays this close to the plan's at every solve of the arm "
                   "once past the port [mm]")
        ->check(positive())
        ->capture_default_str();
    app.add_option("--target", f.target,
                   "(--loop cycle) What the markers are steered to and the tool is judged against: loaded (the plan's "
                   "loaded arm, the statics' joint split under its payload, as the plan checked it for clearance; the "
                   "plan is made on the scene's C) or even (the even split of the plan's numbers, the segment-scaled "
                   "shape; the plan is made on the liner's mid-line unless --keep-c-offset)")
        ->check(CLI::IsMember({"loaded", "even"}))
        ->capture_default_str();
    app.add_option("--hold-s", f.hold_s, "(--loop cycle) Hold the plan's last step this long at the end [s]")
        ->check(non_negative())
        ->capture_default_str();
  }
}

control::CycleControllerOptions cycle_options(const control::ClosedLoopOptions& loop, const CycleFlags& f,
                                              double payload_mass) {
  control::CycleControllerOptions o;
  o.correction_map = f.correction == "kinematic" ? control::CorrectionMap::Kinematic : control::CorrectionMap::Statics;
  o.payload_mass = payload_mass;
  o.load_cell_floor = f.load_cell_floor;
  o.backoff_growth = f.backoff_growth;
  o.period = f.period_us * 1e-6;
  o.slow_every = f.slow_every;
  o.ramp_cycles = std::min(o.ramp_cycles, f.slow_every);
  o.slow_latency_cycles = std::min(o.slow_latency_cycles, f.slow_every);
  o.max_speed = units::mm_to_m(f.max_speed_mm_s);
  // On tension: a spare at most 2 % above its pretension in the reference.
  o.spare_margin = f.spares == "tension" ? 1.02 : 0.0;
  // Keep k_p·T below 1 at short and long periods alike: k_p at most a fifth of the rate.
  o.position_gain = std::min(o.position_gain, 0.2 / o.period);
  o.tension_time_constant = std::max(o.tension_time_constant, 5.0 * o.period);
  o.shape = loop.controller;
  return o;
}

namespace {

/// The run, its log and its files.
struct CycleRun {
  std::string command;
  control::CycleControllerOptions options;
  sim::LockstepResult result;
};

CycleRun run_cycle(const std::string& command, const model::RobotModel& model, statics::StaticsResult start,
                   std::vector<statics::FrictionDirection> directions, const statics::Load& start_load,
                   const control::ReferenceSource& source, const control::ClosedLoopOptions& loop, const CycleFlags& f,
                   std::ostream& err) {
  CycleRun run;
  run.command = command;
  run.options = cycle_options(loop, f, start_load.payload_mass);
  control::CycleController controller(model, run.options);
  sim::PackOptions pack_options;
  pack_options.plant = loop.plant;
  pack_options.seed = f.seed;
  pack_options.marker_noise = units::mm_to_m(f.marker_noise_mm);
  sim::SimulatedPack pack(model, std::move(start), std::move(directions), controller.shape().markers(), start_load,
                          pack_options);
  std::vector<sim::Fault> faults;
  for (const std::string& text : f.faults) faults.push_back(sim::parse_fault(text, model, "--fault"));
  pack.set_faults(faults);
  std::optional<control::SafetySupervisor> safety;
  if (f.supervised()) {
    control::MotorLimits limits =
        f.motor_limits.empty() ? control::MotorLimits::from_model(model) : io::load_motor_limits(f.motor_limits, model);
    control::SafetyOptions safety_options;
    safety_options.period = run.options.period;
    safety_options.stale_cycles = f.stale_cycles;
    safety.emplace(model, std::move(limits), safety_options);
  }
  std::optional<io::CycleLogWriter> log;
  if (!f.out_dir.empty()) {
    std::filesystem::create_directories(f.out_dir);
    log.emplace(model, static_cast<int>(controller.shape().markers().size()),
                std::filesystem::path(f.out_dir) / "cycle-log.csv", f.log_every);
  }
  sim::LockstepOptions o;
  o.progress_every = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::llround(5.0 / run.options.period)));
  o.progress = [&](std::int64_t c, std::int64_t n) {
    if (c > 0 && c < n)
      err << fmt::format("slender: {} in loop, cycle {} of {} ({:.0f} s simulated)\n", command, c, n,
                         static_cast<double>(c) * run.options.period);
  };
  if (log) o.on_cycle = [&log](const sim::CycleRecord& r) { log->write(r); };
  if (safety) {
    o.safety = &*safety;
    o.estop_time = f.estop_at_s;
    o.hold_after_trip = f.hold_after_trip_s;
  }
  run.result = sim::run_lockstep(controller, pack, source, o);
  if (log) {
    nlohmann::json sidecar;
    sidecar["schema"] = "slender.cycle-log/1";
    sidecar["command"] = command;
    sidecar["cables"] = model.cable_count();
    sidecar["markers"] = controller.shape().markers().size();
    sidecar["log_every"] = f.log_every;
    sidecar["controller"] = io::cycle_options_to_json(run.options);
    sidecar["slow_steps"] = log->slow_steps();
    write_text_file(std::filesystem::path(f.out_dir) / "cycle-log.json", sidecar.dump(1) + "\n");
  }
  return run;
}

/// `target`: what a played plan's markers were steered to (null for a hold: its shape);
/// `placement`: the tool's moves over the patch after the plan, when played.
void write_outputs(const model::RobotModel& model, const CycleRun& run, double limit, bool json, const CycleFlags& f,
                   std::ostream& out, const char* target = nullptr, const planning::Placement* placement = nullptr) {
  nlohmann::json j = io::lockstep_to_json(model, run.command, run.options, run.result, limit);
  if (target) j["target"] = target;
  if (placement) j["placement"] = io::placement_to_json(*placement);
  if (json)
    write_json(out, j);
  else
    out << (target ? fmt::format("Markers steered to the plan's {} arm\n", std::string(target) == "loaded" ? "loaded" : "even-split")
                   : std::string())
        << (placement ? io::placement_to_text(*placement) : std::string())
        << io::lockstep_to_text(run.command, run.options, run.result, limit);
  if (f.out_dir.empty()) return;
  const std::filesystem::path dir(f.out_dir);
  write_text_file(dir / "control-cycle.json", j.dump(1) + "\n");
  write_text_file(dir / "tool-error.svg",
                  io::lockstep_to_svg(fmt::format("control {} in loop: the tool against the reference", run.command),
                                      run.result, limit));
  if (!json) out << "Wrote " << f.out_dir << "/ (cycle-log.csv, cycle-log.json, control-cycle.json, tool-error.svg)\n";
}

}  // namespace

int control_hold_cycle(const model::RobotModel& model, const kinematics::SectionConfiguration& configuration,
                       const statics::Load& load, const std::vector<statics::FrictionDirection>& directions,
                       const control::ClosedLoopOptions& loop, int slow_updates, const CycleFlags& f, bool json,
                       std::ostream& out, std::ostream& err) {
  const statics::StaticsResult open_loop = statics::solve_inverse(model, configuration, load, directions, loop.plant.statics);
  if (!open_loop.is_converged()) {
    err << "slender: the open loop's inverse statics: " << open_loop.message << "\n";
    return kExitAnswerNo;
  }
  const control::HoldReference source(model, kinematics::configuration_numbers(model, configuration),
                                      open_loop.displacements, open_loop.tensions, load,
                                      static_cast<std::int64_t>(slow_updates) * f.slow_every);
  const CycleRun run = run_cycle("hold", model, open_loop, directions, load, source, loop, f, err);
  // A hold is judged at its end, on the controller's own view (the markers), as the settled loop's.
  const double tolerance = loop.controller.tolerance;
  write_outputs(model, run, tolerance, json, f, out);
  const sim::LockstepResult& r = run.result;
  if (r.is_complete() && r.final_tool_error <= tolerance && r.over_rated_solves == 0) return kExitDone;
  err << fmt::format("slender: the loop did not hold the shape: {}\n",
                     r.is_complete() ? fmt::format("the tool is {:.2f} mm off at the end", units::m_to_mm(r.final_tool_error))
                                     : r.message);
  return kExitAnswerNo;
}

int control_play_cycle(const planning::InsertionPlanner& planner, const planning::InsertionResult& plan,
                       control::PlayDirection direction, double from_feed, const control::ClosedLoopOptions& loop,
                       int slow_updates, const CycleFlags& f, bool json, std::ostream& out, std::ostream& err,
                       const planning::Placement* placement) {
  const model::RobotModel& model = planner.model();
  const control::CycleControllerOptions options = cycle_options(loop, f, planner.step_load(0.0).payload_mass);
  const control::ShapeController shape(model, options.shape);
  const control::PlanReference source(planner, plan, direction, static_cast<std::int64_t>(slow_updates) * f.slow_every,
                                      static_cast<std::int64_t>(std::llround(f.hold_s / options.period)), from_feed,
                                      shape, control::parse_target_shape(f.target),
                                      placement);
  const planning::InsertionStep& first = source.first_step();
  const statics::StaticsResult start = control::at_rest(planner, first, loop.plant.statics);
  if (!start.is_converged()) {
    err << fmt::format("slender: the arm finds no equilibrium at the plan's displacements at feed {:.1f} mm: {}\n",
                       units::m_to_mm(first.feed), start.message);
    return kExitAnswerNo;
  }
  const std::string command = direction == control::PlayDirection::Insert ? "insert" : "retract";
  const CycleRun run = run_cycle(command, model, start, first.directions, planner.step_load(first.feed), source, loop, f, err);
  const double limit = units::mm_to_m(f.tool_limit_mm);
  write_outputs(model, run, limit, json, f, out, f.target.c_str(), placement);
  if (run.result.meets(limit)) return kExitDone;
  err << "slender: the " << command << " in loop "
      << (run.result.is_complete() ? fmt::format("did not keep to the plan: the tool {:.2f} mm off at worst (limit {:.1f} mm), "
                                                 "{} solves over a rated load, {} with a taut cable slack",
                                                 units::m_to_mm(run.result.worst_tool_error), f.tool_limit_mm,
                                                 run.result.over_rated_solves, run.result.slack_solves)
                                   : "stopped: " + run.result.message)
      << "\n";
  return kExitAnswerNo;
}

namespace {

struct ReplayOptions {
  RobotOptions robot;
  std::string log;
};

int control_replay(const ReplayOptions& o, std::ostream& out, std::ostream& err) {
  const model::RobotModel model = load_model(o.robot);
  const std::filesystem::path csv(o.log);
  std::filesystem::path sidecar_path = csv;
  sidecar_path.replace_extension(".json");
  std::ifstream sidecar_file(sidecar_path);
  if (!sidecar_file) throw ParseError(sidecar_path.string(), 0, "", "cannot read the cycle log's sidecar (written beside it)");
  nlohmann::json sidecar;
  try {
    sidecar = nlohmann::json::parse(sidecar_file);
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(sidecar_path.string(), 0, "", e.what());
  }
  if (sidecar.value("schema", "") != "slender.cycle-log/1")
    throw ParseError(sidecar_path.string(), 0, "schema", "not a cycle log's sidecar (slender.cycle-log/1)");
  if (sidecar.value("log_every", 0) != 1)
    throw ParseError(sidecar_path.string(), 0, "log_every",
                     "the log holds every cycle only with --log-every 1; a replay needs every cycle");
  if (sidecar.value("cables", 0) != model.cable_count())
    throw ParseError(sidecar_path.string(), 0, "cables", "the log is of another robot (give it with --robot)");
  const control::CycleControllerOptions options =
      io::cycle_options_from_json(sidecar.at("controller"), sidecar_path.string());
  control::CycleController controller(model, options);
  const io::CycleLog log = io::read_cycle_log(model, static_cast<int>(controller.shape().markers().size()), csv);
  for (size_t i = 0; i < log.cycle.size(); ++i)
    if (log.cycle[i] != static_cast<std::int64_t>(i))
      throw ParseError(csv.string(), static_cast<int>(i) + 2, "cycle", fmt::format("cycle {} where {} was due", log.cycle[i], i));
  control::ControlInput input = controller.make_input();
  control::ControlOutput output = controller.make_output();
  controller.reset(log.inputs.front());
  std::int64_t mismatches = 0, first_mismatch = -1;
  std::string first_what;
  for (size_t i = 0; i < log.inputs.size(); ++i) {
    const control::ControlInput& in = log.inputs[i];
    const bool slow = controller.is_slow_cycle(static_cast<std::int64_t>(i));
    if (slow) (void)controller.slow_step(in);
    (void)controller.update(in, output);
    bool same = slow == log.slow[i];
    std::string what = same ? "" : "the slow loop's cycle";
    for (int k = 0; k < model.cable_count() && same; ++k) {
      const control::MotorCommand& a = output.commands[k];
      const control::MotorCommand& b = log.commands[i][k];
      if (a.mode != b.mode || a.velocity != b.velocity) {
        same = false;
        what = fmt::format("{}: {} {} m/s logged, {} {} m/s replayed", model.cables()[k].name, control::to_string(b.mode),
                           b.velocity, control::to_string(a.mode), a.velocity);
      }
    }
    if (!same && first_mismatch < 0) {
      first_mismatch = static_cast<std::int64_t>(i);
      first_what = what;
    }
    mismatches += !same;
  }
  (void)input;
  if (o.robot.json) {
    write_json(out, {{"schema", "slender.control-replay/1"},
                     {"log", o.log},
                     {"cycles", log.inputs.size()},
                     {"identical", mismatches == 0},
                     {"mismatched_cycles", mismatches},
                     {"first_mismatch_cycle", first_mismatch},
                     {"first_mismatch", first_what}});
  } else if (mismatches == 0) {
    out << fmt::format("Replayed {} cycles of {}: every command identical, bit for bit\n", log.inputs.size(), o.log);
  } else {
    out << fmt::format("Replayed {} cycles of {}: {} cycles differ, the first at cycle {} ({})\n", log.inputs.size(), o.log,
                       mismatches, first_mismatch, first_what);
  }
  if (mismatches == 0) return kExitDone;
  err << "slender: the replay's commands differ from the log's\n";
  return kExitAnswerNo;
}

}  // namespace

void register_control_replay(CLI::App& control, Action& action) {
  auto o = std::make_shared<ReplayOptions>();
  auto* replay = control.add_subcommand(
      "replay", "Re-run the per-cycle controller on a cycle log's inputs (control hold|insert|retract --loop cycle --out "
                "DIR writes DIR/cycle-log.csv and its sidecar cycle-log.json) and compare its commands with the logged "
                "ones, bit for bit; exit 1 when one differs");
  add_robot_options(*replay, o->robot);
  replay->add_option("LOG", o->log, "The cycle log (cycle-log.csv; its sidecar cycle-log.json beside it)")->required();
  on_chosen(*replay, action, o, control_replay);
}

}  // namespace slender::cli
