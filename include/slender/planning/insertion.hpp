#pragma once
/// Tip-following insertion and retraction through the port (model-notes §6; paper ref. [19]).
///
/// The feed stage moves the arm's base along the port axis (FeedMount); at every step
/// TipFollower (tip_following.hpp) finds the configuration that keeps the disks on the path,
/// warm-started from the previous step.
///
/// The shape planned on. By default the even split: the kinematics' shape, with the statics'
/// shape (loaded_clearance) reported beside it. With InsertionOptions::follow_loaded_shape the
/// loaded arm's (experimental: docs/planning.md). The kinematics split each section's angle evenly
/// over its joints; under the cables' tensions, gravity and the tool the statics split it
/// otherwise (most body joints on an interlock, the tip sagging), which moves the disks by up to
/// centimetres. So the joint angles followed are an affine model of x (JointModel) taken from the
/// latest statics solve, its derivative ∂q/∂x the statics' own (the implicit-function
/// derivative on the solve's active set: statics::Options::sum_sensitivity). Per step: follow with the last model, solve the statics
/// (statics::solve_inverse with the tool's payload and each cable's friction direction from the
/// sign of its displacement rate, model-notes §3), and if a loaded disk lands more than
/// InsertionOptions::shape_tolerance from where the model put it, follow again with the new model
/// (at most shape_rounds times). Deviation and clearance are those of the statics' shape itself;
/// steps between statics solves use the last model (a prediction, flagged). Without statics the
/// plan is of the even split.
/// A collision, a rated load exceeded, a joint beyond its interlock or a statics solve that does
/// not converge stops the plan with a status naming step, feed, section and surface; the steps
/// up to there are kept (a partial result).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "slender/core/extreme.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/planning/distance.hpp"
#include "slender/planning/feed_mount.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/scene.hpp"
#include "slender/planning/tip_following.hpp"
#include "slender/statics/solvers.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::planning {

/// How the port's wall is in the statics (InsertionOptions::port_contact).
enum class PortWall {
  /// A penalty on the disk centres (statics::Channel): it pushes from 0.2 mm inside the measured
  /// clearance and fades over one segment past the mouth (the model before session 13).
  Penalty,
  /// Rigid walls of the engine's active set (statics::Wall, docs/planning.md): the bore on the
  /// disks' rims (on the part of a disk inside it, for a disk across its entry or mouth), to where
  /// it meets the outer liner, and the entry's and mouth's edges as rings on the backbone segment
  /// that crosses them. The default.
  Rim,
};

