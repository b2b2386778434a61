#include "slender/io/statics_output.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "slender/core/units.hpp"
#include "slender/io/json_output.hpp"
#include "slender/io/text_table.hpp"
#include "slender/kinematics/configuration.hpp"

namespace slender::io {

namespace {
struct SectionSummary {
  double joint_min = 0, joint_max = 0;
  int at_interlock = 0;
};
SectionSummary summarise(const model::RobotModel& model, const statics::StaticsResult& r, int s) {
  const auto& sec = model.sections()[s];
  SectionSummary out{1e9, -1e9, 0};
  for (int c = sec.first_coordinate; c < sec.first_coordinate + sec.coordinate_count; ++c) {
    out.joint_min = std::min(out.joint_min, r.joint_angles[c]);
    out.joint_max = std::max(out.joint_max, r.joint_angles[c]);
    if (r.at_limit[c]) ++out.at_interlock;
  }
  return out;
}
}  // namespace

nlohmann::json statics_to_json(const model::RobotModel& model, const statics::StaticsResult& r,
                               const std::vector<statics::FrictionDirection>& directions) {
  nlohmann::json j;
  j["status"] = statics::to_string(r.status);
  j["converged"] = r.is_converged();
  j["message"] = r.message;
  j["iterations"] = r.iterations;
  j["residual_nm"] = r.residual;
  j["stability"] = {{"checked", r.stability_checked}, {"stable", r.stable}, {"control", r.control_mode},
                    {"min_stiffness_eigenvalue_nm_per_rad", r.min_stiffness_eigenvalue}};
  for (int k = 0; k < model.cable_count(); ++k) {
    const auto& c = model.cables()[k];
    j["cables"].push_back({{"name", c.name}, {"section", c.section + 1}, {"tension_n", r.tensions[k]},
                           {"displacement_m", r.displacements[k]}, {"length_change_m", r.length_changes[k]},
                           {"stretch_m", r.stretches[k]}, {"rated_load_n", c.rated_load},
                           {"friction", statics::to_string(directions[k])}});
  }
  const auto config = kinematics::sections_from_joints(model, r.joint_angles);
  for (int s = 0; s < model.section_count(); ++s) {
    const auto sum = summarise(model, r, s);
    nlohmann::json e = {{"section", s + 1}, {"theta_rad", config[s].theta}, {"joint_min_rad", sum.joint_min},
                        {"joint_max_rad", sum.joint_max}, {"joints_at_interlock", sum.at_interlock}};
    if (model.sections()[s].dof == 2) e["phi_rad"] = config[s].phi;
    j["sections"].push_back(e);
  }
  j["joint_angles_rad"] = vector_to_json(r.joint_angles);
  j["contact_moments_nm"] = vector_to_json(r.contact_moments);
  j["X_WT"] = transform_to_json(r.X_WT);
  j["slack_cables"] = r.slack_cables;
  return j;
}

std::string statics_to_text(const model::RobotModel& model, const statics::StaticsResult& r,
                            const std::vector<statics::FrictionDirection>& directions) {
  std::string out = r.brief_report() + "\n\n";
  TextTable cables({"cable", "section", "friction", "tension [N]", "rated [N]", "displacement [mm]", "ΔL [mm]", "stretch [mm]"});
  for (int k = 0; k < model.cable_count(); ++k) {
    const auto& c = model.cables()[k];
    cables.add_row({c.name, std::to_string(c.section + 1), statics::to_string(directions[k]), fixed(r.tensions[k], 3),
                    fixed(c.rated_load, 0), fixed(units::m_to_mm(r.displacements[k]), 4),
                    fixed(units::m_to_mm(r.length_changes[k]), 4), fixed(units::m_to_mm(r.stretches[k]), 4)});
  }
  out += cables.render() + "\n";
  const auto config = kinematics::sections_from_joints(model, r.joint_angles);
  TextTable sections({"section", "θ [°]", "φ [°]", "joint min [°]", "joint max [°]", "on interlock"});
  for (int s = 0; s < model.section_count(); ++s) {
    const auto sum = summarise(model, r, s);
    sections.add_row({std::to_string(s + 1), fixed(units::rad_to_deg(config[s].theta), 4),
                      model.sections()[s].dof == 2 ? fixed(units::rad_to_deg(config[s].phi), 2) : "-",
                      fixed(units::rad_to_deg(sum.joint_min), 4), fixed(units::rad_to_deg(sum.joint_max), 4),
                      fmt::format("{}/{}", sum.at_interlock, model.sections()[s].coordinate_count)});
  }
  out += sections.render() + "\n";
  const Vector3 p = r.X_WT.translation() * 1e3;
  const Vector3 z = r.X_WT.linear().col(2);
  out += fmt::format("Tool in W: position [{}, {}, {}] mm, z axis [{:.4f}, {:.4f}, {:.4f}]\n", fixed(p.x(), 3),
                     fixed(p.y(), 3), fixed(p.z(), 3), z.x() + 0.0, z.y() + 0.0, z.z() + 0.0);
  return out;
}

}  // namespace slender::io
