#include "slender/planning/insertion.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/statics/solvers.hpp"
#include "slender/statics/walls.hpp"

namespace slender::planning {

namespace {

/// A round of the loaded-shape iteration with less clearance than this counts as colliding [m].
constexpr double kRoundMargin = 0.0001;
/// The port's wall as a penalty channel (PortWall::Penalty): its stiffness [N/m] and how far inside
/// the measured clearance it starts to push [m] (20 N before a disk's centre reaches the
/// clearance the checker measures).
constexpr double kPortWallStiffness = 1e5;
constexpr double kPortContactAllowance = 0.0002;
/// The port's rim wall (PortWall::Rim) stands this far inside the bore
/// the checker measures [m]: the wall's gap function (statics/walls.hpp) is exact for a disk square
/// to the bore and short by at most r²·sin²α/(2ρ) for one tilted by α, 1 µm at the 0.01 rad the
/// disks tilt in the port; and a contact converges to |g| ≤ 1e-9 m. So a disk resting on it is
/// measured clear, not a few tenths of a micrometre into the wall.
constexpr double kPortWallAllowance = 0.00001;

/// The combustor's walls as the statics holds them (walls in, either port model), in the carriage's
/// frame F at `feed`: the outer liner (the disks stay inside it, but for those in the port's hole
/// through it), the inner liner (outside it) and the two axial walls, each kPortWallAllowance
/// inside the surface the checker measures. The checker also measures the backbone between two
/// disks as a capsule of the disks' radius on their chord; against the convex inner liner that
/// chord dips below the disks' arc by up to ℓ²/(8·R_i) (12 µm for a 6.875 mm segment at 514 mm),
/// so the inner liner stands that much further out.
std::vector<statics::Wall> combustor_walls(const Scene& scene, const FeedMount& mount, double feed,
                                           double longest_segment, double disk_radius) {
  const Combustor& cb = scene.combustor;
  const Port& port = scene.port;
  const Vector3 axis_point_F = mount.to_F(cb.axis_point_W, feed);
  std::vector<statics::Wall> walls;
  statics::Wall outer;
  outer.name = "outer liner";
  outer.shape = statics::WallShape::InsideCylinder;
  outer.point_W = axis_point_F;
  outer.direction_W = cb.axis_direction_W;
  outer.radius = cb.outer_radius() - kPortWallAllowance;
  // A disk with its centre within the port's radius plus its own of the port's axis is in the
  // hole's footprint (the bore, the mouth's ring and the checker's in-channel points hold it).
  outer.hole_point_W = mount.to_F(port.entry_W, feed);
  outer.hole_direction_W = port.direction_W;
  outer.hole_radius = 0.5 * port.diameter + disk_radius;
  walls.push_back(outer);
  statics::Wall inner = outer;
  inner.name = "inner liner";
  inner.shape = statics::WallShape::OutsideCylinder;
  inner.radius = cb.inner_radius() + kPortWallAllowance + longest_segment * longest_segment / (8 * cb.inner_radius());
  inner.hole_radius = 0.0;
  walls.push_back(inner);
  for (const int side : {1, -1}) {
    statics::Wall axial;
    axial.name = side > 0 ? "front axial wall" : "rear axial wall";
    axial.shape = statics::WallShape::Plane;
    // The normal points into the free side: from the front wall (+axis) back towards the axis point.
    axial.direction_W = -side * cb.axis_direction_W;
    axial.point_W = axis_point_F + side * (0.5 * cb.axial_depth - kPortWallAllowance) * cb.axis_direction_W;
    walls.push_back(axial);
  }
  return walls;
}

std::string mm(double m) { return fmt::format("{:.1f} mm", units::m_to_mm(m)); }

}  // namespace

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Complete: return "complete";
    case PlanStatus::Collision: return "collision";
    case PlanStatus::RatedLoadExceeded: return "rated load exceeded";
    case PlanStatus::JointLimit: return "joint beyond its interlock";
    case PlanStatus::StaticsFailed: return "statics did not converge";
  }
  return "?";
}

const char* to_string(InsertionStep::Shape shape) {
  switch (shape) {
    case InsertionStep::Shape::EvenSplit: return "even split";
    case InsertionStep::Shape::Predicted: return "predicted";
    case InsertionStep::Shape::Loaded: return "loaded";
  }
  return "?";
}

