// Scenes, navigation and reach: scene files and their geometry (io/scene_file.hpp, planning/scene.hpp),
// the planner of a robot in a scene (planning/setup.hpp, insertion.hpp), a plan as numpy arrays per
// step, the work site, tool placement and the repair patch (work_site.hpp, reach.hpp). Every plan and
// reach converts its arguments, then releases the GIL; a progress callback retakes it to be called.
#include <cmath>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "planning_handles.hpp"
#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/patch_output.hpp"
#include "slender/io/planning_output.hpp"
#include "slender/io/scene_file.hpp"
#include "slender/io/text_table.hpp"
#include "slender/planning/plan_check.hpp"
#include "slender/planning/work_site.hpp"

namespace slender::python {

namespace {

using planning::InsertionResult;
using planning::InsertionStep;

// The CLI's shortest feed step (apps/slender/planning_support.hpp, kMinStepMm): finer resolves
// nothing more and takes minutes.
constexpr double kMinStep = 0.05e-3;

std::shared_ptr<Planner> make_planner(const Robot& robot, const std::optional<planning::Scene>& scene_in,
                                            const std::optional<MatrixX>& waypoints_W,
                                            const std::optional<std::string>& path_csv, double step,
                                            const std::optional<double>& payload_kg, bool with_statics,
                                            int statics_every, bool port_contact, const std::optional<std::string>& port_wall,
                                            const std::string& follow, const std::optional<double>& final_feed,
                                            bool midline_c,
                                            const py::object& progress) {
  // As the CLI's make_planning (apps/slender/planning_support.hpp), in SI.
  planning::Scene scene = scene_in ? *scene_in : io::load_scene(io::default_scene_path());
  if (midline_c) scene.c_path.offset = 0.0;
  if (payload_kg) {
    check_non_negative(*payload_kg, "payload_kg", "kg");
    scene.tool.mass = *payload_kg;
  }
  planning::check_robot_fits(scene, robot.get());
  if (waypoints_W && path_csv) throw InvalidArgument("Planner: give waypoints_W or path_csv, not both");
  std::optional<planning::Path> path;
  if (path_csv) path = io::load_waypoint_path(*path_csv);
  if (waypoints_W) {
    if (waypoints_W->cols() != 3)
      throw InvalidArgument(fmt::format("waypoints_W: expected an array of shape (n, 3) [m], got ({}, {})",
                                        waypoints_W->rows(), waypoints_W->cols()));
    std::vector<Vector3> points;
    for (Eigen::Index i = 0; i < waypoints_W->rows(); ++i) points.emplace_back(waypoints_W->row(i).transpose());
    path = planning::path_from_waypoints(points);
  }
  if (!(step >= kMinStep))
    throw InvalidArgument(fmt::format("step: {} is out of range (must be ≥ {}) [m]", io::readable_number(step),
                                      io::readable_number(kMinStep)));
  if (follow != "even" && follow != "loaded")
    throw InvalidArgument(fmt::format("follow: '{}' is not one of even, loaded", follow));
  if (port_wall && *port_wall != "penalty" && *port_wall != "rim")
    throw InvalidArgument(fmt::format("port_wall: '{}' is not one of penalty, rim", *port_wall));
  if (port_wall && !port_contact)
    throw InvalidArgument(fmt::format("port_wall: '{}' needs port_contact=True (the port's wall in the statics)", *port_wall));
  planning::InsertionOptions o;
  o.step = step;
  o.payload_mass = scene.tool.mass;
  o.with_statics = with_statics;
  o.statics_every = statics_every;
  o.port_contact = port_contact;
  o.port_wall = port_wall == "penalty" ? planning::PortWall::Penalty : planning::PortWall::Rim;
  o.follow_loaded_shape = follow == "loaded";
  if (final_feed) {
    check_non_negative(*final_feed, "final_feed", "m");
    o.final_feed = *final_feed;
  }
  auto relay = std::make_shared<ProgressRelay>();
  relay->callback = progress;
  o.progress = relay->function();
  auto setup = std::shared_ptr<planning::PlanningSetup>(
      planning::make_planning(robot.get(), std::move(scene), std::move(path), o));
  if (final_feed && *final_feed > setup->planner->full_feed() + 1e-12)
    throw InvalidArgument(fmt::format("final_feed: {} m is beyond the full insertion at {} m", *final_feed,
                                      setup->planner->full_feed()));
  return std::make_shared<Planner>(Planner{std::move(setup), std::move(relay)});
}

std::shared_ptr<Plan> insert(const std::shared_ptr<Planner>& p) {
  InsertionResult result;
  {
    py::gil_scoped_release release;
    result = p->planner().insert();
  }
  p->relay->rethrow();
  return make_plan(std::move(result), p);
}

std::shared_ptr<Plan> retract(const std::shared_ptr<Planner>& p, const Plan& insertion) {
  InsertionResult result;
  {
    py::gil_scoped_release release;
    result = p->planner().retract(insertion.result);
  }
  p->relay->rethrow();
  return make_plan(std::move(result), p);
}

planning::WorkSite work_site(const std::shared_ptr<Planner>& p, const Plan* plan) {
  if (plan && plan->result.steps.empty()) throw InvalidArgument("work_site: the plan has no step");
  planning::WorkSite site;
  {
    py::gil_scoped_release release;
    site = plan ? planning::work_site(p->planner(), plan->result) : planning::work_site(p->planner());
  }
  p->relay->rethrow();
  return site;
}

double patch_offset(const planning::Scene& scene, const std::optional<double>& offset) {
  // The CLI's --patch-offset-mm check (apps/slender/planning_support.hpp), in m.
  if (!offset) return scene.repair_patch.circumferential_offset;
  const double half_round = units::kPi * scene.combustor.outer_radius();
  if (!(std::abs(*offset) <= half_round))
    throw InvalidArgument(fmt::format("patch_offset: {} m must lie within half the outer liner's circumference "
                                      "(±{:.4f} m)", *offset, half_round));
  return *offset;
}

planning::PatchOptions patch_options(const planning::Scene& scene, double size, int points,
                                     const std::optional<double>& offset) {
  check_positive(size, "size", "m");
  if (points < 1 || points > 41)
    throw InvalidArgument(fmt::format("points: {} is out of range (must be in [1, 41])", points));
  return {size, points, patch_offset(scene, offset), {}};
}

planning::ReachResult reach(const std::shared_ptr<Planner>& p, const std::optional<planning::ReachTarget>& target,
                            const std::optional<planning::WorkSite>& site_in, const std::optional<double>& offset) {
  const auto& scene = p->setup->scene;
  const double centre_offset = patch_offset(scene, offset);
  planning::ReachResult r;
  {
    py::gil_scoped_release release;
    const planning::WorkSite site = site_in ? *site_in : planning::work_site(p->planner());
    // No target: the repair patch's centre, as `slender reach`.
    const planning::ReachTarget goal =
        target ? *target : planning::patch_targets(scene, site, {0.0, 1, centre_offset, {}}).front();
    r = planning::reach(p->planner(), site.feed, site.configuration, goal, scene.tool);
  }
  p->relay->rethrow();
  return r;
}

planning::PatchMap map_patch(const std::shared_ptr<Planner>& p, const std::optional<planning::WorkSite>& site_in,
                             double size, int points, const std::optional<double>& offset, const py::object& progress) {
  const auto& scene = p->setup->scene;
  planning::PatchOptions options = patch_options(scene, size, points, offset);
  ProgressRelay relay{progress, nullptr};
  options.progress = relay.function();
  planning::PatchMap map;
  {
    py::gil_scoped_release release;
    const planning::WorkSite site = site_in ? *site_in : planning::work_site(p->planner());
    map = planning::map_patch(p->planner(), scene, site, options);
  }
  p->relay->rethrow();
  relay.rethrow();
  return map;
}

std::vector<planning::ReachTarget> patch_targets(const std::shared_ptr<Planner>& p, const planning::WorkSite& site,
                                                 double size, int points, const std::optional<double>& offset) {
  return planning::patch_targets(p->setup->scene, site, patch_options(p->setup->scene, size, points, offset));
}

// --- a plan's steps as arrays ----------------------------------------------------------------

/// The steps with statics, in order: the rows of a plan's statics arrays.
std::vector<std::reference_wrapper<const InsertionStep>> statics_steps(const Plan& p) {
  std::vector<std::reference_wrapper<const InsertionStep>> steps;
  for (const auto& st : p.result.steps)
    if (st.has_statics) steps.emplace_back(st);
  return steps;
}

py::array_t<double> configurations(const Plan& p) {
  const auto& model = p.planner->model();
  py::array_t<double> out({static_cast<py::ssize_t>(p.result.steps.size()), py::ssize_t{model.section_count()}, py::ssize_t{2}});
  auto a = out.mutable_unchecked<3>();
  for (size_t i = 0; i < p.result.steps.size(); ++i)
    for (int s = 0; s < model.section_count(); ++s) {
      a(static_cast<py::ssize_t>(i), s, 0) = p.result.steps[i].configuration[s].theta;
      a(static_cast<py::ssize_t>(i), s, 1) = p.result.steps[i].configuration[s].phi;
    }
  return out;
}

py::array_t<double> base_frames(const Plan& p) {
  std::vector<Isometry3> frames;
  for (const auto& st : p.result.steps) frames.push_back(st.X_WB);
  return stack_of(frames);
}

std::vector<std::vector<std::string>> friction_of(const Plan& p) {
  std::vector<std::vector<std::string>> out;
  for (const InsertionStep& st : statics_steps(p)) {
    std::vector<std::string> row;
    for (const auto d : st.directions) row.emplace_back(statics::to_string(d));
    out.push_back(std::move(row));
  }
  return out;
}

void bind_scene(py::module_& m) {
  using planning::Combustor;
  py::class_<Combustor>(m, "Combustor", "The annulus between the inner and the outer liner, around the engine axis (W)")
      .def_readonly("axis_point_W", &Combustor::axis_point_W, "A point on the engine axis, in W [m]")
      .def_readonly("axis_direction_W", &Combustor::axis_direction_W, "Unit engine axis direction, in W")
      .def_readonly("midline_radius", &Combustor::midline_radius, "Liner mid-line radius [m]")
      .def_readonly("annulus_height", &Combustor::annulus_height, "Outer − inner liner radius [m]")
      .def_readonly("axial_depth", &Combustor::axial_depth, "Between the two axial walls [m]")
      .def_property_readonly("inner_radius", &Combustor::inner_radius, "[m]")
      .def_property_readonly("outer_radius", &Combustor::outer_radius, "[m]");
  using planning::Port;
  py::class_<Port>(m, "Port", "The straight borescope port through the casing and the outer liner")
      .def_readonly("entry_W", &Port::entry_W, "Axis point at the casing's outside, in W [m]")
      .def_readonly("direction_W", &Port::direction_W, "Unit axis direction into the engine, in W")
      .def_readonly("diameter", &Port::diameter, "[m]")
      .def_readonly("length", &Port::length, "Entry to where the axis pierces the outer liner [m]")
      .def_property_readonly("inner_end_W", &Port::inner_end_W, "[m]");
  using planning::FeedStage;
  py::class_<FeedStage>(m, "FeedStage", "The linear feed stage; its tube's distal end is the arm's base disk")
      .def_readonly("tube_diameter", &FeedStage::tube_diameter, "[m]")
      .def_readonly("travel", &FeedStage::travel, "Largest feed travel [m]");
  using planning::ToolGeometry;
  py::class_<ToolGeometry>(m, "ToolGeometry", "The tool's working geometry at the repair site")
      .def_readonly("nozzle_offset", &ToolGeometry::nozzle_offset, "Nozzle ahead of the tool frame along its z [m]")
      .def_readonly("stand_off", &ToolGeometry::stand_off, "Nozzle to liner surface [m]")
      .def_readonly("mass", &ToolGeometry::mass, "Carried as the payload [kg]");
  using planning::CPath;
  py::class_<CPath>(m, "CPath", "Where the path's C runs in the annulus (docs/planning.md)")
      .def_readonly("offset", &CPath::offset, "Radial offset of the C from the mid-line, + outwards [m]")
      .def_readonly("start", &CPath::start, "Arc after the c-turn where the ramp begins [m]")
      .def_readonly("ramp", &CPath::ramp, "Arc over which the offset ramps in [m]");
  using planning::Obstacle;
  py::class_<Obstacle>(m, "Obstacle", "A solid obstacle: cylinder, plane (the half-space behind it) or box")
      .def_readonly("name", &Obstacle::name)
      .def_property_readonly("kind",
                             [](const Obstacle& o) {
                               return o.kind == planning::ObstacleKind::Cylinder ? "cylinder"
                                      : o.kind == planning::ObstacleKind::Plane  ? "plane"
                                                                                 : "box";
                             })
      .def_readonly("point_W", &Obstacle::point_W, "Cylinder: axis start; plane: a point; box: centre [m]")
      .def_readonly("point2_W", &Obstacle::point2_W, "Cylinder: axis end [m]")
      .def_readonly("radius", &Obstacle::radius, "Cylinder [m]")
      .def_readonly("normal_W", &Obstacle::normal_W, "Plane: outward unit normal")
      .def_readonly("half_extents", &Obstacle::half_extents, "Box, along the axes of R_WB [m]")
      .def_readonly("R_WB", &Obstacle::R_WB, "Box orientation in W, (3, 3)");
  using planning::Scene;
  py::class_<Scene>(m, "Scene", "A validated scene file (docs/scene-file.md), in SI and W. Load with slender.load_scene().")
      .def_readonly("name", &Scene::name)
      .def_readonly("combustor", &Scene::combustor)
      .def_readonly("port", &Scene::port)
      .def_readonly("feed", &Scene::feed)
      .def_readonly("tool", &Scene::tool)
      .def_readonly("c_path", &Scene::c_path)
      .def_readonly("obstacles", &Scene::obstacles)
      .def_property_readonly("repair_patch_offset", [](const Scene& s) { return s.repair_patch.circumferential_offset; },
                             "Arc along the outer liner from above the tool at full insertion to the patch centre, "
                             "+ towards the tip [m]")
      .def_property_readonly("port_offset", &planning::port_offset, "Distance of the port axis from the engine axis [m]")
      .def("__repr__", [](const Scene& s) { return "<slender.Scene '" + s.name + "'>"; });
  m.def("load_scene", [](const std::optional<std::string>& path) { return io::load_scene(path ? *path : io::default_scene_path()); },
        py::arg("path") = py::none(),
        "Reads and validates a scene file (YAML, docs/scene-file.md); None: scenes/combustor.yaml of the data\n"
        "directory, as the CLI's --scene. Raises slender.ParseError naming file, line and key.");
  m.def("parse_scene", &io::parse_scene, py::arg("yaml_text"), py::arg("file_name") = "<string>",
        "A scene from the text of a scene file; file_name is what messages call it. Raises slender.ParseError.");
  m.def("default_scene_path", &io::default_scene_path, "The default scene file's path");
}

using LeastClearance = std::optional<Extreme<planning::Clearance>>;
// A summary's least clearance as Python sees it: the distance (None when nothing was measured),
// its step and the pair (step 0 and an empty Clearance then).
std::optional<double> clearance_distance(const LeastClearance& c) {
  return c ? std::optional<double>(c->value.distance) : std::nullopt;
}
int clearance_step(const LeastClearance& c) { return c ? c->step : 0; }
planning::Clearance clearance_where(const LeastClearance& c) { return c ? c->value : planning::Clearance{}; }

void bind_plan(py::module_& m) {
  using planning::Clearance;
  py::class_<Clearance>(m, "Clearance", "The least distance of the robot to the scene and where")
      .def_readonly("distance", &Clearance::distance, "[m]; negative: penetration")
      .def_readonly("surface", &Clearance::surface, "'port wall', 'outer liner', ... or an obstacle's name")
      .def_readonly("disk", &Clearance::disk, "Disk index (0 the base disk); -1 the feed tube")
      .def_readonly("is_backbone", &Clearance::is_backbone, "The tube between disk-1 and disk rather than the disk")
      .def_readonly("section", &Clearance::section, "0-based; -1 the feed tube")
      .def_property_readonly("robot_part", &Clearance::robot_part, "'disk 37 (section 5)', ... as the CLI names it");

  using S = planning::PlanSummary;
  using SP = S::StagePeak;
  py::class_<SP>(m, "StagePeak", "The largest tension of a stage ('body' or 'tip') over a plan")
      .def_readonly("stage", &SP::stage)
      .def_readonly("tension", &SP::tension, "[N]")
      .def_readonly("rated_load", &SP::rated_load, "Least rated load of the stage's cables [N]")
      .def_readonly("cable", &SP::cable)
      .def_readonly("step", &SP::step);
  py::class_<S>(m, "PlanSummary", "The largest values over a plan (steps are indices into the plan)")
      .def_readonly("feed_travel", &S::feed_travel, "[m]")
      .def_property_readonly("worst_deviation", [](const S& s) { return s.worst_deviation.value; }, "[m]")
      .def_property_readonly("worst_deviation_step", [](const S& s) { return s.worst_deviation.step; })
      .def_property_readonly("worst_deviation_disk", [](const S& s) { return s.worst_deviation.disk; })
      .def_readonly("worst_deviation_section", &S::worst_deviation_section, "0-based")
      .def_property_readonly("least_clearance", [](const S& s) { return clearance_distance(s.least_clearance); },
                             "[m]; None without steps")
      .def_property_readonly("least_clearance_step", [](const S& s) { return clearance_step(s.least_clearance); })
      .def_property_readonly("least_clearance_where", [](const S& s) { return clearance_where(s.least_clearance); })
      .def_property_readonly("least_loaded_clearance", [](const S& s) { return clearance_distance(s.least_loaded_clearance); },
                             "[m]; None without statics")
      .def_property_readonly("least_loaded_clearance_step", [](const S& s) { return clearance_step(s.least_loaded_clearance); })
      .def_property_readonly("least_loaded_clearance_where", [](const S& s) { return clearance_where(s.least_loaded_clearance); })
      .def_readonly("loaded_collision_steps", &S::loaded_collision_steps)
      .def_property_readonly("worst_loaded_deviation", [](const S& s) { return s.worst_loaded_deviation.value; }, "[m]")
      .def_property_readonly("worst_loaded_deviation_step", [](const S& s) { return s.worst_loaded_deviation.step; })
      .def_property_readonly("peak_wall_force", [](const S& s) { return s.peak_wall_force.value; }, "[N]")
      .def_property_readonly("peak_wall_force_step", [](const S& s) { return s.peak_wall_force.step; })
      .def_readonly("wall_steps", &S::wall_steps)
      .def_readonly("sticking_steps", &S::sticking_steps)
      .def_readonly("least_friction_fraction", &S::least_friction_fraction)
      .def_readonly("below_pretension_steps", &S::below_pretension_steps)
      .def_readonly("least_tension", &S::least_tension, "[N]")
      .def_readonly("least_tension_cable", &S::least_tension_cable)
      .def_readonly("peaks", &S::peaks, "Per stage, when statics were solved");

  py::class_<Plan, std::shared_ptr<Plan>>(
      m, "Plan",
      "An insertion or retraction plan: its status (not an exception when it stops) and every step as numpy\n"
      "arrays, n the number of steps, m the number with statics (statics_steps). Frames in W, SI.")
      .def_property_readonly("status", [](const Plan& p) { return std::string(planning::to_string(p.result.status)); },
                             "'complete', 'collision', ... as the CLI's JSON 'status'")
      .def_property_readonly("message", [](const Plan& p) { return p.result.message; },
                             "Why the planner stopped ('' when it did not)")
      .def_property_readonly("complete", [](const Plan& p) { return p.check.passed; },
                             "The status complete and every check passed (the JSON's 'complete')")
      .def_property_readonly("check_message", [](const Plan& p) { return p.check.message; },
                             "What failed ('' when complete): the JSON's 'message'")
      .def_property_readonly("partial", [](const Plan& p) { return !p.result.is_complete(); }, "The planner stopped early")
      .def_property_readonly("retraction", [](const Plan& p) { return p.result.retraction; })
      .def_property_readonly("full_feed", [](const Plan& p) { return p.result.full_feed; }, "Feed at full insertion [m]")
      .def_property_readonly("summary", [](const Plan& p) { return p.summary; })
      .def("__len__", [](const Plan& p) { return p.result.steps.size(); })
      .def_property_readonly("feed", [](const Plan& p) { return column_of(p.result.steps, [](const InsertionStep& s) { return s.feed; }); },
                             "(n,) [m]")
      .def_property_readonly("X_WB", &base_frames, "(n, 4, 4): the arm's base disk at each feed, in W")
      .def_property_readonly("configurations", &configurations, "(n, section_count, 2): (θ, φ) [rad] per section")
      .def_property_readonly("joint_angles",
                             [](const Plan& p) {
                               return rows_of(p.result.steps, p.planner->model().coordinate_count(),
                                                [](const InsertionStep& s) { return s.joint_angles; });
                             },
                             "(n, coordinate_count): the even split planned on [rad]")
      .def_property_readonly("max_deviation", [](const Plan& p) { return column_of(p.result.steps, [](const InsertionStep& s) { return s.max_deviation; }); },
                             "(n,) largest disk distance from the path [m]")
      .def_property_readonly("deviation_disk", [](const Plan& p) { return column_of<int>(p.result.steps, [](const InsertionStep& s) { return s.deviation_disk; }); })
      .def_property_readonly("clearance", [](const Plan& p) { return column_of(p.result.steps, [](const InsertionStep& s) { return s.clearance.distance; }); },
                             "(n,) least clearance to the scene of the shape measured [m]")
      .def_property_readonly("clearances", [](const Plan& p) {
                               std::vector<planning::Clearance> c;
                               for (const auto& s : p.result.steps) c.push_back(s.clearance);
                               return c;
                             }, "Per step, the least clearance with its surface and robot part")
      .def_property_readonly("p_WT", [](const Plan& p) { return rows_of(p.result.steps, 3, [](const InsertionStep& s) { return VectorX(s.p_WT); }); },
                             "(n, 3) tool position in W [m]")
      .def_property_readonly("shapes", [](const Plan& p) {
                               std::vector<std::string> v;
                               for (const auto& s : p.result.steps) v.emplace_back(planning::to_string(s.shape));
                               return v;
                             }, "Per step, what was measured: 'even split', 'predicted' or 'loaded'")
      .def_property_readonly("has_statics", [](const Plan& p) {
                               std::vector<bool> v;
                               for (const auto& s : p.result.steps) v.push_back(s.has_statics);
                               return v;
                             })
      .def_property_readonly("statics_steps", [](const Plan& p) {
                               return column_of<int>(statics_steps(p), [&p](const InsertionStep& s) {
                                 return static_cast<int>(&s - p.result.steps.data());
                               });
                             }, "(m,) indices of the steps with statics: the rows of the statics arrays")
      .def_property_readonly("tensions",
                             [](const Plan& p) {
                               return rows_of(statics_steps(p), p.planner->model().cable_count(), [](const InsertionStep& s) { return s.tensions; });
                             },
                             "(m, cable_count) input tensions [N]")
      .def_property_readonly("displacements",
                             [](const Plan& p) {
                               return rows_of(statics_steps(p), p.planner->model().cable_count(), [](const InsertionStep& s) { return s.displacements; });
                             },
                             "(m, cable_count) motor displacements [m], + pulling in")
      .def_property_readonly("statics_joint_angles",
                             [](const Plan& p) {
                               return rows_of(statics_steps(p), p.planner->model().coordinate_count(),
                                                   [](const InsertionStep& s) { return s.statics_joint_angles; });
                             },
                             "(m, coordinate_count) the statics' joint split: the loaded arm [rad]")
      .def_property_readonly("loaded_clearance",
                             [](const Plan& p) {
                               return column_of(statics_steps(p), [](const InsertionStep& s) { return s.loaded_clearance.distance; });
                             },
                             "(m,) least clearance of the loaded arm [m]")
      .def_property_readonly("friction_fraction",
                             [](const Plan& p) {
                               return column_of(statics_steps(p), [](const InsertionStep& s) { return s.friction_fraction; });
                             },
                             "(m,) friction's share of its sliding limit (1: sliding)")
      .def_property_readonly("wall_force",
                             [](const Plan& p) {
                               return column_of(statics_steps(p), [](const InsertionStep& s) { return s.wall_force; });
                             },
                             "(m,) the port wall's largest push on a disk [N] (port_contact)")
      .def_property_readonly("friction", &friction_of, "(m lists of cable_count) each cable's friction direction")
      .def("summary_json",
           [](const Plan& p) { return json_to_python(io::plan_summary_to_json(p.planner->model(), p.result, p.summary)); },
           "The plan's summary as `slender navigate --json` gives it (slender.plan/1), a dict")
      .def("to_json", [](const Plan& p) { return json_to_python(io::plan_to_json(p.planner->model(), p.result, p.summary)); },
           "The summary and every step as `navigate --out` writes insertion.json, a dict")
      .def("__repr__", [](const Plan& p) {
        return fmt::format("<slender.Plan {}: {}, {} steps>", p.result.retraction ? "retraction" : "insertion",
                           planning::to_string(p.result.status), p.result.steps.size());
      });
}

void bind_reach(py::module_& m) {
  using planning::WorkSite;
  py::class_<WorkSite>(m, "WorkSite", "The body at full insertion, where the tool is placed from")
      .def_readonly("feed", &WorkSite::feed, "[m]")
      .def_property_readonly("configuration", [](const WorkSite& w) { return sections_to_array(w.configuration); },
                             "(section_count, 2): (θ, φ) [rad]")
      .def_readonly("p_WT", &WorkSite::p_WT, "The tool in W [m]")
      .def_readonly("heading_W", &WorkSite::heading_W, "The arm's heading at the tool (the path's end tangent)");
  using planning::ReachTarget;
  py::class_<ReachTarget>(m, "ReachTarget", "A point on a liner and the surface normal into the annulus, in W")
      .def(py::init([](const Vector3& point_W, const Vector3& normal_W) { return ReachTarget{point_W, normal_W}; }),
           py::arg("point_W"), py::arg("normal_W"))
      .def_readonly("point_W", &ReachTarget::point_W, "[m]")
      .def_readonly("normal_W", &ReachTarget::normal_W);
  using R = planning::ReachResult;
  py::class_<R>(m, "ReachResult", "One tool placement, judged on the loaded arm")
      .def_property_readonly("status", [](const R& r) { return std::string(planning::to_string(r.status)); },
                             "'reached', 'out of reach', 'not held' or 'collision', as the CLI's JSON")
      .def_property_readonly("success", &R::is_success)
      .def_readonly("reached", &R::reached)
      .def_readonly("held", &R::held)
      .def_readonly("clear", &R::clear)
      .def_readonly("position_error", &R::position_error, "Nozzle to its goal (loaded) [m]")
      .def_readonly("angle_error", &R::angle_error, "Tool z to -normal [rad]")
      .def_readonly("statics_offset", &R::statics_offset, "What the statics' split moves the nozzle from the even split [m]")
      .def_property_readonly("configuration", [](const R& r) { return sections_to_array(r.configuration); },
                             "(section_count, 2): (θ, φ) [rad]; the tip sections' are the answer")
      .def_property_readonly("X_WT", [](const R& r) { return matrix_of(r.X_WT); }, "(4, 4) tool frame (loaded) in W")
      .def_readonly("p_nozzle_W", &R::p_nozzle_W, "[m]")
      .def_readonly("clearance", &R::clearance, "Of the arm at the pose; None when not checked")
      .def_readonly("peak_tension", &R::peak_tension, "[N]")
      .def_readonly("peak_cable", &R::peak_cable)
      .def_readonly("statics", &R::statics, "The last inverse statics solved")
      .def_readonly("has_statics", &R::has_statics)
      .def_readonly("starts", &R::starts)
      .def_readonly("iterations", &R::iterations)
      .def_readonly("statics_solves", &R::statics_solves)
      .def_readonly("message", &R::message, "Why not, when not")
      .def("to_json", [](const R& r) { return json_to_python(io::reach_to_json(r)); },
           "As `slender reach --json` (slender.reach/1), a dict");
  using PP = planning::PatchPoint;
  py::class_<PP>(m, "PatchPoint", "One grid point of the repair patch and its placement")
      .def_readonly("target", &PP::target)
      .def_readonly("result", &PP::result)
      .def_readonly("axial", &PP::axial, "From the patch centre along the engine axis [m]")
      .def_readonly("circumferential", &PP::circumferential, "From the patch centre along the liner [m]");
  using PM = planning::PatchMap;
  py::class_<PM>(m, "PatchMap", "The repair patch's grid (row-major: axial outer, circumferential inner)")
      .def_readonly("points", &PM::points)
      .def_readonly("reachable", &PM::reachable, "Points reached and held")
      .def_readonly("size", &PM::size, "[m]")
      .def_readonly("offset", &PM::offset, "Of the centre along the liner [m]")
      .def("to_json", [](const PM& p) { return json_to_python(io::patch_to_json(p)); },
           "As `slender reach --patch --json` (slender.reach-patch/1), a dict");
}

void bind_planner(py::module_& m) {
  py::class_<Planner, std::shared_ptr<Planner>>(
      m, "Planner",
      "A robot in a scene, its path, the scene's distance checker and the insertion planner on them\n"
      "(planning::make_planning), built once. Immutable; its progress callback is not shared between threads.")
      .def(py::init([](const Robot& robot, const std::optional<planning::Scene>& scene,
                       const std::optional<MatrixX>& waypoints_W, const std::optional<std::string>& path_csv,
                       double step, const std::optional<double>& payload_kg, bool with_statics, int statics_every,
                       bool port_contact, const std::optional<std::string>& port_wall, const std::string& follow,
                       const std::optional<double>& final_feed, bool midline_c, const py::object& progress) {
             return make_planner(robot, scene, waypoints_W, path_csv, step, payload_kg, with_statics, statics_every,
                                 port_contact, port_wall, follow, final_feed, midline_c, progress);
           }),
           py::arg("robot"), py::arg("scene") = py::none(), py::kw_only(), py::arg("waypoints_W") = py::none(),
           py::arg("path_csv") = py::none(), py::arg("step") = 0.001, py::arg("payload_kg") = py::none(),
           py::arg("with_statics") = true, py::arg("statics_every") = 1, py::arg("port_contact") = false,
           py::arg("port_wall") = py::none(), py::arg("follow") = "even", py::arg("final_feed") = py::none(), py::arg("midline_c") = false,
           py::arg("progress") = py::none(),
           "As the CLI's navigate flags, in SI: scene (None: scenes/combustor.yaml); waypoints_W (n, 3) in W [m]\n"
           "or path_csv (x_mm,y_mm,z_mm) instead of the scene's path; step [m] (≥ 5e-5); payload_kg (None: the\n"
           "scene's tool mass); with_statics; statics_every (steps); port_contact; port_wall 'rim' (None: the default) or 'penalty'\n"
           "(--port-wall); follow 'even' or 'loaded';\n"
           "final_feed [m] (None: full insertion); midline_c (the C on the liner mid-line); progress: called as\n"
           "progress(step, step_count) with the GIL held. Raises slender.InvalidArgument / ParseError.")
      .def_property_readonly("robot",
                             [](const std::shared_ptr<Planner>& p) {
                               // The robot mounted on the feed at feed 0, kept alive by the planner.
                               return Robot{std::shared_ptr<const model::RobotModel>(p->setup, &p->planner().model()), ""};
                             },
                             "The robot mounted on the feed at feed 0 (its base the feed's, not the robot file's)")
      .def_property_readonly("scene", [](const Planner& p) { return p.setup->scene; })
      .def_property_readonly("full_feed", [](const Planner& p) { return p.planner().full_feed(); }, "[m]")
      .def_property_readonly("path_length", [](const Planner& p) { return p.setup->path.length(); }, "[m]")
      .def("path_point", [](const Planner& p, double sigma) { return p.setup->path.point(sigma); }, py::arg("sigma"),
           "The path at arc length sigma [m], in W [m]")
      .def("X_WB", [](const Planner& p, double feed) { return matrix_of(p.planner().X_WB(feed)); }, py::arg("feed"),
           "(4, 4) the base disk at feed [m], in W")
      .def("disk_frames",
           [](const Planner& p, double feed, const VectorX& q) {
             return stack_of(p.planner().disk_frames(feed, checked_joint_angles(p.planner().model(), q, "q")));
           },
           py::arg("feed"), py::arg("q"), "(disk_count, 4, 4) every disk frame in W at feed [m] and joint angles q [rad]")
      .def("clearance",
           [](const Planner& p, const py::array_t<double>& X_WD) {
             const auto a = X_WD.unchecked<3>();
             if (a.shape(1) != 4 || a.shape(2) != 4 || a.shape(0) != p.planner().model().joint_count() + 1)
               throw InvalidArgument(fmt::format("X_WD: expected an array of shape ({}, 4, 4)", p.planner().model().joint_count() + 1));
             std::vector<Isometry3> frames(static_cast<size_t>(a.shape(0)));
             for (py::ssize_t i = 0; i < a.shape(0); ++i)
               for (int r = 0; r < 4; ++r)
                 for (int c = 0; c < 4; ++c) frames[static_cast<size_t>(i)].matrix()(r, c) = a(i, r, c);
             return p.planner().checker().clearance(frames);
           },
           py::arg("X_WD"), "The least clearance to the scene of the disk frames X_WD (disk_count, 4, 4) in W")
      .def("insert", &insert, "Feed 0 → full insertion (or final_feed): a Plan")
      .def("retract", &retract, py::arg("insertion"),
           "The insertion's shapes in reverse, statics re-solved with the friction of retraction: a Plan")
      .def("work_site", &work_site, py::arg("plan") = py::none(),
           "The body at full insertion: at plan's last step, or of a fresh insert()")
      .def(
          "liner_target",
          [](const Planner& p, const Vector3& point_W, double tolerance) {
            return planning::liner_target(p.setup->scene.combustor, point_W, tolerance,
                                          fmt::format("point_W {},{},{}", point_W.x(), point_W.y(), point_W.z()));
          },
          py::arg("point_W"), py::arg("tolerance") = 0.001,
          "A reach target at a point on a liner in W [m] (within tolerance [m] of its surface), its normal the\n"
          "nearer liner's into the annulus. Raises slender.InvalidArgument for a point not on a liner.")
      .def("reach", &reach, py::arg("target") = py::none(), py::kw_only(), py::arg("site") = py::none(),
           py::arg("patch_offset") = py::none(),
           "Tool placement with the body at the work site (None: a fresh insert()'s), as `slender reach`: target\n"
           "a ReachTarget (None: the repair patch's centre, patch_offset [m] along the liner, None: the scene's).\n"
           "The CLI plans the work site without statics: Planner(..., with_statics=False).")
      .def("patch_targets", &patch_targets, py::arg("site"), py::arg("size") = 0.040, py::arg("points") = 5,
           py::arg("offset") = py::none(), "The repair patch's grid of ReachTargets (size [m], points a side)")
      .def("map_patch", &map_patch, py::arg("site") = py::none(), py::kw_only(), py::arg("size") = 0.040,
           py::arg("points") = 5, py::arg("offset") = py::none(), py::arg("progress") = py::none(),
           "Every grid point of the repair patch placed, as `slender reach --patch`: a PatchMap. progress(i, n)\n"
           "after each point, with the GIL held.");
}

}  // namespace

void bind_planning(py::module_& m) {
  bind_scene(m);
  bind_plan(m);
  bind_reach(m);
  bind_planner(m);
}

}  // namespace slender::python
