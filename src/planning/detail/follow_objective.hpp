#pragma once
/// What TipFollower minimises at one feed: the disks' targets on the path and the port's clearance
/// as a penalty, in the carriage's frame F. Private to planning.
#include <vector>

#include "slender/core/types.hpp"
#include "slender/planning/tip_following.hpp"

namespace slender::planning::detail {

/// Penalty weight of the port clearance in the tip-following objective.
inline constexpr double kPortWeight = 1000.0;

struct FollowObjective {
  FollowObjective(const TipFollower& follower, double feed);
  const Port& port;
  std::vector<Vector3> targets;  ///< per disk, in F
  Vector3 entry;                 ///< the port's entry, in F
  double rho_allow = 0.0, half_thickness = 0.0, past_mouth = 0.0;
  /// How far the disk X reaches beyond the port's allowed radius (0 when clear), and along e_rho.
  double port_excess(const Isometry3& X, Vector3& e_rho) const;
  double cost(const std::vector<Isometry3>& X_FD) const;
};

}  // namespace slender::planning::detail