void InsertionOptions::validate() const {
  if (!(step > 0.0) || step > 0.05) throw InvalidArgument("insertion: the feed step must be in (0, 50] mm");
  if (!(payload_mass >= 0.0)) throw InvalidArgument("insertion: the payload must not be negative");
  if (max_iterations < 1) throw InvalidArgument("insertion: max_iterations must be at least 1");
  if (statics_every < 1) throw InvalidArgument("insertion: statics_every must be at least 1");
  if (!(step_tolerance > 0.0)) throw InvalidArgument("insertion: step_tolerance must be positive");
  if (!(shape_tolerance > 0.0)) throw InvalidArgument("insertion: shape_tolerance must be positive");
  if (shape_rounds < 0) throw InvalidArgument("insertion: shape_rounds must not be negative");
  if (port_contact && !with_statics) throw InvalidArgument("insertion: the port's wall in the statics needs the statics");
  statics.validate();
}

InsertionPlanner::InsertionPlanner(const model::RobotModel& robot, const Scene& scene, Path path,
                                   const DistanceChecker& checker, InsertionOptions options)
    : scene_(scene), path_(std::move(path)), checker_(checker), options_(std::move(options)) {
  options_.validate();
  if (options_.follow_loaded_shape && !options_.with_statics)
    throw InvalidArgument("insertion: following the loaded shape needs the statics");
  // The joint model of the loaded shape (see the header).
  options_.statics.sum_sensitivity = options_.follow_loaded_shape;
  check_robot_fits(scene_, robot);
  TipFollowingOptions following;
  following.max_iterations = options_.max_iterations;
  following.step_tolerance = options_.step_tolerance;
  follower_ = TipFollower(FeedMount(robot, path_), path_, scene_.port, following);
    full_feed_ = path_.length() - model().total_length();
  if (!(full_feed_ > 0.0)) throw InvalidArgument("insertion: the path is shorter than the arm");
  if (path_.pieces().front().length < full_feed_ - 1e-9)
    throw InvalidArgument(fmt::format("insertion: the feed moves the base straight for {}, but the path's first "
                                      "straight piece is only {} long", mm(full_feed_), mm(path_.pieces().front().length)));
}

VectorX InsertionPlanner::joints_of(const VectorX& x) const {
  return follower_.split().joints(x);
}

kinematics::SectionConfiguration InsertionPlanner::configuration_of(const VectorX& x) const {
  return kinematics::configuration_from_numbers(model(), x);
}

JointModel InsertionPlanner::loaded_model(const VectorX& x, const statics::StaticsResult& statics) const {
  if (statics.sum_sensitivity.rows() != model().coordinate_count() || statics.sum_sensitivity.cols() != model().dof())
    throw InvalidArgument("insertion: the statics result carries no section-sum sensitivity");
  return {statics.joint_angles, x, statics.sum_sensitivity};
}

statics::Load InsertionPlanner::step_load(double feed) const {
  statics::Load load;
  load.payload_mass = options_.payload_mass;
  if (!options_.port_contact) return load;
  const Port& port = scene_.port;
  if (options_.port_wall == PortWall::Penalty) {
    // The port's wall carries the arm: a disk centre pressing on it is pushed back (in the
    // carriage's frame F, as the follow objective sees the port). It pushes from a little
    // inside the clearance the checker measures, so that a disk held by up to
    // kPortWallStiffness·kPortContactAllowance stays clear of the wall; past the mouth the push
    // fades over one segment, the edge carrying the backbone there.
    statics::Channel wall;
    wall.entry_W = mount().to_F(port.entry_W, feed);
    wall.direction_W = port.direction_W;
    wall.length = port.length;
    wall.free_radius = std::max(0.0, 0.5 * port.diameter - 0.5 * model().outer_diameter() - kPortContactAllowance);
    wall.stiffness = kPortWallStiffness;
    wall.mouth_taper = follower_.longest_segment();
    load.channels.push_back(wall);
    return load;
  }
  // The port's bore as a rigid wall on the disks' rims (statics::Wall, a unilateral contact of
  // the engine's active set), in the carriage's frame F (FeedMount), as the follow objective sees
  // the port. It holds every disk some part of which is inside the bore, which reaches to where it
  // meets the outer liner: past the port's length by up to port_mouth_reach on its deepest side,
  // taken all round (the liner's tilt across the mouth is a few tenths of a millimetre).
  const double bore_length = port.length + port_mouth_reach(scene_);
  statics::Wall bore;
  bore.name = "port wall";
  bore.shape = statics::WallShape::InsideCylinder;
  bore.point_W = mount().to_F(port.entry_W, feed);
  bore.direction_W = port.direction_W;
  bore.radius = 0.5 * port.diameter - kPortWallAllowance;
  bore.axial_begin = 0.0;
  bore.axial_end = bore_length;
  load.walls.push_back(bore);
  // Its two edges, the entry's and the mouth's, hold the backbone between the last disk on one
  // side and the first on the other.
  statics::Wall entry = bore;
  entry.name = "port entry";
  entry.shape = statics::WallShape::Ring;
  load.walls.push_back(entry);
  statics::Wall mouth = entry;
  mouth.name = "port mouth";
  mouth.point_W = bore.point_W + bore_length * port.direction_W;
  load.walls.push_back(mouth);
  return load;
}

