#include "slender/io/patch_output.hpp"

#include <fmt/format.h>

#include "slender/core/units.hpp"
#include "slender/io/planning_output.hpp"
#include "io/detail/svg_plot.hpp"
#include "slender/io/text_table.hpp"

namespace slender::io {

using namespace detail;  // the plot writer, io/detail/svg_plot.hpp

using units::m_to_mm;

std::string reach_text(const planning::ReachTarget& target, const planning::ReachResult& r, double stand_off) {
  std::string out;
  out += fmt::format("Target {:.1f}, {:.1f}, {:.1f} mm (normal {:.3f}, {:.3f}, {:.3f}), stand-off {:.0f} mm\n",
                     units::m_to_mm(target.point_W.x()), units::m_to_mm(target.point_W.y()),
                     units::m_to_mm(target.point_W.z()), target.normal_W.x(), target.normal_W.y(), target.normal_W.z(),
                     units::m_to_mm(stand_off));
  const bool loaded = r.has_statics && r.statics.is_converged();
  out += fmt::format("{}: nozzle {:.2f} mm from its goal, {:.2f}° off the normal{}",
                     r.is_success() ? "REACHED" : fmt::format("NOT REACHED ({})", planning::to_string(r.status)),
                     units::m_to_mm(r.position_error), units::rad_to_deg(r.angle_error),
                     loaded ? fmt::format(" under load (the statics moves it {:.1f} mm from the even split)",
                                          units::m_to_mm(r.statics_offset))
                            : "");
  if (r.reached && r.held) out += fmt::format("; held, peak tension {:.1f} N ({})", r.peak_tension, r.peak_cable);
  if (r.reached && r.clearance)
    out += fmt::format("; clearance {:.2f} mm ({} to the {})", units::m_to_mm(r.clearance->distance),
                       r.clearance->robot_part(), r.clearance->surface);
  out += fmt::format("; {} start(s), {} statics solve(s)\n", r.starts, r.statics_solves);
  TextTable t({"section", "θ deg", "φ deg"});
  for (size_t k = 10; k < r.configuration.size(); ++k)
    t.add_row({std::to_string(k + 1), fixed(units::rad_to_deg(r.configuration[k].theta), 2),
               fixed(units::rad_to_deg(r.configuration[k].phi), 1)});
  out += t.render();
  return out;
}

std::string patch_table(const planning::PatchMap& m) {
  TextTable t({"axial mm", "circ. mm", "status", "error mm", "angle °", "statics mm", "clear. mm", "peak T N"});
  for (const auto& p : m.points) {
    const auto& r = p.result;
    t.add_row({fixed(m_to_mm(p.axial), 1), fixed(m_to_mm(p.circumferential), 1), planning::to_string(r.status),
               fixed(units::m_to_mm(r.position_error), 2), fixed(units::rad_to_deg(r.angle_error), 2),
               r.has_statics && r.statics.is_converged() ? fixed(units::m_to_mm(r.statics_offset), 1) : "-",
               r.reached && r.clearance ? fixed(units::m_to_mm(r.clearance->distance), 2) : "-",
               r.reached && r.held ? fixed(r.peak_tension, 1) : "-"});
  }
  return t.render() +
         fmt::format("Reach coverage: {} of {} points ({:.0f} %) of the {:.0f} mm patch centred {:.0f} mm along the liner "
                     "from above the tool at full insertion\n"
                     "(error and angle: the loaded nozzle, by the inverse statics with the tool's mass; statics: how far "
                     "the statics' joint split moves it from the even split the search starts from)\n",
                     m.reachable, m.points.size(), 100.0 * m.reachable / static_cast<double>(m.points.size()),
                     units::m_to_mm(m.size), units::m_to_mm(m.offset));
}

CsvMetadata patch_csv_metadata(const planning::PatchMap& m) {
  return {"slender repair patch map: the tool placed over each grid point of the patch", false, false,
          {fmt::format("{} of {} points reachable, held and clear", m.reachable, m.points.size())}};
}

std::string patch_csv(const planning::PatchMap& m) {
  std::string out =
      "axial_mm,circumferential_mm,status,reached,held,clear,position_error_mm,angle_error_deg,statics_offset_mm,"
      "clearance_mm,peak_tension_n\n";
  for (const auto& p : m.points) {
    const auto& r = p.result;
    out += fmt::format("{:.2f},{:.2f},{},{},{},{},{:.4f},{:.4f},{:.3f},{},{:.3f}\n", m_to_mm(p.axial), m_to_mm(p.circumferential),
                       planning::to_string(r.status), r.reached ? 1 : 0, r.held ? 1 : 0, r.clear ? 1 : 0,
                       units::m_to_mm(r.position_error), units::rad_to_deg(r.angle_error),
                       units::m_to_mm(r.statics_offset),
                       r.clearance ? fmt::format("{:.3f}", units::m_to_mm(r.clearance->distance)) : "",
                       r.peak_tension);
  }
  return out;
}

nlohmann::json patch_to_json(const planning::PatchMap& m) {
  nlohmann::json j;
  j["schema"] = "slender.reach-patch/1";
  j["reachable"] = m.reachable;
  j["points"] = m.points.size();
  j["coverage"] = static_cast<double>(m.reachable) / static_cast<double>(m.points.size());
  j["size_m"] = m.size;
  j["circumferential_offset_m"] = m.offset;
  j["targets"] = nlohmann::json::array();
  for (const auto& p : m.points) {
    auto r = reach_to_json(p.result);
    r.erase("schema");  // a part of this document, not one of its own
    r["axial_mm"] = m_to_mm(p.axial);
    r["circumferential_mm"] = m_to_mm(p.circumferential);
    j["targets"].push_back(r);
  }
  return j;
}

std::string patch_svg(const planning::PatchMap& m) {
  Plot p;
  p.title = "Reach over the repair patch (outer liner)";
  p.x = {"circumferential", "mm"};
  p.y = {"axial", "mm"};
  p.equal_aspect = true;
  PlotSeries yes, no;
  yes.label = "reached and held";
  yes.color = "#22aa44";
  no.label = "not";
  no.color = "#cc2222";
  for (const auto& pt : m.points) {
    auto& s = pt.result.is_success() ? yes : no;
    s.x.push_back(m_to_mm(pt.circumferential));
    s.y.push_back(m_to_mm(pt.axial));
  }
  if (!yes.x.empty()) p.series.push_back(yes);
  if (!no.x.empty()) p.series.push_back(no);
  return render_svg(p);
}

nlohmann::json placement_to_json(const planning::Placement& p) {
  const Vector3& x = p.target.point_W;
  const Vector3& n = p.target.normal_W;
  return {{"complete", p.is_complete()},
          {"message", p.message},
          {"target_m", {x.x(), x.y(), x.z()}},
          {"normal", {n.x(), n.y(), n.z()}},
          {"reach", reach_to_json(p.reach)},
          {"moves", p.moves.size()},
          {"feed_m", p.moves.empty() ? 0.0 : p.moves.front().feed}};
}

std::string placement_to_text(const planning::Placement& p) {
  const Vector3 x = units::m_to_mm(1.0) * p.target.point_W;
  if (!p.is_complete())
    return fmt::format("Tool placement over the patch's centre ({:.1f}, {:.1f}, {:.1f}) mm: not made: {}\n", x.x(), x.y(),
                       x.z(), p.message);
  return fmt::format("Tool placed over the patch's centre ({:.1f}, {:.1f}, {:.1f}) mm: the nozzle {:.2f} mm and {:.2f}° off "
                     "(the reach's loaded arm), in {} moves at feed {:.1f} mm\n",
                     x.x(), x.y(), x.z(), units::m_to_mm(p.reach.position_error), p.reach.angle_error * 180.0 / units::kPi,
                     p.moves.size(), units::m_to_mm(p.moves.front().feed));
}

}  // namespace slender::io
