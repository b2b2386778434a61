#include "slender/planning/plan_check.hpp"

#include <fmt/format.h>

#include "slender/core/units.hpp"

namespace slender::planning {

PlanCheck check_plan(const model::RobotModel& model, const InsertionResult& result, const PlanSummary& summary) {
  if (!result.is_complete()) return {false, result.message};
  const char* motion = result.retraction ? "retraction" : "insertion";
  if (summary.loaded_collision_steps > 0) {
    const InsertionStep* first = nullptr;
    for (const InsertionStep& st : result.steps)
      if (st.has_statics && st.loaded_clearance.distance < 0) {
        first = &st;
        break;
      }
    // Steps below zero are statics steps: the least loaded clearance is there.
    const Extreme<Clearance>& deepest = *summary.least_loaded_clearance;
    const InsertionStep& least = result.steps[deepest.step];
    return {false,
            fmt::format("{}: the loaded arm is in collision on {} steps: first at step {} (feed {:.1f} mm), {} "
                        "{:.3f} mm inside the {}; deepest at step {} (feed {:.1f} mm), {} {:.3f} mm inside the {}",
                        motion, summary.loaded_collision_steps, first->index, units::m_to_mm(first->feed),
                        first->loaded_clearance.robot_part(), -units::m_to_mm(first->loaded_clearance.distance),
                        first->loaded_clearance.surface, least.index, units::m_to_mm(least.feed),
                        deepest.value.robot_part(), -units::m_to_mm(deepest.value.distance),
                        deepest.value.surface)};
  }
  for (const InsertionStep& st : result.steps) {
    if (!st.has_statics) continue;
    for (int k = 0; k < model.cable_count(); ++k) {
      const model::Cable& cable = model.cables()[k];
      if (st.tensions[k] > cable.rated_load)
        return {false, fmt::format("{}: cable {} at {:.1f} N exceeds its {:.0f} N rated load at step {} (feed {:.1f} mm)",
                                   motion, cable.name, st.tensions[k], cable.rated_load, st.index,
                                   units::m_to_mm(st.feed))};
    }
  }
  return {};
}

}  // namespace slender::planning
