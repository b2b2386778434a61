#pragma once
/// The paper's validation tests (Sec. IV) and the parameter fit as reports: the human table, the
/// JSON summary and the plots of one run, from the calibration's results. The CLI prints one or
/// files them into a directory (`slender experiment all`); the Python module and the viewer can
/// use the same. Lengths in the tables are in mm, masses in g (docs/experiments.md).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "slender/calibration/experiments.hpp"
#include "slender/calibration/friction_fit.hpp"
#include "slender/calibration/parameter_fit.hpp"
#include "slender/io/experiment_csv.hpp"
#include "slender/io/friction_csv.hpp"
#include "slender/model/mounting.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::io {

/// How an experiment's run ended.
enum class ReportStatus {
  Complete,     ///< its tables, JSON and plots are all there
  SolveFailed,  ///< a prediction's or the fit's solve failed (exit 1)
  Refused,      ///< a request refused: a fitted μ(ψ) below 0 is not written into a robot file (exit 1)
};
const char* to_string(ReportStatus status);

/// What one experiment produced.
struct ExperimentReport {
  std::string name;      ///< "friction", "section", "cc", "stiffness": file names in `experiment all`
  std::string title;     ///< "Test ii: one body section"
  std::string headline;  ///< one line of the key numbers, for the index page
  std::string text;      ///< the human table
  nlohmann::json json;   ///< the JSON summary (its "plots" are added when they are written)
  std::vector<std::pair<std::string, std::string>> plots;  ///< file name → SVG document
  ReportStatus status = ReportStatus::Complete;
  std::string message;   ///< why, when not complete
  bool is_complete() const { return status == ReportStatus::Complete; }
  std::vector<std::string> written;  ///< files written besides the plots, each with what it holds:
                                     ///< "s.csv (SYNTHETIC, 54 disk centres)"
};

/// A report of a run that failed before its tables: `message` says why.
ExperimentReport failed_report(const std::string& name, const std::string& title, const std::string& message);

/// Where an experiment ran, as its report states it.
struct ExperimentSetting {
  std::string robot_name;
  std::string robot_path;  ///< the robot file's path
  model::Rig rig = model::Rig::Vertical;  ///< the rig's pose, or the robot file's base (model-notes §5, §7)
  std::string out_dir;     ///< the directory the plots go to, for the report's "Plots:" line
};

/// The rig's pose in words, for a report's first line ("the robot file's base" for Rig::File).
std::string base_text(model::Rig rig);
/// The rig's pose as the JSON's "base" names it: "test rig", "horizontal test rig" or "robot file".
std::string base_json(model::Rig rig);
/// What a position's y and z are in the rig's bending plane, for the reports' tables.
std::string plane_text(model::Rig rig);
/// "0.123" [mm] from metres with `decimals`, for tables.
std::string mm_text(double metres, int decimals = 3);
std::string percent_text(double value, int decimals = 2);
/// "90.8" [g] from kilograms.
std::string grams_text(double kg);

/// Test i: μ per angle, the quadratic μ(ψ), its plots. `robot_path` empty: no robot named;
/// `friction_before`: that robot's friction before the fit; `robot_written`: the file the robot
/// with the fit went to (empty: none); `non_physical`: friction_non_physical(fit).
ExperimentReport friction_report(const std::string& data_path, const FrictionCsv& data,
                                 const calibration::FrictionFit& fit, const std::string& robot_path,
                                 const model::FrictionDescription& friction_before, const std::string& robot_written,
                                 const std::string& non_physical, const std::string& out_dir);
/// Why the fit's μ is not physical (below zero at a measured angle or along the fitted quadratic
/// up to the largest angle: friction would push the cable along); empty when it is.
std::string friction_non_physical(const calibration::FrictionFit& fit);

/// Test ii on `model` (the section-test robot). `measured` and `comparison` may be null.
ExperimentReport section_report(const ExperimentSetting& setting, const model::RobotModel& model,
                                const calibration::SectionTestOptions& options,
                                const calibration::SectionPrediction& prediction,
                                const calibration::SectionMeasurement* measured,
                                const calibration::SectionComparison* comparison);

/// Test iii on `model`; the commanded radius and payload as given [mm, g], as the report echoes them.
ExperimentReport cc_report(const ExperimentSetting& setting, const model::RobotModel& model, double radius_mm,
                           double payload_g, const calibration::CcPrediction& prediction,
                           const calibration::CcMeasurement* measured, const calibration::CcComparison* comparison);

/// Test iv; the C radius as given [mm]. `measured` and `comparison` may be null.
ExperimentReport stiffness_report(const ExperimentSetting& setting, double radius_mm,
                                  const calibration::StiffnessTestOptions& options,
                                  const calibration::StiffnessPrediction& prediction,
                                  const calibration::StiffnessMeasurement* measured,
                                  const calibration::StiffnessComparison* comparison);

/// The report of a `--write-synthetic` run: which file, how many samples (`what`: "disk
/// centres", ...), and the file's comments.
ExperimentReport synthetic_report(const std::string& name, const std::string& title, const std::string& file,
                                  size_t samples, const std::vector<std::string>& comments, const std::string& text);

/// `slender experiment all`'s index page: a table of the reports (status, headline, files
/// DIR/<name>.txt, DIR/<name>.json and the plots), then each one's plots and table. `robot`: its path.
std::string experiment_index_html(const std::vector<ExperimentReport>& reports, const std::string& robot);
/// One line per report: title, ok or FAILED, `seconds` it took, headline or message.
std::string experiments_summary_text(const std::vector<ExperimentReport>& reports, const std::vector<double>& seconds);
/// "slender.experiment.all/1": each report's name, title, status, time and files in `dir`.
nlohmann::json experiments_to_json(const std::vector<ExperimentReport>& reports, const std::vector<double>& seconds,
                                   const std::string& dir);

/// One measurement file of a parameter fit, as its report lists it.
struct FitFile {
  std::string path;
  MeasurementKind kind = MeasurementKind::Section;
  size_t samples = 0;
  std::vector<std::string> comments;  ///< the file's comment lines
};

/// `slender fit`'s report (name "fit"): the files, each parameter's scale, standard error and
/// identifiability, the residuals and the correlations; ok and message are the fit's. Its JSON's
/// "robot_written" is null: the caller names the file it writes the fitted robot to.
ExperimentReport fit_report(const std::string& robot_path, const model::RobotDescription& robot, model::Rig rig,
                            const std::vector<FitFile>& files, const calibration::ParameterFit& fit);

}  // namespace slender::io
