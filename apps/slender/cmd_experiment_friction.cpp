// slender experiment friction: test i (paper Sec. IV.A) — μ per cable angle and the quadratic μ(ψ).
#include <algorithm>
#include <array>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "experiment_common.hpp"
#include "slender/calibration/friction_fit.hpp"
#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/friction_csv.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/io/svg_plot.hpp"
#include "slender/io/text_table.hpp"

namespace slender::cli::experiment {

namespace {

nlohmann::json array3(const std::array<double, 3>& a) { return nlohmann::json::array({a[0], a[1], a[2]}); }

nlohmann::json matrix3(const Eigen::Matrix3d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return rows;
}

nlohmann::json coefficients_json(const calibration::FrictionFit& fit, bool per_degree) {
  nlohmann::json j;
  j["coefficients"] = array3(per_degree ? fit.coefficients_per_degree() : fit.coefficients());
  if (fit.has_uncertainty()) {
    j["standard_errors"] = array3(per_degree ? fit.standard_errors_per_degree() : fit.standard_errors());
    j["covariance"] = matrix3(per_degree ? fit.covariance_per_degree() : fit.covariance);
  } else {
    j["standard_errors"] = nullptr;
    j["covariance"] = nullptr;
  }
  return j;
}

nlohmann::json friction_json(const io::FrictionCsv& data, const calibration::FrictionFit& fit) {
  nlohmann::json j;
  j["schema"] = "slender.experiment.friction/1";
  j["data"] = data.dataset.source;
  j["data_comments"] = data.comments;
  j["sample_count"] = fit.sample_count;
  j["angles"] = nlohmann::json::array();
  for (const auto& a : fit.angles)
    j["angles"].push_back({{"cable_angle_deg", units::rad_to_deg(a.cable_angle)},
                           {"cable_angle_rad", a.cable_angle},
                           {"samples", a.sample_count},
                           {"mu", a.mu},
                           {"mu_standard_error", a.mu_standard_error},
                           {"r_squared", a.r_squared},
                           {"rows", a.rows},
                           {"normal_force_n", a.normal_forces},
                           {"friction_force_n", a.friction_forces},
                           {"residuals_n", a.residuals}});
  nlohmann::json q;
  q["law"] = "mu = c0 + c1*psi + c2*psi^2, psi = cable angle theta";
  q["weights"] = "1/se^2 of each angle's mu";
  q["covariance_scaling"] = "(X^T W X)^-1 times max(1, reduced chi-square)";
  q["is_exact_fit"] = fit.is_exact_fit;
  q["has_uncertainty"] = fit.has_uncertainty();
  q["chi_square"] = fit.chi_square;
  q["degrees_of_freedom"] = fit.degrees_of_freedom;
  q["residuals"] = fit.quadratic_residuals;
  q["psi_rad"] = coefficients_json(fit, false);
  q["psi_deg"] = coefficients_json(fit, true);
  j["quadratic"] = q;
  return j;
}

/// μ per angle with ±se bars and the fitted quadratic (paper Fig. 6(c)).
io::Plot friction_mu_plot(const calibration::FrictionFit& fit) {
  io::Plot plot;
  plot.title = "Test i: friction coefficient vs cable angle";
  plot.x = {"cable angle θ (= ψ)", "°"};
  plot.y = {"friction coefficient μ", "–"};
  plot.y.min = 0.0;
  plot.legend_position = io::LegendPosition::TopLeft;

  io::PlotSeries measured;
  measured.label = "μ per angle (±1 se)";
  for (const auto& a : fit.angles) {
    measured.x.push_back(units::rad_to_deg(a.cable_angle));
    measured.y.push_back(a.mu);
    measured.y_error.push_back(a.mu_standard_error);
  }
  const double psi_max = 1.1 * fit.angles.back().cable_angle;
  io::PlotSeries curve, upper, lower;
  const auto c = fit.coefficients_per_degree();
  curve.label = fmt::format("fit μ = {:.4g} + {:.4g}·ψ + {:.4g}·ψ² (ψ in °)", c[0], c[1], c[2]);
  curve.points = upper.points = lower.points = false;
  curve.line = upper.line = lower.line = true;
  curve.color = "#d62728";
  upper.color = lower.color = "#d62728";
  upper.dashed = lower.dashed = true;
  upper.line_width = lower.line_width = 1.0;
  upper.label = "fit ±1σ";
  constexpr int kCurvePoints = 101;
  for (int i = 0; i < kCurvePoints; ++i) {
    const double psi = psi_max * i / (kCurvePoints - 1);
    const double deg = units::rad_to_deg(psi);
    curve.x.push_back(deg);
    curve.y.push_back(fit.mu(psi));
    upper.x.push_back(deg);
    upper.y.push_back(fit.mu(psi) + fit.mu_standard_error(psi));
    lower.x.push_back(deg);
    lower.y.push_back(fit.mu(psi) - fit.mu_standard_error(psi));
  }
  measured.color = "#1f77b4";
  plot.series.push_back(measured);
  plot.series.push_back(curve);
  if (fit.has_uncertainty()) {
    plot.series.push_back(upper);
    plot.series.push_back(lower);
  }
  plot.x.min = 0.0;
  return plot;
}

/// F_f against F_N per angle with the fitted lines through the origin (paper Fig. 6(b)).
io::Plot friction_forces_plot(const calibration::FrictionFit& fit) {
  io::Plot plot;
  plot.title = "Test i: friction force vs normal force per cable angle";
  plot.x = {"normal force F_N = (F + W)·sin(θ/2)", "N"};
  plot.y = {"friction force F_f = F − W", "N"};
  plot.x.min = 0.0;
  plot.legend_position = io::LegendPosition::TopLeft;
  for (const auto& a : fit.angles) {
    io::PlotSeries points;
    points.label = fmt::format("θ = {:g}°: μ = {:.4f}", units::rad_to_deg(a.cable_angle), a.mu);
    points.x = a.normal_forces;
    points.y = a.friction_forces;
    plot.series.push_back(points);
  }
  // Each angle's line in the colour of its points.
  for (size_t i = 0; i < fit.angles.size(); ++i) {
    const auto& a = fit.angles[i];
    const double f_max = *std::max_element(a.normal_forces.begin(), a.normal_forces.end());
    io::PlotSeries line;
    line.points = false;
    line.line = true;
    line.x = {0.0, 1.05 * f_max};
    line.y = {0.0, 1.05 * f_max * a.mu};
    line.color = io::palette_colour(i);
    plot.series[i].color = line.color;
    plot.series.push_back(line);
  }
  return plot;
}

}  // namespace

Report friction_report(const FrictionRequest& o, std::ostream& err) {
  std::ostringstream out;
  const std::string data_path = o.data_path.empty() ? default_data_path("friction-test-i.csv") : o.data_path;
  const io::FrictionCsv data = io::load_friction_csv(data_path);
  const calibration::FrictionFit fit = calibration::fit_friction(data.dataset);

  // The robot, when one is to be written or was named.
  std::optional<model::RobotDescription> robot;
  std::string robot_path;
  if (!o.write_robot.empty() || !o.common.robot.robot_path.empty()) {
    robot_path = o.common.robot.robot_path.empty() ? io::default_robot_path() : o.common.robot.robot_path;
    robot = io::load_robot_description(robot_path);
  }
  const model::FrictionDescription robot_friction_before = robot ? robot->friction : model::FrictionDescription{};

  Report report;
  report.name = "friction";
  report.title = "Test i: friction";
  report.plots = {{"friction.svg", io::render_svg(friction_mu_plot(fit))},
                  {"friction-forces.svg", io::render_svg(friction_forces_plot(fit))}};

  // A friction coefficient below zero would have friction push the cable along: no robot file is
  // written with one. Checked at every measured angle and along the fitted quadratic up to the largest.
  std::string non_physical;
  for (const auto& a : fit.angles)
    if (a.mu < 0 && non_physical.empty())
      non_physical = fmt::format("the fit gives μ = {:.4g} at θ = {:g}° (its load-cell readings are below their "
                                 "weights, F < W, so the friction force F − W is negative)",
                                 a.mu, units::rad_to_deg(a.cable_angle));
  if (non_physical.empty() && !fit.angles.empty()) {
    constexpr int kChecks = 100;
    const double psi_max = fit.angles.back().cable_angle;
    for (int i = 0; i <= kChecks && non_physical.empty(); ++i) {
      const double psi = psi_max * i / kChecks;
      if (fit.mu(psi) < 0)
        non_physical = fmt::format("the fitted μ(ψ) is {:.4g} at ψ = {:.3g}°", fit.mu(psi), units::rad_to_deg(psi));
    }
  }
  if (robot) {
    robot->friction = fit.friction;
    if (!o.write_robot.empty() && !non_physical.empty()) {
      report.ok = false;
      report.message = fmt::format("not writing {}: {}; a friction coefficient must be ≥ 0", o.write_robot, non_physical);
    } else if (!o.write_robot.empty()) {
      const std::string yaml = io::format_robot_yaml(*robot);
      (void)io::parse_robot(yaml, o.write_robot);  // what is written must load back
      write_text_file(o.write_robot, yaml);
      err << "slender: wrote " << o.write_robot << " (" << robot_path << " with the fitted μ(ψ))\n";
    }
  }

  {
    nlohmann::json& j = report.json;
    j = friction_json(data, fit);
    j["robot"] = robot ? nlohmann::json(robot_path) : nlohmann::json(nullptr);
    j["robot_mu_coefficients_before_psi_rad"] =
        robot ? array3(robot_friction_before.coefficients) : nlohmann::json(nullptr);
    j["robot_written"] =
        o.write_robot.empty() || !report.ok ? nlohmann::json(nullptr) : nlohmann::json(o.write_robot);
    j["physical"] = non_physical.empty();
    if (!non_physical.empty()) j["non_physical"] = non_physical;
  }

  out << fmt::format("Test i, friction (paper Sec. IV.A): {} samples at {} cable angles from {}\n", fit.sample_count,
                     fit.angles.size(), data_path);
  if (!data.comments.empty() && !data.comments.front().empty()) out << "  data: " << data.comments.front() << "\n";
  out << "\nPer angle: least-squares line through the origin F_f = μ·F_N, with F_f = F − W and "
         "F_N = (F + W)·sin(θ/2)\n";
  io::TextTable per_angle({"angle θ [°]", "samples", "μ", "se(μ)", "R²", "rows"});
  for (const auto& a : fit.angles) {
    const auto [lo, hi] = std::minmax_element(a.rows.begin(), a.rows.end());
    per_angle.add_row({fmt::format("{:g}", units::rad_to_deg(a.cable_angle)), std::to_string(a.sample_count),
                       io::fixed(a.mu, 5), io::fixed(a.mu_standard_error, 5), io::fixed(a.r_squared, 4),
                       fmt::format("{}–{}", *lo, *hi)});
  }
  out << per_angle.render() << "\n";

  out << "Quadratic μ(ψ) = c0 + c1·ψ + c2·ψ², ψ = θ, weighted by 1/se(μ)²\n";
  const auto c_deg = fit.coefficients_per_degree();
  const auto& c_rad = fit.coefficients();
  const auto se_deg = fit.standard_errors_per_degree();
  const auto se_rad = fit.standard_errors();
  auto pm = [&](double value, double se) {
    return fit.has_uncertainty() ? fmt::format("{:.6g} ± {:.2g}", value, se) : fmt::format("{:.6g}", value);
  };
  io::TextTable coefficients({"coefficient", "ψ in degrees", "ψ in rad"});
  const char* names[] = {"c0", "c1", "c2"};
  for (int i = 0; i < 3; ++i) coefficients.add_row({names[i], pm(c_deg[i], se_deg[i]), pm(c_rad[i], se_rad[i])});
  out << coefficients.render();
  if (fit.is_exact_fit)
    out << "Exact fit: three angles fix the quadratic, so no uncertainty is available (give four or more).\n";
  else
    out << fmt::format("χ² = {:.3g} on {} degrees of freedom (reduced {:.3g}); ± is one standard error from the "
                       "per-angle errors, times √(reduced χ²) when that exceeds 1.\n",
                       fit.chi_square, fit.degrees_of_freedom, fit.chi_square / fit.degrees_of_freedom);
  out << fmt::format("Robot file: friction: {{psi_unit: deg, mu_coefficients: [{:.6g}, {:.6g}, {:.6g}]}}\n", c_deg[0],
                     c_deg[1], c_deg[2]);
  if (!non_physical.empty()) out << "NOT PHYSICAL, not for a robot file: " << non_physical << "\n";
  if (robot) {
    const auto& b = robot_friction_before.coefficients;
    const double k = 1.0 / units::kDegPerRad;
    out << fmt::format("{} had [{:.6g}, {:.6g}, {:.6g}] (ψ in degrees){}\n", robot_path, b[0], b[1] * k, b[2] * k * k,
                       o.write_robot.empty() || !report.ok ? "" : fmt::format("; written with the fit to {}", o.write_robot));
  }
  const fs::path dir(o.common.out_dir);
  out << fmt::format("Plots: {}, {}\n", (dir / "friction.svg").string(), (dir / "friction-forces.svg").string());
  const auto c = fit.coefficients_per_degree();
  report.headline = fmt::format("{} samples at {} angles; μ(ψ) = {:.4g} + {:.4g}·ψ + {:.4g}·ψ² (ψ in °)", fit.sample_count,
                                fit.angles.size(), c[0], c[1], c[2]);
  report.text = out.str();
  return report;
}

void register_friction(CLI::App& experiment, Action& action) {
  auto options = std::make_shared<FrictionRequest>();
  auto* cmd = experiment.add_subcommand(
      "friction",
      "Test i: fit μ per cable angle (F_f = μ·F_N through the origin) and the quadratic μ(ψ) through them; "
      "write plots, optionally a robot file with the fitted μ");
  add_common_options(*cmd, options->common, false);
  cmd->add_option("--data", options->data_path,
                  "Test-i CSV: cable_angle_deg, weight_kg (or weight_n), load_cell_n; "
                  "default: data/friction-test-i.csv in the data directory");
  cmd->add_option("--write-robot", options->write_robot,
                  "Write the robot (--robot, or the default robot) with the fitted μ(ψ) to this YAML file");
  cmd->callback([&action, options] {
    action = [options](std::ostream& out, std::ostream& err) {
      Report report = friction_report(*options, err);
      write_plots(report, prepare_out_dir(options->common.out_dir), err);
      return finish(report, options->common.robot.json, out, err);
    };
  });
}

}  // namespace slender::cli::experiment
