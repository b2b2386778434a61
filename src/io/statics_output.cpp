#include "slender/io/statics_output.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "slender/core/units.hpp"
#include "slender/io/friction_state.hpp"
#include "slender/io/json_output.hpp"
#include "io/detail/svg_plot.hpp"
#include "slender/io/text_table.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/statics/rod_strain.hpp"

namespace slender::io {

using namespace detail;  // the plot writer, io/detail/svg_plot.hpp

namespace {
struct SectionSummary {
  double joint_min = 0, joint_max = 0;
  int at_interlock = 0;
};
SectionSummary summarise(const model::RobotModel& model, const statics::StaticsResult& r, int s) {
  const auto& sec = model.sections()[s];
  SectionSummary out{1e9, -1e9, 0};
  for (int c = sec.first_coordinate; c < sec.first_coordinate + sec.coordinate_count; ++c) {
    if (model.joints()[model.joint_of_coordinate(c)].is_twist(model.index_in_joint(c))) continue;  // bends only
    out.joint_min = std::min(out.joint_min, r.joint_angles[c]);
    out.joint_max = std::max(out.joint_max, r.joint_angles[c]);
    if (r.at_limit[c]) ++out.at_interlock;
  }
  return out;
}
}  // namespace

namespace {
std::string joint_name(const model::RobotModel& model, int joint) {
  const auto& j = model.joints()[joint];
  return fmt::format("joint {} of section {}", j.index_in_section + 1, j.section + 1);
}
}  // namespace

nlohmann::json rod_strain_to_json(const model::RobotModel& model, const statics::RodStrain& s) {
  nlohmann::json j = {{"peak", s.strain}, {"limit", s.limit}, {"over_limit", s.over_limit()}};
  if (s.joint >= 0) {
    j["joint"] = s.joint + 1;
    j["section"] = model.joints()[s.joint].section + 1;
  }
  if (s.over_limit_joint >= 0) j["first_joint_over_limit"] = s.over_limit_joint + 1;
  return j;
}

std::string rod_strain_line(const model::RobotModel& model, const statics::RodStrain& s) {
  if (s.joint < 0) return "Peak rod strain: no joints";
  std::string line = fmt::format("Peak rod strain: {:.2f} % at {} (recoverable: {:.1f} %)", 100.0 * s.strain,
                                 joint_name(model, s.joint), 100.0 * s.limit);
  if (s.over_limit())
    line += fmt::format("; OVER the rods' recoverable strain at {} (backbone.strain_limit_pct)",
                        joint_name(model, s.over_limit_joint));
  return line;
}

namespace {
std::string friction_word(const std::vector<statics::FrictionDirection>& directions, const std::vector<bool>* stick,
                          int k) {
  return stick && (*stick)[k] ? "stick" : statics::to_string(directions[k]);
}
}  // namespace

nlohmann::json statics_to_json(const model::RobotModel& model, const statics::StaticsResult& r,
                               const std::vector<statics::FrictionDirection>& directions, const std::vector<bool>* stick) {
  nlohmann::json j;
  j["schema"] = "slender.statics/1";
  j["robot"] = model.description().name;
  j["status"] = statics::to_string(r.status);
  j["converged"] = r.is_converged();
  j["message"] = r.message;
  j["iterations"] = r.iterations;
  j["residual_nm"] = r.residual;
  j["friction_fraction"] = r.friction_fraction;
  j["stability"] = {{"checked", r.stability_checked}, {"stable", r.stable}, {"control", r.control_mode},
                    {"min_stiffness_eigenvalue_nm_per_rad", r.min_stiffness_eigenvalue}};
  for (int k = 0; k < model.cable_count(); ++k) {
    const auto& c = model.cables()[k];
    j["cables"].push_back({{"name", c.name}, {"section", c.section + 1}, {"tension_n", r.tensions[k]},
                           {"displacement_m", r.displacements[k]}, {"length_change_m", r.length_changes[k]},
                           {"stretch_m", r.stretches[k]}, {"rated_load_n", c.rated_load},
                           {"friction", friction_word(directions, stick, k)}});
  }
  const auto config = kinematics::sections_from_joints(model, r.joint_angles);
  for (int s = 0; s < model.section_count(); ++s) {
    const auto sum = summarise(model, r, s);
    nlohmann::json e = {{"section", s + 1}, {"theta_rad", config[s].theta}, {"joint_min_rad", sum.joint_min},
                        {"joint_max_rad", sum.joint_max}, {"joints_at_interlock", sum.at_interlock}};
    if (model.sections()[s].dof == 2) e["phi_rad"] = config[s].phi;
    if (kinematics::section_twists(model, s)) e["twist_rad"] = kinematics::section_twist(model, r.joint_angles, s);
    j["sections"].push_back(e);
  }
  j["joint_angles_rad"] = vector_to_json(r.joint_angles);
  add_coordinate_names(j, model);
  j["rod_strain"] = rod_strain_to_json(model, statics::peak_rod_strain(model, r.joint_angles));
  j["contact_moments_nm"] = vector_to_json(r.contact_moments);
  if (!r.on_land.empty()) {  // a robot with a pivot land (docs/statics.md); without one, as before
    j["on_land"] = r.on_land;
    j["land_capacity_nm"] = vector_to_json(r.land_capacity);
  }
  j["X_WT"] = transform_to_json(r.X_WT);
  j["slack_cables"] = r.slack_cables;
  j["wall_forces"] = nlohmann::json::array();
  for (const auto& w : r.wall_forces) j["wall_forces"].push_back({{"disk", w.disk}, {"force_n", vector_to_json(w.force_W)}});
  if (!r.friction_state.empty()) j["friction_state"] = friction_state_to_json(model, r.joint_angles, r.friction_state);
  return j;
}

std::string statics_to_text(const model::RobotModel& model, const statics::StaticsResult& r,
                            const std::vector<statics::FrictionDirection>& directions, const std::vector<bool>* stick) {
  std::string out = r.brief_report() + "\n\n";
  TextTable cables({"cable", "section", "friction", "tension [N]", "rated [N]", "displacement [mm]", "ΔL [mm]", "stretch [mm]"});
  for (int k = 0; k < model.cable_count(); ++k) {
    const auto& c = model.cables()[k];
    cables.add_row({c.name, std::to_string(c.section + 1), friction_word(directions, stick, k), fixed(r.tensions[k], 3),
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
  if (model.has_twist()) {
    std::string twists;
    for (int s = 0; s < model.section_count(); ++s)
      if (kinematics::section_twists(model, s))
        twists += fmt::format("{}section {} {}°", twists.empty() ? "" : ", ", s + 1,
                              fixed(units::rad_to_deg(kinematics::section_twist(model, r.joint_angles, s)), 4));
    out += "Twist about the backbone: " + twists + "\n";
  }
  const Vector3 p = r.X_WT.translation() * 1e3;
  const Vector3 z = r.X_WT.linear().col(2);
  out += fmt::format("Tool in W: position [{}, {}, {}] mm, z axis [{:.4f}, {:.4f}, {:.4f}]\n", fixed(p.x(), 3),
                     fixed(p.y(), 3), fixed(p.z(), 3), z.x() + 0.0, z.y() + 0.0, z.z() + 0.0);
  out += rod_strain_line(model, statics::peak_rod_strain(model, r.joint_angles)) + "\n";
  if (!r.friction_state.empty()) {
    const auto f = friction_state_to_json(model, r.joint_angles, r.friction_state);
    out += fmt::format("Friction state: {} holes, {} slipped in this increment, {} at their limit μF_N; the most "
                       "a hole's |T_out − T_in| exceeds μF_N: {:.2e} N (--json has every hole)\n",
                       f["holes"].get<int>(), f["holes_slipped"].get<int>(), f["holes_at_limit"].get<int>(),
                       f["largest_friction_excess_n"].get<double>());
  }
  return out;
}

}  // namespace slender::io

namespace slender::io {

namespace {

nlohmann::json reversal_entry(const model::RobotModel& model, const statics::Reversal& r,
                              const std::vector<statics::FrictionDirection>& directions) {
  nlohmann::json e = {{"status", statics::to_string(r.status)}, {"converged", r.is_converged()}};
  if (r.cable >= 0) {
    e["cable"] = model.cables()[r.cable].name;
    e["section"] = model.cables()[r.cable].section + 1;
    e["friction_from"] = statics::to_string(directions[r.cable]);
    e["tension_before_n"] = r.tension_before;
  }
  if (!r.is_converged()) {
    e["message"] = r.message;
    return e;
  }
  if (r.cable >= 0) e["tension_after_n"] = r.tension_after;
  if (r.held.computed) {
    e["held"] = {{"status", statics::to_string(r.held.status)}, {"converged", r.held.is_converged()},
                 {"travel_m", r.held.travel}, {"holes", r.held.holes}};
    if (r.held.is_converged()) {
      e["held"]["tool_displacement_m"] = r.held.tool_displacement;
      e["held"]["holes_reversed"] = r.held.holes_reversed;
    }
  }
  e["tool_displacement_m"] = r.tool_displacement;
  e["tool_rotation_rad"] = r.tool_rotation;
  e["largest_disk_displacement_m"] = r.largest_disk_displacement;
  e["largest_disk"] = r.largest_disk;
  return e;
}

}  // namespace

nlohmann::json reversal_to_json(const model::RobotModel& model, const statics::ReversalReport& report,
                                const std::vector<statics::FrictionDirection>& directions) {
  nlohmann::json j;
  j["schema"] = "slender.statics-reversal/1";
  j["base"] = statics_to_json(model, report.base, directions);
  j["base"].erase("schema");  // a part of this document, not one of its own
  if (!report.base.is_converged()) return j;
  j["reversals"] = nlohmann::json::array();
  for (const auto& r : report.cables) j["reversals"].push_back(reversal_entry(model, r, directions));
  j["all_reversed"] = reversal_entry(model, report.all, directions);
  if (const int k = report.largest(); k >= 0) j["largest"] = model.cables()[report.cables[k].cable].name;
  return j;
}

std::string reversal_to_text(const model::RobotModel& model, const statics::ReversalReport& report,
                             const std::vector<statics::FrictionDirection>& directions) {
  if (!report.base.is_converged())
    return fmt::format("The inverse at the given friction directions: {}\n", report.base.brief_report());
  std::string out = fmt::format(
      "Each cable's friction reversed alone (pulling <-> releasing), the section sums held; the base solve: {}\n\n",
      report.base.brief_report());
  TextTable table({"cable", "from", "T before N", "T after N", "tool moves mm", "tool turns °", "largest disk mm",
                   "disk"});
  auto row = [&](const std::string& name, const std::string& from, const statics::Reversal& r) {
    const bool one = r.cable >= 0;
    if (!r.is_converged()) {
      table.add_row({name, from, one ? fixed(r.tension_before, 2) : "", "", statics::to_string(r.status), "", "", ""});
      return;
    }
    table.add_row({name, from, one ? fixed(r.tension_before, 2) : "", one ? fixed(r.tension_after, 2) : "",
                   fixed(units::m_to_mm(r.tool_displacement), 3), fixed(units::rad_to_deg(r.tool_rotation), 2),
                   fixed(units::m_to_mm(r.largest_disk_displacement), 3),
                   r.largest_disk_displacement < 5e-7 ? "-" : std::to_string(r.largest_disk)});
  };
  for (const auto& r : report.cables) row(model.cables()[r.cable].name, statics::to_string(directions[r.cable]), r);
  row("(all)", "", report.all);
  out += table.render();
  if (!report.cables.empty() && report.cables.front().held.computed) {
    TextTable held({"cable", "motor back mm", "tool moves mm", "holes slipped back"});
    for (const auto& r : report.cables) {
      const auto& h = r.held;
      held.add_row({model.cables()[r.cable].name, fixed(units::m_to_mm(h.travel), 4),
                    h.is_converged() ? fixed(units::m_to_mm(h.tool_displacement), 3) : statics::to_string(h.status),
                    h.is_converged() ? fmt::format("{}/{}", h.holes_reversed, h.holes) : ""});
    }
    out += fmt::format("\nThe held arm, friction that can stick: each cable's motor turned back by {} × its stick travel, "
                       "the other motors fixed\n",
                       statics::kHeldTurnFactor);
    out += held.render();
  }
  if (const int k = report.largest(); k >= 0)
    out += fmt::format("\nLargest single reversal: {} moves the tool {:.3f} mm; every cable reversed at once: {}\n",
                       model.cables()[report.cables[k].cable].name,
                       units::m_to_mm(report.cables[k].tool_displacement),
                       report.all.is_converged() ? fmt::format("{:.3f} mm", units::m_to_mm(report.all.tool_displacement))
                                                 : statics::to_string(report.all.status));
  return out;
}

std::string reversal_to_svg(const model::RobotModel& model, const statics::ReversalReport& report) {
  // One stem per cable, in cable order, at x = its index (the names are in the table and JSON).
  Plot plot;
  plot.title = "Tool displacement when one cable's friction reverses (section sums held)";
  plot.x = {"cable (robot file order, 1 = " + model.cables().front().name + ")", "", 0.0,
            static_cast<double>(model.cable_count() + 1)};
  plot.y = {"tool displacement", "mm", 0.0, std::numeric_limits<double>::quiet_NaN()};
  plot.legend = false;
  PlotSeries tops;
  tops.color = palette_colour(0);
  double most = 0.0;
  for (const auto& r : report.cables)
    if (r.is_converged()) most = std::max(most, r.tool_displacement);
  for (const auto& r : report.cables) {
    if (!r.is_converged()) continue;
    const double x = r.cable + 1.0, y = units::m_to_mm(r.tool_displacement);
    PlotSeries stem;
    stem.x = {x, x};
    stem.y = {0.0, y};
    stem.points = false;
    stem.line = true;
    stem.line_width = 4.0;
    stem.color = tops.color;
    plot.series.push_back(stem);
    tops.x.push_back(x);
    tops.y.push_back(y);
    // Names on the stems that matter; every value is in the table and the JSON.
    if (most > 0.0 && r.tool_displacement >= 0.25 * most) plot.notes.push_back({x, y, model.cables()[r.cable].name});
  }
  plot.series.push_back(tops);
  return render_svg(plot);
}

}  // namespace slender::io
