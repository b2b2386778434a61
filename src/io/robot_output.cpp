#include "slender/io/robot_output.hpp"

#include <cmath>

#include <fmt/format.h>

#include "slender/core/units.hpp"
#include "slender/io/json_output.hpp"
#include "slender/io/text_table.hpp"
#include "slender/statics/layout_stiffness.hpp"

namespace slender::io {

namespace {

std::string limit_deg(double v) { return std::isfinite(v) ? fixed(units::rad_to_deg(v), 3) : "none"; }

std::string pose_line(const char* what, const Isometry3& X) {
  const Vector3 p = X.translation() * 1e3;
  const Vector3 r = rotation_to_xyz(X.linear()) * units::kDegPerRad;
  return fmt::format("{}: position [{}, {}, {}] mm, rotation R_X·R_Y·R_Z [{}, {}, {}]°\n", what, fixed(p.x(), 3),
                     fixed(p.y(), 3), fixed(p.z(), 3), fixed(r.x(), 3), fixed(r.y(), 3), fixed(r.z(), 3));
}

std::string mm3(const Vector3& p) {
  return fmt::format("[{}, {}, {}]", fixed(p.x() * 1e3, 3), fixed(p.y() * 1e3, 3), fixed(p.z() * 1e3, 3));
}

// "+y" / "−x": where a bend about `axis` goes, + for a positive bend.
std::string towards(statics::BendingAxis axis, bool positive) {
  return std::string(positive ? "+" : "−") + (axis == statics::BendingAxis::X ? "y" : "x");
}

// Whether both directions hold alike (a symmetric pair of holes), to within rounding.
bool is_symmetric(const statics::AxisHold& h) {
  return std::abs(h.own_positive - h.own_negative) <= 1e-9 * std::max(h.own_positive, h.own_negative);
}

}  // namespace

std::string layout_stiffness_to_text(const model::RobotModel& model) {
  const statics::LayoutStiffness layout = statics::layout_stiffness(model);
  TextTable t({"section", "axis", "joints", "own cables", "least lever [mm]", "K+ own [N·m/rad]", "K− own [N·m/rad]",
               "K+ all [N·m/rad]", "K− all [N·m/rad]"});
  for (const statics::AxisHold& h : layout.axes) {
    int own = 0;
    for (const auto& c : h.levers) own += c.own ? 1 : 0;
    t.add_row({std::to_string(h.section + 1), statics::to_string(h.axis), std::to_string(h.joint_count),
               std::to_string(own), fixed(units::m_to_mm(h.min_own_lever), 3), fixed(h.own_positive, 4),
               fixed(h.own_negative, 4), fixed(h.crossing_positive, 4), fixed(h.crossing_negative, 4)});
  }
  std::string text =
      "Hole layout: the cables' bending stiffness of each section about its pivot line, Σ EA/ℓ·d² at the straight\n"
      "arm (model-notes §7). K+ holds a bend towards +y (axis x) or +x (axis y): the cables that lengthen then;\n"
      "own: the cables anchored in the section (all that hold it against its neighbour), all: every cable crossing it\n" +
      t.render();
  if (layout.weakest >= 0) {
    const statics::AxisHold& w = layout.axes[layout.weakest];
    const std::string way = is_symmetric(w) ? "either way" : "towards " + towards(w.axis, layout.weakest_positive);
    text += fmt::format("Weakest: section {} about {}, bending {}: {} N·m/rad from its own cables (least lever {} mm)\n",
                        w.section + 1, statics::to_string(w.axis), way, fixed(w.own_weakest(), 4),
                        fixed(units::m_to_mm(w.min_own_lever), 3));
  }
  return text;
}

nlohmann::json layout_stiffness_to_json(const model::RobotModel& model) {
  const statics::LayoutStiffness layout = statics::layout_stiffness(model);
  nlohmann::json j;
  j["definition"] =
      "per section and pivot axis, K = sum of EA/l*d^2 over the cables that lengthen when the section bends towards + "
      "(positive) or - (negative); own: cables anchored in the section, crossing: every cable crossing it";
  nlohmann::json axes = nlohmann::json::array();
  for (const statics::AxisHold& h : layout.axes) {
    nlohmann::json cables = nlohmann::json::array();
    for (const auto& c : h.levers)
      cables.push_back({{"name", model.cables()[c.cable].name}, {"own", c.own}, {"lever_m", c.lever},
                        {"axial_stiffness_n_per_m", c.axial_stiffness}});
    axes.push_back({{"section", h.section + 1}, {"axis", statics::to_string(h.axis)}, {"joint_count", h.joint_count},
                    {"own_positive_nm_per_rad", h.own_positive}, {"own_negative_nm_per_rad", h.own_negative},
                    {"crossing_positive_nm_per_rad", h.crossing_positive},
                    {"crossing_negative_nm_per_rad", h.crossing_negative}, {"min_own_lever_m", h.min_own_lever},
                    {"cables", cables}});
  }
  j["sections"] = axes;
  if (layout.weakest >= 0) {
    const statics::AxisHold& w = layout.axes[layout.weakest];
    j["weakest"] = {{"section", w.section + 1}, {"axis", statics::to_string(w.axis)},
                    {"direction", is_symmetric(w) ? "both" : layout.weakest_positive ? "positive" : "negative"},
                    {"stiffness_nm_per_rad", w.own_weakest()}, {"min_own_lever_m", w.min_own_lever}};
  } else {
    j["weakest"] = nullptr;
  }
  return j;
}

std::string robot_to_text(const model::RobotModel& model) {
  const auto& d = model.description();
  std::string text =
      fmt::format("robot {}: {} sections, {} joints, {} coordinates, {} section DoF, {} cables, length {:.1f} mm\n\n",
                  d.name, model.section_count(), model.joint_count(), model.coordinate_count(), model.dof(),
                  model.cable_count(), units::m_to_mm(model.total_length()));
  TextTable joints({"joint", "section", "#", "axis", "Δℓ [mm]", "K [N·m/rad]", "lower [°]", "upper [°]", "θs+ [°]",
                    "θs− [°]", "disk [g]"});
  for (int i = 0; i < model.joint_count(); ++i) {
    const auto& j = model.joints()[i];
    const char* axis = j.axis == model::JointAxis::X ? "x" : j.axis == model::JointAxis::Y ? "y" : j.twists ? "xy+twist" : "xy";
    joints.add_row({std::to_string(i + 1), std::to_string(j.section + 1), std::to_string(j.index_in_section + 1), axis,
                    fixed(units::m_to_mm(j.segment_length), 3), fmt::format("{:.5f}", j.stiffness), limit_deg(j.lower),
                    limit_deg(j.upper), fixed(units::rad_to_deg(j.face_slope_positive), 3),
                    fixed(units::rad_to_deg(j.face_slope_negative), 3), fixed(units::kg_to_g(j.disk_mass), 4)});
  }
  text += "Joints (from the base)\n" + joints.render() + "\n";
  if (model.has_twist()) {
    // K above is the bending stiffness; a twisting joint's third coordinate has its own.
    std::string list;
    for (int s = 0; s < model.section_count(); ++s) {
      const auto& j = model.joints()[model.sections()[s].first_joint];
      if (j.twists)
        list += fmt::format("{}section {} {:.5f} N·m/rad", list.empty() ? "" : ", ", s + 1, j.torsional_stiffness);
    }
    text += "Twist: each continuous joint's third coordinate ψ, torsional stiffness G·J/Δℓ: " + list + "\n\n";
  }
  TextTable cables({"cable", "section", "anchor joint", "gaps", "hole x [mm]", "hole y [mm]", "ø hole [mm]", "EA [N]",
                    "rated [N]", "pretension [N]", "outside [mm]"});
  for (const auto& c : model.cables()) {
    // The hole in the cable's own section; robot show --json lists it at every gap.
    const auto& h = c.pieces.back().hole_xy;
    cables.add_row({c.name, std::to_string(c.section + 1), std::to_string(c.anchor_joint + 1),
                    std::to_string(c.pieces.size()), fixed(units::m_to_mm(h.x()), 3), fixed(units::m_to_mm(h.y()), 3),
                    fixed(units::m_to_mm(c.hole_diameter), 3), fmt::format("{:.0f}", c.axial_stiffness),
                    fixed(c.rated_load, 1), fixed(c.pretension, 1), fixed(units::m_to_mm(c.outside_length), 1)});
  }
  text += "Cables (hole in the disk frame of the cable's own section; --json gives every gap)\n" + cables.render() + "\n";
  const auto& f = d.friction.coefficients;
  text += fmt::format("Friction μ(ψ) = {:.6g} + {:.6g}·ψ + {:.6g}·ψ²  (ψ in rad)\n", f[0], f[1], f[2]);
  text += pose_line("Base X_WB", model.X_WB()) + pose_line("Tool X_LT", model.X_LT());
  text += fmt::format("Tool mass {:.1f} g, gravity [{}, {}, {}] m/s²\n", units::kg_to_g(d.tool_mass), d.gravity_W.x(),
                      d.gravity_W.y(), d.gravity_W.z());
  return text + "\n" + layout_stiffness_to_text(model);
}

std::string fk_to_text(const model::RobotModel& model, const kinematics::KinematicsResult& kin, bool tool_only) {
  const Vector3 rpy = rotation_to_xyz(kin.X_WT.linear()) * units::kDegPerRad;
  const Vector3 z_axis = kin.X_WT.linear().col(2);
  std::string text =
      fmt::format("Tool in W: position {} mm, rotation R_X·R_Y·R_Z [{}, {}, {}]°, z axis [{:.4f}, {:.4f}, {:.4f}]\n",
                  mm3(kin.X_WT.translation()), fixed(rpy.x(), 3), fixed(rpy.y(), 3), fixed(rpy.z(), 3),
                  z_axis.x() + 0.0, z_axis.y() + 0.0, z_axis.z() + 0.0);
  if (tool_only) return text;
  TextTable t({"disk", "section", "joint", "x [mm]", "y [mm]", "z [mm]", "z axis x", "z axis y", "z axis z"});
  for (size_t i = 0; i < kin.X_WD.size(); ++i) {
    const Vector3 p = kin.X_WD[i].translation() * 1e3;
    const Vector3 z = kin.X_WD[i].linear().col(2);
    const bool base = i == 0;
    const auto& j = model.joints()[base ? 0 : i - 1];
    t.add_row({std::to_string(i), base ? "base" : std::to_string(j.section + 1),
               base ? "-" : std::to_string(j.index_in_section + 1), fixed(p.x(), 3), fixed(p.y(), 3), fixed(p.z(), 3),
               fixed(z.x(), 4), fixed(z.y(), 4), fixed(z.z(), 4)});
  }
  return text + "Disk frames in W (disk 0 is the base disk {O_1,1})\n" + t.render();
}

nlohmann::json fk_to_json(const model::RobotModel& model, const VectorX& q, const kinematics::KinematicsResult& kin,
                          bool tool_only) {
  nlohmann::json j;
  j["schema"] = "slender.fk/1";
  j["robot"] = model.description().name;
  j["joint_angles_rad"] = vector_to_json(q);
  add_coordinate_names(j, model);
  j["configuration"] = configuration_to_json(model, q);
  j["X_WT"] = transform_to_json(kin.X_WT);
  if (!tool_only) {
    nlohmann::json frames = nlohmann::json::array();
    for (size_t i = 0; i < kin.X_WD.size(); ++i) {
      nlohmann::json f = transform_to_json(kin.X_WD[i]);
      f["disk"] = i;
      frames.push_back(f);
    }
    j["X_WD"] = frames;
  }
  return j;
}

std::string cables_to_text(const model::RobotModel& model, const VectorX& dL) {
  TextTable t({"cable", "section", "ΔL [mm]", "displacement [mm]"});
  for (int k = 0; k < model.cable_count(); ++k) {
    const auto& c = model.cables()[k];
    t.add_row({c.name, std::to_string(c.section + 1), fixed(units::m_to_mm(dL[k]), 4), fixed(units::m_to_mm(-dL[k]), 4)});
  }
  return "Cable length changes (geometric, summed over every gap each cable crosses);\n"
         "displacement = −ΔL, positive when the motor pulls cable in (no elastic stretch)\n" +
         t.render();
}

nlohmann::json cables_to_json(const model::RobotModel& model, const VectorX& q, const VectorX& dL) {
  nlohmann::json j;
  j["schema"] = "slender.cables/1";
  j["robot"] = model.description().name;
  j["configuration"] = configuration_to_json(model, q);
  for (int k = 0; k < model.cable_count(); ++k) {
    const auto& c = model.cables()[k];
    j["cables"].push_back(
        {{"name", c.name}, {"section", c.section + 1}, {"length_change_m", dL[k]}, {"displacement_m", -dL[k]}});
  }
  return j;
}

}  // namespace slender::io
