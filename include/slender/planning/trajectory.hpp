#pragma once
/// Time parametrisation of a plan for the controller: the feed advances at a given speed, slowed
/// on any stretch where a cable would exceed its motor speed limit, and every cable's motor
/// displacement is interpolated linearly between the plan's statics steps (its knots), so that a
/// cable's velocity is constant on each stretch and never above the limit. Sampled at a fixed rate
/// (t = k/rate), plus the end point when it falls between two samples.
#include <vector>

#include "slender/core/types.hpp"
#include "slender/planning/insertion.hpp"

namespace slender::planning {

struct TrajectoryOptions {
  double feed_speed = 0.005;        ///< nominal feed speed [m/s]
  double max_cable_speed = 0.005;   ///< motor speed limit of every cable [m/s]
  double rate = 1000.0;             ///< samples per second [Hz]
  /// @throws InvalidArgument.
  void validate() const;
};

struct Trajectory {
  std::vector<double> knot_time;   ///< time of each knot [s]
  std::vector<double> knot_feed;   ///< [m]
  std::vector<int> knot_step;      ///< the plan step of each knot
  std::vector<double> time;        ///< sample times [s]
  std::vector<double> feed;        ///< feed position [m]
  std::vector<double> feed_speed;  ///< [m/s]
  MatrixX displacement;            ///< samples × cables [m], + pulling in
  MatrixX velocity;                ///< samples × cables [m/s]
  double duration = 0.0;           ///< [s]
  int slowed_stretches = 0;        ///< stretches where a cable's limit slowed the feed
  double peak_cable_speed = 0.0;   ///< [m/s]
};

/// Whether `plan` has the two or more steps with statics that time_parametrise() needs.
bool can_time_parametrise(const InsertionResult& plan);

/// @throws InvalidArgument when the plan has fewer than two steps with statics.
Trajectory time_parametrise(const InsertionResult& plan, const TrajectoryOptions& options = {});

}  // namespace slender::planning
