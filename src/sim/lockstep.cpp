#include "slender/sim/lockstep.hpp"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>


namespace slender::sim {

const char* to_string(LockstepStatus status) {
  switch (status) {
    case LockstepStatus::Complete: return "complete";
    case LockstepStatus::NoEquilibrium: return "no equilibrium";
    case LockstepStatus::Tripped: return "tripped";
  }
  return "?";
}

void read_sensors(const SimulatedPack& pack, control::ControlInput& input) {
  for (int k = 0; k < pack.size(); ++k) {
    const control::MotorReading r = pack.unit(k).read();
    input.encoders[k] = r.encoder;
    input.load_cells[k] = r.load_cell;
  }
  pack.markers().read(input.markers);
  input.time = pack.time();
}

LockstepResult run_lockstep(control::CycleController& controller, SimulatedPack& pack,
                            const control::ReferenceSource& source, const LockstepOptions& options) {
  const model::RobotModel& model = pack.plant().model();
  control::ControlInput input = controller.make_input();
  control::ControlOutput output = controller.make_output();
  source.reference(0, input.reference);
  read_sensors(pack, input);
  controller.reset(input);
  for (int k = 0; k < pack.size(); ++k) pack.unit(k).enable(true);
  std::vector<control::MotorReading> readings(pack.size());
  auto read_units = [&] {
    for (int k = 0; k < pack.size(); ++k) readings[k] = pack.unit(k).read();
  };
  read_units();
  if (options.safety) options.safety->reset(readings);

  LockstepResult result;
  result.supervised = options.safety != nullptr;
  std::int64_t trip_cycle = -1;
  const std::int64_t hold_cycles = static_cast<std::int64_t>(std::llround(options.hold_after_trip / controller.options().period));
  const double dt = controller.options().period;
  const int solves_before = pack.solves(), failed_before = pack.failed_solves();
  int failed_in_row = 0;
  const std::int64_t cycles = source.cycles();
  for (std::int64_t c = 0; c < cycles; ++c) {
    if (options.progress && c % options.progress_every == 0) options.progress(c, cycles);
    source.reference(c, input.reference);
    read_sensors(pack, input);
    std::optional<control::SlowStepResult> slow;
    if (controller.is_slow_cycle(c)) slow = controller.slow_step(input);
    const control::StepStatus status = controller.update(input, output);
    if (options.safety) {
      if (options.estop_time >= 0.0 && input.time + 5e-10 >= options.estop_time) options.safety->estop();
      read_units();
      options.safety->check(input, readings, output);
      if (options.safety->holding() && trip_cycle < 0) {
        trip_cycle = c;
        result.trip = options.safety->trip();
        result.trip_message = fmt::format("cycle {} ({:.3f} s, feed {:.1f} mm): {}", c, input.time, input.reference.feed * 1e3,
                                          control::describe(result.trip, model));
      }
    }
    for (int k = 0; k < pack.size(); ++k) pack.unit(k).command(output.commands[k]);
    if (options.on_cycle) options.on_cycle(CycleRecord{input, output, status, slow ? &*slow : nullptr});
    const PackStep step = pack.step(dt, [&] { return source.load(c); });
    result.cycles = c + 1;
    if (trip_cycle >= 0 && c - trip_cycle >= hold_cycles) break;
    if (step == PackStep::NoEquilibrium) {
      if (++failed_in_row >= options.max_failed_solves) {
        result.status = LockstepStatus::NoEquilibrium;
        result.message = fmt::format("cycle {} (feed {:.1f} mm, {}): the arm found no equilibrium in {} solves in a row: {}",
                                     c, input.reference.feed * 1e3, source.stretch(c), failed_in_row, pack.message());
        break;
      }
      continue;
    }
    if (step != PackStep::Solved) continue;
    failed_in_row = 0;
    // The truth at this solve.
    const statics::StaticsResult& arm = pack.plant().state();
    TruthSample s;
    s.cycle = c;
    s.time = pack.time();
    s.feed = input.reference.feed;
    s.judged = source.is_judged(c);
    s.marker_error = output.marker_error;
    s.tool_error = (control::tool_point(model, arm.joint_angles) - source.tool_target(c)).norm();
    s.least_taut_tension = std::numeric_limits<double>::infinity();
    for (int k = 0; k < model.cable_count(); ++k) {
      const model::Cable& cable = model.cables()[k];
      const double t = arm.tensions[k];
      if (t > s.peak_tension) s.peak_tension = t;
      if (t > result.peak_tension) {
        result.peak_tension = t;
        result.peak_tension_cable = cable.name;
      }
      if (input.reference.tensions[k] >= options.taut_share * cable.pretension) s.least_taut_tension = std::min(s.least_taut_tension, t);
    }
    bool over = false, slack = false;
    for (int k = 0; k < model.cable_count(); ++k) {
      const model::Cable& cable = model.cables()[k];
      const double t = arm.tensions[k];
      if (t > cable.rated_load && !over) {
        over = true;
        if (result.first_over_rated.empty())
          result.first_over_rated = fmt::format("cycle {} (feed {:.1f} mm): {} at {:.1f} N, rated {:.0f} N", c,
                                                s.feed * 1e3, cable.name, t, cable.rated_load);
      }
      if (input.reference.tensions[k] >= options.taut_share * cable.pretension && t < options.slack_share * cable.pretension &&
          !slack) {
        slack = true;
        if (result.first_slack.empty())
          result.first_slack = fmt::format("cycle {} (feed {:.1f} mm): {} at {:.2f} N, the reference {:.2f} N", c,
                                           s.feed * 1e3, cable.name, t, input.reference.tensions[k]);
      }
    }
    result.over_rated_solves += over;
    result.slack_solves += slack;
    if (s.least_taut_tension == std::numeric_limits<double>::infinity()) s.least_taut_tension = 0.0;
    const char* name = source.stretch(c);
    if (result.stretches.empty() || result.stretches.back().name != name) {
      StretchFigures f;
      f.name = name;
      f.first_cycle = c;
      result.stretches.push_back(f);
    }
    StretchFigures& f = result.stretches.back();
    f.last_cycle = c;
    f.peak_tension = std::max(f.peak_tension, s.peak_tension);
    if (s.judged) {
      ++f.judged_solves;
      if (s.tool_error > f.worst_tool_error) {
        f.worst_tool_error = s.tool_error;
        f.worst_cycle = c;
        f.worst_feed = s.feed;
      }
      if (s.tool_error > result.worst_tool_error) {
        result.worst_tool_error = s.tool_error;
        result.worst_tool_cycle = c;
      }
    }
    result.final_tool_error = s.tool_error;
    result.samples.push_back(s);
  }
  if (options.progress) options.progress(result.cycles, cycles);
  result.time = pack.time();
  result.diagnostics = controller.diagnostics();
  result.solves = pack.solves() - solves_before;
  if (options.safety) {
    result.safety = options.safety->diagnostics();
    if (trip_cycle >= 0) {
      result.hold_message = control::describe_hold(result.safety, options.safety->limits(), model);
      // A run that tripped is over whatever else happened; a failed arm after it stays in its message.
      const std::string rest = result.message;
      result.status = LockstepStatus::Tripped;
      result.message = "the safety supervisor tripped at " + result.trip_message + "; " + result.hold_message +
                       (rest.empty() ? "" : "; then " + rest);
    }
  }
  result.failed_solves = pack.failed_solves() - failed_before;
  return result;
}

}  // namespace slender::sim
