#include "slender/io/friction_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/io/json_output.hpp"
#include "slender/io/statics_input.hpp"
#include "io/detail/json_read.hpp"

namespace slender::io {

using namespace detail;  // io/detail/json_read.hpp

nlohmann::json friction_state_to_json(const model::RobotModel& model, const VectorX& q,
                                      const statics::FrictionState& state) {
  nlohmann::json j;
  j["cables"] = nlohmann::json::array();
  int holes = 0, slipped = 0, at_limit = 0;
  double largest = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < model.cable_count(); ++k) {
    const auto tensions = statics::piece_tensions(model, q, state, k);
    const auto friction = statics::hole_friction(model, q, state, k);
    nlohmann::json force = nlohmann::json::array(), limit = nlohmann::json::array();
    for (const auto& h : friction) {
      force.push_back(h.force);
      limit.push_back(h.limit);
      ++holes;
      slipped += h.slip != 0.0;
      at_limit += h.limit > 0 && std::abs(h.force) >= h.limit - 1e-9;
      largest = std::max(largest, std::abs(h.force) - h.limit);
    }
    j["cables"].push_back({{"name", model.cables()[k].name},
                           {"rest_lengths_m", vector_to_json(state[k].rest_lengths)},
                           {"slips_m", vector_to_json(state[k].slips)},
                           {"piece_tensions_n", vector_to_json(tensions)},
                           {"hole_friction_n", force},
                           {"hole_limit_n", limit}});
  }
  j["holes"] = holes;
  j["holes_slipped"] = slipped;    // moved in the increment that led here
  j["holes_at_limit"] = at_limit;  // holding μ(ψ)·F_N to 1e-9 N: slipping, or about to
  j["largest_friction_excess_n"] = holes > 0 ? largest : 0.0;
  return j;
}

statics::FrictionState friction_state_from_json(const model::RobotModel& model, const nlohmann::json& j,
                                                const std::string& file, const std::string& where) {
  if (!j.is_object() || !j.contains("cables") || !j["cables"].is_array())
    throw ParseError(file, 0, where + ".cables", "missing: a list with one entry per cable");
  const auto& cables = j["cables"];
  if (static_cast<int>(cables.size()) != model.cable_count())
    throw ParseError(file, 0, where + ".cables",
                     fmt::format("{} cables, the robot '{}' has {}", cables.size(), model.description().name,
                                 model.cable_count()));
  statics::FrictionState state(model.cable_count());
  for (int k = 0; k < model.cable_count(); ++k) {
    const auto& c = cables[k];
    const std::string at = fmt::format("{}.cables[{}]", where, k);
    const auto& cable = model.cables()[k];
    if (!c.is_object() || !c.contains("name") || !c["name"].is_string() || c["name"].get<std::string>() != cable.name)
      throw ParseError(file, 0, at + ".name",
                       fmt::format("expected cable '{}' of robot '{}' (a state of another robot?)", cable.name,
                                   model.description().name));
    const int n = static_cast<int>(cable.pieces.size());
    state[k].rest_lengths = numbers_at(c, "rest_lengths_m", n + 1, file, at + ".rest_lengths_m", "missing");
    state[k].slips = numbers_at(c, "slips_m", n, file, at + ".slips_m", "missing");
    for (int i = 0; i <= n; ++i)
      if (state[k].rest_lengths[i] <= 0)
        throw ParseError(file, 0, fmt::format("{}.rest_lengths_m[{}]", at, i), "not a positive length");
  }
  return state;
}

HoldStart hold_start_from_json(const model::RobotModel& model, const nlohmann::json& j, const std::string& file) {
  check_robot(model, j, file, "state");
  HoldStart h;
  auto& r = h.start;
  if (!j.contains("converged") || !j["converged"].is_boolean() || !j["converged"].get<bool>())
    throw ParseError(file, 0, "converged", "the result is not an equilibrium: it cannot start a hold");
  if (!j.contains("cables") || !j["cables"].is_array())
    throw ParseError(file, 0, "cables", "missing: write the result with `slender statics … --json`");
  const auto& cables = j["cables"];
  const int m = model.cable_count();
  if (static_cast<int>(cables.size()) != m)
    throw ParseError(file, 0, "cables",
                     fmt::format("{} cables, the robot '{}' has {}", cables.size(), model.description().name, m));
  r.tensions.resize(m);
  r.displacements.resize(m);
  h.directions.resize(m);
  for (int k = 0; k < m; ++k) {
    const auto& c = cables[k];
    const std::string at = fmt::format("cables[{}]", k);
    if (!c.is_object() || !c.contains("name") || !c["name"].is_string() ||
        c["name"].get<std::string>() != model.cables()[k].name)
      throw ParseError(file, 0, at + ".name",
                       fmt::format("expected cable '{}' of robot '{}' (a result of another robot?)",
                                   model.cables()[k].name, model.description().name));
    for (const char* key : {"tension_n", "displacement_m"})
      if (!c.contains(key) || !c[key].is_number())
        throw ParseError(file, 0, at + "." + key, "missing or not a number");
    r.tensions[k] = c["tension_n"].get<double>();
    r.displacements[k] = c["displacement_m"].get<double>();
    const std::string word = c.contains("friction") && c["friction"].is_string() ? c["friction"].get<std::string>() : "";
    if (word == "pull" || word == "stick") h.directions[k] = statics::FrictionDirection::Pulling;
    else if (word == "release") h.directions[k] = statics::FrictionDirection::Releasing;
    else if (word == "none") h.directions[k] = statics::FrictionDirection::None;
    else throw ParseError(file, 0, at + ".friction", "expected pull, release, none or stick");
  }
  r.joint_angles = numbers_at(j, "joint_angles_rad", model.coordinate_count(), file, "joint_angles_rad",
                              "missing: write the result with `slender statics … --json`");
  r.status = statics::Status::Converged;
  if (j.contains("friction_state")) r.friction_state = friction_state_from_json(model, j["friction_state"], file);
  return h;
}

HoldStart hold_start_from_file(const model::RobotModel& model, const std::string& file) {
  return hold_start_from_json(model, read_json_file(file, "friction state"), file);
}

}  // namespace slender::io
