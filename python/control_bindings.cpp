// The simulated closed loop as it exists (control/closed_loop.hpp): a shape held under a load
// (`slender control hold`) and a plan played through the loop (`slender control insert`). The
// per-cycle controller (Controller::update at a fixed dt against a MotorUnit) is a later issue.
#include <optional>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "planning_handles.hpp"
#include "slender/control/closed_loop.hpp"
#include "slender/core/error.hpp"
#include "slender/io/control_output.hpp"

namespace slender::python {

namespace {

/// The loop's settings as the CLI's --measure, --correct, --cycles, --tolerance-mm (here [m]),
/// --gain, --posture-gain, --tension-floor (apps/slender/cmd_control.cpp, loop_options).
control::ClosedLoopOptions loop_options(const model::RobotModel& model, const std::string& measure,
                                        const std::string& correct, int cycles, double tolerance, double gain,
                                        double posture_gain, double tension_floor) {
  if (measure != "tool" && measure != "tip" && measure != "section-ends")
    throw InvalidArgument(fmt::format("measure: '{}' is not one of tool, tip, section-ends", measure));
  if (correct != "all" && correct != "tip")
    throw InvalidArgument(fmt::format("correct: '{}' is not one of all, tip", correct));
  control::ClosedLoopOptions c;
  c.controller.max_cycles = cycles;
  c.controller.tolerance = tolerance;
  c.controller.gain = gain;
  c.controller.posture_gain = posture_gain;
  c.controller.tension_floor = tension_floor;
  if (correct == "all") c.controller.sections = control::every_section(model);
  c.controller.markers = measure == "section-ends" ? control::section_end_markers(model)
                         : measure == "tip"        ? control::tip_markers(model)
                                                   : control::tool_markers(model);
  c.controller.validate();
  return c;
}

struct Hold {
  control::HoldResult result;
  std::shared_ptr<const model::RobotModel> model;
};

Hold hold_shape(const Robot& robot, const std::optional<MatrixX>& sections, const std::optional<VectorX>& q,
                double payload_kg, const std::optional<Vector3>& tool_force_W,
                const std::optional<Vector3>& tool_moment_W, const std::string& friction, const std::string& measure,
                const std::string& correct, int cycles, double tolerance, double gain, double posture_gain,
                double tension_floor) {
  const auto& model = robot.get();
  const auto configuration = held_configuration(model, sections, q, "hold_shape");
  const Conditions c = conditions(robot, payload_kg, tool_force_W, tool_moment_W, friction, std::nullopt);
  const auto options = loop_options(model, measure, correct, cycles, tolerance, gain, posture_gain, tension_floor);
  py::gil_scoped_release release;
  return {control::hold_shape(model, configuration, c.load, c.directions, options), robot.model};
}

struct Loop {
  control::ClosedLoopResult result;
  control::ClosedLoopSummary summary;
  std::shared_ptr<Plan> plan;
};

Loop run_closed_loop(const Plan& plan, const std::string& measure, const std::string& correct, int cycles,
                     double tolerance, double gain, double posture_gain, double tension_floor, double from_feed,
                     const py::object& progress) {
  const auto& planner = plan.planner;
  auto options = loop_options(planner->model(), measure, correct, cycles, tolerance, gain, posture_gain, tension_floor);
  check_non_negative(from_feed, "from_feed", "m");
  options.from_feed = from_feed;
  ProgressRelay relay{progress, nullptr};
  options.progress = relay.function();
  Loop loop;
  {
    py::gil_scoped_release release;
    loop.result = control::run_closed_loop(planner->planner(), plan.result, options);
  }
  relay.rethrow();
  loop.summary = control::summarize(planner->model(), loop.result);
  loop.plan = std::make_shared<Plan>(plan);
  return loop;
}

}  // namespace

void bind_control(py::module_& m) {
  using control::TrackingResult;
  py::class_<TrackingResult>(m, "TrackingResult", "How one command went in closed loop")
      .def_property_readonly("status", [](const TrackingResult& t) { return std::string(control::to_string(t.status)); },
                             "'met', 'not met' or 'plant failed'")
      .def_property_readonly("met", &TrackingResult::is_met, "Every marker within tolerance at the end (status 'met')")
      .def_property_readonly("plant_failed", &TrackingResult::is_plant_failed,
                             "The arm found no equilibrium, message says why (status 'plant failed')")
      .def_readonly("message", &TrackingResult::message)
      .def_readonly("cycles", &TrackingResult::cycles, "Plant moves made, the feedforward move included")
      .def_readonly("first_error", &TrackingResult::first_error, "Largest marker error after the first move [m]")
      .def_readonly("error", &TrackingResult::error, "... at the end [m]")
      .def_readonly("error_marker", &TrackingResult::error_marker)
      .def_readonly("errors", &TrackingResult::errors, "After each move [m]")
      .def_readonly("saturated", &TrackingResult::saturated)
      .def_readonly("tension_guarded", &TrackingResult::tension_guarded)
      .def_readonly("commanded", &TrackingResult::commanded, "The numbers last commanded [rad]");
  py::class_<Hold>(m, "HoldResult", "A shape held in closed loop on the simulated arm")
      .def_property_readonly("met", [](const Hold& h) { return h.result.is_met(); })
      .def_property_readonly("configuration", [](const Hold& h) { return sections_to_array(h.result.configuration); },
                             "(section_count, 2) the shape asked for [rad]")
      .def_property_readonly("open_loop", [](const Hold& h) { return h.result.open_loop; },
                             "The inverse: the arm before the loop acts")
      .def_property_readonly("tracking", [](const Hold& h) { return h.result.tracking; })
      .def_property_readonly("arm", [](const Hold& h) { return h.result.arm; }, "The arm at the end (a StaticsResult)")
      .def_property_readonly("motors", [](const Hold& h) { return h.result.motors; }, "The motors at the end [m]")
      .def_property_readonly("targets", [](const Hold& h) {
                               MatrixX t(static_cast<Eigen::Index>(h.result.targets.size()), 3);
                               for (size_t i = 0; i < h.result.targets.size(); ++i) t.row(static_cast<Eigen::Index>(i)) = h.result.targets[i].transpose();
                               return t;
                             }, "(markers, 3) where the markers should be [m]")
      .def_property_readonly("reversals", [](const Hold& h) { return h.result.reversals; })
      .def("to_json", [](const Hold& h) { return json_to_python(io::hold_to_json(*h.model, h.result)); },
           "As `slender control hold --json` (slender.control-hold/1), a dict");
  m.def("hold_shape", &hold_shape, py::arg("robot"), py::arg("sections") = py::none(), py::kw_only(),
        py::arg("q") = py::none(), py::arg("payload_kg") = 0.0, py::arg("tool_force_W") = py::none(),
        py::arg("tool_moment_W") = py::none(), py::arg("friction") = "pull", py::arg("measure") = "tool",
        py::arg("correct") = "all", py::arg("cycles") = 30, py::arg("tolerance") = 0.5e-3, py::arg("gain") = 0.8,
        py::arg("posture_gain") = 0.2, py::arg("tension_floor") = 0.5,
        "`slender control hold`: the configuration (sections or q as inverse(); the CLI's default is the C-c\n"
        "shape with 125 g) held under the load on the simulated arm: the inverse's motor displacements, then\n"
        "control cycles until every marker is within tolerance [m] or `cycles` plant moves are made. measure:\n"
        "'tool', 'tip' or 'section-ends'; correct: 'all' or 'tip'.");

  using S = control::ClosedLoopSummary;
  py::class_<S>(m, "ClosedLoopSummary", "The largest values over a closed-loop run")
      .def_readonly("steps", &S::steps)
      .def_readonly("worst_tracking_error", &S::worst_tracking_error, "[m]")
      .def_readonly("worst_tracking_step", &S::worst_tracking_step)
      .def_readonly("worst_first_move_error", &S::worst_first_move_error, "[m]")
      .def_readonly("steps_not_met", &S::steps_not_met)
      .def_readonly("cycles", &S::cycles)
      .def_readonly("reversals", &S::reversals)
      .def_property_readonly("worst_deviation", [](const S& s) { return s.worst_deviation.value; }, "[m]")
      .def_property_readonly(
          "least_clearance",
          [](const S& s) { return s.least_clearance ? std::optional<double>(s.least_clearance->value.distance) : std::nullopt; },
          "[m]; None without steps")
      .def_readonly("peak_tension", &S::peak_tension, "[N]")
      .def_readonly("peak_tension_cable", &S::peak_tension_cable);
  py::class_<Loop>(m, "ClosedLoopResult", "A plan played through the loop: per step arrays, n the steps run")
      .def_property_readonly("status", [](const Loop& l) { return std::string(control::to_string(l.result.status)); })
      .def_property_readonly("message", [](const Loop& l) { return l.result.message; })
      .def_property_readonly("complete", [](const Loop& l) { return l.result.is_complete(); })
      .def_property_readonly("summary", [](const Loop& l) { return l.summary; })
      .def("__len__", [](const Loop& l) { return l.result.steps.size(); })
      .def_property_readonly("feed", [](const Loop& l) {
                               return column_of(l.result.steps, [](const control::ClosedLoopStep& s) { return s.feed; });
                             }, "(n,) [m]")
      .def_property_readonly("tracking_error", [](const Loop& l) {
                               return column_of(l.result.steps, [](const control::ClosedLoopStep& s) { return s.tracking.error; });
                             }, "(n,) largest marker error at the end of each step [m]")
      .def_property_readonly("displacements", [](const Loop& l) {
                               return rows_of(l.result.steps, l.plan->planner->model().cable_count(), [](const control::ClosedLoopStep& s) { return s.displacements; });
                             }, "(n, cable_count) the motors' last command [m]")
      .def_property_readonly("tensions", [](const Loop& l) {
                               return rows_of(l.result.steps, l.plan->planner->model().cable_count(), [](const control::ClosedLoopStep& s) { return s.tensions; });
                             }, "(n, cable_count) [N]")
      .def_property_readonly("joint_angles", [](const Loop& l) {
                               return rows_of(l.result.steps, l.plan->planner->model().coordinate_count(), [](const control::ClosedLoopStep& s) { return s.joint_angles; });
                             }, "(n, coordinate_count) the arm's joint angles [rad]")
      .def_property_readonly("deviation", [](const Loop& l) {
                               return column_of(l.result.steps, [](const control::ClosedLoopStep& s) { return s.deviation; });
                             }, "(n,) the arm's largest disk distance from the path [m]")
      .def_property_readonly("clearance", [](const Loop& l) {
                               return column_of(l.result.steps, [](const control::ClosedLoopStep& s) { return s.clearance.distance; });
                             }, "(n,) the least clearance over each step's plant moves [m]")
      .def_property_readonly("p_WT", [](const Loop& l) {
                               return rows_of(l.result.steps, 3, [](const control::ClosedLoopStep& s) { return VectorX(s.p_WT); });
                             }, "(n, 3) tool position in W [m]")
      .def("to_json", [](const Loop& l) {
             return json_to_python(io::closed_loop_to_json(l.plan->planner->model(), l.plan->result, l.plan->summary,
                                                           l.result, l.summary));
           }, "As `slender control insert --json` (slender.control-insert/1), a dict");
  m.def("run_closed_loop", &run_closed_loop, py::arg("plan"), py::kw_only(), py::arg("measure") = "tool",
        py::arg("correct") = "all", py::arg("cycles") = 8, py::arg("tolerance") = 0.5e-3, py::arg("gain") = 0.8,
        py::arg("posture_gain") = 0.2, py::arg("tension_floor") = 0.5, py::arg("from_feed") = 0.0,
        py::arg("progress") = py::none(),
        "`slender control insert` after its plan: a Plan with statics at every step (Planner(statics_every=1);\n"
        "the CLI plans with midline_c=True) played on the simulated arm in closed loop from the first step at\n"
        "or past from_feed [m]. progress(step, step_count) with the GIL held.");
}

}  // namespace slender::python
