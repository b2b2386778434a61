#include "slender/control/cycle_controller.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/statics/solvers.hpp"

namespace slender::control {

const char* to_string(CommandMode mode) {
  switch (mode) {
    case CommandMode::Position: return "position";
    case CommandMode::Tension: return "tension";
  }
  return "?";
}

const char* to_string(MotorStatus status) {
  switch (status) {
    case MotorStatus::Disabled: return "disabled";
    case MotorStatus::Enabled: return "enabled";
    case MotorStatus::Saturated: return "saturated";
    case MotorStatus::Fault: return "fault";
  }
  return "?";
}

const char* to_string(StepStatus status) {
  switch (status) {
    case StepStatus::Working: return "working";
    case StepStatus::SpeedLimited: return "speed limited";
    case StepStatus::BelowFloor: return "below floor";
    case StepStatus::OverRatedLoad: return "over rated load";
    case StepStatus::InvalidInput: return "invalid input";
  }
  return "?";
}

const char* to_string(CorrectionMap map) { return map == CorrectionMap::Statics ? "statics" : "kinematic"; }

statics::Options CycleControllerOptions::default_statics() {
  statics::Options o;
  o.residual_tolerance = 1e-8;
  o.constraint_tolerance = 1e-10;
  o.stability = statics::StabilityCheck::None;
  return o;
}

void CycleControllerOptions::validate() const {
  if (!(period >= kMinimumPeriod) || !std::isfinite(period))
    throw InvalidArgument(fmt::format("controller: the period must be at least {:.0f} µs, got {} µs", kMinimumPeriod * 1e6,
                                      period * 1e6));
  if (slow_every < 1) throw InvalidArgument(fmt::format("controller: cycles per slow update must be ≥ 1, got {}", slow_every));
  if (slow_latency_cycles < 1 || slow_latency_cycles > slow_every)
    throw InvalidArgument(fmt::format("controller: the slow loop's latency must be 1…{} cycles, got {}", slow_every,
                                      slow_latency_cycles));
  if (ramp_cycles < 0 || ramp_cycles > slow_every)
    throw InvalidArgument(fmt::format("controller: the slow update's ramp must be 0…{} cycles, got {}", slow_every, ramp_cycles));
  auto positive = [](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v)) throw InvalidArgument(fmt::format("controller: {} must be > 0, got {}", what, v));
  };
  positive(position_gain, "the position gain [1/s]");
  positive(tension_time_constant, "the tension time constant [s]");
  positive(max_speed, "the largest speed [m/s]");
  // A discrete loop v = k_p·e on an integrating drive is stable for k_p·T < 2, and without ringing below 1.
  if (position_gain * period >= 1.0)
    throw InvalidArgument(fmt::format("controller: position gain × period must be < 1 (got {} × {} s)", position_gain, period));
  if (period >= tension_time_constant)
    throw InvalidArgument(fmt::format("controller: the tension time constant ({} s) must be longer than the period ({} s)",
                                      tension_time_constant, period));
  if (!(position_deadband >= 0.0) || !std::isfinite(position_deadband))
    throw InvalidArgument(fmt::format("controller: the position dead band must be ≥ 0 m, got {}", position_deadband));
  if (!(tension_deadband >= 0.0) || !std::isfinite(tension_deadband))
    throw InvalidArgument(fmt::format("controller: the tension dead band must be ≥ 0 N, got {}", tension_deadband));
  if (!(spare_margin >= 0.0) || !std::isfinite(spare_margin))
    throw InvalidArgument(fmt::format("controller: the spare margin must be ≥ 0, got {}", spare_margin));
  if (!(load_cell_floor >= 0.0) || !(load_cell_floor < 1.0))
    throw InvalidArgument(fmt::format("controller: the load cells' floor must be in [0, 1) of the pretension, got {}",
                                      load_cell_floor));
  if (!(backoff_growth >= 0.0) || !std::isfinite(backoff_growth))
    throw InvalidArgument(fmt::format("controller: the back-off's error growth must be ≥ 0, got {}", backoff_growth));
  if (!(payload_mass >= 0.0) || !std::isfinite(payload_mass))
    throw InvalidArgument(fmt::format("controller: the payload must be ≥ 0 kg, got {}", payload_mass));
  shape.validate();
}

