#pragma once
/// The paper's validation tests ii–iv (Sec. IV.B–C) as model predictions, and the arithmetic
/// that compares them with a measurement (model-notes §5; docs/experiments.md).
///
/// Every position is in the rig's bending plane, relative to the base disk centre: y along the
/// base's z axis (the base axis) and z along the base's y axis (the way a positive bend goes). On
/// the vertical test rig (model::test_rig_base()) they are world +Y, horizontal, and world +Z,
/// upwards; on the horizontal rig world +Y and world +X, both horizontal (gravity, along −Z, is
/// across the plane and an offset along it is not a planar coordinate). A frame's heading is the
/// direction of its z axis (the backbone's tangent) in that plane, from +y towards +z; its normal is
/// its y axis projected on the plane.
///
/// - Test ii, one body section: a one-section robot (section 1 of a robot, 54 mm, one cable) is
///   bent from 0° to 90° in equal steps by the inverse statics, with and without a payload on its
///   end disk. Prediction: every disk centre, the cable's tension and motor displacement per step.
///   Comparison: per disk |measured − predicted|, their mean and maximum per step, per payload and
///   overall (the paper's 0.42 / 0.79 mm and 0.94 / 1.59 mm are such per-payload figures).
/// - Test iii, C-c shape: the whole robot set by the inverse statics to the C-c configuration
///   (kinematics::cc_configuration) and straight. Prediction: every section frame (the base disk
///   and the distal disk of each section). The paper's radius measure: the centre c is the
///   least-squares intersection of the normals of the section frames on the C,
///     c = argmin Σ_i |(I − n_i n_iᵀ)(c − p_i)|²,  i.e.  (Σ P_i)·c = Σ P_i·p_i,  P_i = I − n_i n_iᵀ,
///   and the radius is the mean |p_i − c|. The curvature of each section from its two end frames:
///   κ = 2·sin(Δh/2)/chord (exact for a circular arc; Δh the heading change, chord |p_i − p_{i−1}|).
/// - Test iv, stiffness: statics::stiffness_sweep for each shape and hold, whose restart policy
///   `slender stiffness` shares (each payload's forward solve starts from the unloaded shape).
///   A loaded point where that fails is solved again from
///   the previous payload's loaded shape, then from the straight arm. Under tension hold, where the
///   equilibrium need not be unique (model-notes §3), so is a point whose equilibrium is unstable,
///   and the first stable one is taken, else the first converged one (reported unstable). Under
///   displacement hold an unstable equilibrium is kept (and reported): switching equilibria would
///   make the prediction jump with the robot's parameters, which the fit cannot use. A point no
///   start solves fails the prediction. A measured deflection is compared with the displacement
///   hold (position control), which is how the motors hold the real arm.
///
/// A prediction whose solve fails has the status SolveFailed and a message naming the solve and
/// the solver's report; it is never a result. A measurement that does not fit the experiment (a step, disk,
/// frame or payload the experiment does not have, duplicates, missing rows) is InvalidArgument
/// naming the source and row.
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "slender/core/paper.hpp"
#include "slender/core/types.hpp"
#include "slender/core/units.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/statics/statics_types.hpp"
#include "slender/statics/stiffness.hpp"

