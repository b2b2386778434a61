#pragma once
// Shared set-up of the planning commands (navigate, reach, mission): scene, path, planner options,
// the repair patch's flags.
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli.hpp"
#include "slender/core/error.hpp"
#include "slender/core/paper.hpp"
#include "slender/core/units.hpp"
#include "slender/io/scene_file.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/path.hpp"
#include "slender/planning/setup.hpp"
#include "slender/planning/trajectory.hpp"

namespace slender::cli {

struct PlanningOptions {
  RobotOptions robot;
  std::string scene_path;  ///< empty: scenes/combustor.yaml
  std::string path_csv;    ///< waypoints instead of the scene's path
  double step_mm = units::m_to_mm(planning::InsertionOptions{}.step);
  double statics_every_mm = step_mm;  // every step (the whole default insertion: about 4 s)
  bool no_statics = false;
  bool port_contact = false;  ///< the port's wall carries the loaded arm in the statics
  /// how: rim (statics::Wall, the default) or penalty (statics::Channel); empty: not given
  std::string port_wall;
  std::string follow = "even";  ///< the shape planned on: "even" (split) or "loaded" (the statics')
  double feed_speed_mm_s = units::m_to_mm(planning::TrajectoryOptions{}.feed_speed);
  double max_cable_speed_mm_s = units::m_to_mm(planning::TrajectoryOptions{}.max_cable_speed);
  double rate_hz = planning::TrajectoryOptions{}.rate;
  double to_feed_mm = std::numeric_limits<double>::quiet_NaN();  ///< NaN: full insertion
  std::function<void(int, int)> progress;  ///< the planner's, when set by the command
  bool midline_c = false;  ///< plan the C on the liner mid-line whatever the scene's c_path offset
  double payload_g = std::numeric_limits<double>::quiet_NaN();  ///< NaN: the scene's tool mass
};

/// The finest feed step the planners take [mm]. Each step re-solves the tip-following (and the
/// statics), so the cost grows as 1/step: 0.05 mm is already about 16 000 steps on the default
/// 800 mm insertion (minutes). Finer steps resolve nothing more: a 0.05 mm feed moves a joint by
/// about 1e-4 rad, below the model's accuracy and the feed stage's positioning (docs/cli.md).
inline constexpr double kMinStepMm = 0.05;

/// Which planning flags a command offers: only the ones it uses.
enum class PlanningFlags {
  Placement,   ///< reach: the body at full insertion, its own statics — robot, scene, path, feed, payload
  Motion,      ///< navigate, mission: also the step, the statics, the port contact, the trajectory
  ClosedLoop,  ///< control insert: Motion without --no-statics and --statics-every-mm (statics every step)
};

/// The flags of the planning commands (`flags`: which ones, above).
inline void add_planning_options(CLI::App& app, PlanningOptions& o, PlanningFlags flags = PlanningFlags::Motion) {
  add_robot_options(app, o.robot);
  app.add_option("--scene", o.scene_path, "Scene file (YAML); default: scenes/combustor.yaml");
  app.add_option("--path-csv", o.path_csv, "Waypoints (CSV with x_mm,y_mm,z_mm in W) instead of the scene's path");
  app.add_option("--to-feed-mm", o.to_feed_mm, "Stop the insertion at this feed [mm] (default: full insertion)")
      ->check(positive());
  app.add_option("--payload-g", o.payload_g,
                 fmt::format("Payload at the tool in the statics [g] (default: the scene's tool mass, {:g} g)",
                             units::kg_to_g(paper::kToolMass)))
      ->check(non_negative());
  if (flags == PlanningFlags::Placement) return;
  app.add_option("--step-mm", o.step_mm,
                 fmt::format("Feed step [mm], at least {:g} mm (finer resolves nothing more and takes minutes)",
                             kMinStepMm))
      ->check(at_least(kMinStepMm));
  if (flags == PlanningFlags::Motion) {
    app.add_option("--statics-every-mm", o.statics_every_mm,
                   "Solve the tensions every this many mm of feed (and at the end); the trajectory interpolates between")
        ->check(positive());
    app.add_flag("--no-statics", o.no_statics, "Shapes and clearances only");
  }
  app.add_flag("--port-contact,!--no-port-contact", o.port_contact,
               "The port's wall carries the loaded arm in the statics: a disk pressing on it is pushed back instead of "
               "passing through (docs/planning.md); --no-port-contact: the statics sees no wall")
      ->capture_default_str();
  app.add_option("--port-wall", o.port_wall,
                 "How the port's wall is in the statics (with --port-contact): rim (the default: rigid contacts on "
                 "the part of each disk's rim inside the bore, and the entry's and mouth's edges on the backbone) or "
                 "penalty (a spring on the disk centres from 0.2 mm inside the clearance, fading past the mouth; "
                 "the model before session 13), docs/planning.md")
      ->check(CLI::IsMember({"penalty", "rim"}));
  app.add_option("--follow", o.follow,
                 "The shape the path is followed with: even (the kinematics' even split; the loaded arm is "
                 "reported beside it) or loaded (the statics' shape; experimental, docs/planning.md)")
      ->check(CLI::IsMember({"even", "loaded"}));
  app.add_option("--feed-speed-mm-s", o.feed_speed_mm_s, "Nominal feed speed [mm/s]")->check(positive());
  app.add_option("--max-cable-speed-mm-s", o.max_cable_speed_mm_s, "Motor speed limit of every cable [mm/s]")
      ->check(positive());
  app.add_option("--rate-hz", o.rate_hz, "Trajectory sample rate [Hz]")->check(positive());
}

using planning::PlanningSetup;

/// The robot, the scene and the path of the flags, and the planner on them (planning/setup.hpp).
/// @throws InvalidArgument for a file that cannot be read, a flag at odds with another, or a
/// --to-feed-mm beyond the full insertion.
inline std::unique_ptr<PlanningSetup> make_planning(const PlanningOptions& o, std::ostream& err) {
  model::RobotModel robot = load_model(o.robot);
  planning::Scene scene = io::load_scene(o.scene_path.empty() ? io::default_scene_path() : o.scene_path);
  if (o.midline_c) {
    scene.c_path.offset = 0.0;
    scene.c_path.auto_offset = false;
  }
  // --payload-g replaces the scene's tool mass everywhere it is carried (the insertion's statics,
  // the reach solves, the reports); 0 is the bare arm.
  if (!std::isnan(o.payload_g)) scene.tool.mass = units::g_to_kg(o.payload_g);
  warn_if_weightless(robot, scene.tool.mass,
                     std::isnan(o.payload_g) ? fmt::format("the scene's tool mass ({:g} g)", units::kg_to_g(scene.tool.mass))
                                             : fmt::format("--payload-g {:g}", o.payload_g),
                     "", err);
  planning::check_robot_fits(scene, robot);  // before the waypoint file is read, as make_planning() would
  std::optional<planning::Path> path;
  if (!o.path_csv.empty()) path = io::load_waypoint_path(o.path_csv);
  planning::InsertionOptions io;
  io.step = units::mm_to_m(o.step_mm);
  io.payload_mass = scene.tool.mass;
  io.with_statics = !o.no_statics;
  io.follow_loaded_shape = o.follow == "loaded";
  io.port_contact = o.port_contact;
  io.port_wall = o.port_wall == "penalty" ? planning::PortWall::Penalty : planning::PortWall::Rim;
  if (!o.port_wall.empty() && !o.port_contact)
    throw InvalidArgument(fmt::format("--port-wall {} needs --port-contact (the port's wall in the statics)", o.port_wall));
  if (o.port_contact && o.no_statics)
    throw InvalidArgument("--port-contact needs the statics: drop --no-statics, or give --no-port-contact (on by default for mission)");
  if (io.follow_loaded_shape && o.no_statics)
    throw InvalidArgument("--follow loaded needs the statics: drop --no-statics");
  io.statics_every = std::max(1, static_cast<int>(std::lround(o.statics_every_mm / o.step_mm)));
  io.final_feed = units::mm_to_m(o.to_feed_mm);
  io.progress = o.progress;
  auto s = planning::make_planning(std::move(robot), std::move(scene), std::move(path), io);
  if (const auto& c = s->c_offset_choice)
    err << fmt::format("slender: c_path.offset_mm auto: {:.1f} mm, the loaded tool's mean sag along the mid-line C "
                       "({} solves at {:.0f}–{:.0f} mm of feed, {:.1f}–{:.1f} mm)\n",
                       units::m_to_mm(c->offset), c->samples, units::m_to_mm(c->from_feed), units::m_to_mm(c->to_feed),
                       units::m_to_mm(c->least_sag), units::m_to_mm(c->largest_sag));
  if (!std::isnan(o.to_feed_mm) && units::mm_to_m(o.to_feed_mm) > s->planner->full_feed() + 1e-9)
    throw InvalidArgument(fmt::format("--to-feed-mm {:.1f} is beyond the full insertion at {:.1f} mm", o.to_feed_mm,
                                      units::m_to_mm(s->planner->full_feed())));
  return s;
}

inline planning::TrajectoryOptions trajectory_options(const PlanningOptions& o) {
  planning::TrajectoryOptions t;
  t.feed_speed = units::mm_to_m(o.feed_speed_mm_s);
  t.max_cable_speed = units::mm_to_m(o.max_cable_speed_mm_s);
  t.rate = o.rate_hz;
  return t;
}

/// The patch centre's offset along the liner: the flag's [mm] when given, else the scene's.
/// @throws InvalidArgument for an offset beyond half the outer liner's circumference.
inline double patch_offset(const planning::Scene& scene, const std::optional<double>& offset_mm) {
  if (!offset_mm) return scene.repair_patch.circumferential_offset;
  const double half_round = units::kPi * scene.combustor.outer_radius();
  const double offset = units::mm_to_m(*offset_mm);
  if (!(std::abs(offset) <= half_round))
    throw InvalidArgument(fmt::format("--patch-offset-mm {} must lie within half the outer liner's circumference "
                                      "(±{:.1f} mm)", *offset_mm, units::m_to_mm(half_round)));
  return offset;
}

}  // namespace slender::cli
