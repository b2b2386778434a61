#include "slender/io/planning_output.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "slender/core/units.hpp"
#include "slender/io/json_output.hpp"
#include "io/detail/svg_plot.hpp"
#include "slender/planning/plan_check.hpp"
#include "slender/io/text_table.hpp"

namespace slender::io {

using namespace detail;  // the plot writer, io/detail/svg_plot.hpp

namespace {

using units::m_to_mm;
using units::rad_to_deg;

nlohmann::json clearance_json(const planning::Clearance& c) {
  return {{"clearance_m", c.distance}, {"surface", c.surface}, {"robot_part", c.robot_part()}, {"disk", c.disk},
          {"section", c.section + 1}};
}

std::vector<std::string> config_headers(const model::RobotModel& model) {
  std::vector<std::string> h;
  for (int s = 0; s < model.section_count(); ++s) {
    if (model.sections()[s].dof == 1) {
      h.push_back(fmt::format("s{}_theta_deg", s + 1));
    } else {
      h.push_back(fmt::format("s{}_theta_deg", s + 1));
      h.push_back(fmt::format("s{}_phi_deg", s + 1));
    }
  }
  return h;
}

}  // namespace

nlohmann::json plan_summary_to_json(const model::RobotModel& model, const planning::InsertionResult& plan,
                                    const planning::PlanSummary& s) {
  const planning::PlanCheck check = planning::check_plan(model, plan, s);
  nlohmann::json j;
  j["schema"] = "slender.plan/1";
  j["robot"] = model.description().name;
  j["motion"] = plan.retraction ? "retraction" : "insertion";
  j["status"] = planning::to_string(plan.status);
  // Complete only when the status is and every check the plan reports passed.
  j["complete"] = check.passed;
  j["checks_passed"] = check.passed;
  if (!check.passed) j["message"] = check.message;
  j["partial"] = !plan.is_complete();
  j["steps"] = plan.steps.size();
  j["full_feed_m"] = plan.full_feed;
  j["feed_travel_m"] = s.feed_travel;
  const auto& worst = plan.steps.empty() ? planning::InsertionStep{} : plan.steps[s.worst_deviation.step];
  j["worst_deviation"] = {{"deviation_m", s.worst_deviation.value}, {"step", s.worst_deviation.step},
                          {"feed_m", worst.feed}, {"disk", s.worst_deviation.disk},
                          {"section", s.worst_deviation_section + 1}};
  // A plan without steps has the unmeasured clearance (planning::Clearance{}) at step 0.
  const auto least = s.least_clearance.value_or(Extreme<planning::Clearance>{});
  auto c = clearance_json(least.value);
  c["step"] = least.step;
  c["feed_m"] = plan.steps.empty() ? planning::InsertionStep{}.feed : plan.steps[least.step].feed;
  j["least_clearance"] = c;
  if (s.least_loaded_clearance) {
    const auto& loaded = *s.least_loaded_clearance;
    auto l = clearance_json(loaded.value);
    l["step"] = loaded.step;
    l["feed_m"] = plan.steps[loaded.step].feed;
    l["steps_below_zero"] = s.loaded_collision_steps;
    l["worst_deviation"] = {{"deviation_m", s.worst_loaded_deviation.value}, {"step", s.worst_loaded_deviation.step},
                            {"feed_m", plan.steps[s.worst_loaded_deviation.step].feed},
                            {"disk", s.worst_loaded_deviation.disk}};
    if (s.loaded_steps == 0) l["note"] = "the statics' joint split, not the even split planned on (docs/planning.md)";
    j["least_loaded_clearance"] = l;
    if (s.wall_steps > 0)
      j["port_wall"] = {{"peak_force_n", s.peak_wall_force.value}, {"step", s.peak_wall_force.step},
                        {"feed_m", plan.steps[s.peak_wall_force.step].feed}, {"disk", s.peak_wall_force.disk},
                        {"steps_pushed", s.wall_steps}};
    if (s.unrested_steps > 0)
      j["unrested"] = {{"steps", s.unrested_steps}, {"first_step", s.first_unrested.step},
                       {"feed_m", plan.steps[s.first_unrested.step].feed}, {"why", s.first_unrested.why}};
    if (!s.wall_peaks.empty()) {
      j["walls"] = nlohmann::json::array();
      for (const auto& w : s.wall_peaks)
        j["walls"].push_back({{"surface", w.surface}, {"peak_force_n", w.force.value}, {"step", w.force.step},
                              {"feed_m", plan.steps[w.force.step].feed}, {"disk", w.force.disk},
                              {"steps_pushed", w.steps}});
    }
  }
  // Which shape the plan followed (docs/planning.md, "the shape planned on").
  j["followed_shape"] = s.loaded_steps + s.predicted_steps > 0 ? "loaded" : "even split";
  j["shape_rounds"] = s.shape_rounds;
  j["peak_tensions"] = nlohmann::json::array();
  for (const auto& p : s.peaks)
    j["peak_tensions"].push_back({{"stage", p.stage}, {"tension_n", p.tension}, {"rated_load_n", p.rated_load},
                                  {"cable", p.cable}, {"step", p.step}});
  int deferred = 0, solved = 0, restarted = 0;
  for (const auto& st : plan.steps) deferred += st.deferred_flips, solved += st.has_statics, restarted += st.restarted;
  j["statics_steps"] = solved;
  j["deferred_friction_flips"] = deferred;
  j["restarted_steps"] = restarted;
  j["sticking"] = {{"steps", s.sticking_steps}, {"least_friction_fraction", s.least_friction_fraction},
                   {"step", s.least_friction_fraction_step}};
  j["below_pretension"] = {{"steps", s.below_pretension_steps}};
  if (s.below_pretension_steps > 0)
    j["below_pretension"].update({{"least_tension_n", s.least_tension}, {"cable", s.least_tension_cable},
                                  {"step", s.least_tension_step}});
  return j;
}

nlohmann::json plan_steps_to_json(const model::RobotModel& model, const planning::InsertionResult& plan) {
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& st : plan.steps) {
    nlohmann::json j;
    j["step"] = st.index;
    j["feed_m"] = st.feed;
    j["X_WB"] = transform_to_json(st.X_WB);
    j["joint_angles_rad"] = vector_to_json(st.joint_angles);
    add_coordinate_names(j, model);
    if (st.has_statics) j["statics_joint_angles_rad"] = vector_to_json(st.statics_joint_angles);
    nlohmann::json cfg = nlohmann::json::array();
    for (size_t s = 0; s < st.configuration.size(); ++s)
      cfg.push_back({{"section", s + 1}, {"theta_rad", st.configuration[s].theta}, {"phi_rad", st.configuration[s].phi}});
    j["configuration"] = cfg;
    j["max_deviation_m"] = st.max_deviation;
    j["deviation_disk"] = st.deviation_disk;
    j["deviation_section"] = st.deviation_section + 1;
    j["clearance"] = clearance_json(st.clearance);
    j["shape"] = planning::to_string(st.shape);
    if (st.has_statics) {
      nlohmann::json cables = nlohmann::json::array();
      for (int k = 0; k < model.cable_count(); ++k)
        cables.push_back({{"cable", model.cables()[k].name}, {"tension_n", st.tensions[k]},
                          {"displacement_m", st.displacements[k]}, {"friction", statics::to_string(st.directions[k])}});
      j["cables"] = cables;
      j["deferred_friction_flips"] = st.deferred_flips;
      j["restarted"] = st.restarted;
      j["friction_fraction"] = st.friction_fraction;
    }
    steps.push_back(j);
  }
  return steps;
}

