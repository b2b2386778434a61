#pragma once
// The work site and the patch map, shared by reach and mission.
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "planning_support.hpp"
#include "slender/io/planning_output.hpp"
#include "slender/io/svg_plot.hpp"
#include "slender/io/text_table.hpp"
#include "slender/planning/reach.hpp"

namespace slender::cli {

struct WorkSite {
  double feed = 0.0;
  kinematics::SectionConfiguration configuration;
  Vector3 tool_W = Vector3::Zero();
  Vector3 heading_W = Vector3::Zero();  ///< the arm's heading at the tool (the path's end tangent)
};

/// The body at full insertion (tip-following, kinematic).
inline WorkSite work_site(const PlanningSetup& s, const planning::InsertionResult* plan = nullptr) {
  planning::InsertionResult local;
  if (!plan || plan->steps.empty()) {
    local = s.planner->insert();
    plan = &local;
  }
  const auto& last = plan->steps.back();
  return {last.feed, last.configuration, last.p_WT, s.planner->path().tangent(s.planner->path().length())};
}

/// The patch centre's offset along the liner: the flag's [mm] when given, else the scene's.
/// @throws InvalidArgument for an offset beyond half the outer liner's circumference.
inline double patch_offset(const PlanningSetup& s, const std::optional<double>& offset_mm) {
  if (!offset_mm) return s.scene.repair_patch.circumferential_offset;
  const double half_round = units::kPi * s.scene.combustor.outer_radius();
  const double offset = units::mm_to_m(*offset_mm);
  if (!(std::abs(offset) <= half_round))
    throw InvalidArgument(fmt::format("--patch-offset-mm {} must lie within half the outer liner's circumference "
                                      "(±{:.1f} mm)", *offset_mm, units::m_to_mm(half_round)));
  return offset;
}

/// The patch's targets: `size` square, n a side, its centre `offset` along the outer liner from
/// radially above the tool at full insertion (the scene's repair_patch by default).
inline std::vector<planning::ReachTarget> patch_targets(const PlanningSetup& s, const WorkSite& site, double size, int n,
                                                        double offset) {
  return planning::liner_patch(s.scene, site.tool_W, size, n, offset, site.heading_W);
}

struct PatchPoint {
  planning::ReachTarget target;
  planning::ReachResult result;
  double axial_mm = 0, circumferential_mm = 0;
};
struct PatchMap {
  std::vector<PatchPoint> points;
  int reachable = 0;
  double size = 0;
  double offset = 0;  ///< of the centre, along the liner [m]
};

/// Every grid point, through one ReachSolver; each point starts from a solved neighbour (the one
/// before it in its row, else the one above), whose statics is also its warm start.
/// `progress` (optional): called after each point with (index from 0, point count).
inline PatchMap map_patch(const PlanningSetup& s, const WorkSite& site, double size, int n, double offset,
                          const std::function<void(int, int)>& progress = {}) {
  PatchMap m;
  m.size = size;
  m.offset = offset;
  const auto targets = patch_targets(s, site, size, n, offset);
  const planning::ReachSolver solver(*s.planner, site.feed, site.configuration, s.scene.tool);
  for (size_t i = 0; i < targets.size(); ++i) {
    PatchPoint p;
    p.target = targets[i];
    p.axial_mm = n == 1 ? 0 : units::m_to_mm(size * (static_cast<double>(i / n) / (n - 1) - 0.5));
    p.circumferential_mm = n == 1 ? 0 : units::m_to_mm(size * (static_cast<double>(i % n) / (n - 1) - 0.5));
    const planning::ReachResult* near = nullptr;
    if (i % n != 0 && m.points[i - 1].result.is_success()) near = &m.points[i - 1].result;
    else if (i >= static_cast<size_t>(n) && m.points[i - n].result.is_success()) near = &m.points[i - n].result;
    p.result = solver.solve(p.target, near);
    m.reachable += p.result.is_success();
    m.points.push_back(std::move(p));
    if (progress) progress(static_cast<int>(i), static_cast<int>(targets.size()));
  }
  return m;
}

inline std::string patch_table(const PatchMap& m) {
  io::TextTable t({"axial mm", "circ. mm", "status", "error mm", "angle °", "statics mm", "clear. mm", "peak T N"});
  for (const auto& p : m.points) {
    const auto& r = p.result;
    t.add_row({io::fixed(p.axial_mm, 1), io::fixed(p.circumferential_mm, 1), planning::to_string(r.status),
               io::fixed(units::m_to_mm(r.position_error), 2), io::fixed(units::rad_to_deg(r.angle_error), 2),
               r.has_statics && r.statics.is_converged() ? io::fixed(units::m_to_mm(r.statics_offset), 1) : "-",
               r.reached && r.clearance.distance < 1e8 ? io::fixed(units::m_to_mm(r.clearance.distance), 2) : "-",
               r.reached && r.held ? io::fixed(r.peak_tension, 1) : "-"});
  }
  return t.render() +
         fmt::format("Reach coverage: {} of {} points ({:.0f} %) of the {:.0f} mm patch centred {:.0f} mm along the liner "
                     "from above the tool at full insertion\n"
                     "(error and angle: the loaded nozzle, by the inverse statics with the tool's mass; statics: how far "
                     "the statics' joint split moves it from the even split the search starts from)\n",
                     m.reachable, m.points.size(), 100.0 * m.reachable / static_cast<double>(m.points.size()),
                     units::m_to_mm(m.size), units::m_to_mm(m.offset));
}

inline std::string patch_csv(const PatchMap& m) {
  std::string out =
      "axial_mm,circumferential_mm,status,reached,held,clear,position_error_mm,angle_error_deg,statics_offset_mm,"
      "clearance_mm,peak_tension_n\n";
  for (const auto& p : m.points) {
    const auto& r = p.result;
    out += fmt::format("{:.2f},{:.2f},{},{},{},{},{:.4f},{:.4f},{:.3f},{},{:.3f}\n", p.axial_mm, p.circumferential_mm,
                       planning::to_string(r.status), r.reached ? 1 : 0, r.held ? 1 : 0, r.clear ? 1 : 0,
                       units::m_to_mm(r.position_error), units::rad_to_deg(r.angle_error),
                       units::m_to_mm(r.statics_offset),
                       r.clearance.distance < 1e8 ? fmt::format("{:.3f}", units::m_to_mm(r.clearance.distance)) : "",
                       r.peak_tension);
  }
  return out;
}

inline nlohmann::json patch_to_json(const PatchMap& m) {
  nlohmann::json j;
  j["schema"] = "slender.reach-patch/1";
  j["reachable"] = m.reachable;
  j["points"] = m.points.size();
  j["coverage"] = static_cast<double>(m.reachable) / static_cast<double>(m.points.size());
  j["size_m"] = m.size;
  j["circumferential_offset_m"] = m.offset;
  j["targets"] = nlohmann::json::array();
  for (const auto& p : m.points) {
    auto r = io::reach_to_json(p.result);
    r["axial_mm"] = p.axial_mm;
    r["circumferential_mm"] = p.circumferential_mm;
    j["targets"].push_back(r);
  }
  return j;
}

inline std::string patch_svg(const PatchMap& m) {
  io::Plot p;
  p.title = "Reach over the repair patch (outer liner)";
  p.x = {"circumferential", "mm"};
  p.y = {"axial", "mm"};
  p.equal_aspect = true;
  io::PlotSeries yes, no;
  yes.label = "reached and held";
  yes.color = "#22aa44";
  no.label = "not";
  no.color = "#cc2222";
  for (const auto& pt : m.points) {
    auto& s = pt.result.is_success() ? yes : no;
    s.x.push_back(pt.circumferential_mm);
    s.y.push_back(pt.axial_mm);
  }
  if (!yes.x.empty()) p.series.push_back(yes);
  if (!no.x.empty()) p.series.push_back(no);
  return io::render_svg(p);
}

}  // namespace slender::cli
