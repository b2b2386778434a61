// slender experiment all: the four tests into one directory, with an index page linking their
// tables (DIR/<name>.txt), JSON summaries (DIR/<name>.json) and plots.
#include <chrono>
#include <sstream>

#include <fmt/format.h>

#include "experiment_common.hpp"
#include "slender/io/svg_plot.hpp"

namespace slender::cli::experiment {

namespace {

struct AllRequest {
  CommonOptions common;
  std::string friction_data;
  std::string section_measured;
  std::string cc_measured;
  std::string stiffness_measured;
};

std::string index_html(const std::vector<Report>& reports, const std::string& robot) {
  const auto e = io::xml_escape;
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
    h += r.ok ? "<td class=\"ok\">ok</td>" : "<td class=\"fail\">FAILED</td>";
    h += "<td>" + e(r.ok ? r.headline : r.message) + "</td>";
    h += "<td><a href=\"" + e(r.name) + ".txt\">table</a> · <a href=\"" + e(r.name) + ".json\">JSON</a>";
    for (const auto& [file, svg] : r.plots) h += " · <a href=\"" + e(file) + "\">" + e(file) + "</a>";
    h += "</td></tr>\n";
  }
  h += "</table>\n";
  for (const auto& r : reports) {
    h += "<h2 id=\"" + e(r.name) + "\">" + e(r.title) + "</h2>\n";
    if (!r.ok) h += "<p class=\"fail\">FAILED: " + e(r.message) + "</p>\n";
    for (const auto& [file, svg] : r.plots) h += "<p><img src=\"" + e(file) + "\" alt=\"" + e(file) + "\"></p>\n";
    h += "<pre>" + e(r.text) + "</pre>\n";
  }
  h += "</body>\n</html>\n";
  return h;
}

int run_all(const AllRequest& o, std::ostream& out, std::ostream& err) {
  const fs::path dir = prepare_out_dir(o.common.out_dir);
  std::vector<Report> reports;
  std::vector<double> seconds;
  auto timed = [&](auto&& make) {
    const auto t0 = std::chrono::steady_clock::now();
    reports.push_back(make());
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  };
  CommonOptions common = o.common;
  common.robot.json = false;
  timed([&] {
    FrictionRequest r;
    r.common = common;
    r.data_path = o.friction_data;
    return run_friction(r, err);
  });
  timed([&] {
    SectionRequest r;
    r.common = common;
    r.measured = o.section_measured;
    return run_section(r, err);
  });
  timed([&] {
    CcRequest r;
    r.common = common;
    r.measured = o.cc_measured;
    return run_cc(r, err);
  });
  timed([&] {
    StiffnessRequest r;
    r.common = common;
    r.measured = o.stiffness_measured;
    return run_stiffness(r, err);
  });

  bool ok = true;
  nlohmann::json j;
  j["schema"] = "slender.experiment.all/1";
  j["out"] = dir.string();
  j["experiments"] = nlohmann::json::array();
  std::string summary;
  for (size_t i = 0; i < reports.size(); ++i) {
    Report& r = reports[i];
    write_plots(r, dir, err);
    r.json["ok"] = r.ok;
    write_text_file(dir / (r.name + ".txt"), r.text);
    write_text_file(dir / (r.name + ".json"), r.json.dump(2) + "\n");
    ok = ok && r.ok;
    summary += fmt::format("{:<27} {:<6} {:>5.2f} s  {}\n", r.title, r.ok ? "ok" : "FAILED", seconds[i],
                           r.ok ? r.headline : r.message);
    nlohmann::json je{{"name", r.name},     {"title", r.title},     {"ok", r.ok},
                      {"headline", r.headline}, {"message", r.message}, {"seconds", seconds[i]},
                      {"table", (dir / (r.name + ".txt")).string()}, {"json", (dir / (r.name + ".json")).string()},
                      {"plots", r.json.contains("plots") ? r.json["plots"] : nlohmann::json::array()}};
    j["experiments"].push_back(je);
  }
  std::string robot_path;
  (void)load_description(o.common.robot, &robot_path);
  write_text_file(dir / "index.html", index_html(reports, robot_path));
  err << "slender: wrote " << (dir / "index.html").string() << "\n";
  j["index"] = (dir / "index.html").string();
  j["ok"] = ok;
  if (o.common.robot.json) write_json(out, j);
  else out << summary << "Index: " << (dir / "index.html").string() << "\n";
  for (const auto& r : reports)
    if (!r.ok) err << "slender: " << r.title << ": " << r.message << "\n";
  return ok ? kExitDone : kExitAnswerNo;
}

}  // namespace

void register_all(CLI::App& experiment, Action& action) {
  auto o = std::make_shared<AllRequest>();
  auto* cmd = experiment.add_subcommand(
      "all",
      "Run the four tests (friction with its default data set) and write each table (DIR/<name>.txt), JSON "
      "(DIR/<name>.json) and plots into --out, with DIR/index.html linking them; exit 1 if any fails");
  add_common_options(*cmd, o->common, true);
  cmd->add_option("--friction-data", o->friction_data, "Test-i data (default data/friction-test-i.csv)");
  cmd->add_option("--section-measured", o->section_measured, "Test-ii measurement to compare with");
  cmd->add_option("--cc-measured", o->cc_measured, "Test-iii measurement to compare with");
  cmd->add_option("--stiffness-measured", o->stiffness_measured, "Test-iv measurement to compare with");
  cmd->callback([&action, o] {
    action = [o](std::ostream& out, std::ostream& err) { return run_all(*o, out, err); };
  });
}

}  // namespace slender::cli::experiment
