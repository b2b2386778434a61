// Statics: the options, the inverse and forward solves, their result and summary, and the stiffness
// sweep (statics/solvers.hpp, statics_types.hpp, stiffness.hpp). Every solve converts its arguments
// first and then releases the GIL, so other Python threads run while it iterates.
#include <optional>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "slender/core/error.hpp"
#include "slender/io/statics_input.hpp"
#include "slender/statics/reversal.hpp"
#include "slender/statics/solvers.hpp"
#include "slender/statics/stick_slip.hpp"
#include "slender/statics/stiffness.hpp"

namespace slender::python {

namespace {

using statics::StaticsResult;

const char* stability_name(statics::StabilityCheck s) {
  switch (s) {
    case statics::StabilityCheck::None: return "none";
    case statics::StabilityCheck::Definiteness: return "definiteness";
    case statics::StabilityCheck::Eigenvalue: return "eigenvalue";
  }
  return "eigenvalue";
}

statics::StabilityCheck stability_of(const std::string& name) {
  if (name == "none") return statics::StabilityCheck::None;
  if (name == "definiteness") return statics::StabilityCheck::Definiteness;
  if (name == "eigenvalue") return statics::StabilityCheck::Eigenvalue;
  throw InvalidArgument(fmt::format("stability: '{}' is not one of none, definiteness, eigenvalue", name));
}

VectorX start_of(const Robot& robot, const std::optional<VectorX>& q_start) {
  if (!q_start) return VectorX::Zero(robot.get().coordinate_count());
  return checked_joint_angles(robot.get(), *q_start, "q_start");
}

StaticsResult inverse(const Robot& robot, const std::optional<MatrixX>& sections, const std::optional<VectorX>& q,
                      double payload_kg, const std::optional<Vector3>& tool_force_W,
                      const std::optional<Vector3>& tool_moment_W, const std::string& friction,
                      const std::optional<statics::Options>& options, const StaticsResult* warm_start,
                      statics::Workspace* workspace) {
  const auto& model = robot.get();
  const auto configuration = held_configuration(model, sections, q, "inverse");
  const Conditions c = conditions(robot, payload_kg, tool_force_W, tool_moment_W, friction, options);
  py::gil_scoped_release release;
  return statics::solve_inverse(model, configuration, c.load, c.directions, c.options, warm_start, workspace);
}

StaticsResult forward_tension(const Robot& robot, const VectorX& tensions, const std::optional<VectorX>& q_start,
                              double payload_kg, const std::optional<Vector3>& tool_force_W,
                              const std::optional<Vector3>& tool_moment_W, const std::string& friction,
                              const std::optional<statics::Options>& options, statics::Workspace* workspace) {
  const VectorX start = start_of(robot, q_start);
  const Conditions c = conditions(robot, payload_kg, tool_force_W, tool_moment_W, friction, options);
  py::gil_scoped_release release;
  return statics::solve_forward_tension(robot.get(), tensions, c.load, c.directions, start, c.options, workspace);
}

StaticsResult forward_displacement(const Robot& robot, const VectorX& displacements,
                                   const std::optional<VectorX>& q_start, const StaticsResult* start_result,
                                   double payload_kg, const std::optional<Vector3>& tool_force_W,
                                   const std::optional<Vector3>& tool_moment_W, const std::string& friction,
                                   const std::optional<statics::Options>& options, statics::Workspace* workspace) {
  if (q_start && start_result) throw InvalidArgument("forward_displacement: give q_start or start, not both");
  const VectorX start = start_of(robot, q_start);
  const Conditions c = conditions(robot, payload_kg, tool_force_W, tool_moment_W, friction, options);
  py::gil_scoped_release release;
  if (start_result)
    return statics::solve_forward_displacement(robot.get(), displacements, c.load, c.directions, *start_result,
                                               c.options, workspace);
  return statics::solve_forward_displacement(robot.get(), displacements, c.load, c.directions, start, c.options,
                                             workspace);
}

StaticsResult forward_mixed(const Robot& robot, const std::string& hold, const std::optional<VectorX>& displacements,
                            const std::optional<VectorX>& tensions, const std::optional<VectorX>& q_start,
                            const StaticsResult* start_result, double payload_kg,
                            const std::optional<Vector3>& tool_force_W, const std::optional<Vector3>& tool_moment_W,
                            const std::string& friction, const std::optional<statics::Options>& options,
                            statics::Workspace* workspace) {
  const auto& model = robot.get();
  // The CLI's `statics forward --hold`: a cable the hold does not name is on the kind of value
  // given (displacement when displacements are given, else tension).
  if (!displacements && !tensions)
    throw InvalidArgument("forward_mixed: the hold needs the held values: displacements and/or tensions");
  if (q_start && start_result) throw InvalidArgument("forward_mixed: give q_start or start, not both");
  statics::MixedHold mixed;
  mixed.cables = io::parse_cable_holds(model, hold, displacements ? statics::CableHold::Displacement
                                                                  : statics::CableHold::Tension);
  if (displacements) mixed.displacements = *displacements;
  if (tensions) mixed.tensions = *tensions;
  const VectorX start = start_of(robot, q_start);
  const Conditions c = conditions(robot, payload_kg, tool_force_W, tool_moment_W, friction, options);
  py::gil_scoped_release release;
  if (start_result)
    return statics::solve_forward(model, mixed, c.load, c.directions, *start_result, c.options, workspace);
  return statics::solve_forward(model, mixed, c.load, c.directions, start, c.options, workspace);
}

// The CLI's `statics forward --friction stick --state`: one increment of a hold from `start`.
StaticsResult hold(const Robot& robot, const StaticsResult& start, const std::optional<VectorX>& displacements,
                   double payload_kg, const std::optional<Vector3>& tool_force_W,
                   const std::optional<Vector3>& tool_moment_W, const std::string& friction,
                   const std::optional<statics::Options>& options, statics::Workspace* workspace) {
  const auto& model = robot.get();
  const auto laws = io::parse_hold_friction(model, friction);
  const Conditions c = conditions(robot, payload_kg, tool_force_W, tool_moment_W, "pull", options);
  if (!start.is_converged()) throw InvalidArgument("hold: the start is not an equilibrium (" + start.brief_report() + ")");
  const VectorX u = displacements ? *displacements : start.displacements;
  py::gil_scoped_release release;
  return statics::solve_hold(model, u, c.load, laws, start, c.options, workspace);
}

statics::ReversalReport friction_reversals(const Robot& robot, const std::optional<MatrixX>& sections,
                                           const std::optional<VectorX>& q, double payload_kg,
                                           const std::optional<Vector3>& tool_force_W,
                                           const std::optional<Vector3>& tool_moment_W, const std::string& friction,
                                           const std::optional<statics::Options>& options) {
  const auto& model = robot.get();
  const auto configuration = held_configuration(model, sections, q, "friction_reversals");
  const Conditions c = conditions(robot, payload_kg, tool_force_W, tool_moment_W, friction, options);
  py::gil_scoped_release release;
  return statics::friction_reversals(model, configuration, c.load, c.directions, c.options);
}

statics::StiffnessSweep stiffness(const Robot& robot, const MatrixX& sections, const std::vector<double>& payloads_kg,
                                  const std::string& hold, const std::string& friction,
                                  const std::optional<statics::Options>& options) {
  const auto& model = robot.get();
  const auto shape = sections_from_array(model, sections, "sections");
  for (double m : payloads_kg) check_non_negative(m, "payloads_kg", "kg");
  if (hold != "displacement" && hold != "tension")
    throw InvalidArgument(fmt::format("hold: '{}' is not one of displacement, tension", hold));
  const Conditions c = conditions(robot, 0.0, std::nullopt, std::nullopt, friction, options);
  py::gil_scoped_release release;
  return statics::stiffness_sweep(model, shape, payloads_kg,
                                  hold == "tension" ? statics::Hold::Tension : statics::Hold::Displacement,
                                  c.directions, c.options);
}

constexpr const char* kLoadDoc =
    "payload_kg: payload at the tool frame origin [kg] (≥ 0); tool_force_W: external force at the tool, shape (3,),\n"
    "in W [N]; tool_moment_W: external moment on the tool, shape (3,), in W [N·m]; friction: 'pull', 'release',\n"
    "'none' or a list such as 'release,s1+=pull' (the CLI's --friction); options: slender.Options.\n"
    "workspace: a slender.Workspace reused across solves (not shared between threads).\n"
    "Bad input raises slender.InvalidArgument; a solve that fails returns a result whose status says so.";

void bind_options(py::module_& m) {
  using O = statics::Options;
  py::class_<O>(m, "Options", "Every number that decides how a static solve converges (docs/statics.md).")
      .def(py::init<>())
      .def_readwrite("residual_tolerance", &O::residual_tolerance, "Converged: max |Q_c| at most this [N·m]")
      .def_readwrite("constraint_tolerance", &O::constraint_tolerance, "(inverse) section-sum error at most this [rad]")
      .def_readwrite("max_iterations", &O::max_iterations, "Newton and pseudo-time steps of one solve")
      .def_readwrite("max_step", &O::max_step, "Largest change of one joint coordinate per step [rad]")
      .def_readwrite("wall_activation_stiffness", &O::wall_activation_stiffness, "κ of the walls' min-map [N/m]")
      .def_readwrite("line_search_halvings", &O::line_search_halvings)
      .def_readwrite("armijo", &O::armijo)
      .def_readwrite("watchdog_steps", &O::watchdog_steps)
      .def_readwrite("watchdog_growth", &O::watchdog_growth)
      .def_readwrite("limit_retries", &O::limit_retries)
      .def_readwrite("levenberg_marquardt_tries", &O::levenberg_marquardt_tries)
      .def_readwrite("stall_window", &O::stall_window)
      .def_readwrite("stall_ratio", &O::stall_ratio)
      .def_readwrite("pseudo_time_steps", &O::pseudo_time_steps, "0: no pseudo-transient continuation")
      .def_readwrite("pseudo_time_initial", &O::pseudo_time_initial)
      .def_readwrite("pseudo_time_growth", &O::pseudo_time_growth)
      .def_readwrite("pseudo_time_rise", &O::pseudo_time_rise)
      .def_readwrite("pseudo_time_least_damping", &O::pseudo_time_least_damping, "[N·m/rad]")
      .def_readwrite("continuation_first", &O::continuation_first)
      .def_readwrite("continuation_most", &O::continuation_most)
      .def_readwrite("friction_continuation", &O::friction_continuation)
      .def_readwrite("accept_sticking", &O::accept_sticking,
                     "Answer with the equilibrium the holes hold short of sliding where the sliding one ends "
                     "(the CLI's --accept-sticking)")
      .def_readwrite("pretension_shortfall", &O::pretension_shortfall)
      .def_readwrite("fallbacks", &O::fallbacks,
                     "False: one Newton solve from the start, no restarts or continuation (a control cycle)")
      .def_property(
          "stability", [](const O& o) { return stability_name(o.stability); },
          [](O& o, const std::string& name) { o.stability = stability_of(name); },
          "'none', 'definiteness' or 'eigenvalue' (the smallest stiffness eigenvalue too)")
      .def_readwrite("sum_sensitivity", &O::sum_sensitivity, "(inverse) also return ∂q/∂(section sums)")
      .def("validate", &O::validate, "Raises slender.InvalidArgument for a non-positive tolerance or count");
}

void bind_result(py::module_& m) {
  using S = StaticsResult::Summary;
  py::class_<S>(m, "Summary", "How a solve reached its answer: the start, the fallbacks taken, the steps")
      .def_readonly("warm_start", &S::warm_start)
      .def_readonly("cold_restart", &S::cold_restart)
      .def_readonly("min_map_restart", &S::min_map_restart)
      .def_readonly("kinematic_start", &S::kinematic_start)
      .def_readonly("continuation_steps", &S::continuation_steps)
      .def_readonly("friction_continuation_steps", &S::friction_continuation_steps)
      .def_readonly("solves", &S::solves, "Newton solves in all, fallbacks and continuation included")
      .def_readonly("newton_steps", &S::newton_steps)
      .def_readonly("line_search_backtracks", &S::line_search_backtracks)
      .def_readonly("levenberg_marquardt_steps", &S::levenberg_marquardt_steps)
      .def_readonly("watchdog_steps", &S::watchdog_steps)
      .def_readonly("pseudo_time_steps", &S::pseudo_time_steps)
      .def_readonly("pseudo_time_rejections", &S::pseudo_time_rejections)
      .def_readonly("final_pseudo_time", &S::final_pseudo_time)
      .def_readonly("stall_reasons", &S::stall_reasons)
      .def_readonly("attempts", &S::attempts);

  using WF = StaticsResult::WallForce;
  py::class_<WF>(m, "WallForce", "A channel wall's push on one disk")
      .def_readonly("disk", &WF::disk, "0 the base disk")
      .def_readonly("force_W", &WF::force_W, "in W [N], shape (3,)");
  using WC = StaticsResult::WallContact;
  py::class_<WC>(m, "WallContact", "A disk resting on a rigid wall")
      .def_readonly("wall", &WC::wall)
      .def_readonly("wall_name", &WC::wall_name)
      .def_readonly("disk", &WC::disk)
      .def_readonly("force", &WC::force, "contact force λ ≥ 0 [N]")
      .def_readonly("gap", &WC::gap, "[m]")
      .def_readonly("force_W", &WC::force_W, "the force on the disk in W [N], shape (3,)");

  py::class_<StaticsResult>(m, "StaticsResult",
                            "The answer of a static solve: a status (not an exception) when it failed. Arrays are "
                            "read-only views; the cable order is the robot file's.")
      .def_property_readonly("status", [](const StaticsResult& r) { return std::string(statics::to_string(r.status)); },
                             "'converged', 'not converged (iteration limit)', 'infeasible', ... as the CLI's JSON 'status'")
      .def_property_readonly("converged", &StaticsResult::is_converged,
                             "True when converged (also when a cable is above its rated load)")
      .def_readonly("message", &StaticsResult::message)
      .def_readonly("iterations", &StaticsResult::iterations)
      .def_readonly("residual", &StaticsResult::residual, "max |Q_j| over the free joints [N·m]")
      .def_readonly("joint_angles", &StaticsResult::joint_angles, "q [rad], shape (coordinate_count,)")
      .def_readonly("tensions", &StaticsResult::tensions, "Input tension of every cable at its motor [N], shape (cable_count,)")
      .def_readonly("displacements", &StaticsResult::displacements,
                    "Motor displacement of every cable [m], + pulling in, shape (cable_count,)")
      .def_readonly("length_changes", &StaticsResult::length_changes, "Geometric ΔL of every cable [m]")
      .def_readonly("stretches", &StaticsResult::stretches, "Elastic stretch of every cable [m]")
      .def_readonly("contact_moments", &StaticsResult::contact_moments,
                    "Contact moment of every coordinate at its interlock [N·m], else 0")
      .def_readonly("at_limit", &StaticsResult::at_limit, "Per coordinate: resting on an interlock")
      .def_readonly("slack_cables", &StaticsResult::slack_cables)
      .def_property_readonly("X_WT", [](const StaticsResult& r) { return matrix_of(r.X_WT); }, "Tool pose in W, (4, 4) [m]")
      .def_readonly("wall_forces", &StaticsResult::wall_forces)
      .def_readonly("wall_contacts", &StaticsResult::wall_contacts)
      .def_readonly("min_wall_gap", &StaticsResult::min_wall_gap, "[m], inf without walls")
      .def_readonly("friction_fraction", &StaticsResult::friction_fraction,
                    "Friction's share of its sliding limit at every hole: 1 sliding, below 1 sticking")
      .def_readonly("stability_checked", &StaticsResult::stability_checked)
      .def_readonly("stable", &StaticsResult::stable)
      .def_readonly("min_stiffness_eigenvalue", &StaticsResult::min_stiffness_eigenvalue, "[N·m/rad]")
      .def_readonly("control_mode", &StaticsResult::control_mode, "'tension' or 'displacement'")
      .def_readonly("sum_sensitivity", &StaticsResult::sum_sensitivity,
                    "(inverse, Options.sum_sensitivity) ∂q/∂(section sums), shape (coordinate_count, dof)")
      .def_readonly("summary", &StaticsResult::summary)
      .def_readonly("friction_state", &StaticsResult::friction_state,
                    "(a hold, slender.hold) per cable where its material is along its holes; empty for the sliding "
                    "solves")
      .def("brief_report", &StaticsResult::brief_report, "One line: status, iterations, residual, stability")
      .def("full_report", &StaticsResult::full_report, "Several lines: how it was reached and the contacts")
      .def("__repr__", [](const StaticsResult& r) { return "<slender.StaticsResult " + r.brief_report() + ">"; });

  py::class_<statics::CableFrictionState>(m, "CableFrictionState",
                                          "One cable's friction state in a hold (docs/statics.md, \"Friction that "
                                          "can stick\")")
      .def_readonly("rest_lengths", &statics::CableFrictionState::rest_lengths,
                    "Unstretched length outside the arm, then of each piece from the base [m], shape (pieces + 1,)")
      .def_readonly("slips", &statics::CableFrictionState::slips,
                    "How far the cable slid through each hole (base disk first) in the increment that led here, + "
                    "towards the anchor [m]; 0 where the hole stuck");

  py::class_<statics::Workspace>(m, "Workspace",
                                 "Buffers a solve reuses: pass the same one to every solve of a loop so that a warm "
                                 "solve does not allocate. Not shared between threads.")
      .def(py::init<>());
}

void bind_reversals(py::module_& m) {
  using R = statics::Reversal;
  py::class_<R>(m, "Reversal", "What reversing one cable's friction (or every cable's) does against the base solve")
      .def_readonly("cable", &R::cable, "The cable reversed (index in robot.cable_names); -1: every cable")
      .def_property_readonly("status", [](const R& r) { return std::string(statics::to_string(r.status)); })
      .def_property_readonly("converged", &R::is_converged)
      .def_readonly("message", &R::message)
      .def_readonly("tension_before", &R::tension_before, "The cable's input tension in the base solve [N]")
      .def_readonly("tension_after", &R::tension_after, "... with it reversed [N]")
      .def_readonly("tool_displacement", &R::tool_displacement, "|Δp_WT| [m]")
      .def_readonly("tool_rotation", &R::tool_rotation, "Angle between the tool frames [rad]")
      .def_readonly("largest_disk_displacement", &R::largest_disk_displacement, "[m]")
      .def_readonly("largest_disk", &R::largest_disk, "Disk index, 0 the base disk");
  using P = statics::ReversalReport;
  py::class_<P>(m, "ReversalReport", "The base inverse, each cable's friction reversed alone, and all reversed")
      .def_readonly("base", &P::base, "The inverse with the given friction directions")
      .def_readonly("cables", &P::cables, "One Reversal per cable with friction to reverse, in cable order")
      .def_readonly("all", &P::all, "Every cable reversed at once")
      .def_property_readonly("largest", &P::largest,
                             "Index into `cables` of the reversal that moves the tool most (-1 when none converged)");
}

void bind_stiffness(py::module_& m) {
  using P = statics::DeflectionPoint;
  py::class_<P>(m, "DeflectionPoint", "One payload of a stiffness sweep")
      .def_readonly("payload_mass", &P::payload_mass, "[kg]")
      .def_readonly("deflection", &P::deflection, "|p_WT(payload) − p_WT(0)| [m]")
      .def_readonly("displacement_W", &P::displacement_W, "p_WT(payload) − p_WT(0) in W [m], shape (3,)")
      .def_readonly("max_tension", &P::max_tension, "[N]")
      .def_readonly("result", &P::result, "The loaded forward solve")
      .def_readonly("start", &P::start, "'unloaded', 'previous' or 'straight'");
  using W = statics::StiffnessSweep;
  py::class_<W>(m, "StiffnessSweep", "Tool deflection under payload (test iv in model form)")
      .def_readonly("unloaded", &W::unloaded, "The inverse solve that set the shape")
      .def_readonly("points", &W::points)
      .def_property_readonly("ok", &W::is_complete, "Every solve converged within the rated loads")
      .def_property_readonly("status", [](const W& w) {
        switch (w.status) {
          case statics::SweepStatus::Complete: return "complete";
          case statics::SweepStatus::UnloadedFailed: return "unloaded failed";
          case statics::SweepStatus::PointFailed: return "point failed";
        }
        return "?";
      }, "'complete', 'unloaded failed' (the shape's inverse) or 'point failed' (a loaded solve)")
      .def_readonly("message", &W::message);
  m.def("stiffness", &stiffness, py::arg("robot"), py::arg("sections"), py::arg("payloads_kg"),
        py::arg("hold") = "displacement", py::arg("friction") = "pull", py::arg("options") = py::none(),
        "The shape (sections: (θ, φ) [rad] per section, shape (section_count, 2)) set unloaded by the inverse,\n"
        "then each payload [kg] hung on the tool while the motors hold their displacements (hold='displacement')\n"
        "or tensions (hold='tension'); the deflection of each.");
}

}  // namespace

void bind_statics(py::module_& m) {
  bind_options(m);
  bind_result(m);
  bind_stiffness(m);
  bind_reversals(m);
  m.def("inverse", &inverse, py::arg("robot"), py::arg("sections") = py::none(), py::kw_only(), py::arg("q") = py::none(),
        py::arg("payload_kg") = 0.0, py::arg("tool_force_W") = py::none(),
        py::arg("tool_moment_W") = py::none(), py::arg("friction") = "pull", py::arg("options") = py::none(), py::arg("warm_start") = py::none(), py::arg("workspace") = py::none(),
        (std::string("Inverse statics: a section configuration plus the load → every tension, displacement and joint\n"
                     "angle. sections: (θ, φ) [rad] per section, shape (section_count, 2); or q [rad], shape\n"
                     "(coordinate_count,), summed into its sections as the CLI does; neither: straight.\n"
                     "warm_start: a previous StaticsResult to start from.\n") +
         kLoadDoc).c_str());
  m.def("forward_tension", &forward_tension, py::arg("robot"), py::arg("tensions"), py::kw_only(),
        py::arg("q_start") = py::none(), py::arg("payload_kg") = 0.0, py::arg("tool_force_W") = py::none(),
        py::arg("tool_moment_W") = py::none(), py::arg("friction") = "pull", py::arg("options") = py::none(), py::arg("workspace") = py::none(),
        (std::string("Forward statics under tension control: input tensions [N], shape (cable_count,), plus the load\n"
                     "→ q, by continuation from q_start [rad] (default straight).\n") +
         kLoadDoc).c_str());
  m.def("forward_displacement", &forward_displacement, py::arg("robot"), py::arg("displacements"), py::kw_only(),
        py::arg("q_start") = py::none(), py::arg("start") = py::none(), py::arg("payload_kg") = 0.0, py::arg("tool_force_W") = py::none(),
        py::arg("tool_moment_W") = py::none(), py::arg("friction") = "pull", py::arg("options") = py::none(),
        py::arg("workspace") = py::none(),
        (std::string("Forward statics under displacement control: motor displacements [m] (+ pulling in), shape\n"
                     "(cable_count,), plus the load → q and the tensions, from q_start [rad] (default straight) or\n"
                     "from a previous StaticsResult `start`.\n") +
         kLoadDoc).c_str());
  m.def("hold", &hold, py::arg("robot"), py::arg("start"), py::kw_only(), py::arg("displacements") = py::none(),
        py::arg("payload_kg") = 0.0, py::arg("tool_force_W") = py::none(), py::arg("tool_moment_W") = py::none(),
        py::arg("friction") = "stick", py::arg("options") = py::none(), py::arg("workspace") = py::none(),
        (std::string("One increment of a hold with friction that can stick (the CLI's `statics forward --friction stick\n"
                     "--state`): the motors at displacements [m] (+ pulling in, shape (cable_count,); default the\n"
                     "start's) under the load, from `start` — a previous hold's result (its friction_state) or an\n"
                     "inverse answer (every hole at its sliding limit, pulled). friction: 'stick' or a list such as\n"
                     "'stick,s1+=pull' (a cable not on stick slides as the sliding model has it).\n") +
         kLoadDoc).c_str());
  m.def("forward_mixed", &forward_mixed, py::arg("robot"), py::arg("hold"), py::kw_only(),
        py::arg("displacements") = py::none(), py::arg("tensions") = py::none(), py::arg("q_start") = py::none(),
        py::arg("start") = py::none(), py::arg("payload_kg") = 0.0, py::arg("tool_force_W") = py::none(),
        py::arg("tool_moment_W") = py::none(), py::arg("friction") = "pull", py::arg("options") = py::none(),
        py::arg("workspace") = py::none(),
        (std::string("Forward statics of a mixed hold (the CLI's `statics forward --hold`): each cable on displacement\n"
                     "or on tension. hold: 'displacement', 'tension' or a list such as 's1+=displacement,s3-=tension'\n"
                     "(a bare word sets every cable not named; without one, the kind of value given: displacement\n"
                     "when displacements are given). displacements [m] (+ pulling in) and tensions [N], shape\n"
                     "(cable_count,), the held values of the cables on each kind (give both when the hold mixes).\n"
                     "From q_start [rad] (default straight) or a previous StaticsResult `start`.\n") +
         kLoadDoc).c_str());
  m.def("friction_reversals", &friction_reversals, py::arg("robot"), py::arg("sections") = py::none(), py::kw_only(),
        py::arg("q") = py::none(), py::arg("payload_kg") = 0.0, py::arg("tool_force_W") = py::none(),
        py::arg("tool_moment_W") = py::none(), py::arg("friction") = "pull", py::arg("options") = py::none(),
        (std::string("What reversing one cable's friction does to the loaded arm (the CLI's `statics reversal`): the\n"
                     "inverse at the configuration (sections or q, as inverse()), then once per cable with it alone\n"
                     "reversed and once with every cable reversed, each warm-started from the first. The CLI solves\n"
                     "with Options.stability = 'none'.\n") +
         kLoadDoc).c_str());
}

}  // namespace slender::python
