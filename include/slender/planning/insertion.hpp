#pragma once
/// Tip-following insertion and retraction through the port (model-notes §6; paper ref. [19]).
///
/// The feed stage moves the arm's base along the path's first, straight piece (the port axis):
/// at feed s the base disk sits at path(s) with z along the path's tangent and y towards the
/// path's first turn, so that a positive section-1 bend follows the c-turn. At every step the
/// 16-number section configuration x (θ of each body section; the y- and x-bending sums
/// θ·cos φ, θ·sin φ of each tip section) minimises
///   Σ_i |p_i(x) − path(s + ℓ_i)|²
/// over every disk i (ℓ_i its arc length from the base), with the joints split evenly in each
/// section (kinematics::joints_from_sections), within the joint limits (a box on x): projected
/// Levenberg–Marquardt on the analytic disk Jacobians, warm-started from the previous step.
/// Then the clearance to the scene (an injected DistanceChecker) and, through
/// statics::solve_inverse with the tool's payload, the 29 tensions and motor displacements,
/// each cable's friction direction following the sign of its displacement rate (model-notes §3).
/// A collision, a rated load exceeded, a joint beyond its interlock or a statics solve that does
/// not converge stops the plan with a status naming step, feed, section and surface; the steps
/// up to there are kept (a partial result).
#include <functional>
#include <string>
#include <vector>

#include "slender/kinematics/configuration.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/scene.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::planning {

struct InsertionOptions {
  double step = 0.001;          ///< feed step [m]
  double payload_mass = 0.125;  ///< tool payload carried through the insertion [kg]
  bool with_statics = true;     ///< solve the tensions
  /// Solve the statics every this many steps (and at the last): 1 = every step. The steps between
  /// carry the shape and clearance only; the trajectory interpolates the displacements between.
  int statics_every = 1;
  int max_iterations = 50;      ///< Levenberg–Marquardt iterations per step
  double step_tolerance = 1e-10;  ///< stop when no configuration number moves more than this [rad]
  double collision_clearance = 0.0;  ///< a clearance below this is a collision [m]
  /// Where the feed stops; NaN: full insertion (tip at the path's end).
  double final_feed = std::numeric_limits<double>::quiet_NaN();
  statics::Options statics;     ///< defaults: stability not checked (a plan solves hundreds of shapes)
  /// Progress: (step, step count).
  std::function<void(int, int)> progress;
  InsertionOptions() { statics.stability = statics::StabilityCheck::None; }
  /// @throws InvalidArgument.
  void validate() const;
};

/// One step of a plan.
struct InsertionStep {
  int index = 0;
  double feed = 0.0;                               ///< [m]
  kinematics::SectionConfiguration configuration;  ///< the 16 numbers
  VectorX joint_angles;                            ///< even split of the configuration [rad]
  double max_deviation = 0.0;                      ///< largest disk distance from the path [m]
  int deviation_disk = 0;                          ///< where (disk index, 0 the base)
  int deviation_section = 0;                       ///< 0-based
  double rms_deviation = 0.0;                      ///< [m]
  Clearance clearance;                             ///< least clearance to the scene
  Vector3 p_WT = Vector3::Zero();                  ///< tool position (kinematic) [m]
  bool has_statics = false;
  VectorX tensions;                                ///< [N]
  VectorX displacements;                           ///< [m], + pulling in
  VectorX statics_joint_angles;                    ///< the statics' real split [rad]
  /// Least clearance of the loaded arm: the statics' joint split rather than the even split the
  /// tip-following optimises (reported, not yet planned on; docs/planning.md, known limit).
  Clearance loaded_clearance;
  std::vector<statics::FrictionDirection> directions;
  int statics_iterations = 0;
  /// The statics found no equilibrium with the friction directions of this step's displacement rates,
  /// so the cables that would reverse kept the last step's direction (docs/planning.md).
  bool deferred_flips = false;
};

