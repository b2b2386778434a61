#pragma once
/// The insertion path (model-notes §6): an arc-length-parametrised curve in W made of straight
/// pieces and circular arcs. From the scene: down the port axis and on into the annulus to the
/// level R_m + r_c above the engine axis, a +90° c-turn of radius r_c ending tangent to the liner
/// mid-line at its top, then the C along the mid-line towards the engine axis. Or a polyline of
/// waypoints (a recorded tip trajectory). σ = 0 is where the arm's base sits at feed 0; the path
/// ends where the tip sits at full insertion, so full insertion is length() − arm length.
#include <string>
#include <vector>

#include "slender/core/types.hpp"
#include "slender/planning/scene.hpp"

namespace slender::planning {

/// One piece: a straight line (radius 0) or a circular arc.
struct PathPiece {
  double start = 0.0;    ///< σ at the piece's start [m]
  double length = 0.0;   ///< [m]
  Vector3 origin_W = Vector3::Zero();   ///< start point [m]
  Vector3 tangent_W = Vector3::UnitZ(); ///< unit tangent at the start
  Vector3 normal_W = Vector3::Zero();   ///< (arc) unit vector from the start point towards the centre
  double radius = 0.0;   ///< (arc) [m]; 0 for a line
  std::string name;      ///< "port axis", "c-turn", "mid-line C", "waypoints"
};

class Path {
 public:
  Path() = default;
  explicit Path(std::vector<PathPiece> pieces);

  double length() const { return length_; }
  const std::vector<PathPiece>& pieces() const { return pieces_; }
  /// Point at σ (clamped to [0, length] and extended straight beyond the ends) [m].
  Vector3 point(double sigma) const;
  /// Unit tangent at σ.
  Vector3 tangent(double sigma) const;
  /// Curvature at σ [1/m] (0 on lines).
  double curvature(double sigma) const;
  /// Index of the piece holding σ.
  int piece_at(double sigma) const;
  /// Distance from p to the path, searching pieces within ±window of σ = hint [m]; also the σ found.
  double distance(const Vector3& p, double hint, double window, double* sigma_found = nullptr) const;

 private:
  std::vector<PathPiece> pieces_;
  double length_ = 0.0;
};

/// The scene's path for an arm of length `arm_length` [m] (model-notes §6).
/// @throws InvalidArgument when the scene cannot hold it (e.g. the feed stage cannot reach it).
Path path_from_scene(const Scene& scene, double arm_length);

/// A polyline through waypoints in W [m] (at least two, no two consecutive equal).
/// Its curvature is the turning angle at each vertex over the mean of the adjacent pieces.
/// @throws InvalidArgument.
Path path_from_waypoints(const std::vector<Vector3>& waypoints_W);

}  // namespace slender::planning
