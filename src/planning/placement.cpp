#include "slender/planning/placement.hpp"

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/statics/solvers.hpp"

namespace slender::planning {

Placement place_tool(const InsertionPlanner& planner, const Scene& scene, const InsertionResult& plan,
                     const PatchOptions& patch, int substeps) {
  if (plan.steps.empty() || !plan.steps.back().has_statics)
    throw InvalidArgument("tool placement: the plan's last step has no statics to start from");
  if (substeps < 1) throw InvalidArgument(fmt::format("tool placement: {} moves", substeps));
  const model::RobotModel& model = planner.model();
  const WorkSite site = work_site(planner, plan);
  PatchOptions centre = patch;
  centre.points = 1;
  Placement out;
  out.target = patch_targets(scene, site, centre).front();
  out.reach = reach(planner, site.feed, site.configuration, out.target, scene.tool);
  if (!out.reach.is_success()) {
    out.message = "the patch's centre is not reached: " + out.reach.message;
    return out;
  }
  // The tip sections move from the work site's numbers to the reach's in even steps; each step's
  // inverse statics starts from the last, its friction from the motors' rates (as a planned step's).
  const InsertionStep& from = plan.steps.back();
  const VectorX x0 = from.numbers, x1 = kinematics::configuration_numbers(model, out.reach.configuration);
  const statics::Load load = planner.step_load(site.feed);
  const kinematics::EvenSplitMap split = kinematics::even_split_map(model);
  statics::StaticsResult last;
  last.joint_angles = from.statics_joint_angles;
  last.tensions = from.tensions;
  last.displacements = from.displacements;
  const InsertionStep* previous = &from;
  statics::Workspace workspace;
  out.moves.reserve(substeps);
  for (int i = 1; i <= substeps; ++i) {
    InsertionStep step = from;
    step.index = from.index + i;
    step.numbers = x0 + (static_cast<double>(i) / substeps) * (x1 - x0);
    step.configuration = kinematics::configuration_from_numbers(model, step.numbers);
    step.joint_angles = split.joints(step.numbers);
    std::vector<statics::FrictionDirection> dirs = previous->directions;
    statics::StaticsResult solved =
        statics::solve_inverse(model, step.configuration, load, dirs, planner.options().statics, &last, &workspace);
    if (solved.is_converged()) {
      const auto checked = friction_directions_from_rate(solved.displacements - previous->displacements, dirs);
      if (checked != dirs) {
        statics::StaticsResult flipped =
            statics::solve_inverse(model, step.configuration, load, checked, planner.options().statics, &solved, &workspace);
        if (flipped.is_converged()) {
          solved = std::move(flipped);
          dirs = checked;
        }
      }
    }
    if (!solved.is_converged()) {
      out.message = fmt::format("move {} of {} to the patch: the inverse statics did not converge: {}", i, substeps,
                                solved.message);
      return out;
    }
    step.take_statics(solved, dirs);
    last = solved;
    out.moves.push_back(std::move(step));
    previous = &out.moves.back();
  }
  return out;
}

}  // namespace slender::planning
