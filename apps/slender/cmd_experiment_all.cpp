// slender experiment all: the four tests into one directory, with an index page linking their
// tables (DIR/<name>.txt), JSON summaries (DIR/<name>.json) and plots.
#include <chrono>

#include <fmt/format.h>

#include "experiment_common.hpp"

namespace slender::cli::experiment {

namespace {

struct AllRequest {
  CommonOptions common;
  std::string friction_data;
  std::string section_measured;
  std::string cc_measured;
  std::string stiffness_measured;
};

int run_all(const AllRequest& o, std::ostream& out, std::ostream& err) {
  const fs::path dir = io::create_output_directory(o.common.out_dir);
  const io::ExperimentRig rig = o.common.rig();
  std::vector<Report> reports;
  std::vector<double> seconds;
  // Each test on the common rig with its data file.
  auto timed = [&](auto run, const auto& experiment) {
    const auto t0 = std::chrono::steady_clock::now();
    reports.push_back(run(rig, experiment));
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    say_written(reports.back(), err);
  };
  timed(io::run_friction_experiment, io::FrictionExperiment{.data_path = o.friction_data});
  timed(io::run_section_experiment, io::SectionExperiment{.measured = o.section_measured});
  timed(io::run_cc_experiment, io::CcExperiment{.measured = o.cc_measured});
  timed(io::run_stiffness_experiment, io::StiffnessExperiment{.measured = o.stiffness_measured});
  for (auto& r : reports) {
    write_plots(r, dir, err);
    r.json["ok"] = r.is_complete();
    write_text_file(dir / (r.name + ".txt"), r.text);
    write_text_file(dir / (r.name + ".json"), r.json.dump(2) + "\n");
  }
  write_text_file(dir / "index.html", io::experiment_index_html(reports, io::experiment_robot_path(rig.robot_path)));
  err << "slender: wrote " << (dir / "index.html").string() << "\n";
  const auto j = io::experiments_to_json(reports, seconds, dir.string());
  if (o.common.robot.json) write_json(out, j);
  else out << io::experiments_summary_text(reports, seconds) << "Index: " << (dir / "index.html").string() << "\n";
  for (const auto& r : reports)
    if (!r.is_complete()) err << "slender: " << r.title << ": " << r.message << "\n";
  return j["ok"] ? kExitDone : kExitAnswerNo;
}

}  // namespace

void register_all(CLI::App& experiment, Action& action) {
  auto o = std::make_shared<AllRequest>();
  auto* cmd = experiment.add_subcommand(
      "all",
      "Run the four tests (friction with its default data set) and write each table (DIR/<name>.txt), JSON "
      "(DIR/<name>.json) and plots into --out, with DIR/index.html linking them; exit 1 if any fails");
  add_common_options(*cmd, o->common, true);
  cmd->add_option("--friction-data", o->friction_data, "Test-i data (default data/friction-test-i-synthetic.csv)");
  cmd->add_option("--section-measured", o->section_measured, "Test-ii measurement to compare with");
  cmd->add_option("--cc-measured", o->cc_measured, "Test-iii measurement to compare with");
  cmd->add_option("--stiffness-measured", o->stiffness_measured, "Test-iv measurement to compare with");
  on_chosen(*cmd, action, o, run_all);
}

}  // namespace slender::cli::experiment