CycleController::CycleController(const model::RobotModel& model, CycleControllerOptions options)
    : model_(model), options_(std::move(options)), shape_(model, options_.shape) {
  options_.validate();
  section_cables_.resize(model_.section_count());
  for (int k = 0; k < model_.cable_count(); ++k) section_cables_[model_.cables()[k].section].push_back(k);
  stiffness_ = cable_compliances(model_).cwiseInverse();
  const int n = model_.cable_count();
  correction_ = VectorX::Zero(model_.dof());
  last_step_ = VectorX::Zero(model_.dof());
  delta_from_ = delta_to_ = pending_delta_ = last_target_ = VectorX::Zero(n);
  spare_.assign(n, false);
  targets_.assign(shape_.markers().size(), Vector3::Zero());
  statics_load_.payload_mass = options_.payload_mass;
  workspace_ = std::make_unique<statics::Workspace>();
}

CycleController::~CycleController() = default;
CycleController::CycleController(CycleController&&) noexcept = default;

ControlInput CycleController::make_input() const {
  ControlInput in;
  in.reference.numbers = VectorX::Zero(model_.dof());
  in.reference.displacements = VectorX::Zero(model_.cable_count());
  in.reference.tensions = VectorX::Zero(model_.cable_count());
  in.reference.movable.assign(model_.section_count(), true);
  in.reference.targets.assign(shape_.markers().size(), Vector3::Zero());
  in.encoders = VectorX::Zero(model_.cable_count());
  in.load_cells = VectorX::Zero(model_.cable_count());
  in.markers.p_BM.assign(shape_.markers().size(), Vector3::Zero());
  return in;
}

ControlOutput CycleController::make_output() const {
  ControlOutput out;
  out.commands.assign(model_.cable_count(), MotorCommand{});
  return out;
}

bool CycleController::fits(const ControlInput& in) const {
  const int n = model_.cable_count();
  const ControlReference& r = in.reference;
  if (r.numbers.size() != model_.dof() || r.displacements.size() != n || r.tensions.size() != n ||
      in.encoders.size() != n || in.load_cells.size() != n ||
      static_cast<int>(r.movable.size()) != model_.section_count())
    return false;
  if (!r.numbers.allFinite() || !r.displacements.allFinite() || !r.tensions.allFinite() || !in.encoders.allFinite() ||
      !in.load_cells.allFinite() || !std::isfinite(in.time))
    return false;
  // A reference beyond an interlock is not the plan's (1e-9 rad: the plan's own round-off on a bound).
  const kinematics::EvenSplitMap& split = shape_.split();
  for (int k = 0; k < r.numbers.size(); ++k)
    if (r.numbers[k] < split.lower[k] - 1e-9 || r.numbers[k] > split.upper[k] + 1e-9) return false;
  if (r.has_targets) {
    if (r.targets.size() != targets_.size()) return false;
    for (const Vector3& p : r.targets)
      if (!p.allFinite()) return false;
  }
  if (in.markers.valid) {
    if (in.markers.p_BM.size() != targets_.size()) return false;
    for (const Vector3& p : in.markers.p_BM)
      if (!p.allFinite()) return false;
  }
  return true;
}

void CycleController::reset(const ControlInput& first) {
  if (!fits(first))
    throw InvalidArgument("controller: the first input does not fit the robot, is not finite, or its reference is "
                          "beyond an interlock");
  correction_.setZero();
  shape_.reset();
  delta_from_.setZero();
  delta_to_.setZero();
  pending_delta_.setZero();
  last_target_ = first.reference.displacements;
  set_targets(first.reference);
  cycle_ = 0;
  ramp_start_ = 0;
  pending_start_ = -1;
  diagnostics_ = {};
  has_warm_ = false;
  last_step_.setZero();
  error_before_step_ = 0.0;
  trust_ = 1.0;
}

bool CycleController::statics_correction(const VectorX& x_ref, const VectorX& x, VectorX& delta) {
  // Frictionless: the difference of two solves with the same friction would mostly cancel it,
  // and the loop's correction is on markers, not on this model.
  const std::vector<statics::FrictionDirection> frictionless(model_.cable_count(), statics::FrictionDirection::None);
  try {
    const statics::StaticsResult reference =
        statics::solve_inverse(model_, kinematics::configuration_from_numbers(model_, x_ref), statics_load_, frictionless,
                               options_.statics, has_warm_ ? &warm_reference_ : nullptr, workspace_.get());
    if (!reference.is_converged()) return false;
    const statics::StaticsResult corrected =
        statics::solve_inverse(model_, kinematics::configuration_from_numbers(model_, x), statics_load_, frictionless,
                               options_.statics, has_warm_ ? &warm_corrected_ : &reference, workspace_.get());
    if (!corrected.is_converged()) return false;
    delta = corrected.displacements - reference.displacements;
    warm_reference_ = reference;
    warm_corrected_ = corrected;
    has_warm_ = true;
    return delta.allFinite();
  } catch (const Error&) {
    return false;  // a shape beyond an interlock: the last correction stays
  }
}

