// slender experiment section: test ii (paper Sec. IV.B) — one body section bent 0°→90° by one cable.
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

using calibration::SectionComparison;

std::string payload_file_tag(double kg) { return fmt::format("{:g}g", units::kg_to_g(kg)); }

/// Model disk centres per step (and the measured ones) for one payload.
io::Plot section_plot(const calibration::SectionRun& run, const calibration::SectionMeasurement* measured) {
  io::Plot plot;
  plot.title = fmt::format("Test ii: disk centres per step, payload {} g", grams_text(run.payload_mass));
  plot.x = {"y, along the base axis", "mm"};
  plot.y = {"z, up", "mm"};
  plot.equal_aspect = true;
  plot.legend_position = io::LegendPosition::TopLeft;
  for (size_t k = 0; k < run.steps.size(); ++k) {
    const auto& step = run.steps[k];
    io::PlotSeries s;
    s.label = fmt::format("model {:g}°", units::rad_to_deg(step.bend));
    s.line = true;
    s.marker_radius = 2.5;
    s.color = io::palette_colour(k);
    for (const auto& d : step.disks) {
      s.x.push_back(units::m_to_mm(d.x()));
      s.y.push_back(units::m_to_mm(d.y()));
    }
    plot.series.push_back(std::move(s));
  }
  if (measured) {
    io::PlotSeries s;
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

}  // namespace

Report section_report(const SectionRequest& r, std::ostream& err) {
  std::string robot_path;
  const auto robot = load_description(r.common.robot, &robot_path);
  calibration::SectionTestOptions o;
  o.payload_masses = {0.0};
  if (units::g_to_kg(r.payload_g) > 1e-7) o.payload_masses.push_back(units::g_to_kg(r.payload_g));

  std::optional<calibration::SectionMeasurement> measured;
  if (!r.measured.empty()) {
    measured = io::load_section_csv(r.measured);
    if (!r.steps_given) o.steps = std::max(1, calibration::measured_steps(*measured));
  }
  if (r.steps_given) o.steps = r.steps;

  const auto base = rig_base(r.common, robot);
  Report report;
  report.name = "section";
  report.title = "Test ii: one body section";

  if (!r.synthetic.file.empty()) {
    // Generate a SYNTHETIC measurement from the perturbed robot instead of running the experiment.
    const auto [parameters, scales] = parse_perturbation(r.synthetic.perturb);
    const auto truth = calibration::scale_robot(robot, parameters, scales);
    const auto model = model::RobotModel::compile(calibration::section_test_robot(truth, o, base));
    const auto p = calibration::predict_section_test(model, o);
    if (!p.ok) {
      report.ok = false;
      report.message = p.message;
      return report;
    }
    std::mt19937_64 rng(r.synthetic.seed);
    auto m = calibration::synthetic_section_measurement(p, units::mm_to_m(r.synthetic.noise_mm), rng);
    m.comments = synthetic_comments(
        "test-ii", robot_path, r.synthetic, fmt::format("Gaussian, sigma {:g} mm on y and z of every disk", r.synthetic.noise_mm),
        fmt::format("slender experiment section --steps {} --payload-g {:g}{} --write-synthetic {} --noise-mm {:g} "
                    "--seed {}{}",
                    o.steps, r.payload_g, r.common.file_base ? " --file-base" : "", fs::path(r.synthetic.file).filename().string(),
                    r.synthetic.noise_mm, r.synthetic.seed, r.synthetic.perturb.empty() ? "" : " --perturb " + r.synthetic.perturb));
    m.comments.push_back(fmt::format("Columns: step (0..{}, bend = 90 deg * step / {}), payload_g, bend_deg, disk (1..{}; 0 = base "
                                     "disk), y_mm, z_mm",
                                     o.steps, o.steps, p.disk_count - 1));
    write_text_file(r.synthetic.file, io::format_section_csv(m));
    err << "slender: wrote " << r.synthetic.file << " (SYNTHETIC, " << m.samples.size() << " disk centres)\n";
    report.text = fmt::format("Wrote SYNTHETIC test-ii data: {} ({} disk centres, {} steps, payloads {})\n",
                              r.synthetic.file, m.samples.size(), o.steps, [&] {
                                std::string s;
                                for (double kg : o.payload_masses) s += (s.empty() ? "" : " and ") + grams_text(kg);
                                return s + " g";
                              }());
    report.json = {{"schema", "slender.experiment.synthetic/1"}, {"experiment", "section"},
                   {"file", r.synthetic.file}, {"samples", m.samples.size()}, {"comments", m.comments}};
    return report;
  }

  const auto model = model::RobotModel::compile(calibration::section_test_robot(robot, o, base));
  const auto p = calibration::predict_section_test(model, o);
  const auto& sec = model.sections().front();
  std::ostringstream out;
  out << fmt::format("Test ii, one body section (paper Sec. IV.B): section 1 of {} at {:g} mm ({} joints, {} disks), "
                     "cable {} only, friction pull; {}\n",
                     robot.name, units::m_to_mm(sec.length), sec.joint_count, sec.joint_count + 1, o.cable,
                     base_text(r.common));
  out << fmt::format("Bent from 0° to {:g}° in {} steps by the inverse statics, payload on the end disk. Positions: "
                     "y along the base axis, z up, from the base disk centre [mm].\n",
                     units::rad_to_deg(o.final_bend), o.steps);

  nlohmann::json& j = report.json;
  j["schema"] = "slender.experiment.section/1";
  j["robot"] = robot_path;
  j["section_length_mm"] = units::m_to_mm(sec.length);
  j["joints"] = sec.joint_count;
  j["disks"] = sec.joint_count + 1;
  j["cable"] = o.cable;
  j["friction"] = "pull";
  j["base"] = r.common.file_base ? "robot file" : "test rig";
  j["steps"] = o.steps;
  j["final_bend_deg"] = units::rad_to_deg(o.final_bend);
  j["ok"] = p.ok;
  j["message"] = p.message;
  j["runs"] = nlohmann::json::array();
  if (!p.ok) {
    report.ok = false;
    report.message = p.message;
    report.headline = "FAILED: " + p.message;
    out << "FAILED: " << p.message << "\n";
    report.text = out.str();
    return report;
  }

  std::optional<SectionComparison> cmp;
  if (measured) cmp = calibration::compare_section_test(p, *measured);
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
    io::TextTable t(headers);
    nlohmann::json jr;
    jr["payload_g"] = units::kg_to_g(run.payload_mass);
    jr["steps"] = nlohmann::json::array();
    for (const auto& s : run.steps) {
      std::vector<std::string> row{std::to_string(s.step), fmt::format("{:g}", units::rad_to_deg(s.bend)),
                                   io::fixed(s.cable_tension, 3), mm_text(s.cable_displacement, 4),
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
    io::TextTable dt(dh);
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
                                mm_text(last0.disks.back().y(), 2), io::fixed(last0.cable_tension, 2),
                                mm_text(last0.cable_displacement, 2));
  if (cmp) {
    out << fmt::format("\nMeasured: {} ({} disk centres)\n", measured->source, measured->samples.size());
    if (!measured->comments.empty()) out << "  " << measured->comments.front() << "\n";
    io::TextTable t({"payload [g]", "points", "mean error [mm]", "max error [mm]",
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
                            io::render_svg(section_plot(run, measured ? &*measured : nullptr))});
  std::string plots;
  for (const auto& [file, svg] : report.plots)
    plots += (plots.empty() ? "" : ", ") + (fs::path(r.common.out_dir) / file).string();
  out << "Plots: " << plots << "\n";
  report.text = out.str();
  return report;
}

void register_section(CLI::App& experiment, Action& action) {
  auto o = std::make_shared<SectionRequest>();
  auto* cmd = experiment.add_subcommand(
      "section",
      "Test ii: one body section (8 joints, 9 disks, 54 mm, one cable) bent 0°→90° by the inverse statics, with and "
      "without a payload on its end disk: disk centres, cable tension and displacement per step; errors against "
      "--measured");
  add_common_options(*cmd, o->common, true);
  cmd->add_option("--measured", o->measured,
                  "Measured disk centres (CSV: step, payload_g, disk, y_mm, z_mm [, bend_deg]; docs/experiments.md)");
  cmd->add_option("--steps", o->steps, "Equal steps from 0° to 90° (default 9, or the measured file's)")
      ->check(in_range(1, 1000));
  cmd->add_option("--payload-g", o->payload_g, "The payload of the second run, on the end disk [g]")
      ->check(non_negative())
      ->capture_default_str();
  add_synthetic_options(*cmd, o->synthetic, false);
  cmd->callback([&action, o, cmd] {
    o->steps_given = cmd->count("--steps") > 0;
    action = experiment_action(o, section_report);
  });
}

}  // namespace slender::cli::experiment
