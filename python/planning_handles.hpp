#pragma once
// The planning handles the binding files share (planning_bindings.cpp, control_bindings.cpp): a
// planner of a robot in a scene, a plan with its summary and checks, and the relay that calls a
// Python progress callback from a solve running without the GIL.
#include <functional>
#include <memory>

#include "bindings.hpp"
#include "slender/planning/plan_check.hpp"
#include "slender/planning/setup.hpp"

namespace slender::python {

struct ProgressRelay;

/// The planning setup of a robot in a scene, and the relay of its progress callback.
struct Planner {
  std::shared_ptr<planning::PlanningSetup> setup;
  std::shared_ptr<ProgressRelay> relay;
  const planning::InsertionPlanner& planner() const { return *setup->planner; }
  /// The robot mounted on the feed.
  const model::RobotModel& model() const { return setup->planner->model(); }
};

/// A plan and the planner it came from (its mounted robot names the cables and sections).
struct Plan {
  planning::InsertionResult result;
  std::shared_ptr<Planner> planner;
  planning::PlanSummary summary;
  planning::PlanCheck check;
};

inline std::shared_ptr<Plan> make_plan(planning::InsertionResult result, std::shared_ptr<Planner> planner) {
  auto p = std::make_shared<Plan>();
  p->summary = planning::summarize(planner->model(), result);
  p->check = planning::check_plan(planner->model(), result, p->summary);
  p->result = std::move(result);
  p->planner = std::move(planner);
  return p;
}

/// Calls a Python progress callback from a solve that runs without the GIL: the GIL is taken for
/// each call; an exception it raises stops further calls and is raised again when the solve returns.
struct ProgressRelay {
  py::object callback;  // None: no progress
  std::shared_ptr<py::error_already_set> error;

  std::function<void(int, int)> function() {
    if (callback.is_none()) return {};
    return [this](int done, int total) {
      py::gil_scoped_acquire gil;
      if (error) return;
      try {
        callback(done, total);
      } catch (py::error_already_set& e) {
        error = std::make_shared<py::error_already_set>(std::move(e));
      }
    };
  }
  /// With the GIL held, after the solve.
  void rethrow() {
    if (!error) return;
    auto e = std::move(error);
    e->restore();
    throw py::error_already_set();
  }
};

}  // namespace slender::python