std::string plan_steps_csv(const model::RobotModel& model, const planning::InsertionResult& plan) {
  std::string out = fmt::format("# slender {} plan, status: {}{}\n", plan.retraction ? "retraction" : "insertion",
                                planning::to_string(plan.status), plan.is_complete() ? "" : " (PARTIAL: " + plan.message + ")");
  out += "step,feed_mm";
  for (const auto& h : config_headers(model)) out += "," + h;
  out += ",max_deviation_mm,deviation_disk,deviation_section,clearance_mm,clearance_disk,clearance_section,statics";
  for (const auto& c : model.cables()) out += "," + c.name + "_n";
  for (const auto& c : model.cables()) out += "," + c.name + "_mm";
  out += "\n";
  for (const auto& st : plan.steps) {
    out += fmt::format("{},{:.3f}", st.index, m_to_mm(st.feed));
    for (int s = 0; s < model.section_count(); ++s) {
      out += fmt::format(",{:.5f}", rad_to_deg(st.configuration[s].theta));
      if (model.sections()[s].dof == 2) out += fmt::format(",{:.4f}", rad_to_deg(st.configuration[s].phi));
    }
    // A step the planner stopped at before measuring it: empty clearance fields.
    const bool measured = !st.clearance.surface.empty();
    out += fmt::format(",{:.4f},{},{},{},{},{},{}", m_to_mm(st.max_deviation), st.deviation_disk,
                       st.deviation_section + 1, measured ? fmt::format("{:.4f}", m_to_mm(st.clearance.distance)) : "",
                       measured ? std::to_string(st.clearance.disk) : "",
                       measured ? std::to_string(st.clearance.section + 1) : "", st.has_statics ? 1 : 0);
    // A step without statics has no tensions: empty fields, not nan.
    for (int k = 0; k < model.cable_count(); ++k) out += st.has_statics ? fmt::format(",{:.4f}", st.tensions[k]) : ",";
    for (int k = 0; k < model.cable_count(); ++k)
      out += st.has_statics ? fmt::format(",{:.5f}", m_to_mm(st.displacements[k])) : ",";
    out += "\n";
  }
  return out;
}

