#pragma once
/// The task scene (model-notes §6): an annular combustor around the engine axis, a straight
/// borescope port through the casing and the outer liner, the feed stage whose rigid tube carries
/// the arm's base along the port axis, the tool's working geometry, and optional obstacles.
/// Plain data in SI and the world frame W; validate_scene() checks it once, before any planning.
#include <string>
#include <vector>

#include "slender/core/paper.hpp"
#include "slender/core/types.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::planning {

/// The annulus between the inner and the outer liner, around the engine axis.
struct Combustor {
  Vector3 axis_point_W = Vector3::Zero();      ///< a point on the engine axis, in W [m]
  Vector3 axis_direction_W = Vector3::UnitX();  ///< engine axis direction, in W (normalised by validate)
  double midline_radius = 0.564;   ///< liner mid-line radius R_m [m]
  double annulus_height = 0.100;   ///< outer − inner liner radius [m]
  double axial_depth = 0.080;      ///< distance between the two axial walls, centred on the axis point [m]
  double inner_radius() const { return midline_radius - 0.5 * annulus_height; }  ///< [m]
  double outer_radius() const { return midline_radius + 0.5 * annulus_height; }  ///< [m]
};

/// A straight cylindrical channel through the casing and the outer liner.
struct Port {
  Vector3 entry_W = Vector3::Zero();            ///< axis point at the casing's outside, in W [m]
  Vector3 direction_W = -Vector3::UnitZ();      ///< unit axis direction, into the engine, in W
  double diameter = 0.016;   ///< [m]
  double length = 0.040;     ///< from the entry to where the axis pierces the outer liner [m]
  Vector3 inner_end_W() const { return entry_W + length * direction_W; }  ///< [m]
};

/// The linear feed stage and its rigid tube; the tube's distal end is the arm's base disk.
struct FeedStage {
  double tube_diameter = 0.0127;  ///< [m]
  double travel = 0.800;          ///< largest feed travel of the stage [m]
};

/// The tool's working geometry at the repair site.
struct ToolGeometry {
  double nozzle_offset = 0.030;  ///< nozzle ahead of the tool frame along its z axis [m]
  double stand_off = 0.020;      ///< nozzle to liner surface [m]
  double mass = paper::kToolMass;  ///< flame-spray unit, carried as the payload [kg]
};

/// Where the default repair patch lies on the outer liner (docs/planning.md, "Tool placement").
/// Its size and grid are the planner's (reach/mission flags); the scene says where the work is.
struct RepairPatch {
  /// Arc along the outer liner from the point radially outward of the tool at full insertion to
  /// the patch centre, positive the way the arm heads there (from the port towards the tip) [m].
  /// The default, −20 mm, centres the patch on the strip of the liner that the three tip sections
  /// can face at the stand-off with the body at full insertion (docs/planning.md).
  double circumferential_offset = -0.020;
};

/// Where the path's C runs in the annulus (docs/planning.md, "The C offset against the tool's sag").
/// Model-notes §6 puts it on the liner mid-line. Under the 125 g tool the arm's tip sections sag
/// towards the engine axis by 30–60 mm, so that a plan on the mid-line puts the loaded arm into
/// the inner liner; a C offset outwards by about that much keeps the loaded arm in the annulus.
/// The offset ramps in (a smoothstep in the radius) over `ramp` of arc, starting `start` of arc
/// after the c-turn, and holds from there.
struct CPath {
  double offset = 0.0;  ///< radial offset of the C from the mid-line, + outwards [m]
  /// c_path.offset_mm: auto — the offset is chosen from the loaded arm when the planning is set
  /// up (planning::choose_c_offset), and `offset` then holds the choice.
  bool auto_offset = false;
  double start = 0.050; ///< arc after the c-turn where the ramp begins [m]
  double ramp = 0.200;  ///< arc over which the offset ramps in [m]
};

enum class ObstacleKind { Cylinder, Plane, Box };

/// A solid obstacle. Cylinder: axis from `point_W` to `point2_W`, `radius`. Plane: the half-space
/// behind the plane through `point_W` with outward unit normal `normal_W` is solid. Box: centre
/// `point_W`, half extents `half_extents` along the axes of `R_WB`.
struct Obstacle {
  std::string name;
  ObstacleKind kind = ObstacleKind::Cylinder;
  Vector3 point_W = Vector3::Zero();   ///< [m]
  Vector3 point2_W = Vector3::Zero();  ///< [m] (cylinder)
  double radius = 0.0;                 ///< [m] (cylinder)
  Vector3 normal_W = Vector3::UnitZ(); ///< (plane)
  Vector3 half_extents = Vector3::Zero();  ///< [m] (box)
  Matrix3 R_WB = Matrix3::Identity();  ///< (box)
};

struct Scene {
  std::string name = "combustor";
  Combustor combustor;
  Port port;
  FeedStage feed;
  ToolGeometry tool;
  RepairPatch repair_patch;
  CPath c_path;
  std::vector<Obstacle> obstacles;
};

/// The scene of model-notes §6 for a robot whose first section has length `first_section_length`
/// (the port's offset from the engine's vertical centre-line is r_c = L₁/(π/2)).
Scene default_scene(double first_section_length = 0.055);

/// Distance of the port axis from the engine axis [m] (r_c of model-notes §6).
double port_offset(const Scene& scene);

/// How far past its length the port's bore reaches on its deepest side [m]: the bore ends where it
/// meets the outer liner, a curve that lies in the plane square to its axis only when the axis
/// passes through the engine's; offset by r_c the liner there is tilted by about r_c/R_o across
/// it (0.46 mm over the default port's radius).
double port_mouth_reach(const Scene& scene);

/// Checks the scene on its own: positive sizes, unit directions (normalised in place), the port
/// axis perpendicular to the engine axis, its inner end on the outer liner (within 1 mm), the feed
/// tube fitting the port, the repair patch's offset within half the outer liner's circumference.
/// @throws InvalidArgument naming the field.
void validate_scene(Scene& scene);

/// Checks that the robot can enter the scene at all: the port wider than the arm and the feed tube.
/// @throws InvalidArgument ("the port (ø… mm) is not wider than the arm (ø… mm)").
void check_robot_fits(const Scene& scene, const model::RobotModel& model);

}  // namespace slender::planning