void CycleController::set_targets(const ControlReference& reference) {
  if (reference.has_targets)
    std::copy(reference.targets.begin(), reference.targets.end(), targets_.begin());
  else
    targets_ = shape_.targets_of(reference.numbers);
  has_targets_ = true;
}

SlowStepResult CycleController::slow_step(const ControlInput& in) {
  SlowStepResult r;
  r.starts_at = cycle_ + options_.slow_latency_cycles;
  if (!fits(in)) return r;  // update() reports it; the correction stays as it is
  ++diagnostics_.slow_steps;
  const VectorX& x_ref = in.reference.numbers;
  set_targets(in.reference);
  VectorX x = x_ref + correction_;
  r.saturated = shape_.clamp_into_box(x);
  if (!in.markers.valid) {
    ++diagnostics_.stale_markers;
  } else {
    const int m = static_cast<int>(targets_.size());
    Eigen::VectorXd e(3 * m);
    for (int i = 0; i < m; ++i) {
      const Vector3 d = targets_[i] - in.markers.p_BM[i];
      e.segment<3>(3 * i) = d;
      if (d.norm() > r.error) {
        r.error = d.norm();
        r.error_marker = i;
      }
    }
    const bool stepped = !last_step_.isZero(0.0);
    if (options_.backoff_growth > 0.0 && stepped && r.error > 2.0 * options_.shape.tolerance &&
        r.error > (1.0 + options_.backoff_growth) * error_before_step_) {
      // The last correction made it worse: take half of it back and shorten the next ones.
      x -= 0.5 * last_step_;
      r.saturated |= shape_.clamp_into_box(x);
      last_step_.setZero();
      trust_ = std::max(trust_ * 0.5, 1.0 / 64.0);
      r.backed_off = true;
      ++diagnostics_.backoffs;
    } else if (r.error > options_.shape.tolerance) {
      // The Jacobian at the commanded shape: the controller sees markers and encoders, not joints.
      const MatrixX J = shape_.marker_jacobian(shape_.split().joints(x));
      const Eigen::VectorXd dx = trust_ * shape_.correction_step(J, e, x, correction_, in.reference.movable);
      const VectorX before = x;
      const std::vector<int>& numbers = shape_.corrected_numbers();
      for (size_t a = 0; a < numbers.size(); ++a) x[numbers[a]] += dx[a];
      r.saturated |= shape_.clamp_into_box(x);
      last_step_ = x - before;
      error_before_step_ = r.error;
      if (stepped) trust_ = std::min(1.0, trust_ * 2.0);
      r.corrected = true;
      ++diagnostics_.slow_steps_corrected;
    } else {
      last_step_.setZero();
      trust_ = std::min(1.0, trust_ * 2.0);
    }
  }
  correction_ = x - x_ref;
  if (options_.correction_map == CorrectionMap::Statics) {
    if (correction_.isZero(0.0)) {
      pending_delta_.setZero();
    } else if (!statics_correction(x_ref, x, pending_delta_)) {
      // The motors keep the correction they are being blended to.
      r.statics_failed = true;
      ++diagnostics_.statics_failures;
      pending_delta_ = delta_to_;
    }
  } else {
    // The tension floor on the load cells: a corrected section whose cable went below it has all
    // its cables pulled in together (ShapeController's guard; its pulls add up over a run).
    r.tension_guarded = shape_.guard_tensions(in.load_cells);
    // A cable whose path through the arm grows by ΔL must be paid out by as much (u + pulls in).
    pending_delta_ = kinematics::cable_length_changes(model_, shape_.split().joints(x_ref)) -
                     kinematics::cable_length_changes(model_, shape_.split().joints(x)) + shape_.common_pull();
  }
  pending_start_ = r.starts_at;
  return r;
}

namespace {
double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}
}  // namespace