std::string trajectory_csv(const model::RobotModel& model, const planning::Trajectory& t) {
  std::string out = "time_s,feed_mm,feed_speed_mm_s";
  for (const auto& c : model.cables()) out += "," + c.name + "_mm";
  for (const auto& c : model.cables()) out += "," + c.name + "_mm_s";
  out += "\n";
  out.reserve(t.time.size() * 64 * 9);
  for (size_t i = 0; i < t.time.size(); ++i) {
    out += fmt::format("{:.3f},{:.4f},{:.4f}", t.time[i], m_to_mm(t.feed[i]), m_to_mm(t.feed_speed[i]));
    for (int k = 0; k < model.cable_count(); ++k) out += fmt::format(",{:.4f}", m_to_mm(t.displacement(i, k)));
    for (int k = 0; k < model.cable_count(); ++k) out += fmt::format(",{:.4f}", m_to_mm(t.velocity(i, k)));
    out += "\n";
  }
  return out;
}

nlohmann::json trajectory_to_json(const model::RobotModel& model, const planning::InsertionResult& plan,
                                  const planning::Trajectory& t, const planning::TrajectoryOptions& o) {
  nlohmann::json j;
  j["schema"] = "slender.trajectory/1";
  j["motion"] = plan.retraction ? "retraction" : "insertion";
  j["partial"] = !plan.is_complete();
  j["feed_speed_m_s"] = o.feed_speed;
  j["max_cable_speed_m_s"] = o.max_cable_speed;
  j["rate_hz"] = o.rate;
  j["duration_s"] = t.duration;
  j["slowed_stretches"] = t.slowed_stretches;
  j["peak_cable_speed_m_s"] = t.peak_cable_speed;
  nlohmann::json names = nlohmann::json::array();
  for (const auto& c : model.cables()) names.push_back(c.name);
  j["cables"] = names;
  nlohmann::json knots = nlohmann::json::array();
  size_t k = 0;
  for (const auto& st : plan.steps) {
    if (!st.has_statics) continue;
    nlohmann::json u = nlohmann::json::array();
    for (int c = 0; c < st.displacements.size(); ++c) u.push_back(st.displacements[c]);
    knots.push_back({{"time_s", t.knot_time[k]}, {"feed_m", st.feed}, {"step", st.index}, {"displacements_m", u}});
    ++k;
  }
  j["knots"] = knots;
  return j;
}

