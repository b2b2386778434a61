#pragma once
/// Least-squares identification of robot parameters from the measurements of tests ii–iv
/// (issue 4; docs/experiments.md, "slender fit").
///
/// Each parameter is a scale s_p on a group of the robot's quantities (1 = the robot file's value):
///   cable_EA    every cable's axial stiffness EA
///   mu          the friction law μ(ψ) (all three coefficients)
///   E_backbone  every section's backbone modulus E (so every joint's stiffness E·I/Δℓ)
///   disk_mass   every section's disk mass
///   land        the pivot land's width w of every bevelled and twin-pivot section (docs/statics.md,
///               "The pivot land"): w = s·w₀, w₀ the section's own land, or kLandReference where it
///               has none (the default robot) — so the fit starts from a 1 mm land, not from none
/// The residuals r(x) are measured − predicted, in metres: both coordinates of every disk centre
/// of a test-ii file, of every section frame of a test-iii file, and every deflection of a test-iv
/// file (displacement hold), each predicted by the experiment of experiments.hpp with the file's
/// steps and payloads. The unknowns are x_p = ln s_p (so every scale stays positive).
///
/// Levenberg–Marquardt: (JᵀJ + λ·diag JᵀJ)·δ = −Jᵀr, J by central differences of r in x (a failed
/// side falls back to a one-sided difference); λ shrinks tenfold after a step that lowers |r|² and
/// grows tenfold after one that does not. Stops when |r|² falls by less than `tolerance` relative,
/// when no step lowers it, or at the iteration limit.
///
/// Uncertainty: cov(x) = σ²·(JᵀJ)⁻¹ at the solution, σ² = |r|²/(m − p), and se(s_p) = s_p·se(x_p)
/// (first order). A parameter whose standard error is at least its value (se(x_p) ≥ 1), or which
/// lies in a direction JᵀJ cannot see, is not identifiable from the data: it is held at its start
/// (s = 1), the others are refitted without it, and it is reported but not applied.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "slender/calibration/experiments.hpp"
#include "slender/model/mounting.hpp"
#include "slender/model/robot_description.hpp"

namespace slender::calibration {

enum class FitParameter { CableStiffness, Friction, BackboneModulus, DiskMass, Land };

/// The land a `land` scale multiplies on a section that has none [m]: 1 mm, within the range
/// notes §7 asks about (the paper's straight deflections need a land that holds the straight arm).
inline constexpr double kLandReference = 1e-3;

/// w₀ of a section: its own land, or kLandReference where it has none [m]; 0 on a continuous
/// backbone (no land).
double land_reference(const model::SectionDescription& section);

/// "cable_EA", "mu", "E_backbone", "disk_mass", "land".
const char* parameter_name(FitParameter parameter);
/// What the scale multiplies, in words.
const char* parameter_meaning(FitParameter parameter);
const std::vector<FitParameter>& all_fit_parameters();
/// Parses "cable_EA,mu". @throws InvalidArgument for an unknown or repeated name (listing the known ones).
std::vector<FitParameter> parse_fit_parameters(const std::string& list);

/// The robot with each parameter's quantities multiplied by its scale (`land`: w = s·w₀).
/// @throws InvalidArgument for sizes that differ or a scale that is not positive and finite.
model::RobotDescription scale_robot(const model::RobotDescription& robot, const std::vector<FitParameter>& parameters,
                                    const std::vector<double>& scales);

/// The measurement files to fit, and the experiments' settings that are not in the files.
struct FitMeasurements {
  std::vector<SectionMeasurement> section;       ///< test ii; steps and payloads from each file
  std::vector<CcMeasurement> cc;                 ///< test iii; straight pose when the file has it
  std::vector<StiffnessMeasurement> stiffness;   ///< test iv; payloads and shapes from each file
  SectionTestOptions section_options;            ///< section length, cable, final bend, solver
  CcTestOptions cc_options;                      ///< radius, the C's first section, solver
  StiffnessTestOptions stiffness_options;        ///< C-c radius, solver
  model::PoseDescription base = model::test_rig_base();  ///< the rigs' base pose
  /// Number of residuals: 2 per disk centre or frame, 1 per deflection.
  int residual_count() const;
};

/// The residuals exist only when every experiment's prediction solved (Predicted); else the status
/// is SolveFailed and `message` names the measurement and the failed solve.
struct Residuals {
  PredictionStatus status = PredictionStatus::SolveFailed;
  std::string message;  ///< the failed solve
  VectorX values;       ///< measured − predicted [m]
  bool is_predicted() const { return status == PredictionStatus::Predicted; }
};

/// The residuals of every measurement under `robot`.
/// @throws InvalidArgument when a measurement does not fit its experiment (compare_*()).
Residuals measurement_residuals(const model::RobotDescription& robot, const FitMeasurements& data);

struct ParameterFitOptions {
  int max_iterations = 30;
  double difference_step = 1e-3;  ///< step in ln(scale) of the central differences
  double tolerance = 1e-6;        ///< least relative decrease of |r|² to go on
  double initial_damping = 1e-3;  ///< λ at the start
  /// Progress: after every accepted step, (iteration, RMS residual [m]).
  std::function<void(int, double)> progress;
  /// @throws InvalidArgument for a value out of range.
  void validate() const;
};

struct FittedParameter {
  FitParameter parameter = FitParameter::CableStiffness;
  std::string name;
  double scale = 1.0;  ///< fitted multiplier of the robot's value; 1 when not identifiable
  double standard_error = std::numeric_limits<double>::infinity();  ///< of the scale
  bool identifiable = false;
  /// When not identifiable: the scale the fit reached before it was held at 1 (NaN if none).
  double unidentified_scale = std::numeric_limits<double>::quiet_NaN();
};

enum class FitStatus {
  Fitted,       ///< the identifiable scales fitted, the others held at 1
  SolveFailed,  ///< a solve of the experiments failed (at the start, in a step, or after holding a scale)
};

struct ParameterFit {
  FitStatus status = FitStatus::SolveFailed;
  std::string message;  ///< the failed solve, and where in the fit
  bool is_fitted() const { return status == FitStatus::Fitted; }
  std::vector<FittedParameter> parameters;  ///< in the order asked for
  int residual_count = 0;
  int iterations = 0;   ///< accepted LM steps, over every refit
  int evaluations = 0;  ///< model evaluations (each solves every experiment once)
  double rms_before = 0.0;  ///< RMS residual at the start [m]
  double rms_after = 0.0;   ///< at the fit [m]
  double sigma = 0.0;       ///< √(|r|²/(m − p)) at the fit, p identifiable parameters [m]
  /// Covariance of the identifiable scales, in the order they appear in `parameters`.
  Eigen::MatrixXd covariance;
  VectorX residuals_before, residuals_after;  ///< [m]
  model::RobotDescription fitted;  ///< the robot with the identifiable scales applied
};

/// @throws InvalidArgument for no parameters, no measurements, no more residuals than
///   parameters, bad options, or a measurement that does not fit its experiment.
ParameterFit fit_parameters(const model::RobotDescription& robot, const std::vector<FitParameter>& parameters,
                            const FitMeasurements& data, const ParameterFitOptions& options = {});

}  // namespace slender::calibration
