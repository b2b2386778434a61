#include "slender/control/closed_loop.hpp"

#include <fmt/format.h>

#include "slender/control/reference.hpp"
#include "slender/core/error.hpp"
#include "slender/core/units.hpp"

namespace slender::control {

namespace {
std::string mm(double m) { return fmt::format("{:.1f} mm", units::m_to_mm(m)); }
}  // namespace

const char* to_string(ClosedLoopStatus status) {
  switch (status) {
    case ClosedLoopStatus::Complete: return "complete";
    case ClosedLoopStatus::Collision: return "collision";
    case ClosedLoopStatus::RatedLoadExceeded: return "rated load exceeded";
    case ClosedLoopStatus::PlantFailed: return "no equilibrium";
  }
  return "?";
}

ClosedLoopResult run_closed_loop(const planning::InsertionPlanner& planner, const planning::InsertionResult& plan,
                                 ClosedLoopOptions options) {
  const model::RobotModel& model = planner.model();
  if (plan.steps.empty()) throw InvalidArgument("closed loop: the plan has no steps");
  // A plan that stopped early may end in a step whose statics failed: the loop plays up to it.
  const size_t playable = !plan.is_complete() && !plan.steps.back().has_statics ? plan.steps.size() - 1 : plan.steps.size();
  if (playable == 0) throw InvalidArgument("closed loop: the plan's only step has no statics (" + plan.message + ")");
  for (size_t i = 0; i < playable; ++i)
    if (const planning::InsertionStep& st = plan.steps[i]; !st.has_statics)
      throw InvalidArgument(fmt::format("closed loop: plan step {} (feed {}) has no statics; the loop needs the "
                                        "feedforward of every step (solve the statics every 1 mm)",
                                        st.index, mm(st.feed)));
  ShapeController controller(model, options.controller);

  if (!(options.from_feed >= 0.0) || options.from_feed > plan.steps[playable - 1].feed + 1e-9)
    throw InvalidArgument(fmt::format("closed loop: the start feed {} is not within the plan (0 … {})",
                                      mm(options.from_feed), mm(plan.steps[playable - 1].feed)));
  size_t begin = 0;
  while (plan.steps[begin].feed < options.from_feed - 1e-9) ++begin;
  // The arm starts at rest in the first step's equilibrium, solved on its own motor displacements.
  const planning::InsertionStep& first = plan.steps[begin];
  const statics::StaticsResult start = at_rest(planner, first, options.plant.statics);
  ClosedLoopResult result;
  result.markers = controller.markers();
  if (!start.is_converged()) {
    result.status = ClosedLoopStatus::PlantFailed;
    result.message = fmt::format("step {} (feed {}): the arm finds no equilibrium at the plan's displacements: {}",
                                 first.index, mm(first.feed), start.message);
    return result;
  }
  ArmPlant plant(model, start, first.directions, options.plant);

  // A section is corrected once its distal end is past the port's inner end: one still above the
  // port must enter it as planned, and bending it to move the tool would push it into the wall.
  // (Only once all of it is past, measured on the default scene: the loop then has almost nothing
  // to correct with in the c-turn and the C, docs/control.md.)
  const planning::Path& path = planner.path();
  const double port_arc = (planner.scene().port.inner_end_W() - path.point(0.0)).dot(path.tangent(0.0));
  std::vector<double> section_end_arc(model.section_count(), 0.0);
  for (int sec = 0; sec < model.section_count(); ++sec) {
    const model::Section& section = model.sections()[sec];
    section_end_arc[sec] = planner.disk_arcs()[section.first_joint + section.joint_count];
  }

  const int count = static_cast<int>(playable);
  for (int i = static_cast<int>(begin); i < count; ++i) {
    const planning::InsertionStep& st = plan.steps[i];
    if (options.progress) options.progress(i, count);
    const statics::Load load = planner.step_load(st.feed);
    ClosedLoopStep out;
    out.index = st.index;
    out.feed = st.feed;
    const int reversals_before = plant.reversals();
    // Every move is motion of the real arm: its least clearance over the step is the step's, and
    // a cable over its rating at any move is one.
    std::string over_rating;
    auto check = [&](const statics::StaticsResult& state) {
      const planning::Clearance c = planner.checker().clearance(planner.mount().disk_frames(st.feed, state.joint_angles));
      if (c.distance < out.clearance.distance) out.clearance = c;
      if (state.status == statics::Status::RatedLoadExceeded && over_rating.empty()) over_rating = state.message;
    };
    std::vector<bool> movable(model.section_count());
    for (int sec = 0; sec < model.section_count(); ++sec) movable[sec] = st.feed + section_end_arc[sec] >= port_arc;
    out.tracking = controller.track(plant, st.numbers, st.displacements, load, {}, check, movable);
    const std::string where = fmt::format("step {} (feed {})", out.index, mm(out.feed));
    if (out.tracking.cycles == 0) {
      // Not one move of this step found an equilibrium: the arm is still where the last step left
      // it, and there is no step to record.
      result.status = ClosedLoopStatus::PlantFailed;
      result.message = fmt::format("{}: {}", where, out.tracking.message);
      break;
    }
    out.reversals = plant.reversals() - reversals_before;
    const statics::StaticsResult& arm = plant.state();
    out.displacements = plant.motors();
    out.tensions = arm.tensions;
    out.joint_angles = arm.joint_angles;
    const auto frames = planner.mount().disk_frames(st.feed, arm.joint_angles);
    const planning::InsertionPlanner::Deviation dev = planner.deviation_of(frames, st.feed);
    out.deviation = dev.max;
    out.deviation_disk = dev.disk;
    out.p_WT = (frames.back() * model.X_LT()).translation();
    result.steps.push_back(std::move(out));
    const ClosedLoopStep& done = result.steps.back();
    if (done.tracking.is_plant_failed()) {
      result.status = ClosedLoopStatus::PlantFailed;
      result.message = fmt::format("{}: {}", where, done.tracking.message);
      break;
    }
    if (done.clearance.distance < options.collision_clearance) {
      result.status = ClosedLoopStatus::Collision;
      result.message = fmt::format("{}: collision of the {} with the {}: clearance {:.3f} mm", where,
                                   done.clearance.robot_part(), done.clearance.surface,
                                   units::m_to_mm(done.clearance.distance));
      break;
    }
    if (!over_rating.empty()) {
      result.status = ClosedLoopStatus::RatedLoadExceeded;
      result.message = fmt::format("{}: {}", where, over_rating);
      break;
    }
  }
  if (options.progress) options.progress(count, count);
  return result;
}

HoldResult hold_shape(const model::RobotModel& model, const kinematics::SectionConfiguration& configuration,
                      const statics::Load& load, const std::vector<statics::FrictionDirection>& directions,
                      ClosedLoopOptions options) {
  ShapeController controller(model, options.controller);
  HoldResult r;
  r.configuration = configuration;
  r.markers = controller.markers();
  r.open_loop = statics::solve_inverse(model, configuration, load, directions, options.plant.statics);
  const VectorX x = kinematics::configuration_numbers(model, configuration);
  r.targets = controller.targets_of(x);
  if (!r.open_loop.is_converged()) {
    r.tracking.status = TrackingStatus::PlantFailed;
    r.tracking.message = "the open loop's inverse statics: " + r.open_loop.message;
    return r;
  }
  ArmPlant plant(model, r.open_loop, directions, options.plant);
  r.tracking = controller.track(plant, x, r.open_loop.displacements, load, r.targets);
  r.arm = plant.state();
  r.motors = plant.motors();
  r.reversals = plant.reversals();
  return r;
}

ClosedLoopSummary summarize(const model::RobotModel& model, const ClosedLoopResult& result) {
  ClosedLoopSummary s;
  s.steps = static_cast<int>(result.steps.size());
  for (const ClosedLoopStep& st : result.steps) {
    const TrackingResult& t = st.tracking;
    if (t.error > s.worst_tracking_error) {
      s.worst_tracking_error = t.error;
      s.worst_tracking_step = st.index;
    }
    s.worst_first_move_error = std::max(s.worst_first_move_error, t.first_error);
    s.steps_not_met += !t.is_met();
    s.saturated_steps += t.saturated;
    s.cycles += t.cycles;
    s.reversals += st.reversals;
    if (st.deviation > s.worst_deviation.value) s.worst_deviation = {st.deviation, st.index, st.deviation_disk};
    if (!s.least_clearance || st.clearance.distance < s.least_clearance->value.distance)
      s.least_clearance = Extreme<planning::Clearance>{st.clearance, st.index, st.clearance.disk};
    for (int k = 0; k < st.tensions.size(); ++k)
      if (st.tensions[k] > s.peak_tension) {
        s.peak_tension = st.tensions[k];
        s.peak_tension_step = st.index;
        s.peak_tension_cable = model.cables()[k].name;
      }
  }
  return s;
}

}  // namespace slender::control