struct InsertionOptions {
  double step = 0.001;          ///< feed step [m]
  double payload_mass = paper::kToolMass;  ///< tool payload carried through the insertion [kg]
  bool with_statics = true;     ///< solve the tensions
  /// Solve the statics every this many steps (and at the last): 1 = every step. The steps between
  /// carry the shape and clearance only; the trajectory interpolates the displacements between.
  int statics_every = 1;
  int max_iterations = 50;      ///< Levenberg–Marquardt iterations per step
  /// Follow again with the new statics model when a loaded disk lands farther than this from
  /// where the last model put it [m] ...
  double shape_tolerance = 0.0002;
  /// ... at most this many times per step (0: one statics solve per step, the model lags a step).
  int shape_rounds = 6;
  /// How far a round may move each number from where the statics were solved [rad]: the loaded
  /// model is linear on one active set only. Halved after a round that made the loaded shape worse.
  double shape_trust_radius = 0.02;
  double step_tolerance = 1e-10;  ///< stop when no configuration number moves more than this [rad]
  /// Plan on the statics' (loaded) shape instead of the even split (see the header; needs statics).
  bool follow_loaded_shape = false;
  double collision_clearance = 0.0;  ///< a clearance below this is a collision [m]
  /// The port's wall carries the loaded arm in the statics (statics::Channel): a disk pressing on
  /// it is pushed back rather than passing through (experimental: docs/planning.md). Off: the
  /// statics sees no wall, and the loaded arm may be reported inside it.
  bool port_contact = false;
  PortWall port_wall = PortWall::Rim;  ///< how the port's wall is modelled (port_contact)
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
  Isometry3 X_WB = Isometry3::Identity();          ///< the arm's base at this feed, in W
  kinematics::SectionConfiguration configuration;  ///< the 16 numbers
  VectorX numbers;  ///< the configuration as the optimiser's numbers x (see the header) [rad]
  VectorX joint_angles;                            ///< even split of the configuration [rad]
  /// What deviation and clearance are measured on: the statics' own shape (Loaded), the last
  /// statics' joint model (Predicted, steps between statics solves), or the even split
  /// (EvenSplit, a plan without statics).
  enum class Shape { EvenSplit, Predicted, Loaded } shape = Shape::EvenSplit;
  double max_deviation = 0.0;                      ///< largest disk distance from the path [m]
  int deviation_disk = 0;                          ///< where (disk index, 0 the base)
  int deviation_section = 0;                       ///< 0-based
  double rms_deviation = 0.0;                      ///< [m]
  Clearance clearance;                             ///< least clearance to the scene (of `shape`)
  Vector3 p_WT = Vector3::Zero();                  ///< tool position (of `shape`) [m]
  bool has_statics = false;
  VectorX tensions;                                ///< [N]
  VectorX displacements;                           ///< [m], + pulling in
  VectorX statics_joint_angles;                    ///< the statics' real split [rad]
  /// Least clearance of the loaded arm: the statics' joint split (the same as `clearance` when
  /// the plan follows the loaded shape; docs/planning.md, known limit).
  Clearance loaded_clearance;
  double loaded_deviation = 0.0;   ///< the loaded arm's largest disk distance from the path [m]
  int loaded_deviation_disk = 0;   ///< where
  int shape_rounds = 0;  ///< extra follow + statics rounds this step took (follow_loaded_shape)
  /// (port_contact) the largest push of any wall — the port's or the combustor's — on one disk
  /// [N], and which disk.
  double wall_force = 0.0;
  int wall_force_disk = 0;
  /// (port_contact) the largest push of each wall that pushes at this step, by the wall's name
  /// ("port wall", "port mouth", "inner liner", …; the penalty channel is "port wall").
  struct WallPush {
    std::string surface;
    double force = 0.0;  ///< [N]
    int disk = 0;
  };
  std::vector<WallPush> wall_pushes;
  /// (port_contact) Where the inverse's loaded arm reached into a combustor wall and the
  /// displacement hold that rests it there did not converge: the wall and the solver's message
  /// (the step keeps the inverse's arm, in the wall). Empty otherwise.
  std::string unrested;
  std::vector<statics::FrictionDirection> directions;
  int statics_iterations = 0;
  /// The statics found no equilibrium with the friction directions of this step's displacement rates,
  /// so the cables that would reverse kept the last step's direction (docs/planning.md).
  bool deferred_flips = false;
  /// The last step's branch of equilibria ended here (no equilibrium near it, none the arm's motion
  /// from it reached): this step's equilibrium was found from its planned shape, a snap the real
  /// arm makes too (docs/planning.md).
  bool restarted = false;
  /// The fraction of its sliding limit friction takes at the holes (statics::StaticsResult::
  /// friction_fraction): below 1 the sliding equilibrium's branch ended short of μ at this step,
  /// and the holes hold the arm short of sliding (docs/planning.md).
  double friction_fraction = 1.0;
  /// Takes a converged statics answer and the friction it was solved with as this step's: the
  /// tensions, motor displacements, loaded joint angles, iterations and friction fraction.
  void take_statics(const statics::StaticsResult& statics, std::vector<statics::FrictionDirection> friction);
};

const char* to_string(InsertionStep::Shape shape);

