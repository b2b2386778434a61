// slender stiffness: tool deflection per payload with the motors holding displacements or tensions.
#include <algorithm>

#include <fmt/format.h>

#include "cli.hpp"
#include "slender/core/units.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/json_output.hpp"
#include "slender/io/text_table.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/model/mounting.hpp"
#include "slender/statics/stiffness.hpp"

namespace slender::cli {

namespace {

struct StiffnessOptions {
  RobotOptions robot;
  std::string shape = "straight";
  double cc_radius_mm = units::m_to_mm(paper::kCcRadius);
  std::string payloads_g = stiffness_test_payloads_text();
  std::string hold = "displacement";
  std::string friction = "pull";
  bool file_base = false;
};

int stiffness(const StiffnessOptions& o, std::ostream& out, std::ostream& err) {
  const auto file_model = load_model(o.robot);
  const auto model = o.file_base ? file_model : model::remount(file_model, model::test_rig_base());
  const auto configuration = o.shape == "cc" ? kinematics::cc_configuration(model, units::mm_to_m(o.cc_radius_mm))
                                             : kinematics::straight_configuration(model);
  std::vector<double> payloads;
  for (double g : io::parse_number_list(o.payloads_g, "--payloads-g")) {
    if (g < 0) throw InvalidArgument(fmt::format("--payloads-g: payload {} g is negative", g));
    payloads.push_back(units::g_to_kg(g));
  }
  LoadOptions lo;
  lo.friction = o.friction;
  const auto directions = resolve_friction(model, lo);
  const auto hold = o.hold == "tension" ? statics::Hold::Tension : statics::Hold::Displacement;
  err << fmt::format("slender: {} shape, motors holding {}, {} payloads\n", o.shape, statics::to_string(hold), payloads.size());
  const auto sweep = statics::stiffness_sweep(model, configuration, payloads, hold, directions);
  // An unstable equilibrium is a result, not a deflection the arm would show: the smallest
  // disturbance takes it elsewhere (under a tension hold the C-c shape is one). Marked, never
  // plain "converged".
  const auto status_text = [](const statics::StaticsResult& r) {
    const std::string s = statics::to_string(r.status);
    return r.is_converged() && !r.stable ? s + ", unstable" : s;
  };
  const bool all_stable = std::all_of(sweep.points.begin(), sweep.points.end(),
                                      [](const auto& p) { return !p.result.is_converged() || p.result.stable; });
  if (o.robot.json) {
    nlohmann::json j;
    j["robot"] = model.description().name;
    j["shape"] = o.shape;
    j["hold"] = statics::to_string(hold);
    j["base"] = o.file_base ? "robot file" : "test rig (model-notes §5)";
    j["ok"] = sweep.ok;
    j["message"] = sweep.message;
    j["all_stable"] = all_stable;
    j["unloaded_tool_W"] = io::transform_to_json(sweep.unloaded.X_WT);
    for (const auto& p : sweep.points)
      j["points"].push_back({{"payload_kg", p.payload_mass}, {"deflection_m", p.deflection},
                             {"displacement_W_m", {p.displacement_W.x(), p.displacement_W.y(), p.displacement_W.z()}},
                             {"max_tension_n", p.max_tension}, {"status", statics::to_string(p.result.status)},
                             {"stable", p.result.stable}, {"start", p.start}});
    write_json(out, j);
  } else {
    out << fmt::format("Tool deflection, {} shape, motors holding {} ({}), friction {}\n", o.shape,
                       statics::to_string(hold), o.file_base ? "robot file's base" : "test-rig base", o.friction);
    io::TextTable t({"payload [g]", "deflection [mm]", "ΔY [mm]", "ΔZ [mm]", "max tension [N]", "start", "status"});
    for (const auto& p : sweep.points)
      t.add_row({io::fixed(units::kg_to_g(p.payload_mass), 1), io::fixed(units::m_to_mm(p.deflection), 3),
                 io::fixed(units::m_to_mm(p.displacement_W.y()), 3), io::fixed(units::m_to_mm(p.displacement_W.z()), 3),
                 io::fixed(p.max_tension, 2), p.start, status_text(p.result)});
    out << t.render();
    if (!all_stable)
      out << "Unstable: the stiffness at those equilibria is not positive definite, so the arm does not stay "
             "there — the deflections are of an equilibrium the hold cannot keep (docs/statics.md; "
             "--hold displacement holds the shape).\n";
  }
  if (!sweep.ok) {
    err << "slender: " << sweep.message << "\n";
    return kExitAnswerNo;
  }
  return kExitDone;
}

}  // namespace

void register_stiffness_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<StiffnessOptions>();
  auto* cmd = app.add_subcommand("stiffness",
                                 "Tool deflection per payload (paper test iv in model form): the shape is set unloaded "
                                 "by the inverse statics, then held by the motors' displacements or tensions");
  add_robot_options(*cmd, o->robot);
  cmd->add_option("--shape", o->shape, "straight or cc")->check(CLI::IsMember({"straight", "cc"}));
  cmd->add_option("--cc-radius-mm", o->cc_radius_mm, "Radius of the C in the cc shape [mm]")->check(positive());
  cmd->add_option("--payloads-g", o->payloads_g, "Payloads at the tool [g], comma-separated");
  cmd->add_option("--hold", o->hold, "What the motors hold: displacement or tension")
      ->check(CLI::IsMember({"displacement", "tension"}));
  cmd->add_option("--friction", o->friction, "Friction direction while the shape was set (see statics)");
  cmd->add_flag("--file-base", o->file_base,
                "Keep the robot file's base pose instead of the test rig's (base horizontal, bending plane vertical)");
  cmd->callback([&action, o] { action = [o](std::ostream& out, std::ostream& err) { return stiffness(*o, out, err); }; });
}

}  // namespace slender::cli
