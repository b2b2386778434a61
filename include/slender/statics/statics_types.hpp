#pragma once
/// Inputs and outputs shared by the static solves (model-notes §3).
#include <functional>
#include <string>
#include <vector>

#include "slender/core/types.hpp"
#include "slender/kinematics/configuration.hpp"

namespace slender::statics {

/// Which way a cable slides through its holes, and so which way friction acts on it.
enum class FrictionDirection {
  Pulling,    ///< being pulled in (tightening): tension drops from the motor to the anchor
  Releasing,  ///< being paid out: tension rises from the motor to the anchor
  None,       ///< frictionless
};

const char* to_string(FrictionDirection direction);

/// A straight guide the arm slides in (a borescope port). Its wall is a unilateral contact: a disk
/// centre inside the channel (0 ≤ axial position ≤ length + mouth_taper) that is more than free_radius off the
/// axis is pushed back towards it by a stiff spring, f = −k·h(ρ − free_radius)·e_ρ with
/// h(δ) = δ·exp(−δ²/2δ_s²): a penalty, linear for a disk pressing on the wall (δ ≪ δ_s: the disk
/// stays f/k beyond free_radius), largest at δ_s (0.61·k·δ_s) and fading beyond, so that a disk a
/// solver's trial step throws far out, or an arm that is not in the channel at all, is let go
/// (a shape that really needs more push ends through the wall: a collision a clearance check
/// sees); docs/statics.md.
struct Channel {
  Vector3 entry_W = Vector3::Zero();       ///< where the axis enters the channel, in W [m]
  Vector3 direction_W = Vector3::UnitZ();  ///< unit axis, pointing in
  double length = 0.0;                     ///< [m]
  double free_radius = 0.0;                ///< how far a disk centre moves off the axis before the wall pushes [m]
  double stiffness = 1e5;                  ///< the wall's penalty stiffness [N/m]
  double saturation = 0.001;               ///< δ_s: where the push is largest [m]
  /// Past the mouth the push fades out smoothly over this length (the mouth's edge carries the
  /// backbone between the last disk inside and the first outside; 0: it stops at the mouth) [m].
  double mouth_taper = 0.0;
  /// The wall's force on a disk centre at p_W (zero when clear) [N]; its derivative ∂f/∂p when asked.
  Vector3 force_on(const Vector3& p_W, Matrix3* df_dp = nullptr) const;
};

/// Loads beyond the robot's own weight.
struct Load {
  double payload_mass = 0.0;                    ///< [kg] at the tool frame origin (adds to the tool's own mass)
  Vector3 tool_force_W = Vector3::Zero();       ///< external force at the tool origin, in W [N]
  Vector3 tool_moment_W = Vector3::Zero();      ///< external moment on the tool, in W [N·m]
  std::vector<Channel> channels;                ///< guides whose walls push on the disks
};

/// How much to say about stability.
enum class StabilityCheck {
  None,          ///< skip (fastest; control loops)
  Definiteness,  ///< Cholesky of the stiffness: stable or not
  Eigenvalue,    ///< also the smallest eigenvalue [N·m/rad]
};

struct Options {
  double residual_tolerance = 1e-11;  ///< max |Q_j| at convergence [N·m]
  double constraint_tolerance = 1e-12;  ///< section-sum error at convergence [rad] (inverse)
  int max_iterations = 200;           ///< Newton steps, all active-set changes included
  double max_step = 0.2;              ///< largest change of one joint coordinate per step [rad]
  StabilityCheck stability = StabilityCheck::Eigenvalue;
  /// (inverse) Also return StaticsResult::sum_sensitivity, ∂q/∂(section sums) at the solution.
  bool sum_sensitivity = false;
  /// Progress: called after every Newton step with (iteration, residual [N·m]).
  std::function<void(int, double)> progress;
  /// @throws InvalidArgument for a non-positive tolerance or iteration count.
  void validate() const;
};

enum class Status {
  Converged,
  MaxIterations,       ///< did not converge within Options::max_iterations
  Singular,            ///< the Newton system became singular
  Infeasible,          ///< (inverse) no admissible tension set holds the shape
  RatedLoadExceeded,   ///< converged, but a cable's tension exceeds its rated load
};

const char* to_string(Status status);

struct StaticsResult {
  Status status = Status::MaxIterations;
  std::string message;          ///< what happened, naming the section or cable when it failed
  int iterations = 0;
  double residual = 0.0;        ///< max |Q_j| over the free joints at the end [N·m]
  VectorX joint_angles;         ///< q [rad]
  VectorX tensions;             ///< input tension of every cable at its motor [N]
  VectorX displacements;        ///< motor displacement of every cable [m], + pulling in
  VectorX length_changes;       ///< geometric ΔL of every cable [m]
  VectorX stretches;            ///< elastic stretch of every cable, inside and outside the arm [m]
  VectorX contact_moments;      ///< generalized contact force of every coordinate at a limit [N·m], else 0
  std::vector<bool> at_limit;   ///< per coordinate: resting on an interlock
  std::vector<std::string> slack_cables;  ///< (displacement control) cables that went slack
  Isometry3 X_WT = Isometry3::Identity();  ///< tool pose in W
  /// The push of a channel's wall (Load::channels) on each disk it carries: disk index (0 the
  /// base) and force in W [N].
  struct WallForce {
    int disk = 0;
    Vector3 force_W = Vector3::Zero();
  };
  std::vector<WallForce> wall_forces;
  bool stability_checked = false;
  bool stable = false;
  double min_stiffness_eigenvalue = 0.0;  ///< when StabilityCheck::Eigenvalue [N·m/rad]
  std::string control_mode;     ///< "tension" or "displacement": the mode the stability refers to
  /// (inverse, when Options::sum_sensitivity) ∂q/∂(section sums) at the solution, one column per
  /// sum: per section in order, its bend towards x (2-DoF sections) then towards y — the order of
  /// the configuration's numbers (θ; θ·cos φ, θ·sin φ). The implicit-function derivative on the
  /// solution's active set: joints on an interlock stay there, spare cables at pretension.
  MatrixX sum_sensitivity;

  bool is_converged() const { return status == Status::Converged || status == Status::RatedLoadExceeded; }
  /// One line: status, iterations, residual, stability.
  std::string brief_report() const;
};

}  // namespace slender::statics
