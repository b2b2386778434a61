#include "slender/io/urdf.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "slender/core/units.hpp"
#include "slender/io/json_output.hpp"
#include "slender/io/text_table.hpp"

namespace slender::io {

namespace {

// Full precision: a consumer's forward kinematics must agree with the hinge chain to 1e-12 m.
std::string num(double v) { return fmt::format("{:.17g}", v + 0.0); }

std::string origin(const Vector3& xyz, const Vector3& rpy) {
  return fmt::format(R"(<origin xyz="{} {} {}" rpy="{} {} {}"/>)", num(xyz.x()), num(xyz.y()), num(xyz.z()),
                     num(rpy.x()), num(rpy.y()), num(rpy.z()));
}

std::string origin(const Isometry3& X) { return origin(X.translation(), urdf_rpy(X.linear())); }

std::string sanitized(const std::string& name) {
  std::string out = name.empty() ? "slender_robot" : name;
  std::replace_if(out.begin(), out.end(), [](char c) { return !(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'); }, '_');
  return out;
}

// A disk of the section: a flat annulus, mass lumped at the disk frame's origin.
void disk_link(std::ostringstream& out, const std::string& name, double mass, const model::DiskDescription& disk) {
  out << fmt::format("  <link name=\"{}\">\n", name);
  const double ro = disk.outer_diameter / 2, ri = disk.inner_diameter / 2, t = disk.thickness;
  if (mass > 0) {
    const double ixx = mass / 12 * (3 * (ro * ro + ri * ri) + t * t);
    const double izz = mass / 2 * (ro * ro + ri * ri);
    out << fmt::format("    <inertial>\n      {}\n      <mass value=\"{}\"/>\n"
                       "      <inertia ixx=\"{}\" ixy=\"0\" ixz=\"0\" iyy=\"{}\" iyz=\"0\" izz=\"{}\"/>\n    </inertial>\n",
                       origin(Vector3::Zero(), Vector3::Zero()), num(mass), num(ixx), num(ixx), num(izz));
  }
  if (ro > 0 && t > 0)
    out << fmt::format("    <visual>\n      {}\n      <geometry><cylinder radius=\"{}\" length=\"{}\"/></geometry>\n    </visual>\n",
                       origin(Vector3::Zero(), Vector3::Zero()), num(ro), num(t));
  out << "  </link>\n";
}

void plain_link(std::ostringstream& out, const std::string& name) { out << fmt::format("  <link name=\"{}\"/>\n", name); }

void fixed_joint(std::ostringstream& out, const std::string& name, const std::string& parent, const std::string& child,
                 const std::string& origin_xml) {
  out << fmt::format("  <joint name=\"{}\" type=\"fixed\">\n    <parent link=\"{}\"/>\n    <child link=\"{}\"/>\n    {}\n  </joint>\n",
                     name, parent, child, origin_xml);
}

// The largest moment the section's cables can hold about this 1-DoF joint at their rated loads
// (the stronger side's Σ rated load · |lever|): the joint's effort limit. 0 for a continuous piece,
// whose cables' levers the model does not tabulate.
double effort_limit(const model::RobotModel& model, int joint_index) {
  double positive = 0, negative = 0;
  for (const auto& cable : model.cables()) {
    if (joint_index >= static_cast<int>(cable.pieces.size())) continue;
    const double lever = cable.pieces[joint_index].lever;
    (lever > 0 ? positive : negative) += cable.rated_load * std::abs(lever);
  }
  return std::max(positive, negative);
}

void hinge_joint(std::ostringstream& out, const std::string& name, const std::string& parent, const std::string& child,
                 const Vector3& xyz, const Vector3& axis, double lower, double upper, double effort) {
  const bool limited = std::isfinite(lower) && std::isfinite(upper);
  out << fmt::format("  <joint name=\"{}\" type=\"{}\">\n    <parent link=\"{}\"/>\n    <child link=\"{}\"/>\n    {}\n"
                     "    <axis xyz=\"{} {} {}\"/>\n",
                     name, limited ? "revolute" : "continuous", parent, child, origin(xyz, Vector3::Zero()), num(axis.x()),
                     num(axis.y()), num(axis.z()));
  // Velocity 0: the joint's speed is the motor units' business, not the chain's (docs/interop.md).
  if (limited)
    out << fmt::format("    <limit lower=\"{}\" upper=\"{}\" effort=\"{}\" velocity=\"0\"/>\n", num(lower), num(upper),
                       num(effort));
  out << "  </joint>\n";
}

}  // namespace

Vector3 urdf_rpy(const Matrix3& R) {
  // R = R_z(y)·R_y(p)·R_x(r): R(2,0) = −sin p. At the poles only r − y (p = +90°) or r + y
  // (p = −90°) is defined; put it all in roll.
  const double sp = std::clamp(-R(2, 0), -1.0, 1.0);
  const double pitch = std::asin(sp);
  if (std::abs(sp) > 1 - 1e-12) {
    const double roll = std::atan2(sp * R(0, 1), R(1, 1));
    return {roll, sp > 0 ? std::numbers::pi / 2 : -std::numbers::pi / 2, 0.0};
  }
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

std::string robot_to_urdf(const model::RobotModel& model) {
  const auto& d = model.description();
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n";
  out << fmt::format("<!-- {}: exported by slender as its hinge chain (docs/interop.md). SI units. -->\n", d.name);
  out << fmt::format("<robot name=\"{}\">\n", sanitized(d.name));
  plain_link(out, "world");
  disk_link(out, "base_disk", d.sections.empty() ? 0.0 : d.sections[0].disk.mass,
            d.sections.empty() ? model::DiskDescription{} : d.sections[0].disk);
  fixed_joint(out, "base_mount", "world", "base_disk", origin(model.X_WB()));
  std::string proximal = "base_disk";
  for (int i = 0; i < model.joint_count(); ++i) {
    const auto& joint = model.joints()[i];
    const std::string stem = fmt::format("s{:02}_j{:02}", joint.section + 1, joint.index_in_section + 1);
    const std::string disk = fmt::format("s{:02}_disk{:02}", joint.section + 1, joint.index_in_section + 1);
    const Vector3 half(0, 0, joint.segment_length / 2);
    const std::string hinge = stem + "_hinge";
    switch (joint.axis) {
      case model::JointAxis::X:
        hinge_joint(out, stem, proximal, hinge, half, -Vector3::UnitX(), joint.lower, joint.upper, effort_limit(model, i));
        break;
      case model::JointAxis::Y:
        hinge_joint(out, stem, proximal, hinge, half, Vector3::UnitY(), joint.lower, joint.upper, effort_limit(model, i));
        break;
      case model::JointAxis::XY:
        hinge_joint(out, stem + "_bx", proximal, stem + "_bx", half, Vector3::UnitY(), joint.lower, joint.upper, 0.0);
        plain_link(out, stem + "_bx");
        if (!joint.twists) {
          hinge_joint(out, stem + "_by", stem + "_bx", hinge, Vector3::Zero(), -Vector3::UnitX(), joint.lower, joint.upper, 0.0);
          break;
        }
        // A twisting piece: a third hinge at the same point, about the distal z (hinge_chain.hpp).
        hinge_joint(out, stem + "_by", stem + "_bx", stem + "_by", Vector3::Zero(), -Vector3::UnitX(), joint.lower,
                    joint.upper, 0.0);
        plain_link(out, stem + "_by");
        hinge_joint(out, stem + "_tz", stem + "_by", hinge, Vector3::Zero(), Vector3::UnitZ(),
                    joint.lower_of(model::Joint::kTwist), joint.upper_of(model::Joint::kTwist), 0.0);
        break;
    }
    plain_link(out, hinge);
    fixed_joint(out, stem + "_disk", hinge, disk, origin(half, Vector3::Zero()));
    disk_link(out, disk, joint.disk_mass, d.sections[joint.section].disk);
    proximal = disk;
  }
  fixed_joint(out, "tool_mount", proximal, "tool", origin(model.X_LT()));
  out << "  <link name=\"tool\">\n";
  if (model.tool_mass() > 0)
    out << fmt::format("    <inertial>\n      {}\n      <mass value=\"{}\"/>\n"
                       "      <inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/>\n    </inertial>\n",
                       origin(Vector3::Zero(), Vector3::Zero()), num(model.tool_mass()));
  out << "  </link>\n</robot>\n";
  return out.str();
}

nlohmann::json hinge_arc_report_json(const model::RobotModel& model, const kinematics::HingeArcDifference& d,
                                     unsigned seed, double unlimited_bound, const std::string& urdf_written) {
  nlohmann::json j;
  j["schema"] = "slender.export-urdf-report/1";
  j["robot"] = model.description().name;
  j["samples"] = d.samples;
  j["seed"] = seed;
  j["unlimited_bound_rad"] = unlimited_bound;
  j["worst_tool_distance_m"] = d.worst_tool_distance;
  j["mean_tool_distance_m"] = d.mean_tool_distance;
  j["worst_tool_angle_rad"] = d.worst_tool_angle;
  j["worst_joint_angles_rad"] = vector_to_json(d.worst_q);
  add_coordinate_names(j, model);
  j["urdf_written"] = urdf_written.empty() ? nlohmann::json(nullptr) : nlohmann::json(urdf_written);
  return j;
}

std::string hinge_arc_report_text(const model::RobotModel& model, const kinematics::HingeArcDifference& d,
                                  unsigned seed, double unlimited_deg) {
  TextTable t({"quantity", "value"});
  t.add_row({"shapes (uniform within the interlocks)", fmt::format("{} (seed {})", d.samples, seed)});
  t.add_row({"bound of coordinates without limits [deg]", fixed(unlimited_deg, 3)});
  t.add_row({"worst tool position difference [mm]", fixed(units::m_to_mm(d.worst_tool_distance), 4)});
  t.add_row({"mean tool position difference [mm]", fixed(units::m_to_mm(d.mean_tool_distance), 4)});
  t.add_row({"worst tool rotation difference [deg]", fixed(d.worst_tool_angle * units::kDegPerRad, 5)});
  return "The URDF's hinge chain against the model's arc chain (" + model.description().name + ")\n" + t.render();
}

}  // namespace slender::io
