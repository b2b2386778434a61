#include "slender/planning/c_offset.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/path.hpp"

namespace slender::planning {

COffsetChoice choose_c_offset(const model::RobotModel& robot, const Scene& scene, const InsertionOptions& options,
                              int statics_every) {
  if (statics_every < 1) throw InvalidArgument(fmt::format("c_path.offset_mm auto: statics every {} steps", statics_every));
  if (!options.with_statics)
    throw InvalidArgument("c_path.offset_mm auto: the offset is chosen from the loaded arm, which needs the statics");
  Scene midline = scene;
  midline.c_path.offset = 0.0;
  midline.c_path.auto_offset = false;
  const Path path = path_from_scene(midline, robot.total_length());
  const SceneDistanceChecker checker(midline, robot);
  InsertionOptions o = options;
  o.statics_every = statics_every;
  o.follow_loaded_shape = false;
  o.progress = {};
  o.final_feed = std::numeric_limits<double>::quiet_NaN();  // the whole C, whatever the run's own end
  const InsertionPlanner planner(robot, midline, path, checker, o);
  const InsertionResult plan = planner.insert();
  // Where the C's offset applies in full: past the c-turn, its start and its ramp.
  double c_start = -1.0;
  for (const PathPiece& piece : path.pieces())
    if (piece.name == "c-turn") c_start = piece.start + piece.length;
  if (c_start < 0.0) throw InvalidArgument("c_path.offset_mm auto: the scene's path has no c-turn");
  const double full_from = c_start + scene.c_path.start + scene.c_path.ramp;
  const double tool_arc = planner.disk_arcs().back();
  const Combustor& c = scene.combustor;
  COffsetChoice choice;
  choice.plan_reached = plan.steps.empty() ? 0.0 : plan.steps.back().feed;
  double sum = 0.0;
  choice.least_sag = std::numeric_limits<double>::infinity();
  choice.largest_sag = -std::numeric_limits<double>::infinity();
  for (const InsertionStep& step : plan.steps) {
    if (!step.has_statics || step.feed + tool_arc < full_from) continue;
    const Vector3 p = (planner.disk_frames(step.feed, step.statics_joint_angles).back() * planner.model().X_LT()).translation();
    const Vector3 w = p - c.axis_point_W;
    const double radius = (w - c.axis_direction_W.dot(w) * c.axis_direction_W).norm();
    const double sag = c.midline_radius - radius;  // + towards the engine axis
    sum += sag;
    choice.least_sag = std::min(choice.least_sag, sag);
    choice.largest_sag = std::max(choice.largest_sag, sag);
    if (choice.samples == 0) choice.from_feed = step.feed;
    choice.to_feed = step.feed;
    ++choice.samples;
  }
  if (choice.samples == 0)
    throw InvalidArgument(fmt::format("c_path.offset_mm auto: the plan on the liner's mid-line stopped at {:.1f} mm of feed, "
                                      "before the C's offset applies in full ({}); give the offset in mm",
                                      units::m_to_mm(choice.plan_reached), plan.message));
  choice.offset = sum / choice.samples;
  if (!(std::abs(choice.offset) < 0.5 * c.annulus_height))
    throw InvalidArgument(fmt::format("c_path.offset_mm auto: the loaded tool sags {:.1f} mm, beyond the annulus (±{:.1f} mm)",
                                      units::m_to_mm(choice.offset), units::m_to_mm(0.5 * c.annulus_height)));
  return choice;
}

}  // namespace slender::planning