StepStatus CycleController::update(const ControlInput& in, ControlOutput& out) {
  out.cycle = cycle_;
  out.slow_started = false;
  const int n = model_.cable_count();
  ++diagnostics_.cycles;
  if (!fits(in) || static_cast<int>(out.commands.size()) != n) {
    // Stand still: every unit on its position, at zero speed.
    ++diagnostics_.invalid_inputs;
    for (MotorCommand& c : out.commands) {
      c.mode = CommandMode::Position;
      c.velocity = 0.0;
    }
    ++cycle_;
    return StepStatus::InvalidInput;
  }
  const double blend_now =
      options_.ramp_cycles > 0 ? smoothstep(static_cast<double>(cycle_ - ramp_start_ + 1) / options_.ramp_cycles) : 1.0;
  if (pending_start_ >= 0 && cycle_ >= pending_start_) {
    // The new update starts from where the blend is now.
    for (int k = 0; k < n; ++k) delta_from_[k] += blend_now * (delta_to_[k] - delta_from_[k]);
    delta_to_ = pending_delta_;
    ramp_start_ = cycle_;
    pending_start_ = -1;
    out.slow_started = true;
  }
  const double blend =
      options_.ramp_cycles > 0 ? smoothstep(static_cast<double>(cycle_ - ramp_start_ + 1) / options_.ramp_cycles) : 1.0;

  // Spare cables: per section the one the reference holds lowest, when at its pretension.
  const ControlReference& ref = in.reference;
  for (const std::vector<int>& cables : section_cables_) {
    int lowest = -1;
    for (const int k : cables) {
      spare_[k] = false;
      if (lowest < 0 || ref.tensions[k] < ref.tensions[lowest]) lowest = k;
    }
    if (lowest >= 0 && ref.tensions[lowest] <= options_.spare_margin * model_.cables()[lowest].pretension)
      spare_[lowest] = true;
  }

  StepStatus status = StepStatus::Working;
  bool speed_limited = false, over_rated = false, below_floor = false;
  auto worse = [&status](StepStatus s) {
    if (static_cast<int>(s) > static_cast<int>(status)) status = s;
  };
  const double dt = options_.period;
  for (int k = 0; k < n; ++k) {
    const model::Cable& cable = model_.cables()[k];
    MotorCommand& c = out.commands[k];
    const double target = ref.displacements[k] + delta_from_[k] + blend * (delta_to_[k] - delta_from_[k]);
    const double tension_rate = 1.0 / (options_.tension_time_constant * stiffness_[k]);  // [m/s per N]
    double v;
    if (spare_[k]) {
      c.mode = CommandMode::Tension;
      const double error = ref.tensions[k] - in.load_cells[k];
      v = std::abs(error) > options_.tension_deadband ? tension_rate * error : 0.0;
    } else {
      c.mode = CommandMode::Position;
      const double error = target - in.encoders[k];
      v = (target - last_target_[k]) / dt + (std::abs(error) > options_.position_deadband ? options_.position_gain * error : 0.0);
    }
    const double floor = options_.load_cell_floor * cable.pretension;
    if (in.load_cells[k] < floor) {
      // Under its floor: pull in at the tension loop's rate, whatever the position loop asks.
      v = std::max(v, tension_rate * (floor - in.load_cells[k]));
      worse(StepStatus::BelowFloor);
      below_floor = true;
    }
    if (in.load_cells[k] > cable.rated_load) {
      // Over its rating: pay out at the tension loop's rate, whatever the position loop asks.
      v = std::min(v, -tension_rate * (in.load_cells[k] - cable.rated_load));
      worse(StepStatus::OverRatedLoad);
      over_rated = true;
    }
    if (std::abs(v) > options_.max_speed) {
      v = std::copysign(options_.max_speed, v);
      worse(StepStatus::SpeedLimited);
      speed_limited = true;
    }
    c.position = target;
    c.tension = ref.tensions[k];
    c.velocity = v;
    c.max_speed = options_.max_speed;
    c.max_tension = cable.rated_load;
    last_target_[k] = target;
  }
  diagnostics_.speed_limited_cycles += speed_limited;
  diagnostics_.over_rated_cycles += over_rated;
  diagnostics_.below_floor_cycles += below_floor;

  out.marker_error = 0.0;
  if (in.markers.valid && has_targets_)
    for (size_t i = 0; i < targets_.size(); ++i)
      out.marker_error = std::max(out.marker_error, (targets_[i] - in.markers.p_BM[i]).norm());
  ++cycle_;
  return status;
}

}  // namespace slender::control