std::string plan_summary_text(const model::RobotModel& model, const planning::InsertionResult& plan,
                              const planning::PlanSummary& s) {
  const planning::PlanCheck check = planning::check_plan(model, plan, s);
  std::string out;
  const char* motion = plan.retraction ? "Retraction" : "Insertion";
  out += fmt::format("{}: {} ({} steps, feed travel {:.1f} mm of {:.1f} mm){}\n", motion,
                     plan.is_complete() && !check.passed ? "FAILED its checks" : planning::to_string(plan.status),
                     plan.steps.size(), m_to_mm(s.feed_travel), m_to_mm(plan.full_feed),
                     plan.is_complete() ? "" : " — PARTIAL");
  if (!check.passed) out += "  " + check.message + "\n";
  if (plan.steps.empty()) return out;
  const auto& w = plan.steps[s.worst_deviation.step];
  out += fmt::format("  worst deviation  {:8.3f} mm at step {} (feed {:.1f} mm), disk {} (section {})\n",
                     m_to_mm(s.worst_deviation.value), s.worst_deviation.step, m_to_mm(w.feed), s.worst_deviation.disk,
                     s.worst_deviation_section + 1);
  const auto& least = *s.least_clearance;  // a plan with steps has measured them
  out += fmt::format("  least clearance  {:8.3f} mm at step {} (feed {:.1f} mm), {} to the {}\n",
                     m_to_mm(least.value.distance), least.step, m_to_mm(plan.steps[least.step].feed),
                     least.value.robot_part(), least.value.surface);
  if (s.least_loaded_clearance) {
    const auto& loaded = *s.least_loaded_clearance;
    out += fmt::format("  loaded arm       {:8.3f} mm at step {} (feed {:.1f} mm), {} to the {}; {} steps below zero{}\n",
                       m_to_mm(loaded.value.distance), loaded.step, m_to_mm(plan.steps[loaded.step].feed),
                       loaded.value.robot_part(), loaded.value.surface, s.loaded_collision_steps,
                       s.loaded_steps > 0 ? fmt::format(" (planned on: {} extra rounds)", s.shape_rounds)
                                          : " (the statics' joint split, not planned on: docs/planning.md)");
    const auto& d = s.worst_loaded_deviation;
    out += fmt::format("  loaded deviation {:8.3f} mm at step {} (feed {:.1f} mm), disk {}\n", m_to_mm(d.value), d.step,
                       m_to_mm(plan.steps[d.step].feed), d.disk);
    const auto& wall = s.peak_wall_force;
    if (s.wall_steps > 0)
      out += fmt::format("  walls push       {:8.2f} N at step {} (feed {:.1f} mm), disk {}; they push on {} steps\n",
                         wall.value, wall.step, m_to_mm(plan.steps[wall.step].feed), wall.disk, s.wall_steps);
    if (s.unrested_steps > 0)
      out += fmt::format("  not rested       on {} steps the loaded arm reached a combustor wall and its hold on it did "
                         "not converge (measured in the wall); first step {} (feed {:.1f} mm), {}\n",
                         s.unrested_steps, s.first_unrested.step, m_to_mm(plan.steps[s.first_unrested.step].feed),
                         s.first_unrested.why.substr(0, 160));
    for (const auto& peak : s.wall_peaks)
      out += fmt::format("    {:<14} {:8.2f} N at step {} (feed {:.1f} mm), disk {}; on {} steps\n", peak.surface,
                         peak.force.value, peak.force.step, m_to_mm(plan.steps[peak.force.step].feed), peak.force.disk,
                         peak.steps);
  }
  if (s.sticking_steps > 0)
    out += fmt::format("  friction held    {:8.1f} % of its sliding limit at step {} (feed {:.1f} mm); short of "
                       "sliding on {} steps (no sliding equilibrium on the branch: docs/planning.md)\n",
                       100 * s.least_friction_fraction, s.least_friction_fraction_step,
                       m_to_mm(plan.steps[s.least_friction_fraction_step].feed), s.sticking_steps);
  if (s.below_pretension_steps > 0)
    out += fmt::format("  least tension    {:8.2f} N, cable {} at step {} (feed {:.1f} mm); a cable below its "
                       "pretension on {} steps (no choice of spare cables holds every cable at it: docs/statics.md)\n",
                       s.least_tension, s.least_tension_cable, s.least_tension_step,
                       m_to_mm(plan.steps[s.least_tension_step].feed), s.below_pretension_steps);
  for (const auto& p : s.peaks)
    out += fmt::format("  peak tension {:<4} {:8.2f} N of {:.0f} N rated ({:.0f} %), cable {} at step {}\n", p.stage,
                       p.tension, p.rated_load, 100 * p.tension / p.rated_load, p.cable, p.step);
  return out;
}

