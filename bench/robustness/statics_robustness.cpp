// Random admissible shapes × payloads through the inverse and the displacement round trip (issue 13,
// scripts/robustness.sh): per shape the inverse from the even split, then the displacement-controlled
// forward solve at its displacements from the straight arm. Counts how each ended; every failure
// that is not a physical "no" (a tension above a rating) is listed with its shape.
//
// Usage: statics_robustness [--shapes N] [--seed S] [--robot FILE]
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

#include <fmt/format.h>

#include "slender/core/units.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/statics/solvers.hpp"

using namespace slender;

namespace {

// Body sections −9°…20°, tip sections up to 45° in any direction (the range of the tests).
kinematics::SectionConfiguration random_configuration(const model::RobotModel& model, std::mt19937& rng) {
  kinematics::SectionConfiguration c(model.section_count());
  std::uniform_real_distribution<double> body(units::deg_to_rad(-9), units::deg_to_rad(20)),
      bend(0, units::deg_to_rad(45)), dir(0, 2 * units::kPi);
  for (int s = 0; s < model.section_count(); ++s) {
    if (model.sections()[s].dof == 1)
      c[s].theta = body(rng);
    else
      c[s] = {bend(rng), dir(rng)};
  }
  return c;
}

bool finite(const statics::StaticsResult& r) {
  return r.joint_angles.allFinite() && r.tensions.allFinite() && r.displacements.allFinite() && std::isfinite(r.residual);
}

}  // namespace

