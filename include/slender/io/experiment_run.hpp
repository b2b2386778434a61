#pragma once
/// The paper's validation tests (Sec. IV) and the parameter fit from request to report: load the
/// robot and the measured file, mount the robot on the rig, predict with the calibration's
/// models, compare, make the report (experiment_report.hpp); or, with a synthetic request, write
/// a SYNTHETIC measurement file made by the model instead. The CLI's `slender experiment ...` and
/// `slender fit` parse their flags into these structs and print the report; the Python module and
/// the viewer can call the same. Values are in the units their names give (mm, g, °), as the user
/// writes them and the reports echo them; they become SI here (docs/experiments.md).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "slender/calibration/experiments.hpp"
#include "slender/calibration/parameter_fit.hpp"
#include "slender/core/paper.hpp"
#include "slender/core/units.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/experiment_report.hpp"
#include "slender/model/mounting.hpp"
#include "slender/model/robot_description.hpp"

namespace slender::io {

/// Where an experiment runs: the robot and the rig it is mounted on.
struct ExperimentRig {
  std::string robot_path;  ///< the robot file; empty: the default robot (default_robot_path())
  model::Rig rig = model::Rig::Vertical;  ///< the rig's pose, or the robot file's base (model-notes §5, §7)
  std::string out_dir;     ///< where the plots go, as the report names it (they are written by write_plots())
};

/// The robot file an experiment reads: `robot_path`, or the default robot when it is empty.
std::string experiment_robot_path(const std::string& robot_path);
/// The robot file's description (`robot_path`; empty: the default robot); `path` gets the file read.
/// @throws ParseError / InvalidArgument for a file that cannot be read.
model::RobotDescription load_experiment_robot(const std::string& robot_path, std::string* path = nullptr);
/// The base of `rig` for `robot` (model::rig_base with the robot file's base).
model::PoseDescription rig_base(model::Rig rig, const model::RobotDescription& robot);
/// The rig named "vertical", "horizontal" or "file" (model::to_string's names).
/// @throws InvalidArgument naming `what` (e.g. "--rig") and the names it takes.
model::Rig parse_rig(const std::string& name, const std::string& what = "rig");

/// A SYNTHETIC measurement file instead of the experiment: the model's data of the perturbed robot,
/// with Gaussian noise from a seeded generator; the file's comments say how it was made.
struct SyntheticOptions {
  std::string file;        ///< the CSV file to write; empty: run the experiment instead
  double noise_mm = 0.05;  ///< σ on every position or deflection [mm]
  double noise_deg = 0.1;  ///< σ on every heading [°] (test iii only)
  std::uint64_t seed = 1;  ///< of the noise generator
  std::string perturb;     ///< the "true" robot as scales on fit parameters, e.g. "cable_EA=0.8,mu=1.3"
};

/// Test i: μ per cable angle and the quadratic μ(ψ).
struct FrictionExperiment {
  std::string data_path;    ///< the test-i CSV; empty: data/friction-test-i-synthetic.csv in the data directory
  std::string write_robot;  ///< write the robot with the fitted μ(ψ) to this YAML file; empty: none
};
/// A robot is written only when the fit is physical (friction_non_physical()); else the report
/// fails (ok false) saying why. The file written is in the report's `written`.
ExperimentReport run_friction_experiment(const ExperimentRig& rig, const FrictionExperiment& experiment);

/// Test ii: one body section bent 0°→90°, with and without a payload on its end disk.
struct SectionExperiment {
  std::string measured;  ///< measured disk centres (test-ii CSV); empty: none
  int steps = 9;         ///< equal steps from 0° to 90°, when `steps_given`
  bool steps_given = false;  ///< false: 9, or the measured file's
  double payload_g = paper::kSectionTestPayloadG;  ///< the second run's payload [g]; 0: one run
  SyntheticOptions synthetic;
};
ExperimentReport run_section_experiment(const ExperimentRig& rig, const SectionExperiment& experiment);

/// Test iii: the whole robot in the C-c shape.
struct CcExperiment {
  std::string measured;  ///< measured section frames (test-iii CSV); empty: none
  double radius_mm = units::m_to_mm(calibration::CcTestOptions{}.radius);          ///< radius of the C [mm]
  double payload_g = units::kg_to_g(calibration::CcTestOptions{}.payload_mass);  ///< on the tool [g]
  SyntheticOptions synthetic;
};
ExperimentReport run_cc_experiment(const ExperimentRig& rig, const CcExperiment& experiment);

/// Test iv: tool deflection per payload, straight and C-c.
struct StiffnessExperiment {
  std::string measured;  ///< measured deflections (test-iv CSV); empty: none
  double radius_mm = units::m_to_mm(calibration::StiffnessTestOptions{}.cc_radius);  ///< of the C-c shape [mm]
  std::string payloads_g = stiffness_test_payloads_text();  ///< payloads on the tool [g], comma-separated
  /// The displacement hold's tension floor, a share of each cable's pretension (StiffnessTestOptions).
  double tension_floor = statics::kDefaultTensionFloor;
  SyntheticOptions synthetic;
};
ExperimentReport run_stiffness_experiment(const ExperimentRig& rig, const StiffnessExperiment& experiment);

/// The parameter fit to measurement files of tests ii–iv (rig.out_dir is not used).
struct FitExperiment {
  std::vector<std::string> measured;  ///< the files, told apart by their columns; at least one
  std::string params = "cable_EA,mu,E_backbone";  ///< the parameters to fit (parse_fit_parameters())
  std::string write_robot;  ///< write the fitted robot (YAML) here when the fit succeeds; empty: none
  double radius_mm = units::m_to_mm(calibration::CcTestOptions{}.radius);  ///< C radius of tests iii and iv [mm]
  int max_iterations = calibration::ParameterFitOptions{}.max_iterations;
  std::function<void(int iteration, double rms)> progress;  ///< per step, the RMS residual [m]; may be empty
};
/// @throws InvalidArgument without a measurement file or for a malformed parameter list.
ExperimentReport run_fit_experiment(const ExperimentRig& rig, const FitExperiment& experiment);

/// The measurement files of a fit, sorted into `data` by their kind; each as the report lists it.
std::vector<FitFile> load_fit_measurements(const std::vector<std::string>& paths, calibration::FitMeasurements& data);

/// Writes the report's plots into `dir`, records their paths in report.json["plots"] and returns them.
std::vector<std::string> write_plots(ExperimentReport& report, const std::filesystem::path& dir);

}  // namespace slender::io
