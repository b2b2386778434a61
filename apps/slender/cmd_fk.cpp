// slender fk: every disk frame and the tool pose of a configuration.
#include <fmt/format.h>

#include "cli.hpp"
#include "slender/core/units.hpp"
#include "slender/io/json_output.hpp"
#include "slender/io/text_table.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"

namespace slender::cli {

namespace {

struct FkOptions {
  RobotOptions robot;
  ConfigurationOptions configuration;
  bool tool_only = false;
};

std::string mm3(const Vector3& p) {
  return fmt::format("[{}, {}, {}]", io::fixed(p.x() * 1e3, 3), io::fixed(p.y() * 1e3, 3), io::fixed(p.z() * 1e3, 3));
}

int fk(const FkOptions& o, std::ostream& out) {
  const auto model = load_model(o.robot);
  const VectorX q = resolve_configuration(model, o.configuration);
  const auto kin = kinematics::forward(model, q);
  if (o.robot.json) {
    nlohmann::json j;
    j["robot"] = model.description().name;
    j["joint_angles_rad"] = io::vector_to_json(q);
    j["configuration"] = io::configuration_to_json(model, q);
    j["X_WT"] = io::transform_to_json(kin.X_WT);
    if (!o.tool_only) {
      nlohmann::json frames = nlohmann::json::array();
      for (size_t i = 0; i < kin.X_WD.size(); ++i) {
        nlohmann::json f = io::transform_to_json(kin.X_WD[i]);
        f["disk"] = i;
        frames.push_back(f);
      }
      j["X_WD"] = frames;
    }
    write_json(out, j);
    return kExitDone;
  }
  const Vector3 rpy = io::rotation_to_xyz(kin.X_WT.linear()) * units::kDegPerRad;
  const Vector3 z_axis = kin.X_WT.linear().col(2);
  out << fmt::format("Tool in W: position {} mm, rotation R_X·R_Y·R_Z [{}, {}, {}]°, z axis [{:.4f}, {:.4f}, {:.4f}]\n",
                     mm3(kin.X_WT.translation()), io::fixed(rpy.x(), 3), io::fixed(rpy.y(), 3), io::fixed(rpy.z(), 3),
                     z_axis.x() + 0.0, z_axis.y() + 0.0, z_axis.z() + 0.0);
  if (o.tool_only) return kExitDone;
  io::TextTable t({"disk", "section", "joint", "x [mm]", "y [mm]", "z [mm]", "z axis x", "z axis y", "z axis z"});
  for (size_t i = 0; i < kin.X_WD.size(); ++i) {
    const Vector3 p = kin.X_WD[i].translation() * 1e3;
    const Vector3 z = kin.X_WD[i].linear().col(2);
    const bool base = i == 0;
    const auto& j = model.joints()[base ? 0 : i - 1];
    t.add_row({std::to_string(i), base ? "base" : std::to_string(j.section + 1),
               base ? "-" : std::to_string(j.index_in_section + 1), io::fixed(p.x(), 3), io::fixed(p.y(), 3),
               io::fixed(p.z(), 3), io::fixed(z.x(), 4), io::fixed(z.y(), 4), io::fixed(z.z(), 4)});
  }
  out << "Disk frames in W (disk 0 is the base disk {O_1,1})\n" << t.render();
  return kExitDone;
}

}  // namespace

void register_fk_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<FkOptions>();
  auto* cmd = app.add_subcommand("fk", "Forward kinematics: every disk frame and the tool pose in the world frame W "
                                       "(even split of each section's bend over its joints unless --joints-deg)");
  add_robot_options(*cmd, options->robot);
  add_configuration_options(*cmd, options->configuration);
  cmd->add_flag("--tool-only", options->tool_only, "Print only the tool pose");
  cmd->callback([&action, options] { action = [options](std::ostream& out, std::ostream&) { return fk(*options, out); }; });
}

}  // namespace slender::cli
