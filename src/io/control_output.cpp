#include "slender/io/control_output.hpp"

#include <fmt/format.h>

#include "slender/core/units.hpp"
#include "slender/io/csv_metadata.hpp"
#include "slender/io/json_output.hpp"
#include "io/detail/svg_plot.hpp"
#include "slender/io/text_table.hpp"
#include "slender/kinematics/configuration.hpp"

namespace slender::io {

using namespace detail;  // the plot writer, io/detail/svg_plot.hpp

namespace {

using units::m_to_mm;
using units::rad_to_deg;

nlohmann::json markers_json(const std::vector<control::Marker>& markers) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& m : markers) j.push_back({{"disk", m.disk}, {"ahead_m", m.ahead}});
  return j;
}

/// The plan's least loaded clearance, null when it solved no statics.
nlohmann::json loaded_clearance_json(const planning::PlanSummary& open_loop) {
  return open_loop.least_loaded_clearance ? nlohmann::json(open_loop.least_loaded_clearance->value.distance) : nlohmann::json();
}

std::string loaded_clearance_text(const planning::PlanSummary& open_loop) {
  return open_loop.least_loaded_clearance
             ? fmt::format("{:.3f} mm", m_to_mm(open_loop.least_loaded_clearance->value.distance))
             : "-";
}

std::string markers_text(const std::vector<control::Marker>& markers) {
  std::string out;
  for (const auto& m : markers)
    out += (out.empty() ? "" : ", ") +
           (m.ahead == 0.0 ? fmt::format("disk {}", m.disk) : fmt::format("disk {} + {:.0f} mm", m.disk, m_to_mm(m.ahead)));
  return out;
}

nlohmann::json tracking_json(const control::TrackingResult& t) {
  nlohmann::json errors = nlohmann::json::array();
  for (const double e : t.errors) errors.push_back(e);
  return {{"met", t.is_met()},
          {"plant_failed", t.is_plant_failed()},
          {"message", t.message},
          {"cycles", t.cycles},
          {"open_loop_error_m", t.first_error},
          {"error_m", t.error},
          {"error_marker", t.error_marker},
          {"errors_m", errors},
          {"saturated", t.saturated},
          {"tension_guarded", t.tension_guarded}};
}

/// Per section: the configuration asked for and the one the arm took (θ, φ for 2-DoF sections).
TextTable configuration_table(const model::RobotModel& model, const kinematics::SectionConfiguration& asked,
                              const kinematics::SectionConfiguration& took) {
  TextTable t({"section", "θ asked °", "θ arm °", "φ asked °", "φ arm °"});
  for (int s = 0; s < model.section_count(); ++s) {
    const bool two = model.sections()[s].dof == 2;
    t.add_row({std::to_string(s + 1), fixed(rad_to_deg(asked[s].theta), 2), fixed(rad_to_deg(took[s].theta), 2),
               two ? fixed(rad_to_deg(asked[s].phi), 1) : "-", two ? fixed(rad_to_deg(took[s].phi), 1) : "-"});
  }
  return t;
}

}  // namespace

nlohmann::json hold_to_json(const model::RobotModel& model, const control::HoldResult& hold) {
  nlohmann::json j;
  j["schema"] = "slender.control-hold/1";
  j["met"] = hold.is_met();
  j["markers"] = markers_json(hold.markers);
  nlohmann::json targets = nlohmann::json::array();
  for (const Vector3& p : hold.targets) targets.push_back({p.x(), p.y(), p.z()});
  j["targets_m"] = targets;
  j["tracking"] = tracking_json(hold.tracking);
  j["reversals"] = hold.reversals;
  j["open_loop"] = {{"status", statics::to_string(hold.open_loop.status)},
                    {"message", hold.open_loop.message},
                    {"tensions_n", vector_to_json(hold.open_loop.tensions)},
                    {"displacements_m", vector_to_json(hold.open_loop.displacements)}};
  if (hold.arm.joint_angles.size() == model.coordinate_count()) {
    j["arm"] = {{"status", statics::to_string(hold.arm.status)},
                {"configuration", configuration_to_json(model, hold.arm.joint_angles)},
                {"tensions_n", vector_to_json(hold.arm.tensions)},
                {"motor_displacements_m", vector_to_json(hold.motors)},
                {"tool", transform_to_json(hold.arm.X_WT)}};
  }
  return j;
}