std::vector<statics::Wall> InsertionPlanner::scene_walls(double feed) const {
  if (!options_.port_contact) return {};
  return combustor_walls(scene_, mount(), feed, follower_.longest_segment(), 0.5 * model().outer_diameter());
}

std::optional<statics::StaticsResult> InsertionPlanner::statics_continuation(
    const InsertionStep& from, const statics::StaticsResult& from_solution, const InsertionStep& to,
    const std::vector<statics::FrictionDirection>& directions, statics::Workspace& workspace) const {
  // Where a disk comes onto the port's wall the residual has a kink, and Newton from the last
  // step's solution can stall although the equilibrium is there: walk to it from the last step
  // in sub-steps of feed and configuration, each warm-started from the one before.
  statics::Options sub_step_options = options_.statics;
  sub_step_options.pseudo_time_steps = 0;  // solve_step_statics' last attempt has them
  auto solve_at = [&](double l, const statics::StaticsResult& start) {
    const VectorX x = from.numbers + l * (to.numbers - from.numbers);
    return statics::solve_inverse(model(), configuration_of(x), step_load(from.feed + l * (to.feed - from.feed)),
                                  directions, sub_step_options, &start, &workspace);
  };
  // Which walk gets there differs from step to step (the split among a section's joints is
  // ill-conditioned, docs/statics.md): even quarters first, then sixteenths, then strides that
  // halve where a sub-step fails.
  for (const int parts : {4, 16}) {
    statics::StaticsResult current = from_solution;
    bool ok = true;
    for (int i = 1; i <= parts && ok; ++i) {
      statics::StaticsResult next = solve_at(static_cast<double>(i) / parts, current);
      ok = next.is_converged();
      current = std::move(next);
    }
    if (ok) return current;
  }
  constexpr double kSmallest = 1.0 / 64;
  statics::StaticsResult current = from_solution;
  double at = 0.0, stride = 0.25;
  while (at < 1.0) {
    const double next = std::min(1.0, at + stride);
    statics::StaticsResult solved = solve_at(next, current);
    if (!solved.is_converged()) {
      if (stride <= kSmallest) return std::nullopt;
      stride /= 2;
      continue;
    }
    current = std::move(solved);
    at = next;
    stride = std::min(0.25, 2 * stride);
  }
  return current;
}

InsertionPlanner::StaticsFallback InsertionPlanner::walk_from(const InsertionStep* from,
                                                              const statics::StaticsResult& from_solution,
                                                              const InsertionStep& to,
                                                              statics::Workspace& workspace) const {
  if (!from || !options_.port_contact) return {};
  return [this, from, &from_solution, &to, &workspace](const std::vector<statics::FrictionDirection>& d) {
    return statics_continuation(*from, from_solution, to, d, workspace);
  };
}

double InsertionPlanner::shape_cost(double feed, const VectorX& q) const {
  return follower_.cost(feed, mount().disk_frames_F(q));
}

void InsertionPlanner::set_configuration(double feed, const VectorX& x, InsertionStep& step) const {
  step.feed = feed;
  step.X_WB = mount().X_WB(feed);
  step.numbers = x;
  step.configuration = configuration_of(x);
  step.joint_angles = joints_of(x);
}

InsertionPlanner::Deviation InsertionPlanner::deviation_of(const std::vector<Isometry3>& X_WD, double feed) const {
  Deviation dev;
  double sum = 0;
  for (size_t i = 0; i < X_WD.size(); ++i) {
    const double d = path_.distance(X_WD[i].translation(), feed + disk_arcs()[i], 0.08);
    sum += d * d;
    if (d > dev.max) {
      dev.max = d;
      dev.disk = static_cast<int>(i);
      dev.section = i == 0 ? 0 : model().joints()[i - 1].section;
    }
  }
  dev.rms = std::sqrt(sum / static_cast<double>(X_WD.size()));
  return dev;
}

void InsertionPlanner::measure(const std::vector<Isometry3>& X_WD, InsertionStep& step) const {
  const Deviation dev = deviation_of(X_WD, step.feed);
  step.max_deviation = dev.max;
  step.deviation_disk = dev.disk;
  step.deviation_section = dev.section;
  step.rms_deviation = dev.rms;
  step.p_WT = (X_WD.back() * model().X_LT()).translation();
  step.clearance = checker_.clearance(X_WD);
}

