#include "slender/sim/faults.hpp"

#include <charconv>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "slender/core/error.hpp"

namespace slender::sim {

namespace {

struct KindName {
  FaultKind kind;
  const char* word;
};
constexpr KindName kKinds[] = {
    {FaultKind::EncoderDropout, "encoder-dropout"}, {FaultKind::LoadCellSpike, "load-cell-spike"},
    {FaultKind::LoadCellBias, "load-cell-bias"},    {FaultKind::StuckMotor, "stuck-motor"},
    {FaultKind::CableSlack, "cable-slack"},         {FaultKind::CableBreak, "cable-break"},
    {FaultKind::MarkerLost, "marker-lost"},         {FaultKind::StaleReadings, "stale-readings"},
};

std::string kind_words() {
  std::string words;
  for (const KindName& k : kKinds) words += (words.empty() ? "" : ", ") + std::string(k.word);
  return words;
}

double parse_double(const std::string& text, const std::string& flag, const std::string& what) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || p != end || !std::isfinite(v))
    throw InvalidArgument(fmt::format("{}: {} must be a number, got '{}'", flag, what, text));
  return v;
}

}  // namespace

const char* to_string(FaultKind kind) {
  for (const KindName& k : kKinds)
    if (k.kind == kind) return k.word;
  return "?";
}

Fault parse_fault(const std::string& text, const model::RobotModel& model, const std::string& flag) {
  const std::string where = fmt::format("{} '{}'", flag, text);
  const size_t at = text.find('@');
  if (at == std::string::npos)
    throw InvalidArgument(fmt::format("{}: expected KIND@TIME_S[:key=value,...], KIND one of {}", where, kind_words()));
  const std::string word = text.substr(0, at);
  Fault f;
  bool known = false;
  for (const KindName& k : kKinds)
    if (word == k.word) {
      f.kind = k.kind;
      known = true;
    }
  if (!known) throw InvalidArgument(fmt::format("{}: unknown fault '{}', expected one of {}", where, word, kind_words()));
  const size_t colon = text.find(':', at);
  f.time = parse_double(text.substr(at + 1, colon == std::string::npos ? std::string::npos : colon - at - 1), where,
                        "the time [s]");
  if (f.time < 0.0) throw InvalidArgument(fmt::format("{}: the time must be ≥ 0 s, got {}", where, f.time));
  // The kinds' defaults: a spike is a single bad sample, a lost marker or bus a short outage.
  switch (f.kind) {
    case FaultKind::LoadCellSpike: f.cycles = 1; f.size = 200.0; break;
    case FaultKind::LoadCellBias: f.size = 20.0; break;
    case FaultKind::CableSlack: f.size = 5e-3; break;
    case FaultKind::CableBreak: f.size = 50e-3; break;
    case FaultKind::MarkerLost: f.cycles = 100; break;
    case FaultKind::StaleReadings: f.cycles = 10; break;
    default: break;
  }
  if (colon == std::string::npos) return f;
  std::string rest = text.substr(colon + 1);
  while (!rest.empty()) {
    const size_t comma = rest.find(',');
    const std::string pair = rest.substr(0, comma);
    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
    const size_t eq = pair.find('=');
    if (eq == std::string::npos) throw InvalidArgument(fmt::format("{}: expected key=value, got '{}'", where, pair));
    const std::string key = pair.substr(0, eq), value = pair.substr(eq + 1);
    if (key == "cable") {
      int found = -1;
      for (int k = 0; k < model.cable_count(); ++k)
        if (model.cables()[k].name == value) found = k;
      if (found < 0) {
        int number = 0;
        const auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), number);
        if (ec == std::errc() && p == value.data() + value.size() && number >= 1 && number <= model.cable_count())
          found = number - 1;
      }
      if (found < 0)
        throw InvalidArgument(fmt::format("{}: cable '{}' is neither a cable's name nor a number 1 to {}", where, value,
                                          model.cable_count()));
      f.unit = found;
    } else if (key == "cycles") {
      const double c = parse_double(value, where, "cycles");
      if (c < 0.0 || c != std::floor(c) || c > 1e12)
        throw InvalidArgument(fmt::format("{}: cycles must be a whole number ≥ 0, got '{}'", where, value));
      f.cycles = static_cast<std::int64_t>(c);
    } else if (key == "size_n" && (f.kind == FaultKind::LoadCellSpike || f.kind == FaultKind::LoadCellBias)) {
      f.size = parse_double(value, where, "size_n");
    } else if (key == "slack_mm" && (f.kind == FaultKind::CableSlack || f.kind == FaultKind::CableBreak)) {
      f.size = parse_double(value, where, "slack_mm") * 1e-3;
      if (!(f.size > 0.0)) throw InvalidArgument(fmt::format("{}: slack_mm must be > 0, got '{}'", where, value));
    } else {
      throw InvalidArgument(fmt::format("{}: key '{}' does not apply to {} (keys: cable, cycles{})", where, key, word,
                                        f.kind == FaultKind::LoadCellSpike || f.kind == FaultKind::LoadCellBias ? ", size_n"
                                        : f.kind == FaultKind::CableSlack || f.kind == FaultKind::CableBreak   ? ", slack_mm"
                                                                                                                : ""));
    }
  }
  return f;
}

std::string describe(const Fault& f, const model::RobotModel& model) {
  std::string what = fmt::format("{}@{} s", to_string(f.kind), f.time);
  if (f.kind != FaultKind::MarkerLost && f.kind != FaultKind::StaleReadings)
    what += fmt::format(" on {}", model.cables()[f.unit].name);
  if (f.kind == FaultKind::LoadCellSpike || f.kind == FaultKind::LoadCellBias) what += fmt::format(", {} N", f.size);
  if (f.kind == FaultKind::CableSlack || f.kind == FaultKind::CableBreak) what += fmt::format(", {} mm loose", f.size * 1e3);
  if (f.cycles > 0) what += fmt::format(", {} cycles", f.cycles);
  return what;
}

}  // namespace slender::sim
