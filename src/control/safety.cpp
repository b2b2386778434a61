#include "slender/control/safety.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "slender/control/shape_controller.hpp"
#include "slender/core/error.hpp"

namespace slender::control {

const char* to_string(TripKind kind) {
  switch (kind) {
    case TripKind::None: return "none";
    case TripKind::EStop: return "e-stop";
    case TripKind::StaleReading: return "stale reading";
    case TripKind::OutOfSequence: return "reading out of sequence";
    case TripKind::InvalidReading: return "invalid reading";
    case TripKind::MarkerLost: return "marker lost";
    case TripKind::EncoderJump: return "encoder jump";
    case TripKind::NotFollowing: return "motor not following";
    case TripKind::OverRatedLoad: return "over rated load";
    case TripKind::BelowFloor: return "below tension floor";
    case TripKind::CommandOverSpeed: return "command over speed";
    case TripKind::CommandOverRated: return "command over rated load";
  }
  return "?";
}

std::string describe(const Trip& t, const model::RobotModel& model) {
  const std::string unit = t.unit >= 0 && t.unit < model.cable_count() ? model.cables()[t.unit].name : std::string();
  switch (t.kind) {
    case TripKind::None: return "nothing";
    case TripKind::EStop: return "e-stop asked for";
    case TripKind::StaleReading:
      return fmt::format("stale reading: {} has not advanced for {:.0f} cycles (at most {:.0f})", unit, t.value, t.limit);
    case TripKind::OutOfSequence:
      return fmt::format("reading out of sequence: {} sample {:.0f} after {:.0f}", unit, t.value, t.limit);
    case TripKind::InvalidReading:
      return unit.empty() ? "invalid input: readings or commands not one per unit"
                          : fmt::format("invalid reading: {} not finite", unit);
    case TripKind::MarkerLost:
      return fmt::format("marker lost: no valid fix for {:.0f} cycles (at most {:.0f})", t.value, t.limit);
    case TripKind::EncoderJump:
      return fmt::format("encoder jump: {} moved {:.3f} mm in a cycle (at most {:.3f} mm)", unit, t.value * 1e3, t.limit * 1e3);
    case TripKind::NotFollowing:
      return fmt::format("motor not following: {} is {:.3f} mm from its commanded travel (at most {:.3f} mm)", unit,
                         t.value * 1e3, t.limit * 1e3);
    case TripKind::OverRatedLoad:
      return fmt::format("over rated load: {} read {:.1f} N, rated {:.1f} N", unit, t.value, t.limit);
    case TripKind::BelowFloor:
      return fmt::format("below tension floor: {} read {:.2f} N, floor {:.2f} N", unit, t.value, t.limit);
    case TripKind::CommandOverSpeed:
      return fmt::format("command over speed: {} at {:.1f} mm/s, limit {:.1f} mm/s", unit, t.value * 1e3, t.limit * 1e3);
    case TripKind::CommandOverRated:
      return fmt::format("command over rated load: pulling {} would take it to {:.1f} N, rated {:.1f} N", unit, t.value, t.limit);
  }
  return "?";
}

std::string describe_hold(const SafetyDiagnostics& d, const MotorLimits& limits, const model::RobotModel& model) {
  if (d.hold_within_limits) return fmt::format("the hold ({} cycles) is within every limit", d.hold_cycles);
  const int k = d.worst_unit;
  const UnitLimits& l = limits.units[k];
  const std::string& name = model.cables()[k].name;
  if (d.worst_excess > 0.0)
    return fmt::format("the hold ({} cycles) cannot keep every limit: {} reads {:.1f} N over its rating of {:.1f} N{}", d.hold_cycles,
                       name, d.worst_excess, l.rated_load,
                       d.recover_exhausted ? " after it was paid out as far as the hold may (a load cell's bias?)" : "");
  return fmt::format("the hold ({} cycles) cannot keep every limit: {} reads {:.2f} N under its floor of {:.2f} N{}", d.hold_cycles,
                     name, -d.worst_excess, l.tension_floor,
                     d.recover_exhausted ? " after it was taken up as far as the hold may (a broken cable?)" : "");
}

const char* to_string(SafetyState state) { return state == SafetyState::Running ? "running" : "holding"; }

MotorLimits MotorLimits::from_model(const model::RobotModel& model, double max_speed, double max_acceleration,
                                    double floor_share, double following_error) {
  MotorLimits limits;
  for (const model::Cable& cable : model.cables())
    limits.units.push_back({max_speed, max_acceleration, floor_share * cable.pretension, cable.rated_load, following_error});
  return limits;
}

void MotorLimits::validate(const model::RobotModel& model) const {
  if (static_cast<int>(units.size()) != model.cable_count())
    throw InvalidArgument(fmt::format("motor limits: {} units for {} cables", units.size(), model.cable_count()));
  for (size_t k = 0; k < units.size(); ++k) {
    const UnitLimits& u = units[k];
    const std::string& name = model.cables()[k].name;
    auto positive = [&](double v, const char* what) {
      if (!(v > 0.0) || !std::isfinite(v))
        throw InvalidArgument(fmt::format("motor limits of cable {}: {} must be > 0, got {}", name, what, v));
    };
    positive(u.max_speed, "the largest speed [m/s]");
    positive(u.max_acceleration, "the largest acceleration [m/s²]");
    positive(u.rated_load, "the rated load [N]");
    positive(u.following_error, "the following error [m]");
    if (!(u.tension_floor >= 0.0) || !(u.tension_floor < u.rated_load))
      throw InvalidArgument(fmt::format("motor limits of cable {}: the tension floor {} N must be ≥ 0 and below the rated load {} N",
                                        name, u.tension_floor, u.rated_load));
  }
}

void SafetyOptions::validate() const {
  if (floor_cycles < 0) throw InvalidArgument(fmt::format("safety: floor cycles must be ≥ 0, got {}", floor_cycles));
  if (stale_cycles < 1) throw InvalidArgument(fmt::format("safety: stale cycles must be ≥ 1, got {}", stale_cycles));
  if (marker_stale_cycles < 0)
    throw InvalidArgument(fmt::format("safety: marker stale cycles must be ≥ 0, got {}", marker_stale_cycles));
  for (const auto& [v, what] : {std::pair{period, "the period [s]"}, std::pair{hold_pay_out_time, "the hold's pay-out time [s]"}})
    if (!(v > 0.0) || !std::isfinite(v)) throw InvalidArgument(fmt::format("safety: {} must be > 0, got {}", what, v));
  if (!(recover_travel >= 0.0) || !std::isfinite(recover_travel))
    throw InvalidArgument(fmt::format("safety: the recover travel [m] must be ≥ 0, got {}", recover_travel));
}

SafetySupervisor::SafetySupervisor(const model::RobotModel& model, MotorLimits limits, SafetyOptions options)
    : model_(model), limits_(std::move(limits)), options_(options) {
  limits_.validate(model_);
  options_.validate();
  const int n = model_.cable_count();
  stiffness_ = cable_compliances(model_).cwiseInverse();
  last_sequence_.assign(n, 0);
  stale_.assign(n, 0);
  below_.assign(n, 0);
  last_encoder_ = VectorX::Zero(n);
  last_velocity_ = VectorX::Zero(n);
  expected_ = VectorX::Zero(n);
  recovered_ = VectorX::Zero(n);
}

void SafetySupervisor::reset(std::span<const MotorReading> readings) {
  if (static_cast<int>(readings.size()) != model_.cable_count())
    throw InvalidArgument(fmt::format("safety: {} readings for {} units", readings.size(), model_.cable_count()));
  for (int k = 0; k < model_.cable_count(); ++k) {
    last_sequence_[k] = readings[k].sequence;
    stale_[k] = 0;
    below_[k] = 0;
    last_encoder_[k] = expected_[k] = readings[k].encoder;
  }
  last_velocity_.setZero();
  recovered_.setZero();
  marker_sequence_ = 0;
  marker_stale_ = 0;
  cycle_ = 0;
  estop_requested_ = false;
  trip_ = {};
  diagnostics_ = {};
}

void SafetySupervisor::latch(TripKind kind, double time, int unit, double value, double limit) {
  trip_ = {kind, cycle_, time, unit, value, limit};
}

bool SafetySupervisor::check_readings(const ControlInput& input, std::span<const MotorReading> readings) {
  const double dt = options_.period;
  for (int k = 0; k < model_.cable_count(); ++k) {
    const MotorReading& r = readings[k];
    const UnitLimits& l = limits_.units[k];
    if (!std::isfinite(r.encoder) || !std::isfinite(r.load_cell) || !std::isfinite(r.time)) {
      latch(TripKind::InvalidReading, input.time, k, 0.0, 0.0);
      return false;
    }
    if (r.sequence < last_sequence_[k]) {
      latch(TripKind::OutOfSequence, input.time, k, static_cast<double>(r.sequence), static_cast<double>(last_sequence_[k]));
      return false;
    }
    if (r.sequence == last_sequence_[k]) {
      if (++stale_[k] > options_.stale_cycles) {
        latch(TripKind::StaleReading, input.time, k, stale_[k], options_.stale_cycles);
        return false;
      }
      continue;  // nothing new to judge: the last reading was judged
    }
    stale_[k] = 0;
    last_sequence_[k] = r.sequence;
    // A motor moves at most max_speed·dt a cycle; twice that plus five counts of a micrometre
    // encoder leaves room for a late sample and quantisation, not for a lost count or a reset.
    const double jump = std::abs(r.encoder - last_encoder_[k]);
    const double most_jump = 2.0 * l.max_speed * dt + 5e-6;
    last_encoder_[k] = r.encoder;
    if (jump > most_jump) {
      latch(TripKind::EncoderJump, input.time, k, jump, most_jump);
      return false;
    }
    const double drift = std::abs(r.encoder - expected_[k]);
    if (drift > l.following_error) {
      latch(TripKind::NotFollowing, input.time, k, drift, l.following_error);
      return false;
    }
    if (r.load_cell > l.rated_load) {
      latch(TripKind::OverRatedLoad, input.time, k, r.load_cell, l.rated_load);
      return false;
    }
    // Under the floor for longer than floor_cycles: a cable slack or broken. A shorter dip is a
    // correction's transient (the C-c hold's first one dips cables under 1 N for some cycles),
    // which the controller's own floor takes up.
    below_[k] = r.load_cell < l.tension_floor ? below_[k] + 1 : 0;
    if (below_[k] > options_.floor_cycles) {
      latch(TripKind::BelowFloor, input.time, k, r.load_cell, l.tension_floor);
      return false;
    }
  }
  if (options_.marker_stale_cycles > 0) {
    if (input.markers.valid && input.markers.sequence != marker_sequence_) {
      marker_sequence_ = input.markers.sequence;
      marker_stale_ = 0;
    } else if (++marker_stale_ > options_.marker_stale_cycles) {
      latch(TripKind::MarkerLost, input.time, -1, marker_stale_, options_.marker_stale_cycles);
      return false;
    }
  }
  return true;
}

double SafetySupervisor::slew(int k, double wanted) const {
  const double step = limits_.units[k].max_acceleration * options_.period;
  return std::clamp(wanted, last_velocity_[k] - step, last_velocity_[k] + step);
}

bool SafetySupervisor::check_envelope(const ControlInput& input, std::span<const MotorReading> readings,
                                      ControlOutput& output) {
  const double dt = options_.period;
  bool slewed = false, floor_cut = false;
  for (int k = 0; k < model_.cable_count(); ++k) {
    MotorCommand& c = output.commands[k];
    const UnitLimits& l = limits_.units[k];
    if (!std::isfinite(c.velocity) || std::abs(c.velocity) > l.max_speed) {
      latch(TripKind::CommandOverSpeed, input.time, k, c.velocity, l.max_speed);
      return false;
    }
    const double v = slew(k, c.velocity);
    slewed = slewed || v != c.velocity;
    c.velocity = v;
    // The cable's tension after this cycle's travel, as its stiffness says.
    const double next = readings[k].load_cell + stiffness_[k] * v * dt;
    if (v > 0.0 && next > l.rated_load) {
      latch(TripKind::CommandOverRated, input.time, k, next, l.rated_load);
      return false;
    }
    if (v < 0.0 && next < l.tension_floor) {
      // A pay-out that would leave the cable under its floor is cut toward a stop at the floor,
      // as fast as the motor may decelerate (and counted): the controller pays a cable out near its
      // own floor in normal work, and a cable that does go under trips on its reading.
      const double cut = std::min(0.0, (l.tension_floor - readings[k].load_cell) / (stiffness_[k] * dt));
      c.velocity = std::max(v, slew(k, cut));
      floor_cut = true;
    }
    // The drive's own stop at the rating is the supervisor's, not the controller's.
    c.max_speed = std::min(c.max_speed > 0.0 ? c.max_speed : l.max_speed, l.max_speed);
    c.max_tension = l.rated_load;
  }
  diagnostics_.slewed_cycles += slewed;
  diagnostics_.floor_cut_cycles += floor_cut;
  return true;
}

void SafetySupervisor::hold(std::span<const MotorReading> readings, ControlOutput& output) {
  const double dt = options_.period;
  ++diagnostics_.hold_cycles;
  diagnostics_.hold_within_limits = true;
  diagnostics_.worst_unit = -1;
  diagnostics_.worst_excess = 0.0;
  for (int k = 0; k < model_.cable_count(); ++k) {
    const UnitLimits& l = limits_.units[k];
    const double t = readings[k].load_cell;
    double wanted = 0.0;
    double excess = 0.0;
    // A cable over its rating is paid out, one under its floor taken up, each only so far
    // (recover_travel): a broken cable would reel in for ever, and a load cell with a bias would
    // have its cable paid out until the section folds.
    const bool travel_left = recovered_[k] < options_.recover_travel;
    if (t > l.rated_load) {
      excess = t - l.rated_load;
      if (travel_left) wanted = -(t - l.rated_load) / (options_.hold_pay_out_time * stiffness_[k]);
    } else if (t < l.tension_floor) {
      excess = t - l.tension_floor;
      if (travel_left) wanted = (l.tension_floor - t) / (options_.hold_pay_out_time * stiffness_[k]);
    }
    if (excess != 0.0 && !travel_left) diagnostics_.recover_exhausted = true;
    wanted = std::clamp(wanted, -l.max_speed, l.max_speed);
    const double v = slew(k, wanted);
    recovered_[k] += std::abs(v) * dt * (excess != 0.0);
    MotorCommand& c = output.commands[k];
    c.mode = CommandMode::Position;
    c.position = readings[k].encoder;
    c.tension = 0.0;
    c.velocity = v;
    c.max_speed = l.max_speed;
    c.max_tension = l.rated_load;
    if (excess != 0.0) {
      diagnostics_.hold_within_limits = false;
      if (std::abs(excess) > std::abs(diagnostics_.worst_excess)) {
        diagnostics_.worst_excess = excess;
        diagnostics_.worst_unit = k;
      }
    }
  }
}

SafetyState SafetySupervisor::check(const ControlInput& input, std::span<const MotorReading> readings,
                                    ControlOutput& output) {
  ++diagnostics_.cycles;
  const bool sized = static_cast<int>(readings.size()) == model_.cable_count() &&
                     static_cast<int>(output.commands.size()) == model_.cable_count();
  if (!sized) {
    // Nothing can be commanded safely on inputs that do not fit: say so, change nothing.
    if (!holding()) latch(TripKind::InvalidReading, input.time, -1, 0.0, 0.0);
    ++cycle_;
    return SafetyState::Holding;
  }
  if (!holding()) {
    if (estop_requested_)
      latch(TripKind::EStop, input.time, -1, 0.0, 0.0);
    else if (check_readings(input, readings))
      (void)check_envelope(input, readings, output);
  }
  if (holding()) hold(readings, output);
  for (int k = 0; k < model_.cable_count(); ++k) {
    last_velocity_[k] = output.commands[k].velocity;
    expected_[k] += output.commands[k].velocity * options_.period;
  }
  ++cycle_;
  return holding() ? SafetyState::Holding : SafetyState::Running;
}

}  // namespace slender::control
