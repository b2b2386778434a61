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
  sample_sensors();
  sample_markers();
}

void SimulatedPack::sample_sensors() {
  const double q = options_.drive.encoder_resolution;
  for (int k = 0; k < size(); ++k) {
    SimulatedUnit& u = units_[k];
    u.reading_.encoder = q > 0.0 ? std::round(u.position_ / q) * q : u.position_;
    u.reading_.load_cell = tensions_[k] + u.offset_ + options_.drive.load_cell_noise * normal_(random_);
    u.reading_.sequence = static_cast<std::uint64_t>(steps_);
    u.reading_.time = time_;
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
  ++markers_.reading_.sequence;
  markers_.reading_.time = time_;
}

bool SimulatedPack::will_solve() const {
  if (since_solve_ + 1 >= options_.solve_every) return true;
  for (int k = 0; k < size(); ++k)
    if (std::abs(units_[k].position_ - solved_motors_[k]) > options_.solve_threshold) return true;
  return false;
}

PackStep SimulatedPack::step(double dt, const std::function<statics::Load()>& load) {
  const bool solve = will_solve();
  const DriveOptions& d = options_.drive;
  for (int k = 0; k < size(); ++k) {
    SimulatedUnit& u = units_[k];
    if (u.status_ == control::MotorStatus::Disabled || u.status_ == control::MotorStatus::Fault) {
      u.velocity_ = 0.0;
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
  for (int k = 0; k < size(); ++k) motors_[k] = units_[k].position_;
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
