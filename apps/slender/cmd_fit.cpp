// slender fit: least-squares identification of robot parameters (scales on cable EA, friction, backbone
// modulus, disk mass) from the measurement files of tests ii–iv.
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "cli.hpp"
#include "experiment_common.hpp"
#include "slender/calibration/parameter_fit.hpp"
#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/experiment_csv.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/io/text_table.hpp"

namespace slender::cli {

namespace {

using calibration::FitParameter;

struct FitRequest {
  experiment::CommonOptions common;
  std::vector<std::string> measured;
  std::string params = "cable_EA,mu,E_backbone";
  std::string write_robot;
  double radius_mm = 564.14;
  int max_iterations = 30;
};

/// The quantity a scale multiplies, at scale 1 and at `scale`, for the table.
std::string value_text(const model::RobotDescription& robot, FitParameter p, double scale) {
  switch (p) {
    case FitParameter::CableStiffness:
      if (robot.cables.empty()) return "";
      return fmt::format("EA of {}: {:.4g} → {:.4g} kN", robot.cables.front().name,
                         robot.cables.front().axial_stiffness * 1e-3, robot.cables.front().axial_stiffness * scale * 1e-3);
    case FitParameter::Friction:
      return fmt::format("μ at ψ = 10°: {:.4f} → {:.4f}", robot.friction.mu(units::deg_to_rad(10)),
                         robot.friction.mu(units::deg_to_rad(10)) * scale);
    case FitParameter::BackboneModulus:
      if (robot.sections.empty()) return "";
      return fmt::format("E of section 1: {:.4g} → {:.4g} GPa", robot.sections.front().backbone.youngs_modulus * 1e-9,
                         robot.sections.front().backbone.youngs_modulus * scale * 1e-9);
    case FitParameter::DiskMass:
      if (robot.sections.empty()) return "";
      return fmt::format("disk of section 1: {:.4g} → {:.4g} g", units::kg_to_g(robot.sections.front().disk.mass),
                         units::kg_to_g(robot.sections.front().disk.mass * scale));
  }
  return "";
}

int run_fit(const FitRequest& o, std::ostream& out, std::ostream& err) {
  std::string robot_path;
  const auto robot = experiment::load_description(o.common.robot, &robot_path);
  const auto parameters = calibration::parse_fit_parameters(o.params);
  if (o.measured.empty()) throw InvalidArgument("--measured: give at least one measurement file");

  calibration::FitMeasurements data;
  data.base = experiment::rig_base(o.common, robot);
  data.cc_options.radius = units::mm_to_m(o.radius_mm);
  data.stiffness_options.cc_radius = units::mm_to_m(o.radius_mm);
  nlohmann::json files = nlohmann::json::array();
  std::ostringstream text;
  text << fmt::format("Parameter fit (Levenberg–Marquardt, central-difference Jacobian) of {} to {} file{}; {}\n",
                      robot.name, o.measured.size(), o.measured.size() > 1 ? "s" : "", experiment::base_text(o.common));
  for (const auto& path : o.measured) {
    auto any = io::load_measurement_csv(path);
    std::string what;
    std::vector<std::string> comments;
    size_t samples = 0;
    switch (any.kind) {
      case io::MeasurementKind::Section:
        samples = any.section.samples.size();
        what = fmt::format("test ii, {} disk centres", samples);
        comments = any.section.comments;
        data.section.push_back(std::move(any.section));
        break;
      case io::MeasurementKind::Cc:
        samples = any.cc.samples.size();
        what = fmt::format("test iii, {} section frames", samples);
        comments = any.cc.comments;
        data.cc.push_back(std::move(any.cc));
        break;
      case io::MeasurementKind::Stiffness:
        samples = any.stiffness.samples.size();
        what = fmt::format("test iv, {} deflections", samples);
        comments = any.stiffness.comments;
        data.stiffness.push_back(std::move(any.stiffness));
        break;
    }
    text << fmt::format("  {} ({}){}\n", path, what, comments.empty() ? "" : ": " + comments.front());
    files.push_back({{"file", path}, {"experiment", io::to_string(any.kind)}, {"samples", samples}, {"comments", comments}});
  }

  calibration::ParameterFitOptions options;
  options.max_iterations = o.max_iterations;
  options.progress = [&err](int iteration, double rms) {
    err << fmt::format("slender: fit step {}: RMS residual {:.4f} mm\n", iteration, units::m_to_mm(rms));
  };
  const auto fit = calibration::fit_parameters(robot, parameters, data, options);

  nlohmann::json j;
  j["schema"] = "slender.fit/1";
  j["robot"] = robot_path;
  j["files"] = files;
  j["ok"] = fit.ok;
  j["message"] = fit.message;
  j["residual_count"] = fit.residual_count;
  j["iterations"] = fit.iterations;
  j["evaluations"] = fit.evaluations;
  j["rms_before_mm"] = units::m_to_mm(fit.rms_before);
  j["rms_after_mm"] = units::m_to_mm(fit.rms_after);
  j["sigma_mm"] = units::m_to_mm(fit.sigma);
  j["parameters"] = nlohmann::json::array();
  if (!fit.ok) {
    if (o.common.robot.json) write_json(out, j);
    else out << text.str() << "FAILED: " << fit.message << "\n";
    err << "slender: fit failed: " << fit.message << "\n";
    return kExitAnswerNo;
  }

  text << fmt::format("\n{} residuals (disk and frame coordinates, deflections)\n", fit.residual_count);
  io::TextTable t({"parameter", "start", "fitted", "± se", "status", "value"});
  for (const auto& f : fit.parameters) {
    const bool finite_se = std::isfinite(f.standard_error);
    std::string status = f.identifiable ? "fitted" : "NOT IDENTIFIABLE";
    if (!f.identifiable)
      status += std::isfinite(f.unidentified_scale) && finite_se
                    ? fmt::format(" (reached {:.4g} ± {:.2g}; held at 1, not written)", f.unidentified_scale, f.standard_error)
                    : " (the data do not depend on it; held at 1, not written)";
    t.add_row({f.name, "1", f.identifiable ? fmt::format("{:.5g}", f.scale) : "–",
               finite_se ? fmt::format("{:.2g}", f.standard_error) : "∞", status,
               f.identifiable ? value_text(robot, f.parameter, f.scale) : ""});
    j["parameters"].push_back(
        {{"name", f.name},
         {"meaning", calibration::parameter_meaning(f.parameter)},
         {"identifiable", f.identifiable},
         {"scale", f.identifiable ? nlohmann::json(f.scale) : nlohmann::json(nullptr)},
         {"standard_error", finite_se ? nlohmann::json(f.standard_error) : nlohmann::json(nullptr)},
         {"unidentified_scale",
          std::isfinite(f.unidentified_scale) ? nlohmann::json(f.unidentified_scale) : nlohmann::json(nullptr)}});
  }
  text << t.render();
  text << fmt::format("Scales multiply the robot file's values (1 = as in the file). RMS residual: before {:.4f} mm, "
                      "after {:.4f} mm (σ = {:.4f} mm); {} LM steps, {} model evaluations.\n",
                      units::m_to_mm(fit.rms_before), units::m_to_mm(fit.rms_after), units::m_to_mm(fit.sigma),
                      fit.iterations, fit.evaluations);
  if (fit.covariance.size() > 1) {
    text << "Correlations of the fitted scales:";
    const auto& C = fit.covariance;
    for (Eigen::Index a = 0; a < C.rows(); ++a)
      for (Eigen::Index b = a + 1; b < C.cols(); ++b) {
        std::vector<std::string> names;
        for (const auto& f : fit.parameters)
          if (f.identifiable) names.push_back(f.name);
        text << fmt::format(" {}–{} {:+.3f}", names[a], names[b], C(a, b) / std::sqrt(C(a, a) * C(b, b)));
      }
    text << "\n";
  }
  nlohmann::json cov = nlohmann::json::array();
  for (Eigen::Index a = 0; a < fit.covariance.rows(); ++a) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index b = 0; b < fit.covariance.cols(); ++b) row.push_back(fit.covariance(a, b));
    cov.push_back(row);
  }
  j["covariance"] = cov;

