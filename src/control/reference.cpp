#include "slender/control/reference.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/statics/solvers.hpp"

namespace slender::control {

Vector3 tool_point(const model::RobotModel& model, const VectorX& q) {
  const kinematics::KinematicsResult kin = kinematics::forward(model, q);
  return (kin.X_WD.back() * model.X_LT()).translation();
}

const char* to_string(TargetShape target) { return target == TargetShape::Loaded ? "loaded" : "even"; }

TargetShape parse_target_shape(const std::string& word) {
  if (word == "loaded") return TargetShape::Loaded;
  if (word == "even") return TargetShape::EvenSplit;
  throw InvalidArgument(fmt::format("the target shape must be 'loaded' or 'even', got '{}'", word));
}

HoldReference::HoldReference(const model::RobotModel& model, VectorX numbers, VectorX displacements, VectorX tensions,
                             statics::Load load, std::int64_t cycles)
    : load_(std::move(load)), cycles_(cycles) {
  if (numbers.size() != model.dof() || displacements.size() != model.cable_count() ||
      tensions.size() != model.cable_count())
    throw InvalidArgument("hold reference: the numbers, displacements or tensions do not fit the robot");
  if (cycles < 1) throw InvalidArgument(fmt::format("hold reference: {} cycles", cycles));
  reference_.numbers = std::move(numbers);
  reference_.displacements = std::move(displacements);
  reference_.tensions = std::move(tensions);
  reference_.movable.assign(model.section_count(), true);
  tool_ = tool_point(model, kinematics::even_split_map(model).joints(reference_.numbers));
}

void HoldReference::reference(std::int64_t, ControlReference& reference) const {
  reference.numbers = reference_.numbers;
  reference.displacements = reference_.displacements;
  reference.tensions = reference_.tensions;
  std::copy(reference_.movable.begin(), reference_.movable.end(), reference.movable.begin());
  reference.feed = 0.0;
}

statics::StaticsResult at_rest(const planning::InsertionPlanner& planner, const planning::InsertionStep& step,
                               const statics::Options& options) {
  statics::StaticsResult start;
  start.joint_angles = step.statics_joint_angles;
  start.tensions = step.tensions;
  return statics::solve_forward_displacement(planner.model(), step.displacements, planner.step_load(step.feed),
                                             step.directions, start, options);
}

PlanReference::PlanReference(const planning::InsertionPlanner& planner, const planning::InsertionResult& plan,
                             PlayDirection direction, std::int64_t cycles_per_step, std::int64_t hold_cycles,
                             double from_feed, const ShapeController& shape, TargetShape target,
                             const planning::Placement* placement)
    : planner_(planner), direction_(direction), cycles_per_step_(cycles_per_step), hold_cycles_(hold_cycles) {
  if (cycles_per_step < 1) throw InvalidArgument(fmt::format("plan reference: {} cycles per step", cycles_per_step));
  if (hold_cycles < 0) throw InvalidArgument(fmt::format("plan reference: {} hold cycles", hold_cycles));
  // A plan that stopped early may end in a step whose statics failed: it is played up to there.
  size_t playable = plan.steps.size();
  if (playable > 0 && !plan.is_complete() && !plan.steps.back().has_statics) --playable;
  if (playable == 0) throw InvalidArgument("plan reference: the plan has no step with statics");
  for (size_t i = 0; i < playable; ++i)
    if (!plan.steps[i].has_statics)
      throw InvalidArgument(fmt::format("plan reference: plan step {} (feed {:.1f} mm) has no statics; the loop needs "
                                        "the feedforward of every step",
                                        plan.steps[i].index, plan.steps[i].feed * 1e3));
  // A retraction plan's feeds fall from full insertion: the same filter keeps its steps from the
  // start down to from_feed, in its own order.
  std::vector<int> steps;
  for (size_t i = 0; i < playable; ++i)
    if (plan.steps[i].feed >= from_feed - 1e-9) steps.push_back(static_cast<int>(i));
  if (steps.empty())
    throw InvalidArgument(fmt::format("plan reference: the start feed {:.1f} mm is past the plan's deepest ({:.1f} mm)",
                                      from_feed * 1e3,
                                      std::max(plan.steps.front().feed, plan.steps[playable - 1].feed) * 1e3));
  if (direction == PlayDirection::Retract && !plan.retraction) std::reverse(steps.begin(), steps.end());
  for (const int i : steps) steps_.push_back(&plan.steps[i]);
  planned_steps_ = static_cast<int>(steps_.size());
  if (placement) {
    if (direction != PlayDirection::Insert || plan.retraction)
      throw InvalidArgument("plan reference: a tool placement follows an insertion only");
    if (!placement->is_complete() || placement->moves.empty() || !placement->reach.has_statics)
      throw InvalidArgument("plan reference: the tool placement is not complete: " + placement->message);
    for (const planning::InsertionStep& step : placement->moves) steps_.push_back(&step);
  }
  for (const planning::InsertionStep* p : steps_) {
    const planning::InsertionStep& step = *p;
    const VectorX q = target == TargetShape::Loaded ? step.statics_joint_angles : shape.split().joints(step.numbers);
    marker_targets_.push_back(shape.measure(q));
    tool_targets_.push_back(tool_point(planner.model(), q));
  }
  if (placement && target == TargetShape::Loaded) {
    // The moves' targets take over the reach's pose by shares: all of it at the last move.
    const int moves = static_cast<int>(placement->moves.size());
    const std::vector<Vector3> goal = shape.measure(placement->reach.statics.joint_angles);
    const std::vector<Vector3> last = marker_targets_.back();
    const Vector3 goal_tool = tool_point(planner.model(), placement->reach.statics.joint_angles);
    const Vector3 last_tool = tool_targets_.back();
    for (int i = 1; i <= moves; ++i) {
      const double share = static_cast<double>(i) / moves;
      const size_t at = static_cast<size_t>(planned_steps_ + i - 1);
      for (size_t m = 0; m < goal.size(); ++m) marker_targets_[at][m] += share * (goal[m] - last[m]);
      tool_targets_[at] += share * (goal_tool - last_tool);
    }
  }
  has_targets_ = target == TargetShape::Loaded;
  cycles_ = static_cast<std::int64_t>(steps_.size() - 1) * cycles_per_step_ + hold_cycles_ + 1;
  const planning::Path& path = planner.path();
  port_arc_ = (planner.scene().port.inner_end_W() - path.point(0.0)).dot(path.tangent(0.0));
  tool_arc_ = planner.disk_arcs().back();
  const model::RobotModel& model = planner.model();
  section_end_arc_.resize(model.section_count());
  for (int s = 0; s < model.section_count(); ++s) {
    const model::Section& section = model.sections()[s];
    section_end_arc_[s] = planner.disk_arcs()[section.first_joint + section.joint_count];
  }
}

const planning::InsertionStep& PlanReference::first_step() const { return *steps_.front(); }

void PlanReference::locate(std::int64_t cycle, int& segment, double& t) const {
  const std::int64_t last = static_cast<std::int64_t>(steps_.size()) - 1;
  const std::int64_t played = std::clamp<std::int64_t>(cycle, 0, last * cycles_per_step_);
  segment = static_cast<int>(std::min<std::int64_t>(played / cycles_per_step_, std::max<std::int64_t>(last - 1, 0)));
  t = last == 0 ? 0.0 : static_cast<double>(played - segment * cycles_per_step_) / static_cast<double>(cycles_per_step_);
}

double PlanReference::feed(std::int64_t cycle) const {
  int s;
  double t;
  locate(cycle, s, t);
  const double a = steps_[s]->feed;
  const double b = steps_.size() > 1 ? steps_[s + 1]->feed : a;
  return a + t * (b - a);
}

void PlanReference::reference(std::int64_t cycle, ControlReference& reference) const {
  int s;
  double t;
  locate(cycle, s, t);
  const planning::InsertionStep& a = *steps_[s];
  const planning::InsertionStep& b = steps_.size() > 1 ? *steps_[s + 1] : a;
  // Written element by element: the reference is assigned every cycle without allocating.
  for (int k = 0; k < reference.numbers.size(); ++k) reference.numbers[k] = a.numbers[k] + t * (b.numbers[k] - a.numbers[k]);
  for (int k = 0; k < reference.displacements.size(); ++k) {
    reference.displacements[k] = a.displacements[k] + t * (b.displacements[k] - a.displacements[k]);
    reference.tensions[k] = a.tensions[k] + t * (b.tensions[k] - a.tensions[k]);
  }
  reference.feed = a.feed + t * (b.feed - a.feed);
  reference.has_targets = has_targets_;
  if (has_targets_) {
    const std::vector<Vector3>& pa = marker_targets_[s];
    const std::vector<Vector3>& pb = marker_targets_[steps_.size() > 1 ? s + 1 : s];
    for (size_t i = 0; i < reference.targets.size() && i < pa.size(); ++i) reference.targets[i] = pa[i] + t * (pb[i] - pa[i]);
  }
  for (size_t sec = 0; sec < reference.movable.size(); ++sec)
    reference.movable[sec] = reference.feed + section_end_arc_[sec] >= port_arc_;
}

statics::Load PlanReference::load(std::int64_t cycle) const { return planner_.step_load(feed(cycle)); }

Vector3 PlanReference::tool_target(std::int64_t cycle) const {
  int s;
  double t;
  locate(cycle, s, t);
  const Vector3& a = tool_targets_[s];
  const Vector3& b = tool_targets_[steps_.size() > 1 ? s + 1 : s];
  return a + t * (b - a);
}

bool PlanReference::is_judged(std::int64_t cycle) const { return feed(cycle) + tool_arc_ >= port_arc_; }

const char* PlanReference::stretch(std::int64_t cycle) const {
  const std::int64_t last = static_cast<std::int64_t>(steps_.size() - 1) * cycles_per_step_;
  if (cycle > last) return direction_ == PlayDirection::Insert ? "work site" : "out";
  if (cycle > static_cast<std::int64_t>(planned_steps_ - 1) * cycles_per_step_) return "placement";
  const double sigma = feed(cycle) + tool_arc_;
  if (sigma < port_arc_) return "port";
  const planning::Path& path = planner_.path();
  // The C is every piece after the c-turn: the mid-line C, an offset's ramp and the offset C.
  const int piece = path.piece_at(sigma);
  for (int i = 0; i <= piece; ++i)
    if (path.pieces()[i].name == "c-turn") return i == piece ? "c-turn" : "C";
  return "port";
}

}  // namespace slender::control
