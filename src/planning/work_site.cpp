#include "slender/planning/work_site.hpp"

#include "slender/core/error.hpp"

namespace slender::planning {

WorkSite work_site(const InsertionPlanner& planner, const InsertionResult& plan) {
  SLENDER_DEMAND(!plan.steps.empty(), "work_site: the plan has no step");
  const auto& last = plan.steps.back();
  return {last.feed, last.configuration, last.p_WT, planner.path().tangent(planner.path().length())};
}

WorkSite work_site(const InsertionPlanner& planner) { return work_site(planner, planner.insert()); }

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
