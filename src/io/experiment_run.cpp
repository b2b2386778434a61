#include "slender/io/experiment_run.hpp"

#include <algorithm>
#include <optional>
#include <random>
#include <utility>

#include <fmt/format.h>

#include "slender/calibration/friction_fit.hpp"
#include "slender/core/error.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/csv_metadata.hpp"
#include "slender/io/experiment_csv.hpp"
#include "slender/io/friction_csv.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/io/staged_directory.hpp"
#include "slender/model/mounting.hpp"

namespace slender::io {

namespace fs = std::filesystem;

std::string experiment_robot_path(const std::string& robot_path) {
  return robot_path.empty() ? default_robot_path() : robot_path;
}

model::RobotDescription load_experiment_robot(const std::string& robot_path, std::string* path) {
  const std::string p = experiment_robot_path(robot_path);
  if (path) *path = p;
  return load_robot_description(p);
}

model::PoseDescription rig_base(model::Rig rig, const model::RobotDescription& robot) {
  return model::rig_base(rig, robot.base);
}

model::Rig parse_rig(const std::string& name, const std::string& what) {
  for (const model::Rig rig : {model::Rig::Vertical, model::Rig::Horizontal, model::Rig::File})
    if (name == model::to_string(rig)) return rig;
  throw InvalidArgument(fmt::format("{}: '{}' is not a rig: vertical, horizontal or file", what, name));
}

namespace {

ExperimentSetting setting_of(const ExperimentRig& rig, const model::RobotDescription& robot,
                             const std::string& robot_path) {
  return {robot.name, robot_path, rig.rig, rig.out_dir};
}

// Writes a robot file that must load back; returns its line for the report's `written`.
std::string write_robot(const model::RobotDescription& robot, const std::string& path, const std::string& what) {
  const std::string yaml = format_robot_yaml(robot);
  (void)parse_robot(yaml, path);  // what is written must load back
  write_text_file(path, yaml);
  return fmt::format("{} ({})", path, what);
}

// The command that remakes a synthetic file: "slender experiment " + `test` (the test and its own
// flags), then --rig, --write-synthetic, the noise (--noise-deg with `heading_noise`), --seed
// and --perturb as given.
std::string synthetic_command(const std::string& test, const ExperimentRig& rig, const SyntheticOptions& options,
                              bool heading_noise) {
  return fmt::format("slender experiment {} --rig {} --write-synthetic {} --noise-mm {:g}{} --seed {}{}", test,
                     model::to_string(rig.rig), fs::path(options.file).filename().string(),
                     options.noise_mm, heading_noise ? fmt::format(" --noise-deg {:g}", options.noise_deg) : "",
                     options.seed, options.perturb.empty() ? "" : " --perturb " + options.perturb);
}

// A synthetic file says so in its name (and in its sidecar): data made by the model must not pass
// for a measurement. @throws InvalidArgument naming the flag and the file.
void check_synthetic_name(const SyntheticOptions& options) {
  const fs::path file(options.file);
  if (file.filename().string().find("synthetic") != std::string::npos) return;
  throw InvalidArgument(fmt::format("--write-synthetic '{}': the file's name must say that it is synthetic, e.g. '{}'",
                                    options.file, (file.parent_path() / (file.stem().string() + "-synthetic.csv")).string()));
}

// The end of every synthetic run: the file's comments (SYNTHETIC, the robot, the perturbation, the
// noise, the command that remakes it, then `columns`), the file, the report.
using Perturbation = std::pair<std::vector<calibration::FitParameter>, std::vector<double>>;

template <class Measurement, class Format>
ExperimentReport finish_synthetic(Measurement& m, const SyntheticOptions& options, const Perturbation& perturbation,
                                  const std::string& robot_path,
                                  const std::string& test, const std::string& noise_text, const std::string& command,
                                  const std::string& columns, Format format, const std::string& what,
                                  const std::string& name, const std::string& title, const std::string& text) {
  m.comments = synthetic_comments(test, robot_path, perturbation.first, perturbation.second, noise_text, options.seed,
                                  command);
  m.comments.push_back(columns);
  // The file and its sidecar (csv_metadata.hpp): format(m)'s comment lines go into the sidecar.
  write_csv_with_sidecar(options.file, format(m), {title + " (synthetic)", false, true, {}});
  auto report = synthetic_report(name, title, options.file, m.samples.size(), m.comments, text);
  report.written.push_back(fmt::format("{} (SYNTHETIC, {} {})", options.file, m.samples.size(), what));
  return report;
}

// The "true" robot of a synthetic run: `robot` with the --perturb scales.
model::RobotDescription perturbed(const model::RobotDescription& robot, const Perturbation& perturbation) {
  return calibration::scale_robot(robot, perturbation.first, perturbation.second);
}

// Synthetic test ii: the model's disk centres of the perturbed robot, with noise.
ExperimentReport section_synthetic(const ExperimentRig& rig, const SectionExperiment& e,
                                   const model::RobotDescription& robot, const std::string& robot_path,
                                   const calibration::SectionTestOptions& o, const model::PoseDescription& base) {
  check_synthetic_name(e.synthetic);
  const auto perturbation = parse_parameter_scales(e.synthetic.perturb, "--perturb");
  const auto truth = perturbed(robot, perturbation);
  const auto model = model::RobotModel::compile(calibration::section_test_robot(truth, o, base));
  const auto p = calibration::predict_section_test(model, o);
  if (!p.is_predicted()) return failed_report("section", "Test ii: one body section", p.message);
  std::mt19937_64 rng(e.synthetic.seed);
  auto m = calibration::synthetic_section_measurement(p, units::mm_to_m(e.synthetic.noise_mm), rng);
  std::string payloads;
  for (double kg : o.payload_masses) payloads += (payloads.empty() ? "" : " and ") + grams_text(kg);
  return finish_synthetic(
      m, e.synthetic, perturbation, robot_path, "test-ii",
      fmt::format("Gaussian, sigma {:g} mm on y and z of every disk", e.synthetic.noise_mm),
      synthetic_command(fmt::format("section --steps {} --payload-g {:g}", o.steps, e.payload_g), rig, e.synthetic,
                        false),
      fmt::format("Columns: step (0..{}, bend = 90 deg * step / {}), payload_g, bend_deg, disk (1..{}; 0 = base "
                  "disk), y_mm, z_mm",
                  o.steps, o.steps, p.disk_count - 1),
      format_section_csv, "disk centres", "section", "Test ii: one body section",
      fmt::format("Wrote SYNTHETIC test-ii data: {} ({} disk centres, {} steps, payloads {} g)\n", e.synthetic.file,
                  m.samples.size(), o.steps, payloads));
}

// Synthetic test iii: the model's frames of the perturbed robot, with noise.
ExperimentReport cc_synthetic(const ExperimentRig& rig, const CcExperiment& e, const model::RobotDescription& robot,
                              const std::string& robot_path, const calibration::CcTestOptions& o) {
  check_synthetic_name(e.synthetic);
  const auto perturbation = parse_parameter_scales(e.synthetic.perturb, "--perturb");
  const auto p = calibration::predict_cc_test(model::RobotModel::compile(perturbed(robot, perturbation)), o);
  if (!p.is_predicted()) return failed_report("cc", "Test iii: C-c shape", p.message);
  std::mt19937_64 rng(e.synthetic.seed);
  auto m = calibration::synthetic_cc_measurement(p, units::mm_to_m(e.synthetic.noise_mm),
                                                 units::deg_to_rad(e.synthetic.noise_deg), rng);
  return finish_synthetic(
      m, e.synthetic, perturbation, robot_path, "test-iii",
      fmt::format("Gaussian, sigma {:g} mm on y and z, {:g} deg on the heading of every frame", e.synthetic.noise_mm,
                  e.synthetic.noise_deg),
      synthetic_command(fmt::format("cc --radius-mm {:g}{}", e.radius_mm,
                                    e.payload_g > 0 ? fmt::format(" --payload-g {:g}", e.payload_g) : ""),
                        rig, e.synthetic, true),
      "Columns: pose (0 straight, 1 C-c), frame (0 base disk, i = distal disk of section i), y_mm, z_mm, heading_deg "
      "(direction of the frame's z axis from +y towards +z)",
      format_cc_csv, "frames", "cc", "Test iii: C-c shape",
      fmt::format("Wrote SYNTHETIC test-iii data: {} ({} section frames, straight and C-c)\n", e.synthetic.file,
                  m.samples.size()));
}

// Synthetic test iv: the model's deflections of the perturbed robot (displacement hold), with noise.
ExperimentReport stiffness_synthetic(const ExperimentRig& rig, const StiffnessExperiment& e,
                                     const model::RobotDescription& robot, const std::string& robot_path,
                                     calibration::StiffnessTestOptions o) {
  check_synthetic_name(e.synthetic);
  const auto perturbation = parse_parameter_scales(e.synthetic.perturb, "--perturb");
  o.holds = {statics::Hold::Displacement};
  const auto p = calibration::predict_stiffness_test(model::RobotModel::compile(perturbed(robot, perturbation)), o);
  if (!p.is_predicted()) return failed_report("stiffness", "Test iv: stiffness", p.message);
  std::mt19937_64 rng(e.synthetic.seed);
  auto m = calibration::synthetic_stiffness_measurement(p, units::mm_to_m(e.synthetic.noise_mm), rng);
  return finish_synthetic(
      m, e.synthetic, perturbation, robot_path, "test-iv",
      fmt::format("Gaussian, sigma {:g} mm on every deflection (then |.|)", e.synthetic.noise_mm),
      synthetic_command(fmt::format("stiffness --radius-mm {:g} --payloads-g {}", e.radius_mm, e.payloads_g), rig,
                        e.synthetic, false),
      "Columns: pose (0 straight, 1 C-c), payload_g (on the tool), deflection_mm (|tool displacement| from the "
      "unloaded pose, motors holding their displacements)",
      format_stiffness_csv, "deflections", "stiffness", "Test iv: stiffness",
      fmt::format("Wrote SYNTHETIC test-iv data: {} ({} deflections)\n", e.synthetic.file, m.samples.size()));
}

}  // namespace

ExperimentReport run_friction_experiment(const ExperimentRig& rig, const FrictionExperiment& e) {
  const std::string data_path =
      e.data_path.empty() ? (fs::path(data_directory()) / "data" / "friction-test-i-synthetic.csv").string() : e.data_path;
  const FrictionCsv data = load_friction_csv(data_path);
  const calibration::FrictionFit fit = calibration::fit_friction(data.dataset);
  // The robot, when one is to be written or was named.
  std::optional<model::RobotDescription> robot;
  std::string robot_path;
  if (!e.write_robot.empty() || !rig.robot_path.empty()) robot = load_experiment_robot(rig.robot_path, &robot_path);
  // A friction coefficient below zero would have friction push the cable along: no robot file is
  // written with one.
  const std::string non_physical = friction_non_physical(fit);
  const bool refused = !e.write_robot.empty() && !non_physical.empty();
  std::vector<std::string> written;
  if (robot && !e.write_robot.empty() && !refused) {
    auto fitted = *robot;
    fitted.friction = fit.friction;
    written.push_back(write_robot(fitted, e.write_robot, robot_path + " with the fitted μ(ψ)"));
  }
  auto report = friction_report(data_path, data, fit, robot_path, robot ? robot->friction : model::FrictionDescription{},
                                refused ? "" : e.write_robot, non_physical, rig.out_dir);
  report.written = written;
  if (refused) {
    report.status = ReportStatus::Refused;
    report.message = fmt::format("not writing {}: {}; a friction coefficient must be ≥ 0", e.write_robot, non_physical);
  }
  return report;
}

ExperimentReport run_section_experiment(const ExperimentRig& rig, const SectionExperiment& e) {
  std::string robot_path;
  const auto robot = load_experiment_robot(rig.robot_path, &robot_path);
  calibration::SectionTestOptions o;
  o.payload_masses = {0.0};
  if (units::g_to_kg(e.payload_g) > 1e-7) o.payload_masses.push_back(units::g_to_kg(e.payload_g));
  std::optional<calibration::SectionMeasurement> measured;
  if (!e.measured.empty()) {
    measured = load_section_csv(e.measured);
    if (!e.steps_given) o.steps = std::max(1, calibration::measured_steps(*measured));
  }
  if (e.steps_given) o.steps = e.steps;
  const auto base = rig_base(rig.rig, robot);
  if (!e.synthetic.file.empty()) return section_synthetic(rig, e, robot, robot_path, o, base);
  const auto model = model::RobotModel::compile(calibration::section_test_robot(robot, o, base));
  const auto p = calibration::predict_section_test(model, o);
  std::optional<calibration::SectionComparison> cmp;
  if (measured && p.is_predicted()) cmp = calibration::compare_section_test(p, *measured);
  return section_report(setting_of(rig, robot, robot_path), model, o, p, measured ? &*measured : nullptr,
                        cmp ? &*cmp : nullptr);
}

ExperimentReport run_cc_experiment(const ExperimentRig& rig, const CcExperiment& e) {
  std::string robot_path;
  auto robot = load_experiment_robot(rig.robot_path, &robot_path);
  calibration::CcTestOptions o;
  o.radius = units::mm_to_m(e.radius_mm);
  o.payload_mass = units::g_to_kg(e.payload_g);
  robot.base = rig_base(rig.rig, robot);
  if (!e.synthetic.file.empty()) return cc_synthetic(rig, e, robot, robot_path, o);
  std::optional<calibration::CcMeasurement> measured;
  if (!e.measured.empty()) measured = load_cc_csv(e.measured);
  const auto model = model::RobotModel::compile(robot);
  const auto p = calibration::predict_cc_test(model, o);
  std::optional<calibration::CcComparison> cmp;
  if (measured && p.is_predicted()) cmp = calibration::compare_cc_test(p, *measured);
  return cc_report(setting_of(rig, robot, robot_path), model, e.radius_mm, e.payload_g, p,
                   measured ? &*measured : nullptr, cmp ? &*cmp : nullptr);
}

ExperimentReport run_stiffness_experiment(const ExperimentRig& rig, const StiffnessExperiment& e) {
  std::string robot_path;
  auto robot = load_experiment_robot(rig.robot_path, &robot_path);
  calibration::StiffnessTestOptions o;
  o.cc_radius = units::mm_to_m(e.radius_mm);
  o.payload_masses = parse_payloads_g(e.payloads_g);
  o.tension_floor = e.tension_floor;
  robot.base = rig_base(rig.rig, robot);
  if (!e.synthetic.file.empty()) return stiffness_synthetic(rig, e, robot, robot_path, o);
  std::optional<calibration::StiffnessMeasurement> measured;
  if (!e.measured.empty()) measured = load_stiffness_csv(e.measured);
  const auto model = model::RobotModel::compile(robot);
  const auto p = calibration::predict_stiffness_test(model, o);
  std::optional<calibration::StiffnessComparison> cmp;
  if (measured && p.is_predicted()) cmp = calibration::compare_stiffness_test(p, *measured);
  return stiffness_report(setting_of(rig, robot, robot_path), e.radius_mm, o, p, measured ? &*measured : nullptr,
                          cmp ? &*cmp : nullptr);
}

std::vector<FitFile> load_fit_measurements(const std::vector<std::string>& paths, calibration::FitMeasurements& data) {
  std::vector<FitFile> files;
  for (const auto& path : paths) {
    auto any = load_measurement_csv(path);
    auto& file = files.emplace_back(FitFile{path, any.kind, 0, {}});
    const auto take = [&file](auto& measurement, auto& into) {
      file.samples = measurement.samples.size();
      file.comments = measurement.comments;
      into.push_back(std::move(measurement));
    };
    switch (any.kind) {
      case MeasurementKind::Section: take(any.section, data.section); break;
      case MeasurementKind::Cc: take(any.cc, data.cc); break;
      case MeasurementKind::Stiffness: take(any.stiffness, data.stiffness); break;
    }
  }
  return files;
}

ExperimentReport run_fit_experiment(const ExperimentRig& rig, const FitExperiment& e) {
  std::string robot_path;
  const auto robot = load_experiment_robot(rig.robot_path, &robot_path);
  const auto parameters = calibration::parse_fit_parameters(e.params);
  if (e.measured.empty()) throw InvalidArgument("--measured: give at least one measurement file");
  calibration::FitMeasurements data;
  data.base = rig_base(rig.rig, robot);
  data.cc_options.radius = units::mm_to_m(e.radius_mm);
  data.stiffness_options.cc_radius = units::mm_to_m(e.radius_mm);
  const std::vector<FitFile> files = load_fit_measurements(e.measured, data);
  calibration::ParameterFitOptions options;
  options.max_iterations = e.max_iterations;
  options.progress = e.progress;
  const auto fit = calibration::fit_parameters(robot, parameters, data, options);
  auto report = fit_report(robot_path, robot, rig.rig, files, fit);
  if (fit.is_fitted() && !e.write_robot.empty()) {
    report.written.push_back(
        write_robot(fit.fitted, e.write_robot, robot_path + " with the identifiable fitted parameters"));
    report.text += "Robot with the fitted (identifiable) parameters: " + e.write_robot + "\n";
    report.json["robot_written"] = e.write_robot;
  }
  return report;
}

std::vector<std::string> write_plots(ExperimentReport& report, const fs::path& dir) {
  std::vector<std::string> paths;
  if (report.plots.empty()) return paths;
  for (const auto& [file, svg] : report.plots) {
    write_text_file(dir / file, svg);
    paths.push_back((dir / file).string());
  }
  report.json["plots"] = paths;
  return paths;
}

}  // namespace slender::io
