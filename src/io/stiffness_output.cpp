#include "slender/io/stiffness_output.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "slender/core/units.hpp"
#include "slender/io/experiment_report.hpp"
#include "slender/io/json_output.hpp"
#include "slender/io/text_table.hpp"

namespace slender::io {

bool is_all_stable(const statics::StiffnessSweep& sweep) {
  return std::all_of(sweep.points.begin(), sweep.points.end(),
                     [](const auto& p) { return !p.result.is_converged() || p.result.stable; });
}

namespace {
double floor_share(const StiffnessSweepSetting& s) { return s.hold == statics::Hold::Displacement ? s.tension_floor : 0.0; }
std::string floor_text(const StiffnessSweepSetting& s) {
  if (s.hold != statics::Hold::Displacement) return "";
  return s.tension_floor > 0.0 ? fmt::format(" (each cable kept at or above {:g} × its pretension)", s.tension_floor)
                               : " (cables may go slack)";
}
}  // namespace

std::string stiffness_sweep_text(const StiffnessSweepSetting& s, const statics::StiffnessSweep& sweep) {
  // An unstable equilibrium is a result, not a deflection the arm would show: the smallest
  // disturbance takes it elsewhere (under a tension hold the C-c shape is one). Marked, never
  // plain "converged".
  const auto status_text = [](const statics::StaticsResult& r) {
    const std::string status = statics::to_string(r.status);
    return r.is_converged() && !r.stable ? status + ", unstable" : status;
  };
  std::string out;
  out += fmt::format("Tool deflection, {} shape, motors holding {}{}, friction {}; {}\n", s.shape,
                     statics::to_string(s.hold), floor_text(s), s.friction, base_text(s.rig));
  TextTable t({"payload [g]", "deflection [mm]", "ΔX [mm]", "ΔY [mm]", "ΔZ [mm]", "max tension [N]", "start", "status",
               "slack", "held at floor"});
  for (const auto& p : sweep.points)
    t.add_row({fixed(units::kg_to_g(p.payload_mass), 1), fixed(units::m_to_mm(p.deflection), 3),
               fixed(units::m_to_mm(p.displacement_W.x()), 3), fixed(units::m_to_mm(p.displacement_W.y()), 3),
               fixed(units::m_to_mm(p.displacement_W.z()), 3),
               fixed(p.max_tension, 2), p.start, status_text(p.result), std::to_string(p.result.slack_cables.size()),
               std::to_string(p.floored.size())});
  out += t.render();
  if (!is_all_stable(sweep))
    out += "Unstable: the stiffness at those equilibria is not positive definite, so the arm does not stay "
           "there — the deflections are of an equilibrium the hold cannot keep (docs/statics.md; "
           "--hold displacement holds the shape).\n";
  return out;
}

nlohmann::json stiffness_sweep_to_json(const model::RobotModel& model, const StiffnessSweepSetting& s,
                                       const statics::StiffnessSweep& sweep) {
  const bool all_stable = is_all_stable(sweep);
  nlohmann::json j;
  j["schema"] = "slender.stiffness/1";
  j["robot"] = model.description().name;
  j["shape"] = s.shape;
  j["hold"] = statics::to_string(s.hold);
  j["tension_floor"] = floor_share(s);
  j["base"] = base_json(s.rig);
  j["rig"] = model::to_string(s.rig);
  j["ok"] = sweep.is_complete();
  j["message"] = sweep.message;
  j["all_stable"] = all_stable;
  j["unloaded_tool_W"] = transform_to_json(sweep.unloaded.X_WT);
  for (const auto& p : sweep.points)
    j["points"].push_back({{"payload_kg", p.payload_mass}, {"deflection_m", p.deflection},
                           {"displacement_W_m", {p.displacement_W.x(), p.displacement_W.y(), p.displacement_W.z()}},
                           {"max_tension_n", p.max_tension}, {"status", statics::to_string(p.result.status)},
                           {"stable", p.result.stable}, {"start", p.start}, {"slack_cables", p.result.slack_cables},
                           {"floored_cables", p.floored}});
  return j;
}

}  // namespace slender::io