nlohmann::json reach_to_json(const planning::ReachResult& r) {
  nlohmann::json cfg = nlohmann::json::array();
  for (size_t s = 0; s < r.configuration.size(); ++s)
    cfg.push_back({{"section", s + 1}, {"theta_rad", r.configuration[s].theta}, {"phi_rad", r.configuration[s].phi}});
  nlohmann::json j = {{"schema", "slender.reach/1"}, {"status", planning::to_string(r.status)}, {"reached", r.reached}, {"held", r.held},
                      {"clear", r.clear}, {"success", r.is_success()},
                      {"position_error_m", r.position_error}, {"angle_error_rad", r.angle_error},
                      {"statics_offset_m", r.statics_offset},
                      {"nozzle_m", {r.p_nozzle_W.x(), r.p_nozzle_W.y(), r.p_nozzle_W.z()}},
                      {"peak_tension_n", r.peak_tension}, {"peak_cable", r.peak_cable}, {"starts", r.starts},
                      {"statics_solves", r.statics_solves}, {"message", r.message}, {"configuration", cfg}};
  if (r.clearance)
    j["clearance"] = {{"distance_m", r.clearance->distance}, {"surface", r.clearance->surface},
                      {"robot_part", r.clearance->robot_part()}};
  return j;
}

namespace {

/// A quantity of the loaded arm (the statics' shape) over the steps with statics, in mm.
template <typename Value>
PlotSeries loaded_series(const planning::InsertionResult& plan, Value value) {
  PlotSeries s;
  s.label = "loaded arm (statics)";
  s.points = false, s.line = true, s.dashed = true;
  for (const auto& st : plan.steps)
    if (st.has_statics) s.x.push_back(m_to_mm(st.feed)), s.y.push_back(m_to_mm(value(st)));
  return s;
}

}  // namespace

