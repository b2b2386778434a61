#pragma once
/// Clearance between the robot and the scene (model-notes §6).
///
/// The robot: every disk is a cylinder of its outer diameter and thickness, centred at its disk
/// frame with its axis along the frame's z; the backbone between two adjacent disk centres is a
/// swept tube of the arm's outer diameter, taken as a capsule (the chord between the centres,
/// swept by a sphere — the arc's sagitta over one segment is below 0.1 mm); the feed tube is a
/// capsule from the base up the port axis. The scene's surfaces: the port wall (the robot inside),
/// the outer liner and the casing around the port (the robot inside the outer liner radius, except
/// in the port's channel), the inner liner (outside its radius), the two axial walls, and every
/// obstacle. A clearance is the least distance between them, negative for a penetration.
///
/// Exactness: capsules against cylinders about an axis and against planes are exact (the radial
/// distance is convex along a segment); disks against cylinders are evaluated on their rim circles
/// (16 samples each, refined by a parabola through the best three: error below 1 µm); cylinder
/// obstacles are taken as capsules of their radius, boxes are checked at a capsule's ends and middle.
#include <memory>
#include <string>
#include <vector>

#include "slender/core/types.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/planning/scene.hpp"

namespace slender::planning {

/// The least clearance found and the pair that has it.
struct Clearance {
  double distance = 1e9;   ///< [m]; negative: penetration
  std::string surface;     ///< "port wall", "outer liner", "inner liner", "front axial wall", "rear axial wall", obstacle name
  int disk = -1;           ///< disk index (0 the base disk) of the robot part; -1 the feed tube
  bool is_backbone = false;  ///< the tube between disk−1 and disk rather than the disk itself
  int section = -1;        ///< 0-based section of the part; -1 the feed tube
  /// "disk 37 (section 5)", "backbone between disks 36 and 37 (section 5)", "feed tube".
  std::string robot_part() const;
};

/// What the planner asks: the least clearance of the robot at disk frames X_WD (in W; [0] the base).
class DistanceChecker {
 public:
  virtual ~DistanceChecker() = default;
  virtual Clearance clearance(const std::vector<Isometry3>& X_WD) const = 0;
};

/// The scene's own checker.
class SceneDistanceChecker final : public DistanceChecker {
 public:
  /// @param feed_tube_length length of the feed tube's capsule behind the base [m].
  SceneDistanceChecker(const Scene& scene, const model::RobotModel& model, double feed_tube_length = 0.06);
  Clearance clearance(const std::vector<Isometry3>& X_WD) const override;

 private:
  Scene scene_;
  std::vector<int> disk_section_;
  std::vector<double> disk_radius_, disk_half_thickness_;
  double tube_radius_ = 0.0;     ///< of the backbone capsules [m]
  double feed_radius_ = 0.0;
  double port_mouth_reach_ = 0.0;  ///< how far past its length the bore's wall reaches (port_mouth_reach) [m]
  double feed_length_ = 0.0;
};

}  // namespace slender::planning
