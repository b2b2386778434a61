#pragma once
/// Closed-loop shape control: the measured arm driven onto its commanded shape by correcting the
/// section configuration the motors are commanded with.
///
/// A command is a configuration x_ref (the 16 numbers of kinematics::configuration_numbers) with
/// its feedforward motor displacements u_ff (the inverse statics of x_ref: the tensions that hold
/// its section sums under the load, with the friction the motion is expected to have). Open loop,
/// the arm then holds x_ref's section sums but splits them over its joints as the statics does
/// (the tip sags under the tool: docs/planning.md), and where it ends up also depends on which way
/// each cable last slid. The loop measures markers on the arm (a point on a disk's axis: by default
/// the tracked tool, its position and its axis, tool_markers(); section_end_markers() is what a
/// shape sensor would give), compares them with where x_ref's even split puts them,
/// and corrects the numbers of the corrected sections (by default the 2-DoF tip sections) by
/// damped least squares:
///   Δx = g·J⁺e − k·(I − J⁺J)·c,  J⁺ = (JᵀJ + λ²I)⁻¹Jᵀ,  J = ∂p/∂x at the measured joint angles
///   through the even split,
///   u = u_ff − (ΔL(x_ref + c) − ΔL(x_ref)),  c the accumulated correction
/// — the motors move by the correction's cable-length change (paper eq. 3–5). The k term takes
/// back, in the measurement's null space only, what of the correction c it does not need: with
/// the tip alone measured, three numbers would otherwise drift along the six's null space and
/// fold the tip sections while the tip stays on target. The load cells
/// (paper Sec. II) guard the tension: where a corrected section's cable has dropped below its
/// pretension (×ControllerOptions::tension_floor, ½ by default), all of that section's cables are pulled in
/// together by the stretch it lacks (for three cables 120° apart a common pull bends nothing), so
/// that no cable goes slack and lets the section fold. The correction is
/// kept from one command to the next (integral action), so along a plan it starts where the last
/// step's left off. Corrections stay inside the numbers' box (every joint within its interlock);
/// a correction the box cuts is reported as saturated.
#include <functional>
#include <string>
#include <vector>

#include "slender/control/arm_plant.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::control {

/// A point the loop measures: on disk `disk`'s axis, `ahead` beyond its centre [m].
struct Marker {
  int disk = 0;
  double ahead = 0.0;
};

/// The tool tracked: its disk's centre and a point `lever` ahead on its axis (position and pointing;
/// the roll about the axis is the one thing it does not see).
std::vector<Marker> tool_markers(const model::RobotModel& model, double lever = 0.05);

/// A shape sensor's points: the centre of the last disk of every 2-DoF (tip) section.
std::vector<Marker> section_end_markers(const model::RobotModel& model);

/// The tip alone: the centre of the last disk.
std::vector<Marker> tip_markers(const model::RobotModel& model);

/// Per cable: its stretch per newton, straight, inside and outside the arm (length/EA) [m/N].
VectorX cable_compliances(const model::RobotModel& model);

/// Every section, 0-based, for ControllerOptions::sections (the default corrects the tip sections only).
std::vector<int> every_section(const model::RobotModel& model);

struct ControllerOptions {
  /// The sections whose numbers the loop corrects (0-based); empty: every 2-DoF section.
  std::vector<int> sections;
  /// The markers measured; empty: the tracked tool (tool_markers).
  std::vector<Marker> markers;
  double gain = 0.8;          ///< share of the least-squares correction applied per cycle
  double damping = 0.002;     ///< λ of the damped least squares [m]
  /// k: the share of the correction's null-space part taken back per cycle (see the header).
  double posture_gain = 0.2;
  double tolerance = 0.5e-3;  ///< a command is met when every marker is this close [m]
  int max_cycles = 8;         ///< plant moves per command (the feedforward move included)
  double max_step = 0.05;     ///< largest change of one number in one cycle [rad]
  /// A corrected section's cables are kept at or above this share of their pretension (0: off).
  /// Below 1: the feedforward keeps each section's spare cable at its pretension, and the floor
  /// should not fight it over friction's last tenths of a newton.
  double tension_floor = 0.5;
  /// @throws InvalidArgument.
  void validate() const;
};

/// How one command ended.
enum class TrackingStatus {
  Met,          ///< every marker within tolerance at the end
  NotMet,       ///< the cycles ran out with a marker off (message says which and by how much)
  PlantFailed,  ///< the arm found no equilibrium (message says why)
};
const char* to_string(TrackingStatus status);