std::string hold_to_text(const model::RobotModel& model, const control::HoldResult& hold) {
  const control::TrackingResult& t = hold.tracking;
  std::string out;
  out += fmt::format("Closed-loop hold: {} (markers: {})\n",
                     t.is_met() ? "met" : (t.is_plant_failed() ? "NO EQUILIBRIUM" : "NOT MET"), markers_text(hold.markers));
  if (!t.message.empty()) out += "  " + t.message + "\n";
  if (t.cycles == 0) return out;
  out += fmt::format("  open loop        {:8.3f} mm from the target, at worst\n", m_to_mm(t.first_error));
  out += fmt::format("  closed loop      {:8.3f} mm after {} cycles (marker {}){}{}\n", m_to_mm(t.error), t.cycles,
                     t.error_marker + 1, t.saturated ? "; a correction reached an interlock" : "",
                     t.tension_guarded ? "; the tension floor pulled a section in" : "");
  out += fmt::format("  friction reversals {:6d}\n", hold.reversals);
  int k_max = 0;
  hold.arm.tensions.maxCoeff(&k_max);
  out += fmt::format("  peak tension     {:8.2f} N, cable {} (rated {:.0f} N)\n\n", hold.arm.tensions[k_max],
                     model.cables()[k_max].name, model.cables()[k_max].rated_load);
  TextTable cycles({"cycle", "error mm"});
  for (size_t i = 0; i < t.errors.size(); ++i) cycles.add_row({std::to_string(i), fixed(m_to_mm(t.errors[i]), 3)});
  out += cycles.render() + "\n";
  out += configuration_table(model, hold.configuration, kinematics::sections_from_joints(model, hold.arm.joint_angles)).render();
  return out;
}

std::string hold_to_svg(const control::HoldResult& hold) {
  Plot p;
  p.title = "Closed-loop hold: largest marker error";
  p.x = {"control cycle (0: open loop)", "", 0.0, std::numeric_limits<double>::quiet_NaN()};
  p.y = {"error", "mm", 0.0, std::numeric_limits<double>::quiet_NaN()};
  p.legend = false;
  PlotSeries s;
  s.line = true;
  for (size_t i = 0; i < hold.tracking.errors.size(); ++i) {
    s.x.push_back(static_cast<double>(i));
    s.y.push_back(m_to_mm(hold.tracking.errors[i]));
  }
  p.series.push_back(s);
  return render_svg(p);
}

nlohmann::json closed_loop_to_json(const model::RobotModel& model, const planning::InsertionResult& plan,
                                   const planning::PlanSummary& open_loop, const control::ClosedLoopResult& result,
                                   const control::ClosedLoopSummary& s) {
  (void)model;
  nlohmann::json j;
  j["schema"] = "slender.control-insert/1";
  j["status"] = control::to_string(result.status);
  j["partial"] = !result.is_complete() || !plan.is_complete();
  j["message"] = result.message;
  j["markers"] = markers_json(result.markers);
  j["plan"] = {{"status", planning::to_string(plan.status)},
               {"steps", plan.steps.size()},
               {"loaded_worst_deviation_m", open_loop.worst_loaded_deviation.value},
               {"loaded_least_clearance_m", loaded_clearance_json(open_loop)},
               {"loaded_collision_steps", open_loop.loaded_collision_steps}};
  const double feed = result.steps.empty() ? 0.0 : result.steps.back().feed;
  const auto& least = s.least_clearance;
  j["closed_loop"] = {{"steps", s.steps},
                      {"feed_reached_m", feed},
                      {"worst_tracking_error_m", s.worst_tracking_error},
                      {"worst_tracking_step", s.worst_tracking_step},
                      {"worst_first_move_error_m", s.worst_first_move_error},
                      {"steps_not_met", s.steps_not_met},
                      {"saturated_steps", s.saturated_steps},
                      {"cycles", s.cycles},
                      {"reversals", s.reversals},
                      {"worst_deviation_m", s.worst_deviation.value},
                      {"worst_deviation_step", s.worst_deviation.step},
                      {"worst_deviation_disk", s.worst_deviation.disk},
                      {"least_clearance_m", least.has_value() ? nlohmann::json(least->value.distance) : nlohmann::json()},
                      {"least_clearance_step", least ? least->step : 0},
                      {"least_clearance_part", least ? least->value.robot_part() : planning::Clearance{}.robot_part()},
                      {"least_clearance_surface", least ? least->value.surface : std::string()},
                      {"peak_tension_n", s.peak_tension},
                      {"peak_tension_cable", s.peak_tension_cable},
                      {"peak_tension_step", s.peak_tension_step}};
  return j;
}

