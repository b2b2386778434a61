#pragma once
/// Tip-following at one feed (model-notes §6; paper ref. [19]): the 16-number section
/// configuration x (θ of each body section; the y- and x-bending sums θ·cos φ, θ·sin φ of each tip
/// section) that minimises
///   Σ_i |p_i(x) − path(s + ℓ_i)|²
/// over every disk i (ℓ_i its arc length from the base), within the joint limits (a box on x),
/// with the disks inside the port kept within its clearance: projected Levenberg–Marquardt on the
/// analytic disk Jacobians. The insertion planner calls it at every step, warm-started from the
/// step before; the kinematics is that of the arm on its FeedMount, in the carriage's frame F.
#include <vector>

#include "slender/core/types.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/planning/feed_mount.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/scene.hpp"

namespace slender::planning {

/// Joint angles as an affine function of the configuration numbers x (insertion.hpp):
/// q = q0 + S·(x − x0).
struct JointModel {
  VectorX q0, x0;
  MatrixX S;  ///< ∂q/∂x (coordinates × numbers)
  /// The joint angles of x under this model.
  VectorX joints(const VectorX& x) const { return q0 + S * (x - x0); }
};

struct TipFollowingOptions {
  int max_iterations = 50;        ///< Levenberg–Marquardt iterations per call
  double step_tolerance = 1e-10;  ///< stop when no configuration number moves more than this [rad]
};

class TipFollower {
 public:
  TipFollower() = default;
  TipFollower(FeedMount mount, Path path, Port port, TipFollowingOptions options = {});

  /// Improves x (the configuration numbers) in place at a feed; returns the cost Σ|r|² [m²].
  /// @param joints the joint model followed; nullptr: the even split.
  /// @param trust_radius with a joint model, how far each number may move from the model's x0 [rad]
  ///        (0: no limit).
  double follow(double feed, VectorX& x, const JointModel* joints = nullptr, double trust_radius = 0.0) const;
  /// The cost Σ|r|² (deviation and port penalty) of the disk frames X_FD (in F) at a feed [m²].
  double cost(double feed, const std::vector<Isometry3>& X_FD) const;

  const FeedMount& mount() const { return mount_; }
  const Path& path() const { return path_; }
  const Port& port() const { return port_; }
  /// Arc length of every disk from the base, ℓ_i (0 the base disk) [m].
  const std::vector<double>& disk_arcs() const { return disk_arc_; }
  /// The longest joint segment [m]: how far past the port's mouth it reaches.
  double longest_segment() const { return longest_segment_; }
  /// Configuration numbers → coordinates (the even split), and their box.
  const kinematics::EvenSplitMap& split() const { return split_; }

 private:
  FeedMount mount_;
  Path path_;
  Port port_;
  TipFollowingOptions options_;
  std::vector<double> disk_arc_;
  double longest_segment_ = 0.0;
  kinematics::EvenSplitMap split_;
};

}  // namespace slender::planning
