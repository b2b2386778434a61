#include "slender/sim/simulated_pack.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/kinematics/forward_kinematics.hpp"

namespace slender::sim {

void PackOptions::validate() const {
  auto positive = [](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v)) throw InvalidArgument(fmt::format("simulated pack: {} must be > 0, got {}", what, v));
  };
  auto non_negative = [](double v, const char* what) {
    if (!(v >= 0.0) || !std::isfinite(v)) throw InvalidArgument(fmt::format("simulated pack: {} must be ≥ 0, got {}", what, v));
  };
  positive(drive.velocity_time_constant, "the drive's velocity time constant [s]");
  positive(drive.max_speed, "the drive's largest speed [m/s]");
  positive(drive.max_acceleration, "the drive's largest acceleration [m/s²]");
  non_negative(drive.encoder_resolution, "the encoder resolution [m]");
  non_negative(drive.load_cell_noise, "the load cell's noise [N]");
  non_negative(drive.load_cell_offset, "the load cell's offset [N]");
  non_negative(marker_noise, "the tracker's noise [m]");
  positive(solve_threshold, "the solve threshold [m]");
  if (solve_every < 1) throw InvalidArgument(fmt::format("simulated pack: solve every must be ≥ 1 step, got {}", solve_every));
  plant.validate();
}

void SimulatedMarkers::read(control::MarkerReading& reading) const {
  reading.valid = reading_.valid;
  reading.sequence = reading_.sequence;
  reading.time = reading_.time;
  if (reading.p_BM.size() != reading_.p_BM.size()) reading.p_BM.resize(reading_.p_BM.size());
  std::copy(reading_.p_BM.begin(), reading_.p_BM.end(), reading.p_BM.begin());
}

SimulatedPack::SimulatedPack(const model::RobotModel& model, statics::StaticsResult start,
                             std::vector<statics::FrictionDirection> directions, std::vector<control::Marker> markers,
                             const statics::Load& load, PackOptions options)
    : model_(model),
      options_((options.validate(), std::move(options))),
      plant_(model, std::move(start), std::move(directions), options_.plant),
      marker_points_(std::move(markers)),
      random_(options_.seed) {
  (void)load;  // the start is already its equilibrium; kept for a future start solve
  const int n = model_.cable_count();
  units_.resize(n);
  stiffness_ = control::cable_compliances(model_).cwiseInverse();
  solved_motors_ = plant_.motors();
  motors_ = solved_motors_;
  tensions_ = plant_.state().tensions;
  std::uniform_real_distribution<double> offset(-options_.drive.load_cell_offset, options_.drive.load_cell_offset);
  for (int k = 0; k < n; ++k) {
    units_[k].position_ = solved_motors_[k];
    units_[k].offset_ = options_.drive.load_cell_offset > 0.0 ? offset(random_) : 0.0;
    units_[k].command_.position = solved_motors_[k];
    units_[k].command_.max_speed = options_.drive.max_speed;
    units_[k].command_.max_tension = model_.cables()[k].rated_load;
  }
  markers_.reading_.p_BM.assign(marker_points_.size(), Vector3::Zero());
  loose_ = VectorX::Zero(n);
  sample_sensors();
  sample_markers();
}

void SimulatedPack::set_faults(std::vector<Fault> faults) {
  for (const Fault& f : faults)
    if (f.unit < 0 || f.unit >= size())
      throw InvalidArgument(fmt::format("simulated pack: a fault on unit {}, the pack has 0 to {}", f.unit, size() - 1));
  faults_ = std::move(faults);
  fault_start_.assign(faults_.size(), -1);
  fault_active_.assign(faults_.size(), 0);
}

void SimulatedPack::update_faults() {
  loose_.setZero();
  for (size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    // Half a nanosecond early: a fault at 0.2 s strikes at the step that starts at 0.2 s, whatever
    // the round-off of the summed periods.
    if (fault_start_[i] < 0 && time_ + 5e-10 >= f.time) fault_start_[i] = steps_;
    fault_active_[i] = fault_start_[i] >= 0 && (f.cycles == 0 || steps_ - fault_start_[i] < f.cycles);
    if (fault_active_[i] && (f.kind == FaultKind::CableSlack || f.kind == FaultKind::CableBreak)) loose_[f.unit] += f.size;
  }
}

bool SimulatedPack::acting(FaultKind kind, int unit) const {
  for (size_t i = 0; i < faults_.size(); ++i)
    if (fault_active_[i] && faults_[i].kind == kind && (unit < 0 || faults_[i].unit == unit)) return true;
  return false;
}