std::string closed_loop_text(const planning::InsertionResult& plan, const planning::PlanSummary& open_loop,
                             const control::ClosedLoopResult& result, const control::ClosedLoopSummary& s) {
  std::string out;
  const double feed = result.steps.empty() ? 0.0 : result.steps.back().feed;
  out += fmt::format("Closed-loop insertion: {} ({} steps, feed {:.1f} mm of {:.1f} mm){}\n",
                     control::to_string(result.status), s.steps, m_to_mm(feed), m_to_mm(plan.full_feed),
                     result.is_complete() ? "" : " — PARTIAL");
  if (!result.is_complete()) out += "  " + result.message + "\n";
  if (result.steps.empty()) return out;
  out += fmt::format("  tracking error   {:8.3f} mm at worst (step {}); after a step's first move {:.3f} mm; {} steps "
                     "not within tolerance, {} cycles, {} friction reversals\n",
                     m_to_mm(s.worst_tracking_error), s.worst_tracking_step, m_to_mm(s.worst_first_move_error),
                     s.steps_not_met, s.cycles, s.reversals);
  // The summary names plan steps; the run may have started past the plan's first.
  const auto at = [&](int index) -> const control::ClosedLoopStep& { return result.steps[index - result.steps.front().index]; };
  const auto& d = s.worst_deviation;
  out += fmt::format("  arm deviation    {:8.3f} mm at step {} (feed {:.1f} mm), disk {}  [the plan's loaded arm: {:.3f} mm]\n",
                     m_to_mm(d.value), d.step, m_to_mm(at(d.step).feed), d.disk,
                     m_to_mm(open_loop.worst_loaded_deviation.value));
  const auto& c = *s.least_clearance;  // a run with steps has measured them
  out += fmt::format("  least clearance  {:8.3f} mm at step {} (feed {:.1f} mm), {} to the {}  [the plan's loaded arm: "
                     "{}, {} steps below zero]\n",
                     m_to_mm(c.value.distance), c.step, m_to_mm(at(c.step).feed), c.value.robot_part(), c.value.surface,
                     loaded_clearance_text(open_loop), open_loop.loaded_collision_steps);
  out += fmt::format("  peak tension     {:8.2f} N, cable {} at step {}\n", s.peak_tension, s.peak_tension_cable,
                     s.peak_tension_step);
  return out;
}

std::string closed_loop_steps_csv(const model::RobotModel& model, const planning::InsertionResult& plan,
                                  const control::ClosedLoopResult& result) {
  std::string out = fmt::format("# slender closed-loop insertion, status: {}{}\n", control::to_string(result.status),
                                result.is_complete() ? "" : " (PARTIAL: " + result.message + ")");
  out += "step,feed_mm,first_move_error_mm,error_mm,met,cycles,reversals,deviation_mm,deviation_disk,clearance_mm,"
         "clearance_surface,open_loop_deviation_mm,open_loop_clearance_mm";
  for (const auto& c : model.cables()) out += "," + c.name + "_mm";
  for (const auto& c : model.cables()) out += "," + c.name + "_n";
  out += "\n";
  for (size_t i = 0; i < result.steps.size(); ++i) {
    const control::ClosedLoopStep& st = result.steps[i];
    const planning::InsertionStep& open = plan.steps[st.index];
    out += fmt::format("{},{:.3f},{:.4f},{:.4f},{},{},{},{:.4f},{},{:.4f},{},{:.4f},{:.4f}", st.index, m_to_mm(st.feed),
                       m_to_mm(st.tracking.first_error), m_to_mm(st.tracking.error), st.tracking.is_met() ? 1 : 0,
                       st.tracking.cycles, st.reversals, m_to_mm(st.deviation), st.deviation_disk,
                       m_to_mm(st.clearance.distance), st.clearance.surface, m_to_mm(open.loaded_deviation),
                       m_to_mm(open.loaded_clearance.distance));
    for (int k = 0; k < model.cable_count(); ++k) out += fmt::format(",{:.5f}", m_to_mm(st.displacements[k]));
    for (int k = 0; k < model.cable_count(); ++k) out += fmt::format(",{:.4f}", st.tensions[k]);
    out += "\n";
  }
  return out;
}

std::string closed_loop_svg(const planning::InsertionResult& plan, const control::ClosedLoopResult& result,
                            const std::string& what) {
  const bool deviation = what == "deviation";
  Plot p;
  p.title = deviation ? "Largest disk deviation from the path: open loop against closed loop"
                      : "Least clearance to the scene: open loop against closed loop";
  p.x = {"feed", "mm"};
  p.y = {deviation ? "max deviation" : "clearance", "mm"};
  PlotSeries open, closed;
  open.label = "open loop (loaded arm)";
  closed.label = "closed loop";
  for (auto* s : {&open, &closed}) s->points = false, s->line = true;
  open.dashed = true;
  for (size_t i = 0; i < result.steps.size() && i < plan.steps.size(); ++i) {
    const auto& st = result.steps[i];
    const auto& ps = plan.steps[st.index];
    open.x.push_back(m_to_mm(ps.feed));
    open.y.push_back(m_to_mm(deviation ? ps.loaded_deviation : ps.loaded_clearance.distance));
    closed.x.push_back(m_to_mm(st.feed));
    closed.y.push_back(m_to_mm(deviation ? st.deviation : st.clearance.distance));
  }
  p.series.push_back(open);
  p.series.push_back(closed);
  return render_svg(p);
}