/// A cable whose displacement changes by less than this over a step keeps its friction direction [m]
/// (static friction holds it; it also keeps the solver's last digits from flipping directions).
inline constexpr double kFrictionRateThreshold = 1e-6;
/// Friction directions from the motors' displacement change du over a step: pulling where it
/// increases, paying out where it decreases; within kFrictionRateThreshold, the previous.
std::vector<statics::FrictionDirection> friction_directions_from_rate(
    const VectorX& du, const std::vector<statics::FrictionDirection>& previous);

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
  Extreme<double> worst_deviation;  ///< the largest disk distance from the path [m], its step and disk
  int worst_deviation_section = 0;  ///< the section of its disk (0-based)
  /// The least clearance, its step and the pair that has it (value.disk); nothing for a plan
  /// without steps.
  std::optional<Extreme<Clearance>> least_clearance;
  /// The same for the loaded arm over the steps with statics; nothing when none has statics.
  std::optional<Extreme<Clearance>> least_loaded_clearance;
  int loaded_collision_steps = 0;  ///< steps whose loaded arm is below zero clearance
  Extreme<double> worst_loaded_deviation;  ///< the loaded arm's worst deviation over the statics steps [m]
  int loaded_steps = 0, predicted_steps = 0;  ///< steps measured on the statics' shape / predicted
  /// (port_contact) the largest push of any wall on one disk over the plan [N], and where.
  Extreme<double> peak_wall_force;
  int wall_steps = 0;  ///< steps at which a wall pushes
  /// The same per wall, in the order they first push.
  struct WallPeak {
    std::string surface;
    Extreme<double> force;  ///< [N]
    int steps = 0;
  };
  std::vector<WallPeak> wall_peaks;
  /// Steps whose loaded arm could not be rested on the combustor's wall it reached
  /// (InsertionStep::unrested), and the first of them.
  int unrested_steps = 0;
  struct Unrested {
    int step = 0;
    std::string why;
  } first_unrested;
  int shape_rounds = 0;                       ///< extra follow + statics rounds over the plan
  int sticking_steps = 0;                     ///< steps whose holes hold short of sliding
  double least_friction_fraction = 1.0;       ///< over them
  int least_friction_fraction_step = 0;
  /// Steps with a cable below its pretension (the inverse's least-tension rule met short where no
  /// choice of spare cables holds every cable at it: statics::Options::pretension_shortfall), and
  /// the least tension over them [N], its cable and step.
  int below_pretension_steps = 0;
  double least_tension = 0.0;
  std::string least_tension_cable;
  int least_tension_step = 0;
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
  /// Another way to a step's equilibrium with the friction directions given, or nothing (the
  /// planner's last resort when a step's statics does not converge).
  using StaticsFallback =
      std::function<std::optional<statics::StaticsResult>(const std::vector<statics::FrictionDirection>&)>;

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
  const model::RobotModel& model() const { return follower_.mount().model(); }
  /// The arm on the feed stage: base pose and disk frames at a feed.
  const FeedMount& mount() const { return follower_.mount(); }
  /// The tip-following solver of every step.
  const TipFollower& follower() const { return follower_; }
  const Path& path() const { return path_; }
  const Scene& scene() const { return scene_; }
  /// The clearance checker the planner was given.
  const DistanceChecker& checker() const { return checker_; }
  double full_feed() const { return full_feed_; }
  /// Base disk pose at feed s (mount().X_WB).
  Isometry3 X_WB(double feed) const { return mount().X_WB(feed); }
  /// Disk frames in W at feed s and joint angles q (mount().disk_frames).
  std::vector<Isometry3> disk_frames(double feed, const VectorX& q) const { return mount().disk_frames(feed, q); }
  /// Tip-following at one feed (follower().follow): improves x in place; returns the cost Σ|r|² [m²].
  double follow(double feed, VectorX& x, const JointModel* joints = nullptr, double trust_radius = 0.0) const {
    return follower_.follow(feed, x, joints, trust_radius);
  }
  /// The tip-following cost Σ|r|² (deviation and port penalty) of the joint angles q at a feed [m²].
  double shape_cost(double feed, const VectorX& q) const;
  /// The statics' shape, solved at x, as a joint model (see the header).
  JointModel loaded_model(const VectorX& x, const statics::StaticsResult& statics) const;
  /// The joint angles of x under a joint model (JointModel::joints).
  VectorX joints(const JointModel& model, const VectorX& x) const { return model.joints(x); }
  /// x → section configuration, and → joint angles (even split).
  kinematics::SectionConfiguration configuration_of(const VectorX& x) const;
  VectorX joints_of(const VectorX& x) const;
  /// How far a shape is from the path: the largest disk distance, where, and the rms.
  struct Deviation {
    double max = -1.0, rms = 0.0;
    int disk = 0, section = 0;
  };
  /// How far the disks X_WD (at a feed) are from the path.
  Deviation deviation_of(const std::vector<Isometry3>& X_WD, double feed) const;
  /// The statics' load at a feed, in the carriage's frame F (FeedMount): the tool's payload, and the
  /// port's wall (port_contact).
  statics::Load step_load(double feed) const;
  /// The combustor's walls at a feed (walls in, InsertionOptions::port_contact; none without): the
  /// outer and inner liners and the axial walls, in F, on which the loaded arm rests where the
  /// inverse's arm reaches into them (docs/planning.md).
  std::vector<statics::Wall> scene_walls(double feed) const;
  const InsertionOptions& options() const { return options_; }
  /// Arc length of every disk from the base, ℓ_i (0 the base disk) [m].
  const std::vector<double>& disk_arcs() const { return follower_.disk_arcs(); }

 private:
  Scene scene_;
  Path path_;
  const DistanceChecker& checker_;
  InsertionOptions options_;
  double full_feed_ = 0.0;
  TipFollower follower_;

  /// Configuration and even split of x.
  void set_configuration(double feed, const VectorX& x, InsertionStep& step) const;
  /// Deviation, tool position and clearance of the disk frames X_WD (at the step's feed).
  void measure(const std::vector<Isometry3>& X_WD, InsertionStep& step) const;
  /// The statics at `to` reached from `from`'s solution in sub-steps of feed and configuration
  /// (when a warm solve stalls where a disk meets the port wall); nothing when that fails too.
  std::optional<statics::StaticsResult> statics_continuation(const InsertionStep& from,
                                                             const statics::StaticsResult& from_solution,
                                                             const InsertionStep& to,
                                                             const std::vector<statics::FrictionDirection>& directions,
                                                             statics::Workspace& workspace) const;
  /// A last resort for a step's statics that did not converge: statics_continuation from `from`
  /// with the friction directions given (empty without a port wall or a step before).
  StaticsFallback walk_from(const InsertionStep* from, const statics::StaticsResult& from_solution,
                            const InsertionStep& to, statics::Workspace& workspace) const;
  /// Measures the step on its loaded shape, or else on x under `predicted` (nullptr: the even
  /// split); false and the result's status set when the shape collides.
  bool measure_and_check(InsertionStep& step, const VectorX& x, const JointModel* predicted,
                         InsertionResult& result) const;
};

}  // namespace slender::planning