bool InsertionPlanner::measure_and_check(InsertionStep& step, const VectorX& x, const JointModel* predicted,
                                         InsertionResult& result) const {
  std::vector<Isometry3> loaded_frames;
  if (step.has_statics) loaded_frames = mount().disk_frames(step.feed, step.statics_joint_angles);
  if (step.has_statics && options_.follow_loaded_shape) {
    // The shape followed is the loaded one: one measurement serves both.
    step.shape = InsertionStep::Shape::Loaded;
    measure(loaded_frames, step);
    step.loaded_clearance = step.clearance;
    step.loaded_deviation = step.max_deviation;
    step.loaded_deviation_disk = step.deviation_disk;
  } else {
    if (predicted && options_.follow_loaded_shape) {
      step.shape = InsertionStep::Shape::Predicted;
      measure(mount().disk_frames(step.feed, joints(*predicted, x)), step);
    } else {
      step.shape = InsertionStep::Shape::EvenSplit;
      measure(mount().disk_frames(step.feed, step.joint_angles), step);
    }
    if (step.has_statics) {
      step.loaded_clearance = checker_.clearance(loaded_frames);
      const Deviation dev = deviation_of(loaded_frames, step.feed);
      step.loaded_deviation = dev.max;
      step.loaded_deviation_disk = dev.disk;
    }
  }
  if (step.clearance.distance >= options_.collision_clearance) return true;
  result.status = PlanStatus::Collision;
  result.message = fmt::format("step {} (feed {}){}: collision of the {} with the {}: clearance {:.3f} mm", step.index,
                               mm(step.feed), result.retraction ? " of the retraction" : "",
                               step.clearance.robot_part(), step.clearance.surface,
                               units::m_to_mm(step.clearance.distance));
  return false;
}

void InsertionStep::take_statics(const statics::StaticsResult& statics, std::vector<statics::FrictionDirection> friction) {
  has_statics = true;
  tensions = statics.tensions;
  displacements = statics.displacements;
  statics_joint_angles = statics.joint_angles;
  directions = std::move(friction);
  statics_iterations = statics.iterations;
  friction_fraction = statics.friction_fraction;
}

std::vector<statics::FrictionDirection> friction_directions_from_rate(
    const VectorX& du, const std::vector<statics::FrictionDirection>& previous) {
  std::vector<statics::FrictionDirection> d = previous;
  for (int k = 0; k < du.size(); ++k) {
    if (du[k] > kFrictionRateThreshold) d[k] = statics::FrictionDirection::Pulling;
    if (du[k] < -kFrictionRateThreshold) d[k] = statics::FrictionDirection::Releasing;
  }
  return d;
}

