// slender robot show: the resolved robot in SI.
#include <fmt/format.h>

#include "cli.hpp"
#include "slender/core/units.hpp"
#include "slender/io/json_output.hpp"
#include "slender/io/text_table.hpp"

namespace slender::cli {

namespace {

struct RobotShowOptions {
  RobotOptions robot;
};

std::string limit_deg(double v) { return std::isfinite(v) ? io::fixed(units::rad_to_deg(v), 3) : "none"; }

int robot_show(const RobotShowOptions& o, std::ostream& out) {
  const auto model = load_model(o.robot);
  if (o.robot.json) {
    write_json(out, io::robot_to_json(model));
    return kExitDone;
  }
  const auto& d = model.description();
  out << fmt::format("robot {}: {} sections, {} joints, {} coordinates, {} section DoF, {} cables, length {:.1f} mm\n\n",
                     d.name, model.section_count(), model.joint_count(), model.coordinate_count(), model.dof(),
                     model.cable_count(), units::m_to_mm(model.total_length()));
  io::TextTable joints({"joint", "section", "#", "axis", "Δℓ [mm]", "K [N·m/rad]", "lower [°]", "upper [°]",
                        "θs+ [°]", "θs− [°]", "disk [g]"});
  for (int i = 0; i < model.joint_count(); ++i) {
    const auto& j = model.joints()[i];
    const char* axis = j.axis == model::JointAxis::X ? "x" : j.axis == model::JointAxis::Y ? "y" : "xy";
    joints.add_row({std::to_string(i + 1), std::to_string(j.section + 1), std::to_string(j.index_in_section + 1), axis,
                    io::fixed(units::m_to_mm(j.segment_length), 3), fmt::format("{:.5f}", j.stiffness),
                    limit_deg(j.lower), limit_deg(j.upper), io::fixed(units::rad_to_deg(j.face_slope_positive), 3),
                    io::fixed(units::rad_to_deg(j.face_slope_negative), 3),
                    io::fixed(units::kg_to_g(j.disk_mass), 4)});
  }
  out << "Joints (from the base)\n" << joints.render() << "\n";
  io::TextTable cables({"cable", "section", "anchor joint", "gaps", "hole x [mm]", "hole y [mm]", "ø hole [mm]",
                        "EA [N]", "rated [N]", "pretension [N]", "outside [mm]"});
  for (const auto& c : model.cables()) {
    // The hole in the cable's own section; robot show --json lists it at every gap.
    const auto& h = c.pieces.back().hole_xy;
    cables.add_row({c.name, std::to_string(c.section + 1), std::to_string(c.anchor_joint + 1),
                    std::to_string(c.pieces.size()), io::fixed(units::m_to_mm(h.x()), 3),
                    io::fixed(units::m_to_mm(h.y()), 3), io::fixed(units::m_to_mm(c.hole_diameter), 3),
                    fmt::format("{:.0f}", c.axial_stiffness), io::fixed(c.rated_load, 1), io::fixed(c.pretension, 1),
                    io::fixed(units::m_to_mm(c.outside_length), 1)});
  }
  out << "Cables (hole in the disk frame of the cable's own section; --json gives every gap)\n"
      << cables.render() << "\n";
  const auto& f = d.friction.coefficients;
  out << fmt::format("Friction μ(ψ) = {:.6g} + {:.6g}·ψ + {:.6g}·ψ²  (ψ in rad)\n", f[0], f[1], f[2]);
  auto pose_line = [](const char* what, const Isometry3& X) {
    const Vector3 p = X.translation() * 1e3;
    const Vector3 r = io::rotation_to_xyz(X.linear()) * units::kDegPerRad;
    return fmt::format("{}: position [{}, {}, {}] mm, rotation R_X·R_Y·R_Z [{}, {}, {}]°\n", what, io::fixed(p.x(), 3),
                       io::fixed(p.y(), 3), io::fixed(p.z(), 3), io::fixed(r.x(), 3), io::fixed(r.y(), 3),
                       io::fixed(r.z(), 3));
  };
  out << pose_line("Base X_WB", model.X_WB()) << pose_line("Tool X_LT", model.X_LT());
  out << fmt::format("Tool mass {:.1f} g, gravity [{}, {}, {}] m/s²\n", units::kg_to_g(d.tool_mass),
                     d.gravity_W.x(), d.gravity_W.y(), d.gravity_W.z());
  return kExitDone;
}

}  // namespace

void register_robot_command(CLI::App& app, Action& action) {
  auto* robot = app.add_subcommand("robot", "Inspect a robot description");
  robot->require_subcommand(1);
  auto options = std::make_shared<RobotShowOptions>();
  auto* show = robot->add_subcommand(
      "show", "Print the resolved robot in SI: every joint (section, axis, Δℓ, stiffness E·I/Δℓ, limits, face slopes, "
              "disk mass), every cable (section, anchor, holes, EA, loads), friction, base and tool");
  add_robot_options(*show, options->robot);
  show->callback([&action, options] { action = [options](std::ostream& out, std::ostream&) { return robot_show(*options, out); }; });
}

}  // namespace slender::cli