int main(int argc, char** argv) {
  int shapes = 10000;
  unsigned seed = 13;
  std::string robot = std::string(SLENDER_SOURCE_DIR) + "/robots/aeroengine-16dof.yaml";
  for (int i = 1; i < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << "statics_robustness [--shapes N] [--seed S] [--robot FILE]: random admissible shapes × payloads "
                   "0–150 g through the inverse and the displacement round trip from straight; lists every failure, "
                   "then the counts (scripts/robustness.sh, docs/statics.md)\n";
      return 0;
    }
    if (i + 1 >= argc) {
      std::cerr << "statics_robustness: " << a << " needs a value\n";
      return 2;
    }
    if (a == "--shapes") shapes = std::atoi(argv[i + 1]);
    else if (a == "--seed") seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
    else if (a == "--robot") robot = argv[i + 1];
    else {
      std::cerr << "statics_robustness: unknown option " << a << "\n";
      return 2;
    }
  }
  const auto model = io::load_robot(robot);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> payload_g(0.0, 150.0);
  int inverse_converged = 0, inverse_infeasible = 0, inverse_failed = 0, inverse_held = 0, nan = 0;
  int trip_same = 0, trip_other = 0, trip_unstable_other = 0, trip_to_unstable = 0, trip_failed = 0, trip_rated = 0;
  int trip_kinematic = 0;  // converged only from the displacements' kinematic shape (Summary::kinematic_start)
  int trip_failed_from_straight_only = 0;  // failed from straight, back to the inverse's shape from the even split
  double worst_trip = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int n = 0; n < shapes; ++n) {
    const auto c = random_configuration(model, rng);
    statics::Load load;
    load.payload_mass = units::g_to_kg(payload_g(rng));
    const auto dirs = statics::uniform_directions(model, n % 2 ? statics::FrictionDirection::Releasing
                                                               : statics::FrictionDirection::Pulling);
    std::string shape = fmt::format("shape {} ({:.1f} g, {}):", n, units::kg_to_g(load.payload_mass), to_string(dirs[0]));
    for (const auto& b : c) shape += fmt::format(" {:.2f}/{:.1f}", units::rad_to_deg(b.theta), units::rad_to_deg(b.phi));
    // As the planner's last attempt: where the sliding equilibrium's branch ends short of μ, the
    // equilibrium the holes hold short of sliding (Options::accept_sticking).
    statics::Options options;
    options.accept_sticking = true;
    const auto inv = statics::solve_inverse(model, c, load, dirs, options);
    if (inv.is_converged() && inv.friction_fraction < 1.0) ++inverse_held;
    if (!finite(inv)) ++nan;
    if (inv.status == statics::Status::Infeasible) {
      ++inverse_infeasible;
      continue;
    }
    if (inv.status != statics::Status::Converged) {
      ++inverse_failed;
      std::cout << "inverse " << inv.brief_report() << " at " << shape << "\n";
      continue;
    }
    ++inverse_converged;
    if (inv.friction_fraction < 1.0) continue;  // its displacements belong to the scaled friction
    const auto fwd = statics::solve_forward_displacement(model, inv.displacements, load, dirs,
                                                         VectorX::Zero(model.coordinate_count()));
    if (!finite(fwd)) ++nan;
    if (fwd.status == statics::Status::RatedLoadExceeded) {
      ++trip_rated;
      continue;
    }
    if (fwd.status != statics::Status::Converged) {
      // From the shape planned (the configuration's even split) instead of from straight: does the
      // equilibrium exist and the path from straight lose it, or is it not found at all?
      const auto from_even = statics::solve_forward_displacement(model, inv.displacements, load, dirs,
                                                                 kinematics::joints_from_sections(model, c));
      if (!finite(from_even)) ++nan;
      const bool back = from_even.status == statics::Status::Converged &&
                        (from_even.joint_angles - inv.joint_angles).cwiseAbs().maxCoeff() <= 1e-8;
      if (back) ++trip_failed_from_straight_only;
      else ++trip_failed;
      std::cout << "round trip from straight " << fwd.full_report() << (back ? "  from the even split: back to the inverse's shape\n" : "  from the even split: " + from_even.brief_report() + "\n") << " at " << shape << "\n";
      continue;
    }
    const double d = (fwd.joint_angles - inv.joint_angles).cwiseAbs().maxCoeff();
    if (fwd.summary.kinematic_start) {
      ++trip_kinematic;
      if (trip_kinematic == 1) std::cout << "first round trip from the kinematic shape at " << shape << "\n";
    }
    if (d <= 1e-8) {
      ++trip_same;
      worst_trip = std::max(worst_trip, d);
    } else if (inv.stability_checked && !inv.stable) {
      ++trip_unstable_other;  // the inverse's equilibrium is unstable under displacement control
    } else if (fwd.stability_checked && !fwd.stable) {
      ++trip_to_unstable;  // a stable inverse, and the hold found an unstable equilibrium elsewhere
      std::cout << fmt::format("round trip to an unstable equilibrium, {:.3e} rad away ({}) at {}\n", d, fwd.brief_report(), shape);
    } else {
      ++trip_other;
      std::cout << fmt::format("round trip to another equilibrium, {:.3e} rad away ({}) at {}\n", d, fwd.brief_report(), shape);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << fmt::format(
      "{} shapes, payload 0–150 g, seed {}, {:.0f} s\n"
      "  inverse: {} converged ({} of them held short of sliding), {} infeasible (a tension above its rating), {} failed\n"
      "  displacement round trip from straight: {} back to the inverse's shape (worst {:.1e} rad), "
      "{} to another stable equilibrium, {} to an unstable one, {} from an unstable inverse elsewhere, {} rated load "
      "exceeded, {} failed from straight but back from the even split, {} failed from both; {} of the converged "
      "from the displacements' kinematic shape after the start failed\n"
      "  NaN in any result: {}\n",
      shapes, seed, seconds, inverse_converged, inverse_held, inverse_infeasible, inverse_failed, trip_same, worst_trip, trip_other,
      trip_to_unstable, trip_unstable_other, trip_rated, trip_failed_from_straight_only, trip_failed, trip_kinematic, nan);
  return inverse_failed + trip_failed + nan == 0 ? 0 : 1;
}