namespace slender::calibration {

/// A point in the rig's bending plane: (y, z) relative to the base disk centre [m].
using PlanarPoint = Eigen::Vector2d;

/// A frame in the bending plane.
struct PlanarFrame {
  PlanarPoint position = PlanarPoint::Zero();  ///< origin [m]
  double heading = 0.0;                        ///< direction of the z axis from +y towards +z [rad]
  PlanarPoint normal = PlanarPoint(0.0, 1.0);  ///< unit y axis in the plane
};

/// p_W as a point of the bending plane of `model`'s base, relative to the base disk centre.
PlanarPoint to_bending_plane(const model::RobotModel& model, const Vector3& p_W);
/// A direction (or a difference of points) v_W in that plane.
PlanarPoint bending_plane_vector(const model::RobotModel& model, const Vector3& v_W);
/// X_WD as a frame of the bending plane.
PlanarFrame planar_frame(const model::RobotModel& model, const Isometry3& X_WD);

/// Mean and maximum of non-negative errors.
struct ErrorSummary {
  double mean = 0.0;  ///< [m] (or the errors' unit)
  double max = 0.0;
  int count = 0;
};
ErrorSummary summarize_errors(const std::vector<double>& errors);

/// The two shapes of tests iii and iv; in files 0 and 1.
enum class TestShape { Straight = 0, Cc = 1 };
const char* to_string(TestShape shape);

// ---------------------------------------------------------------------------------------------
// Test ii: one body section

struct SectionTestOptions {
  double section_length = 0.054;    ///< [m] (the paper's test section: 54 mm)
  std::string cable = "s1+";        ///< the one cable, by name
  int steps = 9;                    ///< equal steps from 0 to final_bend (steps + 1 poses)
  double final_bend = 1.5707963267948966;  ///< [rad] (90°)
  /// On the end disk [kg], one run each: none and the paper's.
  std::vector<double> payload_masses{0.0, units::g_to_kg(paper::kSectionTestPayloadG)};
  statics::FrictionDirection friction = statics::FrictionDirection::Pulling;
  statics::Options solver;
  /// @throws InvalidArgument for steps < 1, a non-positive length or bend, a negative payload.
  void validate() const;
  /// Commanded bend of step k [rad].
  double bend(int step) const { return final_bend * step / steps; }
};

/// The test-ii robot: section 1 of `robot` with its length set to options.section_length, the one
/// cable options.cable (its pretension 0: with one cable and one DoF nothing is spare, and a
/// pretension would only forbid the straight pose), the tool at the end disk with no mass of its
/// own, mounted at `base`.
/// @throws InvalidArgument when the robot has no such cable or it does not actuate section 1.
model::RobotDescription section_test_robot(const model::RobotDescription& robot, const SectionTestOptions& options,
                                           const model::PoseDescription& base);

struct SectionStep {
  int step = 0;
  double bend = 0.0;                 ///< commanded section angle [rad]
  std::vector<PlanarPoint> disks;    ///< disk centres, [0] the base disk [m]
  double cable_tension = 0.0;        ///< at the motor [N]
  double cable_displacement = 0.0;   ///< motor displacement, + pulling in [m]
  VectorX joint_angles;              ///< [rad]
};

/// How a prediction ended.
enum class PredictionStatus {
  Predicted,    ///< every solve of the experiment converged: the prediction is whole
  SolveFailed,  ///< a solve failed; `message` names it and the solver's report
};

struct SectionRun {
  double payload_mass = 0.0;  ///< [kg]
  std::vector<SectionStep> steps;
};

struct SectionPrediction {
  double section_length = 0.0;  ///< [m]
  int disk_count = 0;           ///< disks including the base disk
  std::vector<SectionRun> runs;
  PredictionStatus status = PredictionStatus::SolveFailed;
  std::string message;  ///< the failed solve, when one failed
  bool is_predicted() const { return status == PredictionStatus::Predicted; }
  /// The run with this payload (within 1e-7 kg), or nullptr.
  const SectionRun* find_run(double payload_mass) const;
};

/// Inverse statics at every step of every payload, warm-started from the previous step.
/// @pre section_model has one section; options.cable is one of its cables.
/// @throws InvalidArgument for bad options or a model that is not a one-section robot.
SectionPrediction predict_section_test(const model::RobotModel& section_model, const SectionTestOptions& options);

/// One measured disk centre.
struct SectionSample {
  int row = 0;                 ///< where it came from (line in the file)
  int step = 0;
  double payload_mass = 0.0;   ///< [kg]
  int disk = 0;                ///< 0 = base disk
  PlanarPoint position = PlanarPoint::Zero();  ///< [m]
  double bend = std::numeric_limits<double>::quiet_NaN();  ///< stated commanded bend [rad], NaN: none
};

struct SectionMeasurement {
  std::string source;                 ///< file name, named in messages
  std::vector<std::string> comments;  ///< the file's comment lines
  std::vector<SectionSample> samples;
};

/// The largest step index in the measurement (the `steps` it was taken with), 0 when empty.
int measured_steps(const SectionMeasurement& measurement);
/// Distinct payloads of the measurement [kg], ascending.
std::vector<double> measured_payloads(const SectionMeasurement& measurement);

struct SectionStepError {
  double payload_mass = 0.0;
  int step = 0;
  double bend = 0.0;
  ErrorSummary error;
};

struct SectionRunError {
  double payload_mass = 0.0;
  ErrorSummary error;
};

struct SectionComparison {
  double section_length = 0.0;
  std::vector<PlanarPoint> residuals;  ///< measured − predicted, per sample in measurement order [m]
  std::vector<double> errors;          ///< |residual| per sample [m]
  std::vector<SectionStepError> steps;  ///< by payload, then step
  std::vector<SectionRunError> runs;    ///< per payload
  ErrorSummary overall;
  /// An error as a percentage of the section length.
  double percent(double error) const { return 100.0 * error / section_length; }
};

/// Compares a measurement with a successful prediction.
/// Every payload measured must be one the prediction ran, and each must hold every step
/// 0..steps with disks 1..n exactly once (the base disk 0 may be given; it is compared too).
/// @throws InvalidArgument naming source and row: a payload, step or disk the experiment does
///   not have, a duplicate, a stated bend that is not the step's, a payload with the wrong
///   number of steps, a step with missing disks; or a prediction that is not ok.
SectionComparison compare_section_test(const SectionPrediction& prediction, const SectionMeasurement& measurement);

// ---------------------------------------------------------------------------------------------
// Test iii: C-c shape

/// The centre of a set of lines (points p_i, unit normals n_i) in the least-squares sense and
/// the mean distance of the points from it.
struct CircleFit {
  PlanarPoint center = PlanarPoint::Zero();  ///< [m]
  double radius = 0.0;             ///< mean |p_i − c| [m]
  double radius_spread = 0.0;      ///< standard deviation of |p_i − c| [m]
  double rms_line_distance = 0.0;  ///< RMS distance of c from the lines [m]: 0 when they meet in a point
  std::vector<double> distances;   ///< |p_i − c| [m]
};

/// @throws InvalidArgument for fewer than two lines, sizes that differ, a zero normal, or normals
///   too close to parallel to intersect (e.g. a straight arm).
CircleFit fit_circle_from_normals(const std::vector<PlanarPoint>& points, const std::vector<PlanarPoint>& normals);

/// Signed curvature between consecutive frames, κ_i = 2·sin(Δh/2)/|p_i − p_{i−1}| [1/m]
/// (i = 1..n−1; positive turning from +Y towards +Z). @throws InvalidArgument for coincident frames.
std::vector<double> section_curvatures(const std::vector<PlanarFrame>& frames);

struct CcTestOptions {
  double radius = paper::kCcRadius;  ///< radius of the C [m]
  int first_circle_section = 2;  ///< the C's frames: the distal frames of sections first..last (1-based)
  bool straight = true;          ///< also predict the straight pose
  double payload_mass = 0.0;     ///< on the tool, in both poses [kg]
  statics::FrictionDirection friction = statics::FrictionDirection::Pulling;
  statics::Options solver;
  /// @throws InvalidArgument for a non-positive radius, a negative payload or first_circle_section < 1.
  void validate() const;
};

struct CcPose {
  std::vector<PlanarFrame> frames;  ///< [0] the base disk, [i] the distal disk of section i
  VectorX joint_angles;             ///< [rad]
  VectorX tensions;                 ///< [N]
  double max_tension = 0.0;         ///< [N]
  std::string report;               ///< the solve's brief report
};

struct CcPrediction {
  double radius = 0.0;  ///< commanded [m]
  int first_circle_section = 2;
  CcPose cc;
  bool has_straight = false;
  CcPose straight;
  CircleFit circle;                ///< the paper's radius measure on the model's C-c frames
  std::vector<double> curvatures;  ///< per section, from the C-c frames [1/m]
  PredictionStatus status = PredictionStatus::SolveFailed;
  std::string message;  ///< the failed solve, when one failed
  bool is_predicted() const { return status == PredictionStatus::Predicted; }
};

/// @pre model is mounted as the rig is (e.g. model::remount(model, model::test_rig_base())).
/// @throws InvalidArgument for bad options (including a first_circle_section that leaves fewer than
///   two frames on the C).
CcPrediction predict_cc_test(const model::RobotModel& model, const CcTestOptions& options);

/// One measured section frame.
struct CcSample {
  int row = 0;
  TestShape shape = TestShape::Cc;
  int frame = 0;  ///< 0 = base disk, i = distal disk of section i
  PlanarPoint position = PlanarPoint::Zero();  ///< [m]
  double heading = 0.0;                        ///< [rad]
};

struct CcMeasurement {
  std::string source;
  std::vector<std::string> comments;
  std::vector<CcSample> samples;
};

struct CcComparison {
  bool has_straight = false;
  ErrorSummary straight_error;              ///< position errors, straight pose [m]
  ErrorSummary cc_error;                    ///< position errors, C-c pose [m]
  std::vector<PlanarPoint> residuals;       ///< measured − predicted, per sample in measurement order [m]
  std::vector<double> errors;               ///< |residual| per sample [m]
  CircleFit measured_circle;                ///< from the measured C-c frames' headings
  std::vector<PlanarFrame> measured_cc;     ///< measured C-c frames by index (missing frame 0: the origin)
  std::vector<double> measured_curvatures;  ///< per section [1/m]
  double model_radius = 0.0;                ///< [m]
  double measured_radius = 0.0;             ///< [m]
  /// (measured − model)/model·100 [%].
  double radius_difference_percent = 0.0;
};

/// @throws InvalidArgument naming source and row: a frame the robot does not have, a duplicate,
///   a pose with missing frames, no C-c pose at all, a straight pose the prediction did not run;
///   or a prediction that is not ok.
CcComparison compare_cc_test(const CcPrediction& prediction, const CcMeasurement& measurement);

// ---------------------------------------------------------------------------------------------
// Test iv: stiffness

struct StiffnessTestOptions {
  std::vector<double> payload_masses{  ///< [kg]
      units::g_to_kg(paper::kStiffnessTestPayloadsG[0]), units::g_to_kg(paper::kStiffnessTestPayloadsG[1]),
      units::g_to_kg(paper::kStiffnessTestPayloadsG[2]), units::g_to_kg(paper::kStiffnessTestPayloadsG[3])};
  double cc_radius = paper::kCcRadius;  ///< [m]
  std::vector<TestShape> shapes{TestShape::Straight, TestShape::Cc};
  std::vector<statics::Hold> holds{statics::Hold::Displacement, statics::Hold::Tension};
  statics::FrictionDirection friction = statics::FrictionDirection::Pulling;
  /// The displacement hold's motors keep every cable at or above this share of its pretension
  /// (issue 16: the paper's motors keep every cable taut; statics::solve_forward_taut); 0: a cable
  /// may go slack.
  double tension_floor = statics::kDefaultTensionFloor;
  statics::Options solver;
  /// @throws InvalidArgument for a negative payload, a non-positive radius, no shape or hold.
  void validate() const;
};

struct StiffnessPoint {
  double payload_mass = 0.0;  ///< [kg]
  double deflection = 0.0;    ///< |Δp_WT| [m]
  PlanarPoint displacement = PlanarPoint::Zero();  ///< Δp_WT in the bending plane (y, z) [m]
  double across = 0.0;        ///< Δp_WT across the plane, along the base's x axis [m] (the horizontal rig's sag)
  double max_tension = 0.0;   ///< [N]
  bool stable = false;
  std::string start;          ///< where the solve that gave it started: "unloaded", "previous", "straight"
  std::vector<std::string> slack_cables;
  /// (displacement hold with its tension floor) the cables held at their pretension there.
  std::vector<std::string> floored_cables;
};

struct StiffnessCurve {
  TestShape shape = TestShape::Straight;
  statics::Hold hold = statics::Hold::Displacement;
  std::vector<StiffnessPoint> points;  ///< by payload, in the options' order
  double unloaded_max_tension = 0.0;   ///< [N]
};

struct StiffnessPrediction {
  std::vector<StiffnessCurve> curves;  ///< shapes × holds, in the options' order
  PredictionStatus status = PredictionStatus::SolveFailed;
  std::string message;  ///< the failed solve, when one failed
  bool is_predicted() const { return status == PredictionStatus::Predicted; }
  const StiffnessCurve* find(TestShape shape, statics::Hold hold) const;
};

/// @pre model is mounted as the rig is. @throws InvalidArgument for bad options.
StiffnessPrediction predict_stiffness_test(const model::RobotModel& model, const StiffnessTestOptions& options);

struct StiffnessSample {
  int row = 0;
  TestShape shape = TestShape::Straight;
  double payload_mass = 0.0;  ///< [kg]
  double deflection = 0.0;    ///< measured |Δp_WT| [m]
};

struct StiffnessMeasurement {
  std::string source;
  std::vector<std::string> comments;
  std::vector<StiffnessSample> samples;
};

/// Distinct payloads of the measurement [kg], ascending, with 0 (the unloaded reference) added.
std::vector<double> measured_payloads(const StiffnessMeasurement& measurement);

struct StiffnessComparison {
  std::vector<double> predicted;  ///< displacement hold, per sample [m]
  std::vector<double> residuals;  ///< measured − predicted, per sample [m]
  ErrorSummary error;             ///< of |residual|, every sample
  ErrorSummary straight_error, cc_error;
};

/// Compares with the displacement-hold curves.
/// @throws InvalidArgument naming source and row: a shape or payload the prediction did not run,
///   a duplicate; or a prediction that is not ok.
StiffnessComparison compare_stiffness_test(const StiffnessPrediction& prediction,
                                           const StiffnessMeasurement& measurement);

// ---------------------------------------------------------------------------------------------
// Synthetic measurements (for tests and the shipped example data sets)

/// A standard normal number from the generator, by Box–Muller on its raw output (so the same seed
/// gives the same numbers on every platform, unlike std::normal_distribution).
double standard_normal(std::mt19937_64& rng);

/// Every disk centre of every step with independent Gaussian noise of σ `noise` [m] per coordinate;
/// rows numbered as a file would be (from 2). The base disk is left out.
SectionMeasurement synthetic_section_measurement(const SectionPrediction& prediction, double noise,
                                                 std::mt19937_64& rng);
/// Every frame 1..n of the C-c pose (and of the straight pose if predicted), with noise σ
/// `position_noise` [m] per coordinate and `heading_noise` [rad] on the heading.
CcMeasurement synthetic_cc_measurement(const CcPrediction& prediction, double position_noise, double heading_noise,
                                       std::mt19937_64& rng);
/// The displacement-hold deflection of every loaded payload with noise σ `noise` [m], as |d + noise|.
StiffnessMeasurement synthetic_stiffness_measurement(const StiffnessPrediction& prediction, double noise,
                                                     std::mt19937_64& rng);

}  // namespace slender::calibration