std::string closed_loop_steps_table(const control::ClosedLoopResult& r, double every_mm) {
  TextTable t({"step", "feed mm", "first-move err mm", "err mm", "cycles", "reversals", "deviation mm",
                "clearance mm", "closest"});
  double next = 0.0;
  for (size_t i = 0; i < r.steps.size(); ++i) {
    const auto& st = r.steps[i];
    if (i + 1 != r.steps.size() && st.feed + 1e-9 < next) continue;
    next = st.feed + units::mm_to_m(every_mm);
    if (st.tracking.cycles == 0) {  // the arm found no equilibrium at this step's first move
      t.add_row({std::to_string(st.index), fixed(m_to_mm(st.feed), 1), "-", "-", "0", "-", "-", "-", "no equilibrium"});
      continue;
    }
    t.add_row({std::to_string(st.index), fixed(m_to_mm(st.feed), 1),
               fixed(m_to_mm(st.tracking.first_error), 3), fixed(m_to_mm(st.tracking.error), 3),
               std::to_string(st.tracking.cycles), std::to_string(st.reversals),
               fixed(m_to_mm(st.deviation), 3), fixed(m_to_mm(st.clearance.distance), 3),
               st.clearance.surface});
  }
  return t.render();
}

nlohmann::json closed_loop_steps_to_json(const model::RobotModel& model, const planning::InsertionResult& plan,
                                         const control::ClosedLoopResult& result) {
  nlohmann::json j;
  j["schema"] = "slender.closed-loop-steps/1";
  j["robot"] = model.description().name;
  add_coordinate_names(j, model);
  j["motion"] = "closed-loop insertion";
  j["status"] = control::to_string(result.status);
  j["partial"] = !result.is_complete() || !plan.is_complete();
  j["message"] = result.message;
  nlohmann::json steps = nlohmann::json::array();
  for (const control::ClosedLoopStep& st : result.steps) {
    const planning::InsertionStep& open = plan.steps[st.index];
    const planning::Clearance& c = st.clearance;
    nlohmann::json s;
    s["step"] = st.index;
    s["feed_m"] = st.feed;
    s["X_WB"] = transform_to_json(open.X_WB);
    s["joint_angles_rad"] = vector_to_json(st.joint_angles);
    s["planned_joint_angles_rad"] = vector_to_json(open.joint_angles);
    s["clearance"] = {{"clearance_m", c.distance}, {"surface", c.surface}, {"robot_part", c.robot_part()},
                      {"disk", c.disk}, {"section", c.section + 1}};
    nlohmann::json cables = nlohmann::json::array();
    for (int k = 0; k < model.cable_count() && k < st.tensions.size() && k < st.displacements.size(); ++k)
      cables.push_back({{"cable", model.cables()[k].name}, {"tension_n", st.tensions[k]},
                        {"displacement_m", st.displacements[k]}});
    s["cables"] = cables;
    s["tracking_error_m"] = st.tracking.error;
    s["tracking_met"] = st.tracking.is_met();
    s["deviation_m"] = st.deviation;
    s["deviation_disk"] = st.deviation_disk;
    steps.push_back(s);
  }
  j["step_details"] = steps;
  return j;
}

std::vector<std::pair<std::string, std::string>> closed_loop_files(const model::RobotModel& model,
                                                                   const planning::InsertionResult& plan,
                                                                   const planning::PlanSummary& open_loop,
                                                                   const control::ClosedLoopResult& result,
                                                                   const control::ClosedLoopSummary& summary) {
  const CsvMetadata steps{"slender closed-loop insertion, steps", !result.is_complete(), false, {}};
  std::vector<std::pair<std::string, std::string>> files;
  add_csv_with_sidecar(files, "closed-loop-steps.csv", closed_loop_steps_csv(model, plan, result), steps);
  files.emplace_back("closed-loop.json", closed_loop_to_json(model, plan, open_loop, result, summary).dump(1) + "\n");
  files.emplace_back("closed-loop-steps.json", closed_loop_steps_to_json(model, plan, result).dump(1) + "\n");
  files.emplace_back("closed-loop-deviation.svg", closed_loop_svg(plan, result, "deviation"));
  files.emplace_back("closed-loop-clearance.svg", closed_loop_svg(plan, result, "clearance"));
  return files;
}

}  // namespace slender::io