  if (!o.write_robot.empty()) {
    const std::string yaml = io::format_robot_yaml(fit.fitted);
    (void)io::parse_robot(yaml, o.write_robot);  // what is written must load back
    write_text_file(o.write_robot, yaml);
    err << "slender: wrote " << o.write_robot << " (" << robot_path << " with the identifiable fitted parameters)\n";
    text << "Robot with the fitted (identifiable) parameters: " << o.write_robot << "\n";
  }
  j["robot_written"] = o.write_robot.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.write_robot);
  if (o.common.robot.json) write_json(out, j);
  else out << text.str();
  return kExitDone;
}

}  // namespace

void register_fit_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<FitRequest>();
  auto* cmd = app.add_subcommand(
      "fit",
      "Fit robot parameters (scales on cable EA, friction μ, backbone E, disk mass) to measurement files of tests "
      "ii–iv by Levenberg–Marquardt; report values, standard errors, residuals; optionally write the robot");
  add_robot_options(*cmd, o->common.robot);
  cmd->add_option("--measured", o->measured,
                  "Measurement files of tests ii, iii, iv (CSV, told apart by their columns), comma-separated")
      ->delimiter(',')
      ->required();
  cmd->add_option("--params", o->params, "Parameters to fit: cable_EA, mu, E_backbone, disk_mass (comma-separated)")
      ->capture_default_str();
  cmd->add_option("--write-robot", o->write_robot, "Write the robot with the fitted identifiable parameters (YAML)");
  cmd->add_option("--radius-mm", o->radius_mm, "C radius of the C-c shape of tests iii and iv [mm]")
      ->check(positive())
      ->capture_default_str();
  cmd->add_option("--max-iterations", o->max_iterations, "Levenberg–Marquardt step limit")
      ->check(in_range(1, 1000))
      ->capture_default_str();
  cmd->add_flag("--file-base", o->common.file_base, "Keep the robot file's base pose instead of the test rig's");
  cmd->callback([&action, o] { action = [o](std::ostream& out, std::ostream& err) { return run_fit(*o, out, err); }; });
}

}  // namespace slender::cli