std::string plot_plan_svg(const model::RobotModel& model, const planning::InsertionResult& plan, const std::string& what) {
  Plot p;
  p.x = {"feed", "mm"};
  if (what == "deviation") {
    p.title = "Largest disk deviation from the path";
    p.y = {"max deviation", "mm"};
    PlotSeries s;
    s.points = false, s.line = true;
    s.label = "as planned";
    for (const auto& st : plan.steps) s.x.push_back(m_to_mm(st.feed)), s.y.push_back(m_to_mm(st.max_deviation));
    p.series.push_back(s);
    p.series.push_back(loaded_series(plan, [](const planning::InsertionStep& st) { return st.loaded_deviation; }));
  } else if (what == "clearance") {
    p.title = "Least clearance to the scene";
    p.y = {"clearance", "mm"};
    PlotSeries s;
    s.points = false, s.line = true;
    s.label = "as planned";
    for (const auto& st : plan.steps) s.x.push_back(m_to_mm(st.feed)), s.y.push_back(m_to_mm(st.clearance.distance));
    p.series.push_back(s);
    p.series.push_back(
        loaded_series(plan, [](const planning::InsertionStep& st) { return st.loaded_clearance.distance; }));
  } else {
    p.title = "Peak cable tension per stage";
    p.y = {"tension", "N"};
    std::vector<std::string> stages;
    for (const auto& c : model.cables())
      if (std::find(stages.begin(), stages.end(), model.sections()[c.section].stage) == stages.end())
        stages.push_back(model.sections()[c.section].stage);
    for (const auto& stage : stages) {
      PlotSeries s;
      s.label = stage;
      s.points = false, s.line = true;
      double rated = 1e9;
      for (const auto& st : plan.steps) {
        if (!st.has_statics) continue;
        double peak = 0;
        for (int k = 0; k < model.cable_count(); ++k)
          if (model.sections()[model.cables()[k].section].stage == stage) {
            peak = std::max(peak, st.tensions[k]);
            rated = std::min(rated, model.cables()[k].rated_load);
          }
        s.x.push_back(m_to_mm(st.feed));
        s.y.push_back(peak);
      }
      p.series.push_back(s);
      if (!s.x.empty()) {
        PlotSeries r;
        r.label = stage + " rated";
        r.points = false, r.line = true, r.dashed = true;
        r.x = {s.x.front(), s.x.back()};
        r.y = {rated, rated};
        p.series.push_back(r);
      }
    }
  }
  return render_svg(p);
}

std::string plot_scene_svg(const planning::Scene& scene, const planning::InsertionPlanner& planner,
                           const planning::InsertionStep& step, const planning::Path& path) {
  Plot p;
  p.title = fmt::format("Shape at feed {:.0f} mm, seen along the engine axis", m_to_mm(step.feed));
  p.x = {"Y", "mm"};
  p.y = {"Z", "mm"};
  p.equal_aspect = true;
  p.legend_position = LegendPosition::BottomLeft;
  const auto& c = scene.combustor;
  const double cy = c.axis_point_W.y(), cz = c.axis_point_W.z();
  // Liner arcs over the working region.
  auto arc = [&](double R, const std::string& label, const std::string& colour) {
    PlotSeries s;
    s.label = label, s.points = false, s.line = true, s.color = colour;
    for (int i = 0; i <= 120; ++i) {
      const double a = units::deg_to_rad(-10.0 + 100.0 * i / 120.0);
      s.x.push_back(m_to_mm(cy - R * std::sin(a)));
      s.y.push_back(m_to_mm(cz + R * std::cos(a)));
    }
    p.series.push_back(s);
  };
  arc(c.outer_radius(), "outer liner", "#444444");
  arc(c.inner_radius(), "inner liner", "#888888");
  // Port walls.
  const Vector3 e = scene.port.entry_W, d = scene.port.direction_W;
  const Vector3 side = d.cross(c.axis_direction_W).normalized() * (0.5 * scene.port.diameter);
  for (int k = -1; k <= 1; k += 2) {
    PlotSeries s;
    s.label = k < 0 ? "port" : "";
    s.points = false, s.line = true, s.color = "#aa5500";
    const Vector3 a = e + k * side, b = e + scene.port.length * d + k * side;
    s.x = {m_to_mm(a.y()), m_to_mm(b.y())};
    s.y = {m_to_mm(a.z()), m_to_mm(b.z())};
    p.series.push_back(s);
  }
  PlotSeries ps;
  ps.label = "path", ps.points = false, ps.line = true, ps.dashed = true, ps.color = "#2277cc";
  for (double sg = 0; sg <= path.length(); sg += 0.002) {
    const Vector3 q = path.point(sg);
    ps.x.push_back(m_to_mm(q.y()));
    ps.y.push_back(m_to_mm(q.z()));
  }
  p.series.push_back(ps);
  PlotSeries arm;
  arm.label = "arm (disk centres)", arm.points = true, arm.line = true, arm.color = "#cc2222", arm.marker_radius = 1.5;
  for (const auto& X : planner.mount().disk_frames(step.feed, step.joint_angles)) {
    arm.x.push_back(m_to_mm(X.translation().y()));
    arm.y.push_back(m_to_mm(X.translation().z()));
  }
  p.series.push_back(arm);
  if (step.has_statics) {
    PlotSeries loaded;
    loaded.label = "loaded arm (statics)", loaded.points = true, loaded.line = true, loaded.color = "#22aa44";
    loaded.marker_radius = 1.5;
    for (const auto& X : planner.mount().disk_frames(step.feed, step.statics_joint_angles)) {
      loaded.x.push_back(m_to_mm(X.translation().y()));
      loaded.y.push_back(m_to_mm(X.translation().z()));
    }
    p.series.push_back(loaded);
  }
  p.width = 800, p.height = 800;
  return render_svg(p);
}

