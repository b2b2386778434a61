#include "slender/io/statics_input.hpp"

#include <sstream>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/io/configuration_input.hpp"

namespace slender::io {

namespace {
/// A per-cable list "WORD" or "WORD,cable=WORD,...": a bare word sets every cable not named, each
/// cable=WORD sets that cable. `value_of(word, item)` reads a word (and throws naming the item).
template <class T, class ValueOf>
std::vector<T> parse_per_cable(const model::RobotModel& model, const std::string& text, const char* flag, T fallback,
                               ValueOf value_of, const char* expected) {
  std::vector<std::pair<int, T>> single;
  std::stringstream ss(text);
  std::string item;
  bool any = false;
  while (std::getline(ss, item, ',')) {
    any = true;
    const auto eq = item.find('=');
    if (eq == std::string::npos) {
      fallback = value_of(item, item);
      continue;
    }
    const std::string name = item.substr(0, eq);
    const int k = model.find_cable(name);
    if (k < 0) throw InvalidArgument(fmt::format("{}: the robot has no cable '{}'", flag, name));
    single.emplace_back(k, value_of(item.substr(eq + 1), item));
  }
  if (!any) throw InvalidArgument(fmt::format("{}: expected {}", flag, expected));
  std::vector<T> out(model.cable_count(), fallback);
  for (const auto& [k, v] : single) out[k] = v;
  return out;
}
}  // namespace

std::vector<statics::FrictionDirection> parse_friction_directions(const model::RobotModel& model, const std::string& text) {
  auto direction_from = [](const std::string& word, const std::string& item) {
    if (word == "pull") return statics::FrictionDirection::Pulling;
    if (word == "release") return statics::FrictionDirection::Releasing;
    if (word == "none") return statics::FrictionDirection::None;
    if (word == "stick")
      throw InvalidArgument(fmt::format("--friction: '{}' in '{}': stick is a hold's law, only `statics forward` "
                                        "takes it (docs/statics.md, \"Friction that can stick\")",
                                        word, item));
    throw InvalidArgument(fmt::format("--friction: '{}' in '{}' is not pull, release or none", word, item));
  };
  return parse_per_cable(model, text, "--friction", statics::FrictionDirection::Pulling, direction_from,
                         "pull, release, none or a list of cable=direction");
}

statics::HoldFriction parse_hold_friction(const model::RobotModel& model, const std::string& text) {
  // A stick cable's direction is how its start slid when the start has no state of its own: pulled.
  enum class Law { Pull, Release, None, Stick };
  auto law_from = [](const std::string& word, const std::string& item) {
    if (word == "pull") return Law::Pull;
    if (word == "release") return Law::Release;
    if (word == "none") return Law::None;
    if (word == "stick") return Law::Stick;
    throw InvalidArgument(fmt::format("--friction: '{}' in '{}' is not pull, release, none or stick", word, item));
  };
  const auto laws = parse_per_cable(model, text, "--friction", Law::Pull, law_from,
                                    "pull, release, none, stick or a list of cable=law");
  statics::HoldFriction friction;
  for (Law law : laws) {
    friction.stick.push_back(law == Law::Stick);
    friction.directions.push_back(law == Law::Release ? statics::FrictionDirection::Releasing
                                  : law == Law::None  ? statics::FrictionDirection::None
                                                      : statics::FrictionDirection::Pulling);
  }
  return friction;
}

std::vector<statics::CableHold> parse_cable_holds(const model::RobotModel& model, const std::string& text,
                                                  statics::CableHold fallback) {
  auto hold_from = [](const std::string& word, const std::string& item) {
    if (word == "displacement") return statics::CableHold::Displacement;
    if (word == "tension") return statics::CableHold::Tension;
    throw InvalidArgument(fmt::format("--hold: '{}' in '{}' is neither displacement nor tension", word, item));
  };
  return parse_per_cable(model, text, "--hold", fallback, hold_from,
                         "displacement, tension or a list of cable=displacement|tension");
}

Vector3 parse_vector3(const std::string& text, const std::string& what) {
  const auto v = parse_number_list(text, what);
  if (v.size() != 3) throw InvalidArgument(fmt::format("{}: expected 3 numbers X,Y,Z, got {}", what, v.size()));
  return {v[0], v[1], v[2]};
}

VectorX parse_cable_values(const model::RobotModel& model, const std::string& text, double scale, const std::string& what) {
  const auto v = parse_number_list(text, what);
  if (static_cast<int>(v.size()) != model.cable_count())
    throw InvalidArgument(fmt::format("{}: expected {} values (one per cable, in the robot file's order), got {}", what,
                                      model.cable_count(), v.size()));
  VectorX out(v.size());
  for (size_t i = 0; i < v.size(); ++i) out[static_cast<int>(i)] = v[i] * scale;
  return out;
}

statics::MixedHold parse_mixed_hold(const model::RobotModel& model, const std::string& holds,
                                    const std::string& displacements_mm, const std::string& tensions_n) {
  statics::MixedHold hold;
  hold.cables = parse_cable_holds(model, holds, displacements_mm.empty() ? statics::CableHold::Tension
                                                                         : statics::CableHold::Displacement);
  if (!displacements_mm.empty()) hold.displacements = parse_cable_values(model, displacements_mm, 1e-3, "--displacements-mm");
  if (!tensions_n.empty()) hold.tensions = parse_cable_values(model, tensions_n, 1.0, "--tensions-n");
  return hold;
}

}  // namespace slender::io
