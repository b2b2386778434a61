#pragma once
/// What the controller follows, cycle by cycle: a shape held (HoldReference) or a planned insertion
/// played forward or backward at a fixed number of cycles per plan step (PlanReference), each step's
/// numbers, feedforward displacements and tensions interpolated linearly in between.
#include <cstdint>
#include <string>
#include <vector>

#include "slender/control/cycle_controller.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/placement.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::control {

class ReferenceSource {
 public:
  virtual ~ReferenceSource() = default;
  /// The cycles the reference lasts.
  virtual std::int64_t cycles() const = 0;
  /// Writes cycle `cycle`'s reference into `reference` (sized by CycleController::make_input; no allocation).
  virtual void reference(std::int64_t cycle, ControlReference& reference) const = 0;
  /// The arm's load at cycle `cycle` (a channel's entry moves with the feed).
  virtual statics::Load load(std::int64_t cycle) const = 0;
  /// The stretch of the mission cycle `cycle` is in ("port", "c-turn", "C", "work site", "hold").
  virtual const char* stretch(std::int64_t cycle) const = 0;
  /// Whether the tool's error counts at this cycle (false while the tool is still in the port).
  virtual bool is_judged(std::int64_t cycle) const = 0;
  /// Where the tool should be at cycle `cycle`, in the model's frame [m]: what a run is judged against.
  virtual Vector3 tool_target(std::int64_t cycle) const = 0;
};

/// The tool point (the last disk's frame moved by the tool's X_LT) at joint angles q [m].
Vector3 tool_point(const model::RobotModel& model, const VectorX& q);

/// What a plan's markers are steered to: the plan's loaded arm (the statics' joint split under its
/// payload, the arm the plan checked for clearance) or the even split of its numbers (the
/// segment-scaled shape itself, which the loaded arm hangs below).
enum class TargetShape { Loaded, EvenSplit };
const char* to_string(TargetShape target);
/// "loaded" or "even". @throws InvalidArgument naming the word.
TargetShape parse_target_shape(const std::string& word);

/// One shape held for `cycles` cycles.
class HoldReference final : public ReferenceSource {
 public:
  /// @throws InvalidArgument for sizes that do not fit the model.
  HoldReference(const model::RobotModel& model, VectorX numbers, VectorX displacements, VectorX tensions,
                statics::Load load, std::int64_t cycles);
  std::int64_t cycles() const override { return cycles_; }
  void reference(std::int64_t cycle, ControlReference& reference) const override;
  statics::Load load(std::int64_t) const override { return load_; }
  const char* stretch(std::int64_t) const override { return "hold"; }
  bool is_judged(std::int64_t) const override { return true; }
  Vector3 tool_target(std::int64_t) const override { return tool_; }

 private:
  ControlReference reference_;
  statics::Load load_;
  std::int64_t cycles_;
  Vector3 tool_;  ///< the shape's tool point [m]
};

/// The arm at rest in a plan step's open-loop equilibrium: the forward statics on the step's own
/// motor displacements, from its statics' joint angles (check is_converged()).
statics::StaticsResult at_rest(const planning::InsertionPlanner& planner, const planning::InsertionStep& step,
                               const statics::Options& options);

enum class PlayDirection { Insert, Retract };

/// A plan with statics at every step, played at `cycles_per_step` cycles per step, then held at its
/// last step (the work site) for `hold_cycles`. Retract plays the steps backward from the last
/// (with the insertion's feedforward: its friction directions are the insertion's), then holds at
/// the first. A retraction plan (InsertionResult::retraction: its steps already in retraction order,
/// with the friction of retraction) is played in its own order either way. Only sections whose
/// distal end is past the port's inner end are movable. The markers' targets and the tool's are
/// those of `target` (TargetShape), interpolated between steps as the rest.
class PlanReference final : public ReferenceSource {
 public:
  /// Plays the steps from the first at or past `from_feed` [m] to the end (insert), or from the end
  /// back to it (retract). `shape` gives the markers whose targets are written. `placement` (a
  /// complete one, or null): its moves played after an insertion's last step at its feed (stretch
  /// "placement"), then the hold. Their targets (TargetShape::Loaded) go over from each move's
  /// own loaded arm to the reach's loaded pose, so that the hold keeps the tool where the reach put
  /// it over the patch (the moves' statics, with the friction of the motion, hang it a few mm
  /// elsewhere). Plan and placement are kept by reference: they must outlive the reference.
  /// @throws InvalidArgument for a plan without statics at every step, or cycles_per_step < 1.
  PlanReference(const planning::InsertionPlanner& planner, const planning::InsertionResult& plan,
                PlayDirection direction, std::int64_t cycles_per_step, std::int64_t hold_cycles, double from_feed,
                const ShapeController& shape, TargetShape target = TargetShape::Loaded,
                const planning::Placement* placement = nullptr);
  std::int64_t cycles() const override { return cycles_; }
  void reference(std::int64_t cycle, ControlReference& reference) const override;
  statics::Load load(std::int64_t cycle) const override;
  const char* stretch(std::int64_t cycle) const override;
  bool is_judged(std::int64_t cycle) const override;
  Vector3 tool_target(std::int64_t cycle) const override;
  /// The plan step the arm starts at (at rest in its open-loop equilibrium).
  const planning::InsertionStep& first_step() const;
  /// The feed at cycle `cycle` [m].
  double feed(std::int64_t cycle) const;

 private:
  const planning::InsertionPlanner& planner_;
  std::vector<const planning::InsertionStep*> steps_;  ///< the steps in playing order
  int planned_steps_ = 0;  ///< of them, the plan's (the placement's follow)
  /// Per step in playing order: the markers' targets and the tool's [m].
  std::vector<std::vector<Vector3>> marker_targets_;
  std::vector<Vector3> tool_targets_;
  bool has_targets_ = false;  ///< the markers steered to marker_targets_ (TargetShape::Loaded)
  PlayDirection direction_;
  std::int64_t cycles_per_step_, hold_cycles_, cycles_;
  double port_arc_ = 0.0, tool_arc_ = 0.0;
  std::vector<double> section_end_arc_;
  /// The playing-order segment and its fraction at a cycle.
  void locate(std::int64_t cycle, int& segment, double& t) const;
};

}  // namespace slender::control