std::string plan_steps_table(const planning::InsertionResult& plan, double every_mm) {
  TextTable t({"step", "feed mm", "max dev mm", "where", "clearance mm", "closest", "peak T N"});
  double next = 0.0;
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    const auto& st = plan.steps[i];
    const double travelled = std::abs(st.feed - plan.steps.front().feed);
    if (i + 1 != plan.steps.size() && travelled + 1e-9 < next) continue;
    next = travelled + units::mm_to_m(every_mm);
    t.add_row({std::to_string(st.index), fixed(units::m_to_mm(st.feed), 1), fixed(units::m_to_mm(st.max_deviation), 3),
               fmt::format("disk {} (s{})", st.deviation_disk, st.deviation_section + 1),
               // A step the planner stopped at before measuring it has no clearance.
               st.clearance.surface.empty() ? "-" : fixed(units::m_to_mm(st.clearance.distance), 3), st.clearance.surface,
               st.has_statics ? fixed(st.tensions.maxCoeff(), 1) : "-"});
  }
  return t.render();
}

nlohmann::json plan_to_json(const model::RobotModel& model, const planning::InsertionResult& plan,
                            const planning::PlanSummary& summary) {
  nlohmann::json j = plan_summary_to_json(model, plan, summary);
  j["step_details"] = plan_steps_to_json(model, plan);
  return j;
}

CsvMetadata plan_csv_metadata(const planning::InsertionResult& plan, const std::string& what) {
  CsvMetadata m;
  m.title = fmt::format("slender {} plan, {}", plan.retraction ? "retraction" : "insertion", what);
  m.partial = !plan.is_complete();  // the steps CSV's own comment line says why
  return m;
}

std::vector<std::pair<std::string, std::string>> plan_files(const model::RobotModel& model, const std::string& name,
                                                            const planning::InsertionResult& plan,
                                                            const planning::PlanSummary& summary,
                                                            const planning::TrajectoryOptions& trajectory) {
  std::vector<std::pair<std::string, std::string>> files;
  add_csv_with_sidecar(files, name + "-steps.csv", plan_steps_csv(model, plan), plan_csv_metadata(plan, "steps"));
  files.emplace_back(name + ".json", plan_to_json(model, plan, summary).dump(1) + "\n");
  if (planning::can_time_parametrise(plan)) {
    const auto timed = planning::time_parametrise(plan, trajectory);
    add_csv_with_sidecar(files, name + "-trajectory.csv", trajectory_csv(model, timed),
                         plan_csv_metadata(plan, "trajectory (motor positions in time)"));
    files.emplace_back(name + "-trajectory.json", trajectory_to_json(model, plan, timed, trajectory).dump(1) + "\n");
  }
  return files;
}

}  // namespace slender::io