namespace {

/// Newton steps allowed from the last step's solution before starting again from the even split.
constexpr int kWarmIterations = 25;

std::vector<statics::FrictionDirection> directions_from_rate(const VectorX& du,
                                                             const std::vector<statics::FrictionDirection>& previous) {
  return friction_directions_from_rate(du, previous);
}

/// The first wall of `walls` that a disk of the arm at joint angles q reaches into (its gap below
/// zero), or nothing.
const statics::Wall* first_wall_reached(const model::RobotModel& model, const std::vector<statics::Wall>& walls,
                                        const VectorX& q) {
  if (walls.empty()) return nullptr;
  const auto X_WD = kinematics::forward(model, q).X_WD;
  for (const statics::Wall& wall : walls)
    for (int d = 1; d < static_cast<int>(X_WD.size()); ++d) {
      const double r = statics::disk_radius(model, d), h = statics::disk_half_thickness(model, d);
      if (statics::wall_holds(wall, r, h, X_WD[d]) && statics::disk_gap(wall, r, h, X_WD[d]) < 0) return &wall;
    }
  return nullptr;
}

/// Statics of one step; returns false and fills the result's status on failure. `load` has the
/// port's walls (the inverse holds the planned configuration against them); `scene_walls` are the
/// combustor's, which the arm rests on where the inverse's loaded arm reaches into them.
bool solve_step_statics(const model::RobotModel& model, const statics::Options& options, const statics::Load& load,
                        const std::vector<statics::Wall>& scene_walls, InsertionStep& step,
                        const InsertionStep* previous, const statics::StaticsResult* warm,
                        statics::StaticsResult& out, InsertionResult& result, const std::string& where,
                        statics::Workspace& workspace, const InsertionPlanner::StaticsFallback& fallback) {
  // One solve from `start`: the last step's solution, or this step's with other directions (the
  // solver falls back on the even split and a continuation from straight by itself).
  // Its pseudo-time steps only in the last attempt below: tried in every attempt that fails (and
  // the first direction guess often does) they made the planner several times slower.
  auto attempt = [&](const std::vector<statics::FrictionDirection>& d, const statics::StaticsResult* start,
                     bool pseudo_time = false) {
    statics::Options warm_options = options;
    // The last attempt (pseudo_time) has the solver's whole iteration budget: its friction
    // continuation can meet a snap, where the equilibrium jumps by degrees in one step of μ.
    if (start && !pseudo_time) warm_options.max_iterations = std::min(options.max_iterations, kWarmIterations);
    if (!pseudo_time) warm_options.pseudo_time_steps = 0;
    // Only the last attempt may settle for friction short of sliding: an earlier one, capped,
    // can end its friction continuation at a snap that the whole budget gets through.
    warm_options.accept_sticking = pseudo_time;
    // The friction continuation too: in every failing attempt (and the first direction guess often
    // fails) it made the default insertion twice as slow (BM_PlanInsertion/1 6.3 → 12.6 s).
    warm_options.friction_continuation = options.friction_continuation && pseudo_time;
    return statics::solve_inverse(model, step.configuration, load, d, warm_options, start, &workspace);
  };
  // First every cable keeps sliding as it did (the first step: all pulled in, or all paid out in a
  // retraction); when that finds no equilibrium, the directions of the geometric length change
  // (u ≈ −ΔL). Then the directions are checked against the solved displacement rates, and a cable
  // whose rate reversed is flipped in a second solve from the first's solution. Predicting from
  // the last step rather than from the geometry keeps the warm start's friction state: the
  // geometric guess flips cables whose stretch, not their path, sets the rate, and the solve
  // from a warm start with other directions often stalls.
  const auto uniform = statics::uniform_directions(
      model, result.retraction ? statics::FrictionDirection::Releasing : statics::FrictionDirection::Pulling);
  std::vector<statics::FrictionDirection> dirs = previous ? previous->directions : uniform;
  auto usable = [](const statics::StaticsResult& r) {
    return r.is_converged() || r.status == statics::Status::Infeasible;
  };
  // The directions of the cables' geometric length change since the last step (u ≈ −ΔL).
  auto geometric_directions = [&] {
    const VectorX du = kinematics::cable_length_changes(model, previous->joint_angles) -
                       kinematics::cable_length_changes(model, step.joint_angles);
    return directions_from_rate(du, previous->directions);
  };
  // A shape whose even split passes an interlock has no statics (solve_inverse would throw).
  if (auto beyond = kinematics::first_beyond_limit(model, step.configuration)) {
    result.status = PlanStatus::JointLimit;
    result.message = fmt::format("{}: {}", where, beyond->message);
    return false;
  }
  out = attempt(dirs, warm);
  if (!out.is_converged() && previous) {
    const auto geometric = geometric_directions();
    if (geometric != dirs) {
      auto again = attempt(geometric, warm);
      if (usable(again)) {
        out = std::move(again);
        dirs = geometric;
      }
    }
  }
  // Any failure, an infeasible one included: where the solve stopped need not be where the
  // equilibrium is, and an equilibrium the fallback reaches is as good as any.
  if (!out.is_converged() && fallback) {
    if (auto continued = fallback(dirs)) out = std::move(*continued);
  }
  if (!out.is_converged() && out.status != statics::Status::Infeasible && options.pseudo_time_steps > 0) {
    // Its failure too is the one to report: the whole budget's, not a capped attempt's.
    out = attempt(dirs, warm, true);
  }
  if (!out.is_converged() && out.status != statics::Status::Infeasible && previous) {
    // The branch of equilibria the last step was on has ended here (a fold: no equilibrium near
    // it, and the arm's overdamped motion from it, the pseudo-time attempt, found none it could
    // reach): the arm snaps to another. Seek one from this step's planned shape with the last
    // step's directions, the geometric ones, and then every cable as the first step has it (all
    // pulled in, or all paid out in a retraction): which of them a cold solve converges with
    // differs from step to step. A retraction's step last tries the friction state its shape had
    // on the way in (the insertion's directions, which the step carries): an equilibrium of this
    // very shape, and one friction can hold, since a hole's friction may take any value up to its
    // sliding limit. One it finds is an equilibrium of this step, reported as a restart
    // (docs/planning.md).
    std::vector<std::vector<statics::FrictionDirection>> candidates{dirs, geometric_directions(), uniform};
    if (result.retraction && static_cast<int>(step.directions.size()) == model.cable_count())
      candidates.push_back(step.directions);
    for (const auto& d : candidates) {
      auto cold = attempt(d, nullptr, true);
      if (cold.is_converged()) {
        out = std::move(cold);
        dirs = d;
        step.restarted = true;
        break;
      }
    }
  }
  if (previous && out.is_converged()) {
    const auto checked = directions_from_rate(out.displacements - previous->displacements, dirs);
    if (checked != dirs) {
      auto flipped = attempt(checked, &out);
      if (flipped.is_converged()) {
        out = std::move(flipped);
        dirs = checked;
      } else {
        // No equilibrium with the reversed cables: defer their flips by one step (static
        // friction holds them through the reversal).
        step.deferred_flips = true;
      }
    }
  }
  // The combustor's walls. The inverse holds the planned configuration, which a liner cannot
  // change: held with it, a contact and the section sums fix the same motion twice (the Newton
  // system is singular: docs/statics.md). The real arm's motors are at the inverse's
  // displacements; where its loaded arm reaches into a wall, they press the arm onto it, and the
  // arm rests there: the displacement hold with every wall, from the inverse's answer.
  if (out.is_converged()) {
    if (const statics::Wall* reached = first_wall_reached(model, scene_walls, out.joint_angles)) {
      statics::Load with_scene = load;
      with_scene.walls.insert(with_scene.walls.end(), scene_walls.begin(), scene_walls.end());
      statics::StaticsResult resting =
          statics::solve_forward_displacement(model, out.displacements, with_scene, dirs, out, options, &workspace);
      if (!resting.is_converged()) {
        // Where the displacement hold does not converge (a known limit: docs/planning.md), the
        // inverse with the combustor's walls too, from the last step's answer, may: the planned
        // configuration held on the wall, with friction held short of sliding where it must be.
        statics::Options held_options = options;
        held_options.accept_sticking = true;
        statics::StaticsResult held = statics::solve_inverse(model, step.configuration, with_scene, dirs, held_options,
                                                             warm ? warm : &out, &workspace);
        if (held.is_converged()) resting = std::move(held);
      }
      if (resting.is_converged()) {
        // The planner's loaded-shape model keeps the inverse's sensitivity of the free arm.
        if (resting.sum_sensitivity.size() == 0) resting.sum_sensitivity = out.sum_sensitivity;
        out = std::move(resting);
      } else {
        // Not found (a known limit: docs/planning.md): the step keeps the inverse's loaded arm,
        // which the clearance check then reports in the wall, and says why.
        step.unrested = reached->name + ": " + resting.message;
      }
    }
  }
  if (out.status == statics::Status::RatedLoadExceeded || out.status == statics::Status::Infeasible) {
    result.status = PlanStatus::RatedLoadExceeded;
    result.message = fmt::format("{}: {}", where, out.message);
    return false;
  }
  if (!out.is_converged()) {
    result.status = PlanStatus::StaticsFailed;
    result.message = fmt::format("{}: the inverse statics did not converge: {} ({})", where, out.message,
                                 out.brief_report());
    return false;
  }
  if (auto beyond = kinematics::first_beyond_limit(model, out.joint_angles)) {
    result.status = PlanStatus::JointLimit;
    result.message = fmt::format("{}: {}", where, beyond->message);
    return false;
  }
  step.take_statics(out, dirs);
  step.wall_force = 0.0;
  step.wall_pushes.clear();
  auto push = [&](const std::string& surface, double force, int disk) {
    if (!(force > 0.0)) return;
    if (force > step.wall_force) {
      step.wall_force = force;
      step.wall_force_disk = disk;
    }
    auto it = std::find_if(step.wall_pushes.begin(), step.wall_pushes.end(),
                           [&](const InsertionStep::WallPush& w) { return w.surface == surface; });
    if (it == step.wall_pushes.end()) step.wall_pushes.push_back({surface, force, disk});
    else if (force > it->force) *it = {surface, force, disk};
  };
  // The rim and ring contacts by their walls' names; a penalty channel's pushes (in wall_forces,
  // which has every contact too, unnamed) are the port wall's.
  for (const auto& c : out.wall_contacts) push(c.wall_name, c.force_W.norm(), c.disk);
  if (out.wall_contacts.empty())
    for (const auto& w : out.wall_forces) push("port wall", w.force_W.norm(), w.disk);
  return true;
}

std::string step_label(const InsertionStep& s) {
  return fmt::format("step {} (feed {})", s.index, mm(s.feed));
}

}  // namespace

