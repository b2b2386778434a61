// slender experiment cc: test iii (paper Sec. IV.B) — the C-c shape, its section frames and its radius.
#include <cmath>
#include <optional>
#include <random>
#include <sstream>

#include <fmt/format.h>

#include "experiment_common.hpp"
#include "slender/calibration/experiments.hpp"
#include "slender/calibration/parameter_fit.hpp"
#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/experiment_csv.hpp"
#include "slender/io/svg_plot.hpp"
#include "slender/io/text_table.hpp"

namespace slender::cli::experiment {

namespace {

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

io::PlotSeries frame_series(const std::vector<calibration::PlanarFrame>& frames, const std::string& label,
                            const std::string& colour) {
  io::PlotSeries s;
  s.label = label;
  s.color = colour;
  for (const auto& f : frames) {
    s.x.push_back(units::m_to_mm(f.position.x()));
    s.y.push_back(units::m_to_mm(f.position.y()));
  }
  return s;
}

io::Plot cc_plot(const CcPrediction& p, const CcComparison* cmp) {
  io::Plot plot;
  plot.title = fmt::format("Test iii: C-c shape (commanded radius {:g} mm) and its fitted circle",
                           units::m_to_mm(p.radius));
  plot.x = {"y, along the base axis", "mm"};
  plot.y = {"z, up", "mm"};
  plot.equal_aspect = true;
  plot.legend_position = io::LegendPosition::BottomLeft;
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
  io::PlotCircle circle;
  circle.center_x = units::m_to_mm(p.circle.center.x());
  circle.center_y = units::m_to_mm(p.circle.center.y());
  circle.radius = units::m_to_mm(p.circle.radius);
  circle.label = fmt::format("model circle R = {:.2f} mm", units::m_to_mm(p.circle.radius));
  circle.color = "#1f77b4";
  plot.circles.push_back(circle);
  io::PlotSeries centre;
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
    io::PlotCircle mc;
    mc.center_x = units::m_to_mm(cmp->measured_circle.center.x());
    mc.center_y = units::m_to_mm(cmp->measured_circle.center.y());
    mc.radius = units::m_to_mm(cmp->measured_circle.radius);
    mc.label = fmt::format("measured circle R = {:.2f} mm", units::m_to_mm(cmp->measured_circle.radius));
    mc.color = "#d62728";
    plot.circles.push_back(mc);
    io::PlotSeries mcentre;
    mcentre.label = "measured centre";
    mcentre.color = "#d62728";
    mcentre.marker_radius = 5;
    mcentre.x = {mc.center_x};
    mcentre.y = {mc.center_y};
    plot.series.push_back(mcentre);
  }
  return plot;
}

}  // namespace