void SimulatedPack::sample_sensors() {
  // Lost on the bus: every unit keeps its last sample, its sequence number with it.
  if (acting(FaultKind::StaleReadings, -1)) return;
  const double q = options_.drive.encoder_resolution;
  for (int k = 0; k < size(); ++k) {
    SimulatedUnit& u = units_[k];
    u.reading_.encoder = q > 0.0 ? std::round(u.position_ / q) * q : u.position_;
    const double cell = u.offset_ + options_.drive.load_cell_noise * normal_(random_);
    u.reading_.load_cell = tensions_[k] + cell;
    u.reading_.sequence = static_cast<std::uint64_t>(steps_);
    u.reading_.time = time_;
    if (faults_.empty()) continue;
    if (acting(FaultKind::EncoderDropout, k)) u.reading_.encoder = 0.0;
    if (acting(FaultKind::CableBreak, k)) u.reading_.load_cell = cell;  // nothing hangs on the cell
    for (size_t i = 0; i < faults_.size(); ++i)
      if (fault_active_[i] && faults_[i].unit == k &&
          (faults_[i].kind == FaultKind::LoadCellSpike || faults_[i].kind == FaultKind::LoadCellBias))
        u.reading_.load_cell += faults_[i].size;
  }
}

void SimulatedPack::sample_markers() {
  const kinematics::KinematicsResult kin = kinematics::forward(model_, plant_.state().joint_angles);
  for (size_t i = 0; i < marker_points_.size(); ++i) {
    const Isometry3& X_BD = kin.X_WD[marker_points_[i].disk];
    Vector3 p = X_BD.translation() + marker_points_[i].ahead * X_BD.linear().col(2);
    if (options_.marker_noise > 0.0)
      for (int c = 0; c < 3; ++c) p[c] += options_.marker_noise * normal_(random_);
    markers_.reading_.p_BM[i] = p;
  }
  markers_.reading_.valid = !marker_points_.empty();
  if (acting(FaultKind::MarkerLost, -1)) {
    markers_.reading_.valid = false;  // no fix, and no new sample number
    return;
  }
  ++markers_.reading_.sequence;
  markers_.reading_.time = time_;
}

bool SimulatedPack::will_solve() const {
  if (since_solve_ + 1 >= options_.solve_every) return true;
  for (int k = 0; k < size(); ++k)
    if (std::abs(arm_motor(k) - solved_motors_[k]) > options_.solve_threshold) return true;
  return false;
}

PackStep SimulatedPack::step(double dt, const std::function<statics::Load()>& load) {
  if (!faults_.empty()) update_faults();
  const bool solve = will_solve();
  const DriveOptions& d = options_.drive;
  for (int k = 0; k < size(); ++k) {
    SimulatedUnit& u = units_[k];
    if (u.status_ == control::MotorStatus::Disabled || u.status_ == control::MotorStatus::Fault) {
      u.velocity_ = 0.0;
      continue;
    }
    if (!faults_.empty() && acting(FaultKind::StuckMotor, k)) {
      u.velocity_ = 0.0;  // seized: it says nothing, it just does not move
      continue;
    }
    bool saturated = false;
    const double top = std::min(d.max_speed, u.command_.max_speed > 0.0 ? u.command_.max_speed : d.max_speed);
    double wanted = u.command_.velocity;
    if (std::abs(wanted) > top) {
      wanted = std::copysign(top, wanted);
      saturated = true;
    }
    // The drive will not pull a cable in past its rated load.
    if (wanted > 0.0 && tensions_[k] > u.command_.max_tension && u.command_.max_tension > 0.0) {
      wanted = 0.0;
      saturated = true;
    }
    double dv = (wanted - u.velocity_) * std::min(1.0, dt / d.velocity_time_constant);
    const double most = d.max_acceleration * dt;
    if (std::abs(dv) > most) {
      dv = std::copysign(most, dv);
      saturated = true;
    }
    u.velocity_ += dv;
    u.position_ += u.velocity_ * dt;
    u.status_ = saturated ? control::MotorStatus::Saturated : control::MotorStatus::Enabled;
  }
  time_ += dt;
  ++steps_;
  ++since_solve_;
  for (int k = 0; k < size(); ++k) motors_[k] = arm_motor(k);
  PackStep result = PackStep::Moved;
  if (solve) {
    since_solve_ = 0;
    ++solves_;
    if (plant_.move_to(motors_, load()) == control::MoveStatus::Settled) {
      solved_motors_ = plant_.motors();
      tensions_ = plant_.state().tensions;
      sample_markers();
      result = PackStep::Solved;
    } else {
      ++failed_solves_;
      result = PackStep::NoEquilibrium;
    }
  }
  // Between solves each load cell follows its own cable's stretch.
  if (result != PackStep::Solved)
    for (int k = 0; k < size(); ++k)
      tensions_[k] = plant_.state().tensions[k] + stiffness_[k] * (motors_[k] - solved_motors_[k]);
  sample_sensors();
  return result;
}

}  // namespace slender::sim
