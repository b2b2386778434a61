#pragma once
/// The tool placed over a point of the repair patch from the work site, as steps a controller can
/// play after the insertion: the body at full insertion held, the tip sections moved in even steps
/// of their numbers to the reach solver's answer, the inverse statics under the tool solved at
/// every one (docs/control.md, "The tool over the patch").
#include <string>
#include <vector>

#include "slender/planning/insertion.hpp"
#include "slender/planning/reach.hpp"
#include "slender/planning/work_site.hpp"

namespace slender::planning {

struct Placement {
  ReachTarget target;               ///< the patch point and its normal
  ReachResult reach;                ///< the tool's pose there (loaded, with statics), or why not
  std::vector<InsertionStep> moves; ///< from the plan's last step to the reach's shape, at its feed
  std::string message;              ///< why the moves stop short, when they do
  bool is_complete() const { return reach.is_success() && message.empty(); }
};

/// Places the tool over the centre of the repair patch `patch` (its offset along the liner; size
/// and grid are not used) from the last step of `plan`, in `substeps` moves.
/// @throws InvalidArgument for an empty plan, one whose last step has no statics, or substeps < 1.
Placement place_tool(const InsertionPlanner& planner, const Scene& scene, const InsertionResult& plan,
                     const PatchOptions& patch, int substeps = 20);

}  // namespace slender::planning