namespace {

/// The largest distance between the disks of two sets of joint angles [m].
double largest_disk_distance(const model::RobotModel& model, const VectorX& qa, const VectorX& qb) {
  kinematics::KinematicsResult a, b;
  kinematics::forward(model, qa, a);
  kinematics::forward(model, qb, b);
  double d = 0.0;
  for (size_t i = 0; i < a.X_WD.size(); ++i) d = std::max(d, (a.X_WD[i].translation() - b.X_WD[i].translation()).norm());
  return d;
}

}  // namespace

InsertionResult InsertionPlanner::insert() const {
  InsertionResult result;
  result.full_feed = full_feed_;
  const double end = std::isnan(options_.final_feed) ? full_feed_ : std::clamp(options_.final_feed, 0.0, full_feed_);
  const int count = static_cast<int>(std::ceil(end / options_.step - 1e-9)) + 1;
  VectorX x = VectorX::Zero(model().dof());
  int last_solved = -1;
  statics::StaticsResult warm, solved;
  statics::Workspace workspace;
  std::optional<JointModel> loaded;  // of the latest statics solve
  for (int k = 0; k < count; ++k) {
    const double feed = std::min(k * options_.step, end);
    follow(feed, x, loaded ? &*loaded : nullptr);
    InsertionStep step;
    step.index = k;
    set_configuration(feed, x, step);
    if (options_.with_statics && (k % options_.statics_every == 0 || k == count - 1)) {
      const InsertionStep* previous = last_solved >= 0 ? &result.steps[last_solved] : nullptr;
      auto solve_at = [&](InsertionStep& st, statics::StaticsResult& out, InsertionResult& into) {
        return solve_step_statics(model(), options_.statics, step_load(st.feed), scene_walls(st.feed), st, previous,
                                  previous ? &warm : nullptr, out, into, step_label(st), workspace,
                                  walk_from(previous, warm, st, workspace));
      };
      if (!solve_at(step, solved, result)) {
        result.steps.push_back(std::move(step));
        return result;
      }
      if (options_.follow_loaded_shape) {
        // How far the loaded disks are from where the model followed put them.
        double error = largest_disk_distance(model(), loaded ? joints(*loaded, x) : step.joint_angles,
                                             step.statics_joint_angles);
        loaded = loaded_model(x, solved);
        // A round's merit: collision-free first, then the tip-following cost of its loaded shape.
        // One kinematics per round: the objective takes the frames in F, the checker those in W.
        auto merit = [&](const InsertionStep& st) {
          auto frames = mount().disk_frames_F(st.statics_joint_angles);
          const double cost = follower_.cost(feed, frames);
          mount().to_W(frames, feed);
          const double clearance = checker_.clearance(frames).distance;
          return cost + (clearance < kRoundMargin ? 1.0 + (kRoundMargin - clearance) : 0.0);
        };
        double best = error > options_.shape_tolerance ? merit(step) : 0.0;
        double radius = options_.shape_trust_radius;
        for (int round = 0; round < options_.shape_rounds && error > options_.shape_tolerance; ++round) {
          // The loaded arm is not where the model said: follow the path again with the new model,
          // within its trust region; keep the round if its loaded shape follows the path better.
          ++step.shape_rounds;
          VectorX x_try = x;
          follow(feed, x_try, &*loaded, radius);
          InsertionStep trial = step;
          set_configuration(feed, x_try, trial);
          statics::StaticsResult trial_solved;
          InsertionResult discarded;  // a round that fails is not the plan's failure: the best round stands
          discarded.retraction = result.retraction;
          if (!solve_at(trial, trial_solved, discarded)) {
            radius /= 4;
            continue;
          }
          error = largest_disk_distance(model(), joints(*loaded, x_try), trial.statics_joint_angles);
          const double trial_merit = merit(trial);
          if (trial_merit < best) {
            x = x_try;
            step = std::move(trial);
            solved = std::move(trial_solved);
            best = trial_merit;
            loaded = loaded_model(x, solved);
          } else {
            radius /= 4;
          }
        }
      }
      warm = solved;
      last_solved = k;
    }
    const bool clear = measure_and_check(step, x, loaded ? &*loaded : nullptr, result);
    result.steps.push_back(std::move(step));
    if (!clear) return result;
    if (options_.progress) options_.progress(k, count);
  }
  return result;
}

