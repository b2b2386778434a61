// slender experiment stiffness: test iv (paper Sec. IV.C) — tool deflection per payload, straight and C-c,
// with the motors holding displacements and holding tensions.
#include <optional>
#include <random>
#include <sstream>

#include <fmt/format.h>

#include "experiment_common.hpp"
#include "slender/calibration/experiments.hpp"
#include "slender/calibration/parameter_fit.hpp"
#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/experiment_csv.hpp"
#include "slender/io/svg_plot.hpp"
#include "slender/io/text_table.hpp"

namespace slender::cli::experiment {

namespace {

using calibration::StiffnessCurve;
using calibration::StiffnessPrediction;
using calibration::TestShape;

std::string curve_label(const StiffnessCurve& c) {
  return fmt::format("{}, {} hold", c.shape == TestShape::Cc ? "C-c" : "straight", statics::to_string(c.hold));
}

io::Plot stiffness_plot(const StiffnessPrediction& p, const calibration::StiffnessMeasurement* measured,
                        bool displacement_only) {
  io::Plot plot;
  plot.title = displacement_only ? "Test iv: tool deflection vs payload, motors holding displacements"
                                 : "Test iv: tool deflection vs payload, both shapes and both hold modes";
  plot.x = {"payload", "g"};
  plot.y = {"tool deflection |Δp|", "mm"};
  plot.x.min = 0.0;
  plot.y.min = 0.0;
  plot.legend_position = io::LegendPosition::TopLeft;
  const std::string colours[2][2] = {{"#1f77b4", "#9ecae1"}, {"#d62728", "#fc9272"}};  // [shape][hold]
  for (const auto& c : p.curves) {
    if (displacement_only && c.hold != statics::Hold::Displacement) continue;
    io::PlotSeries s;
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
      io::PlotSeries s;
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

}  // namespace

Report stiffness_report(const StiffnessRequest& r, std::ostream& err) {
  std::string robot_path;
  auto robot = load_description(r.common.robot, &robot_path);
  calibration::StiffnessTestOptions o;
  o.cc_radius = units::mm_to_m(r.radius_mm);
  o.payload_masses.clear();
  for (double g : io::parse_number_list(r.payloads_g, "--payloads-g")) {
    if (!(g >= 0)) throw InvalidArgument(fmt::format("--payloads-g: payload {} g is negative", g));
    o.payload_masses.push_back(units::g_to_kg(g));
  }
  robot.base = rig_base(r.common, robot);
  Report report;
  report.name = "stiffness";
  report.title = "Test iv: stiffness";

  if (!r.synthetic.file.empty()) {
    const auto [parameters, scales] = parse_perturbation(r.synthetic.perturb);
    auto so = o;
    so.holds = {statics::Hold::Displacement};
    const auto p = calibration::predict_stiffness_test(
        model::RobotModel::compile(calibration::scale_robot(robot, parameters, scales)), so);
    if (!p.ok) {
      report.ok = false;
      report.message = p.message;
      return report;
    }
    std::mt19937_64 rng(r.synthetic.seed);
    auto m = calibration::synthetic_stiffness_measurement(p, units::mm_to_m(r.synthetic.noise_mm), rng);
    m.comments = synthetic_comments(
        "test-iv", robot_path, r.synthetic,
        fmt::format("Gaussian, sigma {:g} mm on every deflection (then |.|)", r.synthetic.noise_mm),
        fmt::format("slender experiment stiffness --radius-mm {:g} --payloads-g {}{} --write-synthetic {} --noise-mm {:g} "
                    "--seed {}{}",
                    r.radius_mm, r.payloads_g, r.common.file_base ? " --file-base" : "",
                    fs::path(r.synthetic.file).filename().string(), r.synthetic.noise_mm, r.synthetic.seed,
                    r.synthetic.perturb.empty() ? "" : " --perturb " + r.synthetic.perturb));
    m.comments.push_back(
        "Columns: pose (0 straight, 1 C-c), payload_g (on the tool), deflection_mm (|tool displacement| from the "
        "unloaded pose, motors holding their displacements)");
    write_text_file(r.synthetic.file, io::format_stiffness_csv(m));
    err << "slender: wrote " << r.synthetic.file << " (SYNTHETIC, " << m.samples.size() << " deflections)\n";
    report.text = fmt::format("Wrote SYNTHETIC test-iv data: {} ({} deflections)\n", r.synthetic.file, m.samples.size());
    report.json = {{"schema", "slender.experiment.synthetic/1"}, {"experiment", "stiffness"},
                   {"file", r.synthetic.file}, {"samples", m.samples.size()}, {"comments", m.comments}};
    return report;
  }

  std::optional<calibration::StiffnessMeasurement> measured;
  if (!r.measured.empty()) measured = io::load_stiffness_csv(r.measured);
  const auto model = model::RobotModel::compile(robot);
  const auto p = calibration::predict_stiffness_test(model, o);

  std::ostringstream out;
  out << fmt::format("Test iv, stiffness (paper Sec. IV.C): {}, straight and C-c (radius {:g} mm); the shape set "
                     "unloaded by the inverse statics (friction pull), then each payload hung on the tool while the "
                     "motors hold their displacements or their tensions; {}\n",
                     robot.name, r.radius_mm, base_text(r.common));
  nlohmann::json& j = report.json;
  j["schema"] = "slender.experiment.stiffness/1";
  j["robot"] = robot_path;
  j["cc_radius_mm"] = r.radius_mm;
  j["base"] = r.common.file_base ? "robot file" : "test rig";
  j["payloads_g"] = nlohmann::json::array();
  for (double m : o.payload_masses) j["payloads_g"].push_back(units::kg_to_g(m));
  j["ok"] = p.ok;
  j["message"] = p.message;
  if (!p.ok) {
    report.ok = false;
    report.message = p.message;
    report.headline = "FAILED: " + p.message;
    out << "FAILED: " << p.message << "\n";
    report.text = out.str();
    return report;
  }

  // Summary: one column per curve.
  std::vector<std::string> headers{"payload [g]"};
  for (const auto& c : p.curves) headers.push_back(curve_label(c) + " [mm]");
  io::TextTable t(headers);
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
    io::TextTable d({"payload [g]", "deflection [mm]", "Δy [mm]", "Δz [mm]", "max tension [N]", "stable", "start",
                     "slack cables"});
    nlohmann::json jc;
    jc["shape"] = calibration::to_string(c.shape);
    jc["hold"] = statics::to_string(c.hold);
    jc["unloaded_max_tension_n"] = c.unloaded_max_tension;
    jc["points"] = nlohmann::json::array();
    for (const auto& pt : c.points) {
      d.add_row({grams_text(pt.payload_mass), mm_text(pt.deflection, 3), mm_text(pt.displacement.x(), 3),
                 mm_text(pt.displacement.y(), 3), io::fixed(pt.max_tension, 2), pt.stable ? "yes" : "NO", pt.start,
                 join(pt.slack_cables)});
      jc["points"].push_back({{"payload_g", units::kg_to_g(pt.payload_mass)},
                              {"deflection_mm", units::m_to_mm(pt.deflection)},
                              {"dy_mm", units::m_to_mm(pt.displacement.x())},
                              {"dz_mm", units::m_to_mm(pt.displacement.y())},
                              {"max_tension_n", pt.max_tension},
                              {"stable", pt.stable},
                              {"start", pt.start},
                              {"slack_cables", pt.slack_cables}});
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

  if (measured) {
    const auto cmp = calibration::compare_stiffness_test(p, *measured);
    out << fmt::format("\nMeasured: {} ({} deflections), against the displacement hold\n", measured->source,
                       measured->samples.size());
    if (!measured->comments.empty()) out << "  " << measured->comments.front() << "\n";
    io::TextTable m({"shape", "payload [g]", "measured [mm]", "model [mm]", "measured − model [mm]"});
    nlohmann::json rows = nlohmann::json::array();
    for (size_t i = 0; i < measured->samples.size(); ++i) {
      const auto& s = measured->samples[i];
      m.add_row({s.shape == TestShape::Cc ? "C-c" : "straight", grams_text(s.payload_mass), mm_text(s.deflection),
                 mm_text(cmp.predicted[i]), mm_text(cmp.residuals[i])});
      rows.push_back({{"shape", calibration::to_string(s.shape)},
                      {"payload_g", units::kg_to_g(s.payload_mass)},
                      {"measured_mm", units::m_to_mm(s.deflection)},
                      {"model_mm", units::m_to_mm(cmp.predicted[i])},
                      {"residual_mm", units::m_to_mm(cmp.residuals[i])}});
    }
    out << m.render();
    out << fmt::format("|measured − model|: mean {} mm, max {} mm\n", mm_text(cmp.error.mean), mm_text(cmp.error.max));
    j["measured"] = {{"file", measured->source},
                     {"comments", measured->comments},
                     {"rows", rows},
                     {"mean_abs_error_mm", units::m_to_mm(cmp.error.mean)},
                     {"max_abs_error_mm", units::m_to_mm(cmp.error.max)}};
    report.headline += fmt::format("; measured vs model mean/max {}/{} mm", mm_text(cmp.error.mean, 2),
                                   mm_text(cmp.error.max, 2));
  } else {
    j["measured"] = nullptr;
  }
  report.plots.push_back({"stiffness.svg", io::render_svg(stiffness_plot(p, measured ? &*measured : nullptr, false))});
  report.plots.push_back(
      {"stiffness-displacement.svg", io::render_svg(stiffness_plot(p, measured ? &*measured : nullptr, true))});
  out << "Plots: " << (fs::path(r.common.out_dir) / "stiffness.svg").string() << ", "
      << (fs::path(r.common.out_dir) / "stiffness-displacement.svg").string() << "\n";
  report.text = out.str();
  return report;
}

void register_stiffness(CLI::App& experiment, Action& action) {
  auto o = std::make_shared<StiffnessRequest>();
  auto* cmd = experiment.add_subcommand(
      "stiffness",
      "Test iv: tool deflection per payload (0 to 136.2 g) for the straight and the C-c shape, the motors holding "
      "displacements and holding tensions; against --measured (displacement hold)");
  add_common_options(*cmd, o->common, true);
  cmd->add_option("--measured", o->measured,
                  "Measured deflections (CSV: pose, payload_g, deflection_mm; docs/experiments.md)");
  cmd->add_option("--radius-mm", o->radius_mm, "Radius of the C of the C-c shape [mm]")
      ->check(positive())
      ->capture_default_str();
  cmd->add_option("--payloads-g", o->payloads_g, "Payloads on the tool [g], comma-separated")->capture_default_str();
  add_synthetic_options(*cmd, o->synthetic, false);
  cmd->callback([&action, o] {
    action = experiment_action(o, stiffness_report);
  });
}

}  // namespace slender::cli::experiment