enum class PlanStatus {
  Complete,
  Collision,
  RatedLoadExceeded,
  JointLimit,
  StaticsFailed,
};
const char* to_string(PlanStatus status);

struct InsertionResult {
  PlanStatus status = PlanStatus::Complete;
  std::string message;     ///< empty when complete; else names step, feed, section and surface/cable
  bool retraction = false;
  double full_feed = 0.0;  ///< feed at full insertion [m]
  std::vector<InsertionStep> steps;  ///< in the order played; up to and including a failed step
  bool is_complete() const { return status == PlanStatus::Complete; }
};

/// The largest values over a plan.
struct PlanSummary {
  double feed_travel = 0.0;  ///< [m]
  double worst_deviation = 0.0;
  int worst_deviation_step = 0, worst_deviation_disk = 0, worst_deviation_section = 0;
  double least_clearance = 1e9;
  int least_clearance_step = 0;
  Clearance least_clearance_where;
  /// The same for the loaded arm over the steps with statics (1e9 when none).
  double least_loaded_clearance = 1e9;
  int least_loaded_clearance_step = 0;
  Clearance least_loaded_clearance_where;
  int loaded_collision_steps = 0;  ///< steps whose loaded arm is below zero clearance
  struct StagePeak {
    std::string stage;
    double tension = 0.0;  ///< [N]
    double rated_load = 0.0;  ///< least rated load of the stage's cables [N]
    std::string cable;
    int step = 0;
  };
  std::vector<StagePeak> peaks;  ///< per stage ("body", "tip"), when statics were solved
};
PlanSummary summarize(const model::RobotModel& model, const InsertionResult& result);

class InsertionPlanner {
 public:
  /// @param model the robot (its file's base is replaced by the feed's).
  /// @param checker kept by reference; must outlive the planner.
  /// @throws InvalidArgument when the robot does not fit the scene or the options are bad.
  InsertionPlanner(const model::RobotModel& model, const Scene& scene, Path path, const DistanceChecker& checker,
                   InsertionOptions options = {});

  /// Feed 0 → full insertion (or options.final_feed).
  InsertionResult insert() const;
  /// The insertion's shapes in reverse order, its statics re-solved with the friction of retraction.
  InsertionResult retract(const InsertionResult& insertion) const;

  /// The robot mounted on the feed at feed 0 (base pose from the scene's feed, not the robot file).
  const model::RobotModel& model() const { return model_; }
  const Path& path() const { return path_; }
  const Scene& scene() const { return scene_; }
  /// The clearance checker the planner was given.
  const DistanceChecker& checker() const { return checker_; }
  double full_feed() const { return full_feed_; }
  /// Base disk pose at feed s.
  Isometry3 X_WB(double feed) const;
  /// Disk frames in W at feed s and joint angles q.
  std::vector<Isometry3> disk_frames(double feed, const VectorX& q) const;
  /// Tip-following at one feed: improves x (16 numbers, see the header) in place; returns the cost Σ|r|² [m²].
  double follow(double feed, VectorX& x) const;
  /// x → section configuration, and → joint angles (even split).
  kinematics::SectionConfiguration configuration_of(const VectorX& x) const;
  VectorX joints_of(const VectorX& x) const;

 private:
  model::RobotModel model_;
  Scene scene_;
  Path path_;
  const DistanceChecker& checker_;
  InsertionOptions options_;
  double full_feed_ = 0.0;
  Vector3 feed_direction_W_ = Vector3::UnitZ();
  std::vector<double> disk_arc_;  ///< ℓ_i of every disk [m]
  // Configuration numbers → coordinates: q_c = x[var_[c]] * factor_[c].
  std::vector<int> var_;
  std::vector<double> factor_;
  VectorX lower_, upper_;
  std::vector<int> var_section_;

  void evaluate(double feed, const VectorX& x, InsertionStep& step) const;
  void check_loaded(InsertionStep& step) const;
};

}  // namespace slender::planning
