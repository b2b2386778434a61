#include "slender/planning/work_site.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"

namespace slender::planning {

WorkSite work_site(const InsertionPlanner& planner, const InsertionResult& plan) {
  SLENDER_DEMAND(!plan.steps.empty(), "work_site: the plan has no step");
  const auto& last = plan.steps.back();
  return {last.feed, last.configuration, last.p_WT, planner.path().tangent(planner.path().length())};
}

WorkSite work_site(const InsertionPlanner& planner) { return work_site(planner, planner.insert()); }

ReachTarget liner_target(const Combustor& c, const Vector3& point_W, double tolerance, const std::string& what) {
  const Vector3 w = point_W - c.axis_point_W;
  const Vector3 across = w - c.axis_direction_W.dot(w) * c.axis_direction_W;
  const double r = across.norm();
  const double axial = c.axis_direction_W.dot(w);
  const double off = std::min(std::abs(r - c.inner_radius()), std::abs(r - c.outer_radius()));
  const double half_depth = 0.5 * c.axial_depth;
  if (off > tolerance || std::abs(axial) > half_depth + tolerance)
    throw InvalidArgument(fmt::format(
        "{}: not a point on a liner: it is {:.1f} mm from the engine axis and {:.1f} mm along it, the "
        "liners are at {:.1f} mm (inner) and {:.1f} mm (outer) from the axis, between {:.1f} and {:.1f} mm along it "
        "(within {:.0f} mm)",
        what, units::m_to_mm(r), units::m_to_mm(axial), units::m_to_mm(c.inner_radius()),
        units::m_to_mm(c.outer_radius()), -units::m_to_mm(half_depth), units::m_to_mm(half_depth),
        units::m_to_mm(tolerance)));
  const Vector3 radial = across.normalized();
  ReachTarget target;
  target.point_W = point_W;
  target.normal_W = std::abs(r - c.outer_radius()) < std::abs(r - c.inner_radius()) ? Vector3(-radial) : radial;
  return target;
}

std::vector<ReachTarget> patch_targets(const Scene& scene, const WorkSite& site, const PatchOptions& options) {
  return liner_patch(scene, site.p_WT, options.size, options.points, options.offset, site.heading_W);
}

PatchMap map_patch(const InsertionPlanner& planner, const Scene& scene, const WorkSite& site,
                   const PatchOptions& options) {
  const int n = options.points;
  PatchMap m;
  m.size = options.size;
  m.offset = options.offset;
  const auto targets = patch_targets(scene, site, options);
  const ReachSolver solver(planner, site.feed, site.configuration, scene.tool);
  for (size_t i = 0; i < targets.size(); ++i) {
    PatchPoint p;
    p.target = targets[i];
    p.axial = n == 1 ? 0 : options.size * (static_cast<double>(i / n) / (n - 1) - 0.5);
    p.circumferential = n == 1 ? 0 : options.size * (static_cast<double>(i % n) / (n - 1) - 0.5);
    const ReachResult* near = nullptr;
    if (i % n != 0 && m.points[i - 1].result.is_success()) near = &m.points[i - 1].result;
    else if (i >= static_cast<size_t>(n) && m.points[i - n].result.is_success()) near = &m.points[i - n].result;
    p.result = solver.solve(p.target, near);
    m.reachable += p.result.is_success();
    m.points.push_back(std::move(p));
    if (options.progress) options.progress(static_cast<int>(i), static_cast<int>(targets.size()));
  }
  return m;
}

}  // namespace slender::planning
