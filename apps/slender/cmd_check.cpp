// slender check: the requirements of the paper's Section II and its Table I, from the robot file.
#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "cli.hpp"
#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/text_table.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/statics/solvers.hpp"

namespace slender::cli {

namespace {

struct CheckOptions {
  RobotOptions robot;
};

enum class Verdict { Pass, Fail };

struct Requirement {
  std::string name;
  std::string required;
  std::string actual;
  Verdict verdict;
};

const char* verdict_text(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "pass";
    case Verdict::Fail: return "FAIL";
  }
  return "?";
}

Verdict verdict_of(bool ok) { return ok ? Verdict::Pass : Verdict::Fail; }

// Per-stage rows of Table I.
struct StageSummary {
  int sections = 0, dof = 0, disks = 0, cables = 0;
  double mass = 0, length = 0;
  double bend_min = 0, bend_max = 0;  // per section [rad]
  std::string joint_kind, backbone, cable_diameter;
};

std::map<std::string, StageSummary> summarise_stages(const model::RobotModel& model, std::vector<std::string>& order) {
  std::map<std::string, StageSummary> stages;
  for (const auto& s : model.sections()) {
    if (!stages.count(s.stage)) order.push_back(s.stage);
    StageSummary& st = stages[s.stage];
    const auto& first = model.joints()[s.first_joint];
    st.sections += 1;
    st.dof += s.dof;
    st.disks += s.joint_count;
    st.mass += s.joint_count * s.disk.mass;
    st.length += s.length;
    // Bending capability of one section in one plane: its joints bending that way.
    int in_plane = 0;
    for (int k = 0; k < s.joint_count; ++k)
      if (model.joints()[s.first_joint + k].axis != model::JointAxis::Y) ++in_plane;
    st.bend_min = in_plane * first.lower;
    st.bend_max = in_plane * first.upper;
    st.joint_kind = model::to_string(s.kind);
    const auto& b = model.description().sections[&s - model.sections().data()].backbone;
    // The robot file's material; without one, no name is made up.
    st.backbone = fmt::format("{}× {} ø{:.2f} mm, E {:.0f} GPa", b.rod_count, b.material.empty() ? "rod" : b.material,
                              units::m_to_mm(b.rod_diameter), b.youngs_modulus / 1e9);
  }
  for (const auto& c : model.cables()) {
    StageSummary& st = stages[model.sections()[c.section].stage];
    st.cables += 1;
    st.cable_diameter = fmt::format("ø{:.2f} mm", units::m_to_mm(c.diameter));
  }
  return stages;
}

std::string range_deg(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return "unlimited";
  return fmt::format("{:+.1f}° to {:+.1f}°", units::rad_to_deg(lo), units::rad_to_deg(hi));
}

// Sec. II: the 125 g tool held at the tip in the C-c shape (model-notes §5), as mounted in the robot
// file, within every cable's rated load; the margin of the worst cable.
Requirement payload_requirement(const model::RobotModel& model) {
  constexpr double kRequiredPayload = 0.125;
  Requirement r{"tip payload", "≥ 125 g held in the C-c shape", "", Verdict::Fail};
  statics::Load load;
  load.payload_mass = kRequiredPayload;
  statics::Options options;
  options.stability = statics::StabilityCheck::None;
  kinematics::SectionConfiguration cc;
  try {
    cc = kinematics::cc_configuration(model, 0.56414);
  } catch (const InvalidArgument& e) {
    r.actual = e.what();  // a robot that cannot make the shape does not hold the tool in it
    return r;
  }
  const auto result = statics::solve_inverse(model, cc, load,
                                             statics::uniform_directions(model, statics::FrictionDirection::Pulling), options);
  if (!result.is_converged()) {
    r.actual = result.status == statics::Status::Infeasible ? result.message : "statics: " + result.brief_report();
    return r;
  }
  int worst = 0;
  for (int k = 0; k < model.cable_count(); ++k)
    if (result.tensions[k] / model.cables()[k].rated_load > result.tensions[worst] / model.cables()[worst].rated_load) worst = k;
  const auto& c = model.cables()[worst];
  r.actual = fmt::format("worst cable {} at {:.1f} N of {:.0f} N rated (margin {:.0f} %)", c.name, result.tensions[worst],
                         c.rated_load, 100.0 * (1.0 - result.tensions[worst] / c.rated_load));
  r.verdict = verdict_of(result.status == statics::Status::Converged);
  return r;
}

int check(const CheckOptions& o, std::ostream& out) {
  const auto model = load_model(o.robot);
  const double length = model.total_length();
  const double diameter = model.outer_diameter();
  double longest_section = 0, inner_outer = 1e9;
  for (const auto& s : model.sections()) {
    longest_section = std::max(longest_section, s.length);
    inner_outer = std::min(inner_outer, s.disk.inner_diameter / s.disk.outer_diameter);
  }
  std::vector<Requirement> reqs{
      {"arm length", "≥ 700 mm", fmt::format("{:.1f} mm", units::m_to_mm(length)), verdict_of(length >= 0.700 - 1e-12)},
      {"arm diameter", "≤ 15 mm", fmt::format("{:.2f} mm", units::m_to_mm(diameter)), verdict_of(diameter <= 0.015 + 1e-12)},
      {"section length", "< 60 mm each", fmt::format("{:.1f} mm longest", units::m_to_mm(longest_section)),
       verdict_of(longest_section < 0.060)},
      {"sections", "≥ 11", std::to_string(model.section_count()), verdict_of(model.section_count() >= 11)},
      {"diameter-to-length ratio", "< 0.02", fmt::format("{:.4f}", diameter / length), verdict_of(diameter / length < 0.02)},
      {"inner-to-outer diameter ratio", "> 0.5", fmt::format("{:.3f}", inner_outer), verdict_of(inner_outer > 0.5)},
  };
  reqs.push_back(payload_requirement(model));
  const bool all_pass = std::none_of(reqs.begin(), reqs.end(), [](const Requirement& r) { return r.verdict == Verdict::Fail; });

  std::vector<std::string> order;
  const auto stages = summarise_stages(model, order);
  if (o.robot.json) {
    nlohmann::json j;
    j["robot"] = model.description().name;
    j["passed"] = all_pass;
    for (const auto& r : reqs)
      j["requirements"].push_back({{"name", r.name}, {"required", r.required}, {"actual", r.actual},
                                   {"verdict", verdict_text(r.verdict)}});
    for (const auto& name : order) {
      const auto& st = stages.at(name);
      j["stages"].push_back({{"stage", name}, {"sections", st.sections}, {"dof", st.dof}, {"mass_kg", st.mass},
                             {"length_m", st.length}, {"disks", st.disks}, {"cables", st.cables},
                             {"joint_kind", st.joint_kind}, {"bend_min_rad", st.bend_min}, {"bend_max_rad", st.bend_max},
                             {"backbone", st.backbone}, {"cable", st.cable_diameter}});
    }
    j["dof"] = model.dof();
    j["cables"] = model.cable_count();
    write_json(out, j);
    return all_pass ? kExitDone : kExitAnswerNo;
  }
  io::TextTable t({"requirement (paper Sec. II)", "required", "actual", "verdict"});
  for (const auto& r : reqs) t.add_row({r.name, r.required, r.actual, verdict_text(r.verdict)});
  out << "Design check of " << model.description().name << "\n" << t.render() << "\n";
  std::vector<std::string> headers{"Table I"};
  for (const auto& n : order) headers.push_back(n);
  io::TextTable t1(headers);
  auto row = [&](const std::string& what, auto fn) {
    std::vector<std::string> cells{what};
    for (const auto& n : order) cells.push_back(fn(stages.at(n)));
    t1.add_row(cells);
  };
  row("sections", [](const StageSummary& s) { return std::to_string(s.sections); });
  row("DoF", [](const StageSummary& s) { return std::to_string(s.dof); });
  row("mass", [](const StageSummary& s) { return fmt::format("{:.2f} g", units::kg_to_g(s.mass)); });
  row("length", [](const StageSummary& s) { return fmt::format("{:.0f} mm", units::m_to_mm(s.length)); });
  row("joints", [](const StageSummary& s) { return s.joint_kind; });
  row("bending per section", [](const StageSummary& s) { return range_deg(s.bend_min, s.bend_max); });
  row("disks", [](const StageSummary& s) { return std::to_string(s.disks); });
  row("cables / motors", [](const StageSummary& s) { return std::to_string(s.cables); });
  row("backbone", [](const StageSummary& s) { return s.backbone; });
  row("cable", [](const StageSummary& s) { return s.cable_diameter; });
  out << t1.render();
  out << fmt::format("\nTotal: {} DoF, {} cables, diameter-to-length {:.4f}. {}\n", model.dof(), model.cable_count(),
                     diameter / length, all_pass ? "All evaluated requirements pass." : "A requirement FAILS.");
  return all_pass ? kExitDone : kExitAnswerNo;
}

}  // namespace

void register_check_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<CheckOptions>();
  auto* cmd = app.add_subcommand("check",
                                 "Check the robot against the paper's requirements (Sec. II) and reproduce Table I; "
                                 "exit 1 if a requirement fails");
  add_robot_options(*cmd, options->robot);
  cmd->callback([&action, options] { action = [options](std::ostream& out, std::ostream&) { return check(*options, out); }; });
}

}  // namespace slender::cli
