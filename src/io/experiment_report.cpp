#include "slender/io/experiment_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "slender/core/units.hpp"
#include "io/detail/svg_plot.hpp"
#include "slender/io/text_table.hpp"

namespace slender::io {

using namespace detail;  // the plot writer, io/detail/svg_plot.hpp

namespace fs = std::filesystem;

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

nlohmann::json friction_json(const FrictionCsv& data, const calibration::FrictionFit& fit) {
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
Plot friction_mu_plot(const calibration::FrictionFit& fit) {
  Plot plot;
  plot.title = "Test i: friction coefficient vs cable angle";
  plot.x = {"cable angle θ (= ψ)", "°"};
  plot.y = {"friction coefficient μ", "–"};
  plot.y.min = 0.0;
  plot.legend_position = LegendPosition::TopLeft;

  PlotSeries measured;
  measured.label = "μ per angle (±1 se)";
  for (const auto& a : fit.angles) {
    measured.x.push_back(units::rad_to_deg(a.cable_angle));
    measured.y.push_back(a.mu);
    measured.y_error.push_back(a.mu_standard_error);
  }
  const double psi_max = 1.1 * fit.angles.back().cable_angle;
  PlotSeries curve, upper, lower;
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
Plot friction_forces_plot(const calibration::FrictionFit& fit) {
  Plot plot;
  plot.title = "Test i: friction force vs normal force per cable angle";
  plot.x = {"normal force F_N = (F + W)·sin(θ/2)", "N"};
  plot.y = {"friction force F_f = F − W", "N"};
  plot.x.min = 0.0;
  plot.legend_position = LegendPosition::TopLeft;
  for (const auto& a : fit.angles) {
    PlotSeries points;
    points.label = fmt::format("θ = {:g}°: μ = {:.4f}", units::rad_to_deg(a.cable_angle), a.mu);
    points.x = a.normal_forces;
    points.y = a.friction_forces;
    plot.series.push_back(points);
  }
  // Each angle's line in the colour of its points.
  for (size_t i = 0; i < fit.angles.size(); ++i) {
    const auto& a = fit.angles[i];
    const double f_max = *std::max_element(a.normal_forces.begin(), a.normal_forces.end());
    PlotSeries line;
    line.points = false;
    line.line = true;
    line.x = {0.0, 1.05 * f_max};
    line.y = {0.0, 1.05 * f_max * a.mu};
    line.color = palette_colour(i);
    plot.series[i].color = line.color;
    plot.series.push_back(line);
  }
  return plot;
}


using calibration::SectionComparison;

std::string payload_file_tag(double kg) { return fmt::format("{:g}g", units::kg_to_g(kg)); }

/// Model disk centres per step (and the measured ones) for one payload.
Plot section_plot(const calibration::SectionRun& run, const calibration::SectionMeasurement* measured) {
  Plot plot;
  plot.title = fmt::format("Test ii: disk centres per step, payload {} g", grams_text(run.payload_mass));
  plot.x = {"y, along the base axis", "mm"};
  plot.y = {"z, up", "mm"};
  plot.equal_aspect = true;
  plot.legend_position = LegendPosition::TopLeft;
  for (size_t k = 0; k < run.steps.size(); ++k) {
    const auto& step = run.steps[k];
    PlotSeries s;
    s.label = fmt::format("model {:g}°", units::rad_to_deg(step.bend));
    s.line = true;
    s.marker_radius = 2.5;
    s.color = palette_colour(k);
    for (const auto& d : step.disks) {
      s.x.push_back(units::m_to_mm(d.x()));
      s.y.push_back(units::m_to_mm(d.y()));
    }
    plot.series.push_back(std::move(s));
  }
  if (measured) {
    PlotSeries s;
    s.label = "measured";
    s.color = "#000000";
    s.marker_radius = 1.8;
    for (const auto& m : measured->samples)
      if (std::abs(m.payload_mass - run.payload_mass) <= 1e-7) {
        s.x.push_back(units::m_to_mm(m.position.x()));
        s.y.push_back(units::m_to_mm(m.position.y()));
      }
    plot.series.push_back(std::move(s));
  }
  return plot;
}

nlohmann::json summary_json(const calibration::ErrorSummary& e, double length) {
  return {{"mean_mm", units::m_to_mm(e.mean)},
          {"max_mm", units::m_to_mm(e.max)},
          {"mean_percent_of_length", 100.0 * e.mean / length},
          {"max_percent_of_length", 100.0 * e.max / length},
          {"points", e.count}};
}


using calibration::CcComparison;
using calibration::CcPrediction;

nlohmann::json frames_json(const std::vector<calibration::PlanarFrame>& frames) {
  nlohmann::json a = nlohmann::json::array();
  for (size_t i = 0; i < frames.size(); ++i)
    a.push_back({{"frame", i},
                 {"y_mm", units::m_to_mm(frames[i].position.x())},
                 {"z_mm", units::m_to_mm(frames[i].position.y())},
                 {"heading_deg", units::rad_to_deg(frames[i].heading)}});
  return a;
}

nlohmann::json circle_json(const calibration::CircleFit& c, int first, int last) {
  return {{"center_mm", {units::m_to_mm(c.center.x()), units::m_to_mm(c.center.y())}},
          {"radius_mm", units::m_to_mm(c.radius)},
          {"radius_spread_mm", units::m_to_mm(c.radius_spread)},
          {"rms_line_distance_mm", units::m_to_mm(c.rms_line_distance)},
          {"frames", {first, last}}};
}

nlohmann::json error_json(const calibration::ErrorSummary& e) {
  return {{"mean_mm", units::m_to_mm(e.mean)}, {"max_mm", units::m_to_mm(e.max)}, {"points", e.count}};
}

PlotSeries frame_series(const std::vector<calibration::PlanarFrame>& frames, const std::string& label,
                            const std::string& colour) {
  PlotSeries s;
  s.label = label;
  s.color = colour;
  for (const auto& f : frames) {
    s.x.push_back(units::m_to_mm(f.position.x()));
    s.y.push_back(units::m_to_mm(f.position.y()));
  }
  return s;
}

Plot cc_plot(const CcPrediction& p, const CcComparison* cmp) {
  Plot plot;
  plot.title = fmt::format("Test iii: C-c shape (commanded radius {:g} mm) and its fitted circle",
                           units::m_to_mm(p.radius));
  plot.x = {"y, along the base axis", "mm"};
  plot.y = {"z, up", "mm"};
  plot.equal_aspect = true;
  plot.legend_position = LegendPosition::BottomLeft;
  if (p.has_straight) {
    auto s = frame_series(p.straight.frames, "model, straight", "#7f7f7f");
    s.line = true;
    s.dashed = true;
    s.marker_radius = 2.0;
    plot.series.push_back(s);
  }
  auto model = frame_series(p.cc.frames, "model C-c, section frames", "#1f77b4");
  model.line = true;
  plot.series.push_back(model);
  PlotCircle circle;
  circle.center_x = units::m_to_mm(p.circle.center.x());
  circle.center_y = units::m_to_mm(p.circle.center.y());
  circle.radius = units::m_to_mm(p.circle.radius);
  circle.label = fmt::format("model circle R = {:.2f} mm", units::m_to_mm(p.circle.radius));
  circle.color = "#1f77b4";
  plot.circles.push_back(circle);
  PlotSeries centre;
  centre.label = "model centre";
  centre.color = "#1f77b4";
  centre.marker_radius = 5;
  centre.x = {circle.center_x};
  centre.y = {circle.center_y};
  plot.series.push_back(centre);
  if (cmp) {
    auto m = frame_series(cmp->measured_cc, "measured C-c", "#d62728");
    m.marker_radius = 3;
    plot.series.push_back(m);
    PlotCircle mc;
    mc.center_x = units::m_to_mm(cmp->measured_circle.center.x());
    mc.center_y = units::m_to_mm(cmp->measured_circle.center.y());
    mc.radius = units::m_to_mm(cmp->measured_circle.radius);
    mc.label = fmt::format("measured circle R = {:.2f} mm", units::m_to_mm(cmp->measured_circle.radius));
    mc.color = "#d62728";
    plot.circles.push_back(mc);
    PlotSeries mcentre;
    mcentre.label = "measured centre";
    mcentre.color = "#d62728";
    mcentre.marker_radius = 5;
    mcentre.x = {mc.center_x};
    mcentre.y = {mc.center_y};
    plot.series.push_back(mcentre);
  }
  return plot;
}


using calibration::StiffnessCurve;
using calibration::StiffnessPrediction;
using calibration::TestShape;

std::string curve_label(const StiffnessCurve& c) {
  return fmt::format("{}, {} hold", c.shape == TestShape::Cc ? "C-c" : "straight", statics::to_string(c.hold));
}

Plot stiffness_plot(const StiffnessPrediction& p, const calibration::StiffnessMeasurement* measured,
                        bool displacement_only) {
  Plot plot;
  plot.title = displacement_only ? "Test iv: tool deflection vs payload, motors holding displacements"
                                 : "Test iv: tool deflection vs payload, both shapes and both hold modes";
  plot.x = {"payload", "g"};
  plot.y = {"tool deflection |Δp|", "mm"};
  plot.x.min = 0.0;
  plot.y.min = 0.0;
  plot.legend_position = LegendPosition::TopLeft;
  const std::string colours[2][2] = {{"#1f77b4", "#9ecae1"}, {"#d62728", "#fc9272"}};  // [shape][hold]
  for (const auto& c : p.curves) {
    if (displacement_only && c.hold != statics::Hold::Displacement) continue;
    PlotSeries s;
    s.label = "model, " + curve_label(c);
    s.line = true;
    s.dashed = c.hold == statics::Hold::Tension;
    s.color = colours[c.shape == TestShape::Cc][c.hold == statics::Hold::Tension];
    for (const auto& pt : c.points) {
      s.x.push_back(units::kg_to_g(pt.payload_mass));
      s.y.push_back(units::m_to_mm(pt.deflection));
    }
    plot.series.push_back(s);
  }
  if (measured)
    for (TestShape shape : {TestShape::Straight, TestShape::Cc}) {
      PlotSeries s;
      s.label = fmt::format("measured, {}", shape == TestShape::Cc ? "C-c" : "straight");
      s.color = colours[shape == TestShape::Cc][0];
      s.marker_radius = 5;
      for (const auto& m : measured->samples)
        if (m.shape == shape) {
          s.x.push_back(units::kg_to_g(m.payload_mass));
          s.y.push_back(units::m_to_mm(m.deflection));
        }
      if (!s.x.empty()) plot.series.push_back(s);
    }
  return plot;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

/// The quantity a scale multiplies, at scale 1 and at `scale`, for the table.
std::string value_text(const model::RobotDescription& robot, calibration::FitParameter p, double scale) {
  switch (p) {
    case calibration::FitParameter::CableStiffness:
      if (robot.cables.empty()) return "";
      return fmt::format("EA of {}: {:.4g} → {:.4g} kN", robot.cables.front().name,
                         robot.cables.front().axial_stiffness * 1e-3, robot.cables.front().axial_stiffness * scale * 1e-3);
    case calibration::FitParameter::Friction:
      return fmt::format("μ at ψ = 10°: {:.4f} → {:.4f}", robot.friction.mu(units::deg_to_rad(10)),
                         robot.friction.mu(units::deg_to_rad(10)) * scale);
    case calibration::FitParameter::BackboneModulus:
      if (robot.sections.empty()) return "";
      return fmt::format("E of section 1: {:.4g} → {:.4g} GPa", robot.sections.front().backbone.youngs_modulus * 1e-9,
                         robot.sections.front().backbone.youngs_modulus * scale * 1e-9);
    case calibration::FitParameter::DiskMass:
      if (robot.sections.empty()) return "";
      return fmt::format("disk of section 1: {:.4g} → {:.4g} g", units::kg_to_g(robot.sections.front().disk.mass),
                         units::kg_to_g(robot.sections.front().disk.mass * scale));
    case calibration::FitParameter::Land:
      if (robot.sections.empty()) return "";
      return fmt::format("land of section 1: {:.4g} → {:.4g} mm", units::m_to_mm(robot.sections.front().joint_land),
                         units::m_to_mm(calibration::land_reference(robot.sections.front()) * scale));
  }
  return "";
}

}  // namespace

std::string base_text(model::Rig rig) {
  switch (rig) {
    case model::Rig::Vertical: return "test-rig base (model-notes §5: base axis along world +Y, bending up)";
    case model::Rig::Horizontal:
      return "horizontal test-rig base (model-notes §7: base axis along world +Y, bending plane horizontal, bending "
             "towards world +X, gravity across the plane)";
    case model::Rig::File: return "the robot file's base";
  }
  return "";
}

std::string base_json(model::Rig rig) {
  switch (rig) {
    case model::Rig::Vertical: return "test rig";
    case model::Rig::Horizontal: return "horizontal test rig";
    case model::Rig::File: return "robot file";
  }
  return "";
}

std::string plane_text(model::Rig rig) {
  switch (rig) {
    case model::Rig::Vertical: return "y along the base axis, z up";
    case model::Rig::Horizontal: return "y along the base axis, z towards the bend (world +X, horizontal)";
    case model::Rig::File: return "y along the base axis, z towards the bend (the base's +y)";
  }
  return "";
}

std::string mm_text(double metres, int decimals) { return fixed(units::m_to_mm(metres), decimals); }
std::string percent_text(double value, int decimals) { return fixed(value, decimals); }
std::string grams_text(double kg) { return fmt::format("{:g}", units::kg_to_g(kg)); }

const char* to_string(ReportStatus status) {
  switch (status) {
    case ReportStatus::Complete: return "complete";
    case ReportStatus::SolveFailed: return "solve failed";
    case ReportStatus::Refused: return "refused";
  }
  return "?";
}

ExperimentReport failed_report(const std::string& name, const std::string& title, const std::string& message) {
  ExperimentReport report;
  report.name = name;
  report.title = title;
  report.status = ReportStatus::SolveFailed;
  report.message = message;
  return report;
}

ExperimentReport synthetic_report(const std::string& name, const std::string& title, const std::string& file,
                                  size_t samples, const std::vector<std::string>& comments, const std::string& text) {
  ExperimentReport report;
  report.name = name;
  report.title = title;
  report.text = text;
  report.json = {{"schema", "slender.experiment.synthetic/1"}, {"experiment", name},
                 {"file", file}, {"samples", samples}, {"comments", comments}};
  return report;
}

std::string friction_non_physical(const calibration::FrictionFit& fit) {
  for (const auto& a : fit.angles)
    if (a.mu < 0)
      return fmt::format("the fit gives μ = {:.4g} at θ = {:g}° (its load-cell readings are below their "
                         "weights, F < W, so the friction force F − W is negative)",
                         a.mu, units::rad_to_deg(a.cable_angle));
  if (fit.angles.empty()) return "";
  constexpr int kChecks = 100;
  const double psi_max = fit.angles.back().cable_angle;
  for (int i = 0; i <= kChecks; ++i) {
    const double psi = psi_max * i / kChecks;
    if (fit.mu(psi) < 0)
      return fmt::format("the fitted μ(ψ) is {:.4g} at ψ = {:.3g}°", fit.mu(psi), units::rad_to_deg(psi));
  }
  return "";
}

ExperimentReport friction_report(const std::string& data_path, const FrictionCsv& data,
                                 const calibration::FrictionFit& fit, const std::string& robot_path,
                                 const model::FrictionDescription& friction_before, const std::string& robot_written,
                                 const std::string& non_physical, const std::string& out_dir) {
  std::ostringstream out;
  const bool robot = !robot_path.empty();
  ExperimentReport report;
  report.name = "friction";
  report.title = "Test i: friction";
  report.plots = {{"friction.svg", render_svg(friction_mu_plot(fit))},
                  {"friction-forces.svg", render_svg(friction_forces_plot(fit))}};
  {
    nlohmann::json& j = report.json;
    j = friction_json(data, fit);
    j["robot"] = robot ? nlohmann::json(robot_path) : nlohmann::json(nullptr);
    j["robot_mu_coefficients_before_psi_rad"] = robot ? array3(friction_before.coefficients) : nlohmann::json(nullptr);
    j["robot_written"] = robot_written.empty() ? nlohmann::json(nullptr) : nlohmann::json(robot_written);
    j["physical"] = non_physical.empty();
    if (!non_physical.empty()) j["non_physical"] = non_physical;
  }
  out << fmt::format("Test i, friction (paper Sec. IV.A): {} samples at {} cable angles from {}\n", fit.sample_count,
                     fit.angles.size(), data_path);
  if (!data.comments.empty() && !data.comments.front().empty()) out << "  data: " << data.comments.front() << "\n";
  out << "\nPer angle: least-squares line through the origin F_f = μ·F_N, with F_f = F − W and "
         "F_N = (F + W)·sin(θ/2)\n";
  TextTable per_angle({"angle θ [°]", "samples", "μ", "se(μ)", "R²", "rows"});
  for (const auto& a : fit.angles) {
    const auto [lo, hi] = std::minmax_element(a.rows.begin(), a.rows.end());
    per_angle.add_row({fmt::format("{:g}", units::rad_to_deg(a.cable_angle)), std::to_string(a.sample_count),
                       fixed(a.mu, 5), fixed(a.mu_standard_error, 5), fixed(a.r_squared, 4),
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
  TextTable coefficients({"coefficient", "ψ in degrees", "ψ in rad"});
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
    const auto& b = friction_before.coefficients;
    const double k = 1.0 / units::kDegPerRad;
    out << fmt::format("{} had [{:.6g}, {:.6g}, {:.6g}] (ψ in degrees){}\n", robot_path, b[0], b[1] * k, b[2] * k * k,
                       robot_written.empty() ? "" : fmt::format("; written with the fit to {}", robot_written));
  }
  const fs::path dir(out_dir);
  out << fmt::format("Plots: {}, {}\n", (dir / "friction.svg").string(), (dir / "friction-forces.svg").string());
  const auto c = fit.coefficients_per_degree();
  report.headline = fmt::format("{} samples at {} angles; μ(ψ) = {:.4g} + {:.4g}·ψ + {:.4g}·ψ² (ψ in °)", fit.sample_count,
                                fit.angles.size(), c[0], c[1], c[2]);
  report.text = out.str();
  return report;
}


ExperimentReport section_report(const ExperimentSetting& setting, const model::RobotModel& model,
                                const calibration::SectionTestOptions& o, const calibration::SectionPrediction& p,
                                const calibration::SectionMeasurement* measured,
                                const calibration::SectionComparison* cmp) {
  ExperimentReport report;
  report.name = "section";
  report.title = "Test ii: one body section";
  const auto& sec = model.sections().front();
  std::ostringstream out;
  out << fmt::format("Test ii, one body section (paper Sec. IV.B): section 1 of {} at {:g} mm ({} joints, {} disks), "
                     "cable {} only, friction pull; {}\n",
                     setting.robot_name, units::m_to_mm(sec.length), sec.joint_count, sec.joint_count + 1, o.cable,
                     base_text(setting.rig));
  out << fmt::format("Bent from 0° to {:g}° in {} steps by the inverse statics, payload on the end disk. Positions: "
                     "{}, from the base disk centre [mm].\n",
                     units::rad_to_deg(o.final_bend), o.steps, plane_text(setting.rig));

  nlohmann::json& j = report.json;
  j["schema"] = "slender.experiment.section/1";
  j["robot"] = setting.robot_path;
  j["section_length_mm"] = units::m_to_mm(sec.length);
  j["joints"] = sec.joint_count;
  j["disks"] = sec.joint_count + 1;
  j["cable"] = o.cable;
  j["friction"] = "pull";
  j["base"] = base_json(setting.rig);
  j["rig"] = model::to_string(setting.rig);
  j["steps"] = o.steps;
  j["final_bend_deg"] = units::rad_to_deg(o.final_bend);
  j["ok"] = p.is_predicted();
  j["message"] = p.message;
  j["runs"] = nlohmann::json::array();
  if (!p.is_predicted()) {
    report.status = ReportStatus::SolveFailed;
    report.message = p.message;
    report.headline = "FAILED: " + p.message;
    out << "FAILED: " << p.message << "\n";
    report.text = out.str();
    return report;
  }

  auto step_error = [&](double payload, int step) -> const calibration::SectionStepError* {
    if (!cmp) return nullptr;
    for (const auto& s : cmp->steps)
      if (std::abs(s.payload_mass - payload) <= 1e-7 && s.step == step) return &s;
    return nullptr;
  };

  for (const auto& run : p.runs) {
    out << fmt::format("\nPayload {} g\n", grams_text(run.payload_mass));
    std::vector<std::string> headers{"step", "bend [°]", "tension [N]", "displacement [mm]", "tip y [mm]", "tip z [mm]"};
    if (cmp) {
      headers.push_back("mean error [mm]");
      headers.push_back("max error [mm]");
    }
    TextTable t(headers);
    nlohmann::json jr;
    jr["payload_g"] = units::kg_to_g(run.payload_mass);
    jr["steps"] = nlohmann::json::array();
    for (const auto& s : run.steps) {
      std::vector<std::string> row{std::to_string(s.step), fmt::format("{:g}", units::rad_to_deg(s.bend)),
                                   fixed(s.cable_tension, 3), mm_text(s.cable_displacement, 4),
                                   mm_text(s.disks.back().x()), mm_text(s.disks.back().y())};
      const auto* e = step_error(run.payload_mass, s.step);
      if (cmp) {
        row.push_back(e ? mm_text(e->error.mean) : "–");
        row.push_back(e ? mm_text(e->error.max) : "–");
      }
      t.add_row(row);
      nlohmann::json js;
      js["step"] = s.step;
      js["bend_deg"] = units::rad_to_deg(s.bend);
      js["cable_tension_n"] = s.cable_tension;
      js["cable_displacement_mm"] = units::m_to_mm(s.cable_displacement);
      js["disks_mm"] = nlohmann::json::array();
      for (const auto& d : s.disks) js["disks_mm"].push_back({units::m_to_mm(d.x()), units::m_to_mm(d.y())});
      js["joint_angles_deg"] = nlohmann::json::array();
      for (Eigen::Index i = 0; i < s.joint_angles.size(); ++i) js["joint_angles_deg"].push_back(units::rad_to_deg(s.joint_angles[i]));
      if (e) js["error"] = summary_json(e->error, p.section_length);
      jr["steps"].push_back(js);
    }
    out << t.render();
    // Every disk centre, one row per step.
    std::vector<std::string> dh{"step"};
    for (int d = 1; d < p.disk_count; ++d) dh.push_back(fmt::format("disk {} y, z", d));
    TextTable dt(dh);
    for (const auto& s : run.steps) {
      std::vector<std::string> row{std::to_string(s.step)};
      for (int d = 1; d < p.disk_count; ++d)
        row.push_back(fmt::format("{}, {}", mm_text(s.disks[d].x(), 2), mm_text(s.disks[d].y(), 2)));
      dt.add_row(row);
    }
    out << "Disk centres [mm]:\n" << dt.render();
    j["runs"].push_back(jr);
  }

  const auto& last0 = p.runs.front().steps.back();
  report.headline = fmt::format("{} steps to {:g}°: tip at ({}, {}) mm, cable {} N / {} mm at the last step (no payload)",
                                o.steps, units::rad_to_deg(o.final_bend), mm_text(last0.disks.back().x(), 2),
                                mm_text(last0.disks.back().y(), 2), fixed(last0.cable_tension, 2),
                                mm_text(last0.cable_displacement, 2));
  if (cmp) {
    out << fmt::format("\nMeasured: {} ({} disk centres)\n", measured->source, measured->samples.size());
    if (!measured->comments.empty()) out << "  " << measured->comments.front() << "\n";
    TextTable t({"payload [g]", "points", "mean error [mm]", "max error [mm]",
                     fmt::format("mean [% of {:g} mm]", units::m_to_mm(p.section_length)), "max [%]"});
    for (const auto& e : cmp->runs)
      t.add_row({grams_text(e.payload_mass), std::to_string(e.error.count), mm_text(e.error.mean), mm_text(e.error.max),
                 percent_text(cmp->percent(e.error.mean)), percent_text(cmp->percent(e.error.max))});
    t.add_row({"all", std::to_string(cmp->overall.count), mm_text(cmp->overall.mean), mm_text(cmp->overall.max),
               percent_text(cmp->percent(cmp->overall.mean)), percent_text(cmp->percent(cmp->overall.max))});
    out << t.render();
    nlohmann::json jm;
    jm["file"] = measured->source;
    jm["comments"] = measured->comments;
    jm["overall"] = summary_json(cmp->overall, p.section_length);
    jm["runs"] = nlohmann::json::array();
    for (const auto& e : cmp->runs) {
      auto je = summary_json(e.error, p.section_length);
      je["payload_g"] = units::kg_to_g(e.payload_mass);
      jm["runs"].push_back(je);
    }
    j["measured"] = jm;
    std::string per_run;
    for (const auto& e : cmp->runs)
      per_run += fmt::format("{}{} g: {}/{} mm", per_run.empty() ? "" : "; ", grams_text(e.payload_mass),
                             mm_text(e.error.mean, 2), mm_text(e.error.max, 2));
    report.headline += "; measured mean/max error " + per_run;
  } else {
    j["measured"] = nullptr;
    out << "\nNo measurement given (--measured FILE.csv): the errors need one.\n";
  }
  for (const auto& run : p.runs)
    report.plots.push_back({fmt::format("section-{}.svg", payload_file_tag(run.payload_mass)),
                            render_svg(section_plot(run, measured))});
  std::string plots;
  for (const auto& [file, svg] : report.plots)
    plots += (plots.empty() ? "" : ", ") + (fs::path(setting.out_dir) / file).string();
  out << "Plots: " << plots << "\n";
  report.text = out.str();
  return report;
}


ExperimentReport cc_report(const ExperimentSetting& setting, const model::RobotModel& model, double radius_mm,
                           double payload_g, const calibration::CcPrediction& p, const calibration::CcMeasurement* measured,
                           const calibration::CcComparison* cmp) {
  ExperimentReport report;
  report.name = "cc";
  report.title = "Test iii: C-c shape";
  const double radius = units::mm_to_m(radius_mm);  // the commanded radius, as CcTestOptions has it
  const int sections = model.section_count();
  const double degrees = units::rad_to_deg(model.sections().back().length / radius);

  std::ostringstream out;
  out << fmt::format("Test iii, C-c shape (paper Sec. IV.B): {}, section 1 at +90° (c), sections 2–{} along a C of "
                     "radius {:g} mm (about {:.3f}° per section, towards −y); inverse statics, friction pull, payload {:g} "
                     "g; {}\n",
                     setting.robot_name, sections, radius_mm, degrees, payload_g, base_text(setting.rig));
  out << "Section frames: 0 = base disk, i = distal disk of section i; " << plane_text(setting.rig)
      << ", from the base disk centre [mm]; heading = direction of the frame's z axis.\n";
  nlohmann::json& j = report.json;
  j["schema"] = "slender.experiment.cc/1";
  j["robot"] = setting.robot_path;
  j["radius_commanded_mm"] = radius_mm;
  j["payload_g"] = payload_g;
  j["base"] = base_json(setting.rig);
  j["rig"] = model::to_string(setting.rig);
  j["ok"] = p.is_predicted();
  j["message"] = p.message;
  if (!p.is_predicted()) {
    report.status = ReportStatus::SolveFailed;
    report.message = p.message;
    report.headline = "FAILED: " + p.message;
    out << "FAILED: " << p.message << "\n";
    report.text = out.str();
    return report;
  }

  std::vector<std::string> headers{"frame", "C-c y [mm]", "C-c z [mm]", "heading [°]", "κ [1/m]", "straight y [mm]",
                                   "straight z [mm]"};
  if (cmp) {
    headers.push_back("measured y [mm]");
    headers.push_back("measured z [mm]");
    headers.push_back("error [mm]");
  }
  TextTable t(headers);
  for (int f = 0; f <= sections; ++f) {
    const auto& c = p.cc.frames[f];
    std::vector<std::string> row{std::to_string(f), mm_text(c.position.x(), 2), mm_text(c.position.y(), 2),
                                 fixed(units::rad_to_deg(c.heading), 3),
                                 f > 0 ? fixed(p.curvatures[f - 1], 4) : "",
                                 mm_text(p.straight.frames[f].position.x(), 2), mm_text(p.straight.frames[f].position.y(), 2)};
    if (cmp) {
      const auto& m = cmp->measured_cc[f];
      row.push_back(mm_text(m.position.x(), 2));
      row.push_back(mm_text(m.position.y(), 2));
      row.push_back(mm_text((m.position - c.position).norm(), 3));
    }
    t.add_row(row);
  }
  out << t.render();
  const double model_r = p.circle.radius;
  out << fmt::format("Radius measure (least-squares intersection of the normals of frames {}–{}): centre ({}, {}) mm, "
                     "radius {} mm (spread {} mm; the normals miss the centre by {} mm RMS); commanded {:g} mm "
                     "({:+.3f} %)\n",
                     p.first_circle_section, sections, mm_text(p.circle.center.x(), 2), mm_text(p.circle.center.y(), 2),
                     mm_text(model_r, 3), mm_text(p.circle.radius_spread, 3), mm_text(p.circle.rms_line_distance, 3),
                     radius_mm, 100.0 * (model_r - radius) / radius);
  out << fmt::format("Largest cable tension: C-c {:.2f} N, straight {:.2f} N\n", p.cc.max_tension, p.straight.max_tension);

  j["model"] = {{"cc_frames", frames_json(p.cc.frames)},
                {"straight_frames", frames_json(p.straight.frames)},
                {"curvatures_per_m", p.curvatures},
                {"circle", circle_json(p.circle, p.first_circle_section, sections)},
                {"cc_max_tension_n", p.cc.max_tension},
                {"straight_max_tension_n", p.straight.max_tension},
                {"cc_solve", p.cc.report},
                {"straight_solve", p.straight.report}};
  report.headline = fmt::format("model radius {} mm (commanded {:g} mm)", mm_text(model_r, 2), radius_mm);
  if (cmp) {
    out << fmt::format("\nMeasured: {} ({} frames)\n", measured->source, measured->samples.size());
    if (!measured->comments.empty()) out << "  " << measured->comments.front() << "\n";
    out << fmt::format("Radius: measured {} mm, model {} mm, difference {:+.3f} % of the model's\n",
                       mm_text(cmp->measured_radius, 2), mm_text(cmp->model_radius, 2), cmp->radius_difference_percent);
    out << fmt::format("Position errors: C-c mean {} mm, max {} mm", mm_text(cmp->cc_error.mean), mm_text(cmp->cc_error.max));
    if (cmp->has_straight)
      out << fmt::format("; straight mean {} mm, max {} mm", mm_text(cmp->straight_error.mean),
                         mm_text(cmp->straight_error.max));
    out << "\n";
    j["measured"] = {{"file", measured->source},
                     {"comments", measured->comments},
                     {"circle", circle_json(cmp->measured_circle, p.first_circle_section, sections)},
                     {"radius_mm", units::m_to_mm(cmp->measured_radius)},
                     {"model_radius_mm", units::m_to_mm(cmp->model_radius)},
                     {"radius_difference_percent", cmp->radius_difference_percent},
                     {"curvatures_per_m", cmp->measured_curvatures},
                     {"cc_error", error_json(cmp->cc_error)},
                     {"straight_error", cmp->has_straight ? error_json(cmp->straight_error) : nlohmann::json(nullptr)}};
    report.headline += fmt::format("; measured {} mm ({:+.2f} %), C-c error {}/{} mm", mm_text(cmp->measured_radius, 2),
                                   cmp->radius_difference_percent, mm_text(cmp->cc_error.mean, 2),
                                   mm_text(cmp->cc_error.max, 2));
  } else {
    j["measured"] = nullptr;
    out << "No measurement given (--measured FILE.csv): the measured radius and the errors need one.\n";
  }
  report.plots.push_back({"cc.svg", render_svg(cc_plot(p, cmp))});
  out << "Plot: " << (fs::path(setting.out_dir) / "cc.svg").string() << "\n";
  report.text = out.str();
  return report;
}


ExperimentReport stiffness_report(const ExperimentSetting& setting, double radius_mm,
                                  const calibration::StiffnessTestOptions& o, const calibration::StiffnessPrediction& p,
                                  const calibration::StiffnessMeasurement* measured,
                                  const calibration::StiffnessComparison* cmp) {
  ExperimentReport report;
  report.name = "stiffness";
  report.title = "Test iv: stiffness";
  std::ostringstream out;
  out << fmt::format("Test iv, stiffness (paper Sec. IV.C): {}, straight and C-c (radius {:g} mm); the shape set "
                     "unloaded by the inverse statics (friction pull), then each payload hung on the tool while the "
                     "motors hold their displacements or their tensions; {}\n",
                     setting.robot_name, radius_mm, base_text(setting.rig));
  nlohmann::json& j = report.json;
  j["schema"] = "slender.experiment.stiffness/1";
  j["robot"] = setting.robot_path;
  j["cc_radius_mm"] = radius_mm;
  j["base"] = base_json(setting.rig);
  j["rig"] = model::to_string(setting.rig);
  j["payloads_g"] = nlohmann::json::array();
  for (double m : o.payload_masses) j["payloads_g"].push_back(units::kg_to_g(m));
  j["ok"] = p.is_predicted();
  j["message"] = p.message;
  if (!p.is_predicted()) {
    report.status = ReportStatus::SolveFailed;
    report.message = p.message;
    report.headline = "FAILED: " + p.message;
    out << "FAILED: " << p.message << "\n";
    report.text = out.str();
    return report;
  }

  // Summary: one column per curve.
  std::vector<std::string> headers{"payload [g]"};
  for (const auto& c : p.curves) headers.push_back(curve_label(c) + " [mm]");
  TextTable t(headers);
  bool any_unstable = false, any_restart = false;
  for (size_t i = 0; i < o.payload_masses.size(); ++i) {
    std::vector<std::string> row{grams_text(o.payload_masses[i])};
    for (const auto& c : p.curves) {
      const auto& pt = c.points[i];
      std::string cell = mm_text(pt.deflection, 2);
      if (!pt.stable) {
        cell += " *";
        any_unstable = true;
      }
      if (pt.start != "unloaded") {
        cell += " †";
        any_restart = true;
      }
      row.push_back(cell);
    }
    t.add_row(row);
  }
  out << t.render();
  if (any_unstable) out << "*  the equilibrium found is UNSTABLE (least stiffness eigenvalue < 0)\n";
  if (any_restart)
    out << "†  solved again from the previous payload's shape or the straight arm (the details name the start): from "
           "the unloaded shape the solve failed or (tension hold) found an unstable equilibrium\n";

  j["curves"] = nlohmann::json::array();
  for (const auto& c : p.curves) {
    out << fmt::format("\n{} (largest tension unloaded {:.2f} N)\n", curve_label(c), c.unloaded_max_tension);
    TextTable d({"payload [g]", "deflection [mm]", "Δy [mm]", "Δz [mm]", "Δx across [mm]", "max tension [N]",
                 "stable", "start", "slack cables", "held at floor"});
    nlohmann::json jc;
    jc["shape"] = calibration::to_string(c.shape);
    jc["hold"] = statics::to_string(c.hold);
    jc["unloaded_max_tension_n"] = c.unloaded_max_tension;
    jc["points"] = nlohmann::json::array();
    for (const auto& pt : c.points) {
      d.add_row({grams_text(pt.payload_mass), mm_text(pt.deflection, 3), mm_text(pt.displacement.x(), 3),
                 mm_text(pt.displacement.y(), 3), mm_text(pt.across, 3), fixed(pt.max_tension, 2), pt.stable ? "yes" : "NO", pt.start,
                 join(pt.slack_cables), join(pt.floored_cables)});
      jc["points"].push_back({{"payload_g", units::kg_to_g(pt.payload_mass)},
                              {"deflection_mm", units::m_to_mm(pt.deflection)},
                              {"dy_mm", units::m_to_mm(pt.displacement.x())},
                              {"dz_mm", units::m_to_mm(pt.displacement.y())},
                              {"dx_mm", units::m_to_mm(pt.across)},
                              {"max_tension_n", pt.max_tension},
                              {"stable", pt.stable},
                              {"start", pt.start},
                              {"slack_cables", pt.slack_cables},
                              {"floored_cables", pt.floored_cables}});
    }
    out << d.render();
    j["curves"].push_back(jc);
  }

  auto deflection_at = [&](TestShape shape, statics::Hold hold, double kg) -> std::optional<double> {
    const auto* c = p.find(shape, hold);
    if (!c) return std::nullopt;
    for (const auto& pt : c->points)
      if (std::abs(pt.payload_mass - kg) <= 1e-7) return pt.deflection;
    return std::nullopt;
  };
  {
    const double last = o.payload_masses.back();
    const auto s = deflection_at(TestShape::Straight, statics::Hold::Displacement, last);
    const auto c = deflection_at(TestShape::Cc, statics::Hold::Displacement, last);
    report.headline = fmt::format("displacement hold at {} g: straight {} mm, C-c {} mm", grams_text(last),
                                  s ? mm_text(*s, 1) : "–", c ? mm_text(*c, 1) : "–");
    const auto st = deflection_at(TestShape::Straight, statics::Hold::Tension, last);
    const auto ct = deflection_at(TestShape::Cc, statics::Hold::Tension, last);
    if (st || ct)
      report.headline += fmt::format("; tension hold: straight {} mm, C-c {} mm", st ? mm_text(*st, 0) : "–",
                                     ct ? mm_text(*ct, 0) : "–");
  }

  if (measured && cmp) {
    out << fmt::format("\nMeasured: {} ({} deflections), against the displacement hold\n", measured->source,
                       measured->samples.size());
    if (!measured->comments.empty()) out << "  " << measured->comments.front() << "\n";
    TextTable m({"shape", "payload [g]", "measured [mm]", "model [mm]", "measured − model [mm]"});
    nlohmann::json rows = nlohmann::json::array();
    for (size_t i = 0; i < measured->samples.size(); ++i) {
      const auto& s = measured->samples[i];
      m.add_row({s.shape == TestShape::Cc ? "C-c" : "straight", grams_text(s.payload_mass), mm_text(s.deflection),
                 mm_text(cmp->predicted[i]), mm_text(cmp->residuals[i])});
      rows.push_back({{"shape", calibration::to_string(s.shape)},
                      {"payload_g", units::kg_to_g(s.payload_mass)},
                      {"measured_mm", units::m_to_mm(s.deflection)},
                      {"model_mm", units::m_to_mm(cmp->predicted[i])},
                      {"residual_mm", units::m_to_mm(cmp->residuals[i])}});
    }
    out << m.render();
    out << fmt::format("|measured − model|: mean {} mm, max {} mm\n", mm_text(cmp->error.mean), mm_text(cmp->error.max));
    j["measured"] = {{"file", measured->source},
                     {"comments", measured->comments},
                     {"rows", rows},
                     {"mean_abs_error_mm", units::m_to_mm(cmp->error.mean)},
                     {"max_abs_error_mm", units::m_to_mm(cmp->error.max)}};
    report.headline += fmt::format("; measured vs model mean/max {}/{} mm", mm_text(cmp->error.mean, 2),
                                   mm_text(cmp->error.max, 2));
  } else {
    j["measured"] = nullptr;
  }
  report.plots.push_back({"stiffness.svg", render_svg(stiffness_plot(p, measured, false))});
  report.plots.push_back(
      {"stiffness-displacement.svg", render_svg(stiffness_plot(p, measured, true))});
  out << "Plots: " << (fs::path(setting.out_dir) / "stiffness.svg").string() << ", "
      << (fs::path(setting.out_dir) / "stiffness-displacement.svg").string() << "\n";
  report.text = out.str();
  return report;
}

std::string experiment_index_html(const std::vector<ExperimentReport>& reports, const std::string& robot) {
  const auto e = xml_escape;
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<title>slender: the paper's validation tests</title>\n";
  h += "<style>body{font-family:sans-serif;max-width:1000px;margin:2em auto;padding:0 1em;color:#222}"
       "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:4px 8px;text-align:left}"
       ".ok{color:#2a7a2a;font-weight:bold}.fail{color:#b00;font-weight:bold}img{max-width:100%;border:1px solid #eee}"
       "pre{background:#f7f7f7;padding:8px;overflow-x:auto;font-size:12px}</style>\n</head>\n<body>\n";
  h += "<h1>The paper's validation tests (Sec. IV) in model form</h1>\n";
  h += "<p>Robot: " + e(robot) +
       ". Made by <code>slender experiment all</code>. Model predictions; a comparison only where a measurement file "
       "was given. See docs/experiments.md and docs/validation.md.</p>\n";
  h += "<table>\n<tr><th>test</th><th>status</th><th>result</th><th>files</th></tr>\n";
  for (const auto& r : reports) {
    h += "<tr><td><a href=\"#" + e(r.name) + "\">" + e(r.title) + "</a></td>";
    h += r.is_complete() ? "<td class=\"ok\">ok</td>" : "<td class=\"fail\">FAILED</td>";
    h += "<td>" + e(r.is_complete() ? r.headline : r.message) + "</td>";
    h += "<td><a href=\"" + e(r.name) + ".txt\">table</a> · <a href=\"" + e(r.name) + ".json\">JSON</a>";
    for (const auto& [file, svg] : r.plots) h += " · <a href=\"" + e(file) + "\">" + e(file) + "</a>";
    h += "</td></tr>\n";
  }
  h += "</table>\n";
  for (const auto& r : reports) {
    h += "<h2 id=\"" + e(r.name) + "\">" + e(r.title) + "</h2>\n";
    if (!r.is_complete()) h += "<p class=\"fail\">FAILED: " + e(r.message) + "</p>\n";
    for (const auto& [file, svg] : r.plots) h += "<p><img src=\"" + e(file) + "\" alt=\"" + e(file) + "\"></p>\n";
    h += "<pre>" + e(r.text) + "</pre>\n";
  }
  h += "</body>\n</html>\n";
  return h;
}

std::string experiments_summary_text(const std::vector<ExperimentReport>& reports, const std::vector<double>& seconds) {
  std::string summary;
  for (size_t i = 0; i < reports.size(); ++i) {
    const auto& r = reports[i];
    summary += fmt::format("{:<27} {:<6} {:>5.2f} s  {}\n", r.title, r.is_complete() ? "ok" : "FAILED", seconds[i],
                           r.is_complete() ? r.headline : r.message);
  }
  return summary;
}

nlohmann::json experiments_to_json(const std::vector<ExperimentReport>& reports, const std::vector<double>& seconds,
                                   const std::string& dir_name) {
  const fs::path dir(dir_name);
  bool ok = true;
  nlohmann::json j;
  j["schema"] = "slender.experiment.all/1";
  j["out"] = dir.string();
  j["experiments"] = nlohmann::json::array();
  for (size_t i = 0; i < reports.size(); ++i) {
    const auto& r = reports[i];
    ok = ok && r.is_complete();
    nlohmann::json je{{"name", r.name},     {"title", r.title},     {"ok", r.is_complete()},
                      {"headline", r.headline}, {"message", r.message}, {"seconds", seconds[i]},
                      {"table", (dir / (r.name + ".txt")).string()}, {"json", (dir / (r.name + ".json")).string()},
                      {"plots", r.json.contains("plots") ? r.json["plots"] : nlohmann::json::array()}};
    j["experiments"].push_back(je);
  }
  j["index"] = (dir / "index.html").string();
  j["ok"] = ok;
  return j;
}

ExperimentReport fit_report(const std::string& robot_path, const model::RobotDescription& robot, model::Rig rig,
                            const std::vector<FitFile>& files, const calibration::ParameterFit& fit) {
  std::ostringstream text;
  text << fmt::format("Parameter fit (Levenberg–Marquardt, central-difference Jacobian) of {} to {} file{}; {}\n",
                      robot.name, files.size(), files.size() > 1 ? "s" : "", base_text(rig));
  nlohmann::json files_json = nlohmann::json::array();
  for (const auto& f : files) {
    const char* what = f.kind == MeasurementKind::Section ? "test ii, {} disk centres"
                       : f.kind == MeasurementKind::Cc    ? "test iii, {} section frames"
                                                          : "test iv, {} deflections";
    text << fmt::format("  {} ({}){}\n", f.path, fmt::format(fmt::runtime(what), f.samples),
                        f.comments.empty() ? "" : ": " + f.comments.front());
    files_json.push_back({{"file", f.path}, {"experiment", to_string(f.kind)}, {"samples", f.samples}, {"comments", f.comments}});
  }
  nlohmann::json j;
  j["schema"] = "slender.fit/1";
  j["robot"] = robot_path;
  j["base"] = base_json(rig);
  j["rig"] = model::to_string(rig);
  j["files"] = files_json;
  j["ok"] = fit.is_fitted();
  j["message"] = fit.message;
  j["residual_count"] = fit.residual_count;
  j["iterations"] = fit.iterations;
  j["evaluations"] = fit.evaluations;
  j["rms_before_mm"] = units::m_to_mm(fit.rms_before);
  j["rms_after_mm"] = units::m_to_mm(fit.rms_after);
  j["sigma_mm"] = units::m_to_mm(fit.sigma);
  j["parameters"] = nlohmann::json::array();
  if (!fit.is_fitted()) {
    text << "FAILED: " << fit.message << "\n";
    auto report = failed_report("fit", "Parameter fit", "fit failed: " + fit.message);
    report.text = text.str();
    report.json = j;
    return report;
  }

  text << fmt::format("\n{} residuals (disk and frame coordinates, deflections)\n", fit.residual_count);
  TextTable t({"parameter", "start", "fitted", "± se", "status", "value"});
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
  j["robot_written"] = nullptr;
  ExperimentReport report;
  report.name = "fit";
  report.title = "Parameter fit";
  report.text = text.str();
  report.json = j;
  return report;
}

}  // namespace slender::io
