#pragma once
/// The arm on the feed stage (model-notes §6): the stage translates the arm's base along the
/// path's first, straight piece (the port axis). At feed 0 the base disk sits at path(0) with z
/// along the path's tangent and y towards the path's first turn, so that a positive section-1
/// bend follows the c-turn.
///
/// Frames: W the world; F the stage's carriage, which is W at feed 0 and moves with the feed,
/// X_WF(feed) = a translation by feed·direction_W. The base is fixed in F (X_FB = X_WB(0)), so the
/// kinematics of model() — the robot with that base — gives disk frames in F, and a point of the
/// scene (the path, the port) is seen from the arm at p_F = p_W − feed·direction_W.
#include <vector>

#include "slender/core/types.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/planning/path.hpp"

namespace slender::planning {

class FeedMount {
 public:
  FeedMount() = default;
  /// The robot mounted on the feed stage of `path` (its file's base pose is replaced).
  FeedMount(const model::RobotModel& robot, const Path& path);

  /// The robot with its base at X_FB: the model the statics solve, their frames F's.
  const model::RobotModel& model() const { return model_; }
  /// Unit direction in which a positive feed moves the base, in W.
  const Vector3& direction_W() const { return direction_W_; }
  /// The base disk's pose in W at a feed [m].
  Isometry3 X_WB(double feed) const;
  /// A point of W as the carriage sees it at a feed: p_F = p_W − feed·direction_W [m].
  Vector3 to_F(const Vector3& p_W, double feed) const { return p_W - feed * direction_W_; }
  /// A frame in F (e.g. the statics' tool frame) in W at a feed.
  Isometry3 to_W(Isometry3 X_F, double feed) const;
  /// Frames in F (e.g. the statics' disk frames) moved into W at a feed, in place.
  void to_W(std::vector<Isometry3>& X_FD, double feed) const;
  /// Disk frames in F at joint angles q ([0] the base disk).
  std::vector<Isometry3> disk_frames_F(const VectorX& q) const;
  /// Disk frames in W at a feed and joint angles q ([0] the base disk).
  std::vector<Isometry3> disk_frames(double feed, const VectorX& q) const;

 private:
  model::RobotModel model_;
  Vector3 direction_W_ = Vector3::UnitZ();
};

}  // namespace slender::planning