/// How one command went.
struct TrackingResult {
  TrackingStatus status = TrackingStatus::NotMet;
  std::string message;
  bool is_met() const { return status == TrackingStatus::Met; }
  bool is_plant_failed() const { return status == TrackingStatus::PlantFailed; }
  int cycles = 0;              ///< plant moves made (the feedforward move included)
  double first_error = 0.0;    ///< largest marker error after the first move [m]
  double error = 0.0;          ///< ... at the end [m]
  int error_marker = 0;        ///< where (index into the markers)
  std::vector<double> errors;  ///< after each move [m]
  bool saturated = false;      ///< a correction was cut by the numbers' box
  bool tension_guarded = false;  ///< the tension floor pulled a section's cables in
  VectorX commanded;           ///< the numbers the motors were last commanded with, x_ref + correction [rad]
};

class ShapeController {
 public:
  /// @throws InvalidArgument for bad options, a section or disk that is not the robot's.
  ShapeController(const model::RobotModel& model, ControllerOptions options = {});

  /// Where x_ref's even split puts the markers, in the model's frame [m].
  std::vector<Vector3> targets_of(const VectorX& x_ref) const;
  /// The markers' positions at joint angles q, in the model's frame [m].
  std::vector<Vector3> measure(const VectorX& q) const;

  /// Called after every plant move with the arm's new state (to check its clearance, say).
  using MoveObserver = std::function<void(const statics::StaticsResult&)>;

  /// Drives `plant` towards x_ref under `load` (see the header). `targets`: the markers' goals in
  /// the model's frame; empty: targets_of(x_ref). `movable`: per section, whether this command
  /// may change its correction (empty: every corrected section) — a section still to pass the
  /// port, say, keeps the one it has.
  /// @throws InvalidArgument for sizes that do not fit the robot.
  TrackingResult track(ArmPlant& plant, const VectorX& x_ref, const VectorX& u_ff, const statics::Load& load,
                       const std::vector<Vector3>& targets = {}, const MoveObserver& on_move = {},
                       const std::vector<bool>& movable = {});

  /// ∂(marker positions)/∂(corrected numbers) at joint angles q through the even split
  /// (3·markers × corrected numbers, in corrected_numbers() order) [m/rad].
  MatrixX marker_jacobian(const VectorX& q) const;

  /// One damped-least-squares step of the correction (see the header), per corrected number in
  /// corrected_numbers() order [rad]: for marker errors e (targets − measured, 3 per marker) [m]
  /// with J = marker_jacobian(), at the commanded numbers x whose accumulated correction is
  /// `correction` (both per configuration number). A number on its box that the step would push
  /// further out, or one of a section not `movable` (empty: all movable), is held and the step
  /// solved for the others; the step is scaled so that no number moves more than max_step.
  Eigen::VectorXd correction_step(const MatrixX& J, const Eigen::VectorXd& e, const VectorX& x,
                                  const VectorX& correction, const std::vector<bool>& movable = {}) const;
  /// The tension floor (see the header): raises common_pull() where a corrected section's cable
  /// is below its floor at `tensions` [N] (the load cells); true when it did.
  bool guard_tensions(const VectorX& tensions);
  /// Puts the corrected numbers of x back into their interlock box; true when one was cut.
  bool clamp_into_box(VectorX& x) const;
  /// The even split of the configuration numbers onto the joints.
  const kinematics::EvenSplitMap& split() const { return split_; }

  /// The accumulated correction of every number (zero for those not corrected) [rad].
  const VectorX& correction() const { return correction_; }
  /// The common pull added to every cable by the tension floor [m].
  const VectorX& common_pull() const { return common_pull_; }
  void reset() {
    correction_.setZero();
    common_pull_.setZero();
  }
  const std::vector<Marker>& markers() const { return markers_; }
  const std::vector<int>& corrected_numbers() const { return numbers_; }
  const ControllerOptions& options() const { return options_; }

 private:
  const model::RobotModel& model_;
  ControllerOptions options_;
  kinematics::EvenSplitMap split_;
  std::vector<int> numbers_;  ///< the configuration numbers corrected
  std::vector<Marker> markers_;
  VectorX correction_;
  VectorX common_pull_;          ///< per cable [m]
  std::vector<std::vector<int>> section_cables_;  ///< per corrected section: its cables
  VectorX compliance_;           ///< per cable: stretch per newton, straight, inside and outside [m/N]
  /// Motor displacements for the numbers x: u_ff moved by the cable-length change from x_ref.
  /// `base` = u_ff + ΔL(x_ref), taken once per command.
  VectorX command_displacements(const VectorX& x, const VectorX& base) const;
};

}  // namespace slender::control