Report cc_report(const CcRequest& r, std::ostream& err) {
  std::string robot_path;
  auto robot = load_description(r.common.robot, &robot_path);
  calibration::CcTestOptions o;
  o.radius = units::mm_to_m(r.radius_mm);
  o.payload_mass = units::g_to_kg(r.payload_g);
  const auto base = rig_base(r.common, robot);
  Report report;
  report.name = "cc";
  report.title = "Test iii: C-c shape";

  if (!r.synthetic.file.empty()) {
    const auto [parameters, scales] = parse_perturbation(r.synthetic.perturb);
    auto truth = calibration::scale_robot(robot, parameters, scales);
    truth.base = base;
    const auto p = calibration::predict_cc_test(model::RobotModel::compile(truth), o);
    if (!p.ok) {
      report.ok = false;
      report.message = p.message;
      return report;
    }
    std::mt19937_64 rng(r.synthetic.seed);
    auto m = calibration::synthetic_cc_measurement(p, units::mm_to_m(r.synthetic.noise_mm),
                                                   units::deg_to_rad(r.synthetic.noise_deg), rng);
    m.comments = synthetic_comments(
        "test-iii", robot_path, r.synthetic,
        fmt::format("Gaussian, sigma {:g} mm on y and z, {:g} deg on the heading of every frame", r.synthetic.noise_mm,
                    r.synthetic.noise_deg),
        fmt::format("slender experiment cc --radius-mm {:g}{}{} --write-synthetic {} --noise-mm {:g} --noise-deg {:g} "
                    "--seed {}{}",
                    r.radius_mm, r.payload_g > 0 ? fmt::format(" --payload-g {:g}", r.payload_g) : "",
                    r.common.file_base ? " --file-base" : "", fs::path(r.synthetic.file).filename().string(),
                    r.synthetic.noise_mm, r.synthetic.noise_deg, r.synthetic.seed,
                    r.synthetic.perturb.empty() ? "" : " --perturb " + r.synthetic.perturb));
    m.comments.push_back(
        "Columns: pose (0 straight, 1 C-c), frame (0 base disk, i = distal disk of section i), y_mm, z_mm, heading_deg "
        "(direction of the frame's z axis from +y towards +z)");
    write_text_file(r.synthetic.file, io::format_cc_csv(m));
    err << "slender: wrote " << r.synthetic.file << " (SYNTHETIC, " << m.samples.size() << " frames)\n";
    report.text = fmt::format("Wrote SYNTHETIC test-iii data: {} ({} section frames, straight and C-c)\n",
                              r.synthetic.file, m.samples.size());
    report.json = {{"schema", "slender.experiment.synthetic/1"}, {"experiment", "cc"},
                   {"file", r.synthetic.file}, {"samples", m.samples.size()}, {"comments", m.comments}};
    return report;
  }

  std::optional<calibration::CcMeasurement> measured;
  if (!r.measured.empty()) measured = io::load_cc_csv(r.measured);
  robot.base = base;
  const auto model = model::RobotModel::compile(robot);
  const auto p = calibration::predict_cc_test(model, o);
  const int sections = model.section_count();
  const double degrees = units::rad_to_deg(model.sections().back().length / o.radius);

  std::ostringstream out;
  out << fmt::format("Test iii, C-c shape (paper Sec. IV.B): {}, section 1 at +90° (c), sections 2–{} along a C of "
                     "radius {:g} mm (about {:.3f}° per section, towards −y); inverse statics, friction pull, payload {:g} "
                     "g; {}\n",
                     robot.name, sections, r.radius_mm, degrees, r.payload_g, base_text(r.common));
  out << "Section frames: 0 = base disk, i = distal disk of section i; y along the base axis, z up, from the base disk "
         "centre [mm]; heading = direction of the frame's z axis.\n";
  nlohmann::json& j = report.json;
  j["schema"] = "slender.experiment.cc/1";
  j["robot"] = robot_path;
  j["radius_commanded_mm"] = r.radius_mm;
  j["payload_g"] = r.payload_g;
  j["base"] = r.common.file_base ? "robot file" : "test rig";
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
  std::optional<CcComparison> cmp;
  if (measured) cmp = calibration::compare_cc_test(p, *measured);

  std::vector<std::string> headers{"frame", "C-c y [mm]", "C-c z [mm]", "heading [°]", "κ [1/m]", "straight y [mm]",
                                   "straight z [mm]"};
  if (cmp) {
    headers.push_back("measured y [mm]");
    headers.push_back("measured z [mm]");
    headers.push_back("error [mm]");
  }
  io::TextTable t(headers);
  for (int f = 0; f <= sections; ++f) {
    const auto& c = p.cc.frames[f];
    std::vector<std::string> row{std::to_string(f), mm_text(c.position.x(), 2), mm_text(c.position.y(), 2),
                                 io::fixed(units::rad_to_deg(c.heading), 3),
                                 f > 0 ? io::fixed(p.curvatures[f - 1], 4) : "",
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
                     r.radius_mm, 100.0 * (model_r - o.radius) / o.radius);
  out << fmt::format("Largest cable tension: C-c {:.2f} N, straight {:.2f} N\n", p.cc.max_tension, p.straight.max_tension);

  j["model"] = {{"cc_frames", frames_json(p.cc.frames)},
                {"straight_frames", frames_json(p.straight.frames)},
                {"curvatures_per_m", p.curvatures},
                {"circle", circle_json(p.circle, p.first_circle_section, sections)},
                {"cc_max_tension_n", p.cc.max_tension},
                {"straight_max_tension_n", p.straight.max_tension},
                {"cc_solve", p.cc.report},
                {"straight_solve", p.straight.report}};
  report.headline = fmt::format("model radius {} mm (commanded {:g} mm)", mm_text(model_r, 2), r.radius_mm);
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
  report.plots.push_back({"cc.svg", io::render_svg(cc_plot(p, cmp ? &*cmp : nullptr))});
  out << "Plot: " << (fs::path(r.common.out_dir) / "cc.svg").string() << "\n";
  report.text = out.str();
  return report;
}

void register_cc(CLI::App& experiment, Action& action) {
  auto o = std::make_shared<CcRequest>();
  auto* cmd = experiment.add_subcommand(
      "cc",
      "Test iii: the whole robot in the C-c shape (section 1 at +90°, the rest along a C) by the inverse statics: "
      "every section frame, the radius from the intersection of the frames' normals, per-section curvature; "
      "radius and position errors against --measured");
  add_common_options(*cmd, o->common, true);
  cmd->add_option("--measured", o->measured,
                  "Measured section frames (CSV: pose, frame, y_mm, z_mm, heading_deg; docs/experiments.md)");
  cmd->add_option("--radius-mm", o->radius_mm, "Radius of the C [mm]")->check(positive())->capture_default_str();
  cmd->add_option("--payload-g", o->payload_g, "Payload on the tool [g]")->check(non_negative())->capture_default_str();
  add_synthetic_options(*cmd, o->synthetic, true);
  cmd->callback([&action, o] {
    action = experiment_action(o, cc_report);
  });
}

}  // namespace slender::cli::experiment
