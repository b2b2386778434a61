#include "slender/io/requirements_output.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "slender/core/units.hpp"
#include "slender/statics/solvers.hpp"
#include "slender/io/text_table.hpp"

namespace slender::io {

namespace {

struct Requirement {
  std::string name;
  std::string required;
  std::string actual;
  bool passes;
};

const char* verdict_text(bool passes) { return passes ? "pass" : "FAIL"; }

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

std::string payload_actual(const model::RobotModel& model, const calibration::RequirementsCheck& c) {
  if (!c.shape_error.empty()) return c.shape_error;
  const auto& r = c.payload;
  if (!r.is_converged()) return r.status == statics::Status::Infeasible ? r.message : "statics: " + r.brief_report();
  const auto& cable = model.cables()[c.worst_cable];
  const double T = r.tensions[c.worst_cable];
  return fmt::format("worst cable {} at {:.1f} N of {:.0f} N rated (margin {:.0f} %)", cable.name, T, cable.rated_load,
                     100.0 * (1.0 - T / cable.rated_load));
}

// The slack margin's line (reported, not a requirement).
std::string slack_text(const calibration::Requirements& q, const calibration::RequirementsCheck& c) {
  const auto& m = c.slack;
  const std::string what = fmt::format("Slack margin (C-c set unloaded, {:g} g hung with the motors held): ",
                                       units::kg_to_g(q.payload_mass));
  if (!c.shape_error.empty()) return "";
  if (!m.solved) return what + "not solved: " + m.message + "\n";
  std::string slack;
  for (size_t i = 0; i < m.slack_cables.size(); ++i) slack += (i ? ", " : "") + m.slack_cables[i];
  std::string text = what + fmt::format("least tension {:.2f} N ({}); {}\n", m.least_tension, m.least_cable,
                                        m.slack_cables.empty()
                                            ? "no cable slack"
                                            : fmt::format("{} slack: {} (model-notes §7)", m.slack_cables.size(), slack));
  if (!m.taut_solved) return text + "  with the motors' tension floor (test iv's hold): not solved\n";
  std::string floored;
  for (size_t i = 0; i < m.floored_cables.size(); ++i) floored += (i ? ", " : "") + m.floored_cables[i];
  return text + fmt::format("  with the motors keeping every cable at or above {:g} × its pretension (test iv's hold): "
                            "{}, {}\n",
                            statics::kDefaultTensionFloor,
                            m.taut_slack_cables.empty() ? "none slack" : fmt::format("{} slack", m.taut_slack_cables.size()),
                            m.floored_cables.empty() ? "none held at its floor"
                                                     : fmt::format("{} held at it: {}", m.floored_cables.size(), floored));
}

std::vector<Requirement> rows(const model::RobotModel& model, const calibration::Requirements& q,
                              const calibration::RequirementsCheck& c) {
  using units::m_to_mm;
  return {
      {"arm length", fmt::format("≥ {:g} mm", m_to_mm(q.min_length)), fmt::format("{:.1f} mm", m_to_mm(c.length)),
       c.length_passes},
      {"arm diameter", fmt::format("≤ {:g} mm", m_to_mm(q.max_diameter)), fmt::format("{:.2f} mm", m_to_mm(c.diameter)),
       c.diameter_passes},
      {"section length", fmt::format("< {:g} mm each", m_to_mm(q.max_section_length)),
       fmt::format("{:.1f} mm longest", m_to_mm(c.longest_section)), c.section_length_passes},
      {"sections", fmt::format("≥ {}", q.min_sections), std::to_string(c.sections), c.sections_pass},
      {"diameter-to-length ratio", fmt::format("< {:g}", q.max_diameter_to_length),
       fmt::format("{:.4f}", c.diameter / c.length), c.ratio_passes},
      {"inner-to-outer diameter ratio", fmt::format("> {:g}", q.min_inner_to_outer), fmt::format("{:.3f}", c.inner_to_outer),
       c.inner_to_outer_passes},
      {"tip payload", fmt::format("≥ {:g} g held in the C-c shape", units::kg_to_g(q.payload_mass)),
       payload_actual(model, c), c.payload_passes},
  };
}

}  // namespace

std::string requirements_text(const model::RobotModel& model, const calibration::Requirements& requirements,
                              const calibration::RequirementsCheck& check) {
  std::ostringstream out;
  const double diameter = check.diameter, length = check.length;
  const bool all_pass = check.passed();
  std::vector<std::string> order;
  const auto stages = summarise_stages(model, order);
  const auto reqs = rows(model, requirements, check);
  TextTable t({"requirement (paper Sec. II)", "required", "actual", "verdict"});
  for (const auto& r : reqs) t.add_row({r.name, r.required, r.actual, verdict_text(r.passes)});
  out << "Design check of " << model.description().name << "\n" << t.render() << "\n";
  std::vector<std::string> headers{"Table I"};
  for (const auto& n : order) headers.push_back(n);
  TextTable t1(headers);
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
  out << slack_text(requirements, check);
  return out.str();
}

nlohmann::json requirements_to_json(const model::RobotModel& model, const calibration::Requirements& requirements,
                                    const calibration::RequirementsCheck& check) {
  std::vector<std::string> order;
  const auto stages = summarise_stages(model, order);
  const bool all_pass = check.passed();
  nlohmann::json j;
  j["schema"] = "slender.check/1";
  j["robot"] = model.description().name;
  j["passed"] = all_pass;
  for (const auto& r : rows(model, requirements, check))
    j["requirements"].push_back({{"name", r.name}, {"required", r.required}, {"actual", r.actual},
                                 {"verdict", verdict_text(r.passes)}});
  for (const auto& name : order) {
    const auto& st = stages.at(name);
    j["stages"].push_back({{"stage", name}, {"sections", st.sections}, {"dof", st.dof}, {"mass_kg", st.mass},
                           {"length_m", st.length}, {"disks", st.disks}, {"cables", st.cables},
                           {"joint_kind", st.joint_kind}, {"bend_min_rad", st.bend_min}, {"bend_max_rad", st.bend_max},
                           {"backbone", st.backbone}, {"cable", st.cable_diameter}});
  }
  j["dof"] = model.dof();
  j["cables"] = model.cable_count();
  if (check.shape_error.empty()) {
    const auto& m = check.slack;
    j["slack_margin"] = {{"solved", m.solved}, {"payload_kg", requirements.payload_mass}};
    if (m.solved) {
      j["slack_margin"]["least_tension_n"] = m.least_tension;
      j["slack_margin"]["least_cable"] = m.least_cable;
      j["slack_margin"]["slack_cables"] = m.slack_cables;
      j["slack_margin"]["taut_solved"] = m.taut_solved;
      j["slack_margin"]["floored_cables"] = m.floored_cables;
      j["slack_margin"]["taut_slack_cables"] = m.taut_slack_cables;
    } else {
      j["slack_margin"]["message"] = m.message;
    }
  }
  return j;
}

}  // namespace slender::io