InsertionResult InsertionPlanner::retract(const InsertionResult& insertion) const {
  InsertionResult result;
  result.retraction = true;
  result.full_feed = full_feed_;
  statics::StaticsResult warm, solved;
  statics::Workspace workspace;
  std::optional<JointModel> loaded;
  int last_solved = -1;
  const int count = static_cast<int>(insertion.steps.size());
  for (int k = 0; k < count; ++k) {
    InsertionStep step = insertion.steps[count - 1 - k];
    step.index = k;
    step.shape_rounds = 0;
    const bool solve = step.has_statics;
    step.has_statics = false;
    if (options_.with_statics && solve) {
      if (last_solved < 0) {
        // The first retraction step is the last insertion step as it stands: same friction state.
        step = insertion.steps[count - 1];
        step.index = 0;
        step.shape_rounds = 0;
        warm = statics::solve_inverse(model(), step.configuration, step_load(step.feed), step.directions, options_.statics, nullptr,
                                      &workspace);
      } else {
        const InsertionStep& previous = result.steps[last_solved];
        const bool ok = solve_step_statics(model(), options_.statics, step_load(step.feed), scene_walls(step.feed), step,
                                           &previous, &warm,
                                           solved, result, step_label(step) + " of the retraction", workspace,
                                           walk_from(&previous, warm, step, workspace));
        if (!ok) {
          result.steps.push_back(std::move(step));
          return result;
        }
        warm = solved;
      }
      if (options_.follow_loaded_shape) loaded = loaded_model(step.numbers, warm);
      last_solved = k;
    }
    const bool clear = measure_and_check(step, step.numbers, loaded ? &*loaded : nullptr, result);
    result.steps.push_back(std::move(step));
    if (!clear) return result;
    if (options_.progress) options_.progress(k, count);
  }
  return result;
}

PlanSummary summarize(const model::RobotModel& model, const InsertionResult& result) {
  PlanSummary s;
  if (result.steps.empty()) return s;
  s.feed_travel = std::abs(result.steps.back().feed - result.steps.front().feed);
  for (const InsertionStep& st : result.steps) {
    if (st.max_deviation > s.worst_deviation.value) {
      s.worst_deviation = {st.max_deviation, st.index, st.deviation_disk};
      s.worst_deviation_section = st.deviation_section;
    }
    if (!s.least_clearance || st.clearance.distance < s.least_clearance->value.distance)
      s.least_clearance = Extreme<Clearance>{st.clearance, st.index, st.clearance.disk};
    s.loaded_steps += st.shape == InsertionStep::Shape::Loaded;
    s.predicted_steps += st.shape == InsertionStep::Shape::Predicted;
    s.shape_rounds += st.shape_rounds;
    if (!st.has_statics) continue;
    if (st.friction_fraction < 1.0) {
      ++s.sticking_steps;
      if (st.friction_fraction < s.least_friction_fraction) {
        s.least_friction_fraction = st.friction_fraction;
        s.least_friction_fraction_step = st.index;
      }
    }
    bool below = false;
    for (int k = 0; k < model.cable_count(); ++k) {
      const model::Cable& cable = model.cables()[k];
      if (st.tensions[k] >= cable.pretension - 1e-9) continue;
      below = true;
      if (s.below_pretension_steps == 0 || st.tensions[k] < s.least_tension) {
        s.least_tension = st.tensions[k];
        s.least_tension_cable = cable.name;
        s.least_tension_step = st.index;
      }
    }
    s.below_pretension_steps += below;
    if (!s.least_loaded_clearance || st.loaded_clearance.distance < s.least_loaded_clearance->value.distance)
      s.least_loaded_clearance = Extreme<Clearance>{st.loaded_clearance, st.index, st.loaded_clearance.disk};
    s.loaded_collision_steps += st.loaded_clearance.distance < 0;
    if (!st.unrested.empty() && s.unrested_steps++ == 0) s.first_unrested = {st.index, st.unrested};
    s.wall_steps += st.wall_force > 0.0;
    if (st.wall_force > s.peak_wall_force.value) s.peak_wall_force = {st.wall_force, st.index, st.wall_force_disk};
    for (const auto& w : st.wall_pushes) {
      auto it = std::find_if(s.wall_peaks.begin(), s.wall_peaks.end(),
                             [&](const PlanSummary::WallPeak& p) { return p.surface == w.surface; });
      if (it == s.wall_peaks.end()) it = s.wall_peaks.insert(s.wall_peaks.end(), {w.surface, {}, 0});
      ++it->steps;
      if (w.force > it->force.value) it->force = {w.force, st.index, w.disk};
    }
    if (st.loaded_deviation > s.worst_loaded_deviation.value)
      s.worst_loaded_deviation = {st.loaded_deviation, st.index, st.loaded_deviation_disk};
    for (int k = 0; k < model.cable_count(); ++k) {
      const model::Cable& cable = model.cables()[k];
      const std::string& stage = model.sections()[cable.section].stage;
      auto it = std::find_if(s.peaks.begin(), s.peaks.end(), [&](const auto& p) { return p.stage == stage; });
      if (it == s.peaks.end()) {
        s.peaks.push_back({stage, 0.0, cable.rated_load, cable.name, st.index});
        it = s.peaks.end() - 1;
      }
      it->rated_load = std::min(it->rated_load, cable.rated_load);
      if (st.tensions[k] > it->tension) {
        it->tension = st.tensions[k];
        it->cable = cable.name;
        it->step = st.index;
      }
    }
  }
  return s;
}

}  // namespace slender::planning
