#include "slender/io/robot_file.hpp"

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"

namespace slender::io {

namespace {

namespace fs = std::filesystem;
using model::BackboneDescription;
using model::CableDescription;
using model::DiskDescription;
using model::HoleDescription;
using model::JointKind;
using model::RobotDescription;
using model::SectionDescription;

constexpr const char* kDefaultRobotFile = "robots/aeroengine-16dof.yaml";
constexpr int kFormatVersion = 1;

// ---------------------------------------------------------------------------------------------
// Units: the one place where the file's units meet SI. The writer inverts exactly these.

/// How a unit converts to SI.
enum class Scale {
  None,     ///< already SI (N, m/s², plain numbers)
  Decimal,  ///< a power of ten (mm, g, GPa): the decimal exponent is shifted before rounding, so the
            ///< value reads exactly as if it had been written in SI
  Degree,   ///< degrees: converted in extended precision, rounded once
};

/// A unit a key names in its suffix.
struct Unit {
  const char* label;  ///< for messages ("mm", "°", ...); "" for a plain number
  Scale scale;
  int exponent;  ///< SI value = file value × 10^exponent (Scale::Decimal)
};

constexpr Unit kPlain{"", Scale::None, 0};
constexpr Unit kMm{"mm", Scale::Decimal, -3};
constexpr Unit kDeg{"°", Scale::Degree, 0};
constexpr Unit kGram{"g", Scale::Decimal, -3};
constexpr Unit kGpa{"GPa", Scale::Decimal, 9};
constexpr Unit kNewton{"N", Scale::None, 0};
constexpr Unit kAcceleration{"m/s²", Scale::None, 0};

/// A decimal number split into its mantissa ("-12.7") and decimal exponent.
struct DecimalText {
  std::string mantissa;
  long exponent = 0;
};

/// Splits "[+-]digits[.digits][e[+-]digits]"; nullopt for anything else (words, hex, .inf, ...).
std::optional<DecimalText> split_decimal(std::string_view s) {
  DecimalText out;
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
    if (s[i] == '-') out.mantissa += '-';
    ++i;
  }
  bool digits = false;
  bool point = false;
  for (; i < s.size(); ++i) {
    const char ch = s[i];
    if (std::isdigit(static_cast<unsigned char>(ch))) {
      out.mantissa += ch;
      digits = true;
    } else if (ch == '.' && !point) {
      if (!digits) out.mantissa += '0';
      out.mantissa += ch;
      point = true;
    } else {
      break;
    }
  }
  if (!digits) return std::nullopt;
  if (out.mantissa.back() == '.') out.mantissa += '0';
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
    if (i == s.size()) return std::nullopt;
    for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i)
      out.exponent = std::min(out.exponent * 10 + (s[i] - '0'), 100000L);
    if (negative) out.exponent = -out.exponent;
  }
  if (i != s.size()) return std::nullopt;
  return out;
}

/// The SI value of a number written in the unit; nullopt when it is not a number or out of range.
std::optional<double> text_to_si(std::string_view text, const Unit& unit) {
  const auto parts = split_decimal(text);
  if (!parts) return std::nullopt;
  const long exponent = parts->exponent + (unit.scale == Scale::Decimal ? unit.exponent : 0);
  const std::string number = fmt::format("{}e{}", parts->mantissa, exponent);
  const char* first = number.data();
  const char* last = number.data() + number.size();
  if (unit.scale == Scale::Degree) {
    long double degrees = 0;
    const auto [end, ec] = std::from_chars(first, last, degrees);
    if (ec != std::errc() || end != last) return std::nullopt;
    const double si = static_cast<double>(degrees * (std::numbers::pi_v<long double> / 180.0L));
    return std::isfinite(si) ? std::optional<double>(si) : std::nullopt;
  }
  double si = 0;
  const auto [end, ec] = std::from_chars(first, last, si);
  if (ec != std::errc() || end != last || !std::isfinite(si)) return std::nullopt;
  return si;
}

/// Moves the decimal point of a number's text by `shift` places, in plain notation where it is short.
std::string shift_decimal(const std::string& text, long shift) {
  const auto parts = split_decimal(text);
  if (!parts) return text;
  std::string digits = parts->mantissa;
  const bool negative = !digits.empty() && digits.front() == '-';
  if (negative) digits.erase(0, 1);
  long exponent = parts->exponent + shift;  // value = digits × 10^exponent
  if (const auto dot = digits.find('.'); dot != std::string::npos) {
    exponent -= static_cast<long>(digits.size() - dot - 1);
    digits.erase(dot, 1);
  }
  digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size() - 1));
  if (digits == "0") return negative ? "-0" : "0";
  while (digits.size() > 1 && digits.back() == '0') {
    digits.pop_back();
    ++exponent;
  }
  const long n = static_cast<long>(digits.size());
  std::string out;
  if (exponent >= 0 && n + exponent <= 17) {
    out = digits + std::string(static_cast<std::size_t>(exponent), '0');
  } else if (exponent < 0 && n + exponent > 0) {
    out = digits.substr(0, static_cast<std::size_t>(n + exponent)) + "." + digits.substr(static_cast<std::size_t>(n + exponent));
  } else if (exponent < 0 && n + exponent > -5) {
    out = "0." + std::string(static_cast<std::size_t>(-(n + exponent)), '0') + digits;
  } else {
    out = digits.substr(0, 1) + (n > 1 ? "." + digits.substr(1) : std::string()) + fmt::format("e{}", exponent + n - 1);
  }
  return negative ? "-" + out : out;
}

/// The shortest text, in the unit, that text_to_si() reads back as exactly `si`.
std::string si_to_text(double si, const Unit& unit) {
  if (std::isnan(si)) return ".nan";
  if (std::isinf(si)) return si > 0 ? ".inf" : "-.inf";
  if (unit.scale == Scale::None) return fmt::format("{}", si);
  if (unit.scale == Scale::Decimal) return shift_decimal(fmt::format("{}", si), -unit.exponent);
  // Degrees: try the neighbours of the double and of the extended-precision value; keep the shortest exact one.
  std::vector<std::string> candidates;
  double d = si * units::kDegPerRad;
  double d_down = d;
  candidates.push_back(fmt::format("{}", d));
  for (int k = 0; k < 8; ++k) {
    d = std::nextafter(d, std::numeric_limits<double>::infinity());
    d_down = std::nextafter(d_down, -std::numeric_limits<double>::infinity());
    candidates.push_back(fmt::format("{}", d));
    candidates.push_back(fmt::format("{}", d_down));
  }
  long double e = static_cast<long double>(si) * (180.0L / std::numbers::pi_v<long double>);
  long double e_down = e;
  candidates.push_back(fmt::format("{}", e));
  for (int k = 0; k < 4; ++k) {
    e = std::nextafterl(e, std::numeric_limits<long double>::infinity());
    e_down = std::nextafterl(e_down, -std::numeric_limits<long double>::infinity());
    candidates.push_back(fmt::format("{}", e));
    candidates.push_back(fmt::format("{}", e_down));
  }
  std::optional<std::string> best;
  for (const auto& text : candidates)
    if (text_to_si(text, unit) == si && (!best || text.size() < best->size())) best = text;
  return best ? *best : candidates.front();
}

/// Unit suffixes of the schema's keys (compound ones first).
constexpr std::string_view kKeyUnitSuffixes[] = {"m_s2", "mm", "deg", "gpa", "g", "n"};

/// Words that look like a unit, to tell a wrong unit suffix from a misspelled key.
bool is_unit_word(std::string word) {
  std::transform(word.begin(), word.end(), word.begin(), [](unsigned char ch) { return std::tolower(ch); });
  static const std::set<std::string> words = {
      "m",    "cm",      "mm",     "um",     "µm",      "nm",  "km",     "in",    "inch", "inches", "ft",
      "deg",  "degs",    "degree", "degrees", "rad",    "rads", "radian", "radians", "g",  "kg",     "mg",
      "gram", "grams",   "lb",     "n",      "kn",      "mn",  "newton", "newtons", "pa", "kpa",    "mpa",
      "gpa",  "psi",     "m_s2",   "mm_s2",  "m_s_2",   "ms2", "g0",     "percent", "s",  "ms"};
  return words.count(word) > 0;
}

/// Splits a schema key into its name and unit suffix: "length_mm" → {"length", "mm"}.
std::pair<std::string, std::string> split_unit(const std::string& key) {
  for (std::string_view suffix : kKeyUnitSuffixes) {
    const std::string tail = "_" + std::string(suffix);
    if (key.size() > tail.size() && key.ends_with(tail)) return {key.substr(0, key.size() - tail.size()), std::string(suffix)};
  }
  return {key, ""};
}

// ---------------------------------------------------------------------------------------------
// Suggestions

/// Optimal-string-alignment distance (Levenshtein plus transpositions), case-insensitive.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  const auto lower = [](char ch) { return static_cast<char>(std::tolower(static_cast<unsigned char>(ch))); };
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

/// The candidate closest to word, if it is close enough to be a likely typo.
std::optional<std::string> closest(const std::string& word, const std::vector<std::string>& candidates) {
  const std::size_t allowed = word.size() <= 4 ? 1 : word.size() <= 10 ? 2 : 3;
  std::optional<std::string> best;
  std::size_t best_distance = allowed + 1;
  for (const auto& candidate : candidates) {
    const std::size_t distance = edit_distance(word, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

std::string join(const std::vector<std::string>& words, std::string_view separator = ", ") {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += separator;
    out += words[i];
  }
  return out;
}

/// The message for a key the map does not know: a missing unit, a wrong unit, a typo, or none of these.
std::string unknown_key_message(const std::string& key, const std::vector<std::string>& known, const std::string& what) {
  for (const auto& k : known) {
    const auto [base, unit] = split_unit(k);
    if (unit.empty()) continue;
    if (key == base) return fmt::format("'{}' has no unit; give the unit in the key: {}", key, k);
    if (key.size() > base.size() + 1 && key.starts_with(base + "_") && is_unit_word(key.substr(base.size() + 1)))
      return fmt::format("unknown unit '{}'; this key takes {}: write {}", key.substr(base.size() + 1), unit, k);
  }
  if (auto near = closest(key, known)) return fmt::format("unknown key '{}'; did you mean '{}'?", key, *near);
  for (const auto& k : known)
    if (k.ends_with("_" + key) || k.starts_with(key + "_"))
      return fmt::format("unknown key '{}'; did you mean '{}'?", key, k);
  return fmt::format("unknown key '{}'; {} takes: {}", key, what, join(known));
}

// ---------------------------------------------------------------------------------------------
// Where values come from

/// Where a value was written in the file: its line and its key path there.
struct Origin {
  int line = 0;
  std::string source;
};
/// Description path (in the file's key names) → where its value was written.
using OriginMap = std::map<std::string, Origin>;
/// Origins of a parsed item's parts, by path relative to the item ("" is the item's own key).
using Origins = std::vector<std::pair<std::string, Origin>>;

/// A parsed value with the origins of its parts.
template <class T>
struct Item {
  T value{};
  Origins origins;
  const Origin& origin() const { return origins.front().second; }
};

void record(OriginMap& map, const std::string& path, const Origins& origins) {
  for (const auto& [relative, origin] : origins) map[path + relative] = origin;
}

/// The origin of the longest prefix of path that the map knows ("cables[4].hole.diameter_mm" →
/// "cables[4].hole" → "cables[4]" → "cables").
Origin find_origin(const OriginMap& map, std::string path) {
  while (!path.empty()) {
    if (const auto it = map.find(path); it != map.end()) return it->second;
    const auto cut = path.find_last_of(".[");
    if (cut == std::string::npos) break;
    path.resize(cut);
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// Reading YAML nodes

class Context {
 public:
  explicit Context(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(int line, const std::string& key, const std::string& what) const {
    throw ParseError(file_, line, key, what);
  }

 private:
  std::string file_;
};

int line_of(const YAML::Node& node, int fallback) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() || mark.line < 0 ? fallback : mark.line + 1;
}

const char* describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar: return "a single value";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined: return "no value";
  }
  return "no value";
}

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

/// One key of a map with its value.
struct Entry {
  std::string key;
  YAML::Node value;
  int line = 0;      ///< line of the key
  std::string path;  ///< full key path
};

/// A YAML map, checked for type and duplicate keys, with its known keys for the unknown-key check.
class MapView {
 public:
  /// @param what names the map in messages ("a disk", "a cable entry", ...).
  MapView(const Context& context, const YAML::Node& node, std::string path, int line, const std::vector<std::string>& known,
          std::string what)
      : context_(context), path_(std::move(path)), line_(line), known_(known), what_(std::move(what)) {
    if (!node.IsMap())
      context_.fail(line_, path_, fmt::format("expected {} (a map of keys), got {}", what_, describe(node)));
    for (const auto& kv : node) {
      const int key_line = line_of(kv.first, line_);
      if (!kv.first.IsScalar()) context_.fail(key_line, path_, "a key must be a plain name, not a list or a map");
      Entry entry{kv.first.Scalar(), kv.second, key_line, child_path(path_, kv.first.Scalar())};
      if (const Entry* previous = find(entry.key))
        context_.fail(entry.line, entry.path, fmt::format("duplicate key; it is already given on line {}", previous->line));
      entries_.push_back(std::move(entry));
    }
  }

  /// Throws for the first key that is not one of the known keys.
  void check_unknown() const {
    for (const Entry& e : entries_)
      if (std::find(known_.begin(), known_.end(), e.key) == known_.end())
        context_.fail(e.line, e.path, unknown_key_message(e.key, known_, what_));
  }

  const Entry* find(std::string_view key) const {
    for (const Entry& e : entries_)
      if (e.key == key) return &e;
    return nullptr;
  }

  /// @param hint what to say after "missing key '...'"; by default, where it is missing.
  const Entry& require(const std::string& key, const std::string& hint = "") const {
    if (const Entry* e = find(key)) return *e;
    context_.fail(line_, child_path(path_, key),
                  fmt::format("missing key '{}'{}", key, hint.empty() ? fmt::format(" in {}", what_) : "; " + hint));
  }
  const std::vector<std::string>& known() const { return known_; }
  const std::string& what() const { return what_; }

  const std::vector<Entry>& entries() const { return entries_; }
  const std::string& path() const { return path_; }
  int line() const { return line_; }

 private:
  const Context& context_;
  std::string path_;
  int line_;
  std::vector<std::string> known_;
  std::string what_;
  std::vector<Entry> entries_;
};

enum class Sign { Any, Positive, NonNegative };

std::string with_unit(const std::string& value, const Unit& unit) {
  if (unit.label[0] == '\0') return value;
  return std::string(unit.label) == "°" ? value + "°" : value + " " + unit.label;
}

/// Reads a number in the key's unit and returns it in SI.
double read_number(const Context& c, const YAML::Node& node, int line, const std::string& path, const Unit& unit, Sign sign) {
  const std::string expected = unit.label[0] == '\0' ? std::string("a number") : fmt::format("a number in {}", unit.label);
  if (!node.IsScalar()) c.fail(line, path, fmt::format("expected {}, got {}", expected, describe(node)));
  const std::string& text = node.Scalar();
  if (!split_decimal(text)) c.fail(line, path, fmt::format("expected {}, got '{}'", expected, text));
  const auto value = text_to_si(text, unit);
  if (!value) c.fail(line, path, fmt::format("'{}' is out of range; expected a finite number", text));
  if (sign == Sign::Positive && !(*value > 0.0))
    c.fail(line, path, fmt::format("must be greater than zero, got {}", with_unit(text, unit)));
  if (sign == Sign::NonNegative && *value < 0.0)
    c.fail(line, path, fmt::format("must not be negative, got {}", with_unit(text, unit)));
  return *value;
}

double read_number(const Context& c, const Entry& e, const Unit& unit, Sign sign) {
  return read_number(c, e.value, e.line, e.path, unit, sign);
}

int read_int(const Context& c, const Entry& e, int minimum) {
  if (!e.value.IsScalar()) c.fail(e.line, e.path, fmt::format("expected a whole number, got {}", describe(e.value)));
  std::string_view text = e.value.Scalar();
  if (text.size() > 1 && text.front() == '+') text.remove_prefix(1);
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size())
    c.fail(e.line, e.path, fmt::format("expected a whole number, got '{}'", e.value.Scalar()));
  if (value < minimum) c.fail(e.line, e.path, fmt::format("must be at least {}, got {}", minimum, value));
  return value;
}

std::string read_text(const Context& c, const Entry& e) {
  if (!e.value.IsScalar()) c.fail(e.line, e.path, fmt::format("expected a text value, got {}", describe(e.value)));
  return e.value.Scalar();
}

/// A list of n numbers in the key's unit, in SI.
std::vector<double> read_numbers(const Context& c, const Entry& e, std::size_t n, const Unit& unit) {
  const std::string like = n == 3 ? "[0, 0, 0]" : "[...]";
  if (!e.value.IsSequence())
    c.fail(e.line, e.path, fmt::format("expected a list of {} numbers like {}, got {}", n, like, describe(e.value)));
  if (e.value.size() != n)
    c.fail(e.line, e.path, fmt::format("expected a list of {} numbers, got {}", n, e.value.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(read_number(c, e.value[i], line_of(e.value[i], e.line), fmt::format("{}[{}]", e.path, i), unit, Sign::Any));
  return out;
}

Vector3 read_vector3(const Context& c, const Entry& e, const Unit& unit) {
  const auto v = read_numbers(c, e, 3, unit);
  return {v[0], v[1], v[2]};
}

template <class T>
Item<T> leaf(T value, const Entry& e) {
  return {std::move(value), {{"", {e.line, e.path}}}};
}

// ---------------------------------------------------------------------------------------------
// Schema

const std::vector<std::string> kTopKeys = {"format_version", "name",    "summary",  "gravity_m_s2", "base",
                                           "tool",           "friction", "stages", "sections",     "cables"};
const std::vector<std::string> kBaseKeys = {"position_mm", "rotation_deg"};
const std::vector<std::string> kToolKeys = {"position_mm", "rotation_deg", "mass_g"};
const std::vector<std::string> kFrictionKeys = {"psi_unit", "mu_coefficients"};
const std::vector<std::string> kLayerKeys = {"joint", "length_mm", "joints", "disk", "interlock_deg", "limits_deg", "backbone"};
const std::vector<std::string> kDiskKeys = {"outer_diameter_mm", "inner_diameter_mm", "thickness_mm", "mass_g"};
const std::vector<std::string> kAngleKeys = {"positive", "negative"};
const std::vector<std::string> kBackboneKeys = {"youngs_modulus_gpa", "rod_diameter_mm", "rod_count", "rod_offset_mm"};
const std::vector<std::string> kCablePropertyKeys = {"diameter_mm",   "effective_modulus_gpa", "axial_stiffness_n",
                                                     "breaking_load_n", "rated_load_n",        "pretension_n",
                                                     "outside_length_mm"};
const std::vector<std::string> kHoleKeys = {"pitch_radius_mm", "phase_deg", "diameter_mm"};
const std::vector<std::string> kJointKinds = {"bevelled", "twin_pivot", "continuous"};

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
const std::vector<std::string> kStageKeys = concat(kLayerKeys, {"cable"});
const std::vector<std::string> kSectionKeys = concat({"stage"}, kLayerKeys);
const std::vector<std::string> kCableKeys = concat({"name", "section", "hole", "holes"}, kCablePropertyKeys);

/// Angles towards the positive and the negative side [rad].
struct AnglePair {
  double positive = 0.0;
  double negative = 0.0;
};

/// The section keys a stage or a section entry gives (each optional).
struct SectionLayer {
  std::optional<Item<JointKind>> joint;
  std::optional<Item<double>> length;
  std::optional<Item<int>> joints;
  std::optional<Item<DiskDescription>> disk;
  std::optional<Item<AnglePair>> interlock;
  std::optional<Item<AnglePair>> limits;
  std::optional<Item<BackboneDescription>> backbone;
};

/// The cable properties a stage's cable defaults or a cable entry gives (each optional).
struct CableLayer {
  std::optional<Item<double>> diameter;
  std::optional<Item<double>> effective_modulus;
  std::optional<Item<double>> axial_stiffness;
  std::optional<Item<double>> breaking_load;
  std::optional<Item<double>> rated_load;
  std::optional<Item<double>> pretension;
  std::optional<Item<double>> outside_length;
};

struct Stage {
  SectionLayer section;
  CableLayer cable;
};
using StageMap = std::map<std::string, Stage>;

/// Reads a fixed sub-map whose keys are all required, recording the origins of its parts.
class SubMap {
 public:
  SubMap(const Context& c, const Entry& e, const std::vector<std::string>& keys, const std::string& what)
      : c_(c), map_(c, e.value, e.path, e.line, keys, what) {
    map_.check_unknown();
    origins_.push_back({"", {e.line, e.path}});
  }
  const Entry& get(const std::string& key) {
    const Entry& e = map_.require(key, fmt::format("{} needs: {}", map_.what(), join(map_.known())));
    origins_.push_back({"." + key, {e.line, e.path}});
    return e;
  }
  double number(const std::string& key, const Unit& unit, Sign sign) { return read_number(c_, get(key), unit, sign); }
  Origins take_origins() { return std::move(origins_); }

 private:
  const Context& c_;
  MapView map_;
  Origins origins_;
};

Item<DiskDescription> parse_disk(const Context& c, const Entry& e) {
  SubMap m(c, e, kDiskKeys, "a disk");
  DiskDescription d;
  d.outer_diameter = m.number("outer_diameter_mm", kMm, Sign::Positive);
  d.inner_diameter = m.number("inner_diameter_mm", kMm, Sign::NonNegative);
  d.thickness = m.number("thickness_mm", kMm, Sign::Positive);
  d.mass = m.number("mass_g", kGram, Sign::NonNegative);
  return {d, m.take_origins()};
}

Item<AnglePair> parse_angles(const Context& c, const Entry& e) {
  SubMap m(c, e, kAngleKeys, e.key);
  AnglePair a;
  a.positive = m.number("positive", kDeg, Sign::Any);
  a.negative = m.number("negative", kDeg, Sign::Any);
  return {a, m.take_origins()};
}

Item<BackboneDescription> parse_backbone(const Context& c, const Entry& e) {
  SubMap m(c, e, kBackboneKeys, "a backbone");
  BackboneDescription b;
  b.youngs_modulus = m.number("youngs_modulus_gpa", kGpa, Sign::Positive);
  b.rod_diameter = m.number("rod_diameter_mm", kMm, Sign::Positive);
  b.rod_count = read_int(c, m.get("rod_count"), 1);
  b.rod_offset = m.number("rod_offset_mm", kMm, Sign::NonNegative);
  return {b, m.take_origins()};
}

Item<HoleDescription> parse_hole(const Context& c, const Entry& e) {
  SubMap m(c, e, kHoleKeys, "a hole");
  HoleDescription h;
  h.pitch_radius = m.number("pitch_radius_mm", kMm, Sign::Positive);
  h.phase = m.number("phase_deg", kDeg, Sign::Any);
  h.diameter = m.number("diameter_mm", kMm, Sign::Positive);
  return {h, m.take_origins()};
}

Item<JointKind> parse_joint_kind(const Context& c, const Entry& e) {
  const std::string word = read_text(c, e);
  if (word == "bevelled") return leaf(JointKind::Bevelled, e);
  if (word == "twin_pivot") return leaf(JointKind::TwinPivot, e);
  if (word == "continuous") return leaf(JointKind::Continuous, e);
  std::string what = fmt::format("unknown joint kind '{}'; expected bevelled, twin_pivot or continuous", word);
  if (auto near = closest(word, kJointKinds)) what += fmt::format(" (did you mean '{}'?)", *near);
  c.fail(e.line, e.path, what);
}

SectionLayer parse_section_layer(const Context& c, const MapView& m) {
  SectionLayer l;
  if (const Entry* e = m.find("joint")) l.joint = parse_joint_kind(c, *e);
  if (const Entry* e = m.find("length_mm")) l.length = leaf(read_number(c, *e, kMm, Sign::Positive), *e);
  if (const Entry* e = m.find("joints")) l.joints = leaf(read_int(c, *e, 1), *e);
  if (const Entry* e = m.find("disk")) l.disk = parse_disk(c, *e);
  if (const Entry* e = m.find("interlock_deg")) l.interlock = parse_angles(c, *e);
  if (const Entry* e = m.find("limits_deg")) l.limits = parse_angles(c, *e);
  if (const Entry* e = m.find("backbone")) l.backbone = parse_backbone(c, *e);
  return l;
}

/// interlock_deg belongs to bevelled and twin-pivot joints, limits_deg to continuous ones.
void check_angle_key(const Context& c, const SectionLayer& l, JointKind kind) {
  if (kind == JointKind::Continuous && l.interlock)
    c.fail(l.interlock->origin().line, l.interlock->origin().source,
           "a continuous joint has no bevels to interlock: give its bending limits as limits_deg {positive, negative}, "
           "or leave them out for none");
  if (kind != JointKind::Continuous && l.limits)
    c.fail(l.limits->origin().line, l.limits->origin().source,
           fmt::format("limits_deg is for continuous joints; a {} joint takes interlock_deg {{positive, negative}}",
                       model::to_string(kind)));
}

CableLayer parse_cable_layer(const Context& c, const MapView& m) {
  CableLayer l;
  auto number = [&](const char* key, const Unit& unit, Sign sign, std::optional<Item<double>>& out) {
    if (const Entry* e = m.find(key)) out = leaf(read_number(c, *e, unit, sign), *e);
  };
  number("diameter_mm", kMm, Sign::Positive, l.diameter);
  number("effective_modulus_gpa", kGpa, Sign::Positive, l.effective_modulus);
  number("axial_stiffness_n", kNewton, Sign::Positive, l.axial_stiffness);
  number("breaking_load_n", kNewton, Sign::Positive, l.breaking_load);
  number("rated_load_n", kNewton, Sign::Positive, l.rated_load);
  number("pretension_n", kNewton, Sign::NonNegative, l.pretension);
  number("outside_length_mm", kMm, Sign::NonNegative, l.outside_length);
  if (l.effective_modulus && l.axial_stiffness) {
    const Origin& a = l.effective_modulus->origin();
    const Origin& b = l.axial_stiffness->origin();
    const Origin& second = a.line > b.line ? a : b;
    c.fail(second.line, second.source,
           "give either effective_modulus_gpa (EA = E·π·d²/4) or axial_stiffness_n (EA), not both");
  }
  return l;
}

std::string unknown_stage_message(const std::string& name, const StageMap& stages) {
  std::vector<std::string> names;
  for (const auto& [stage_name, stage] : stages) names.push_back(stage_name);
  if (names.empty()) return fmt::format("unknown stage '{}': the file defines no stages", name);
  std::string what = fmt::format("unknown stage '{}'", name);
  if (auto near = closest(name, names)) what += fmt::format("; did you mean '{}'?", *near);
  return what + fmt::format(" (the file's stages: {})", join(names));
}

StageMap parse_stages(const Context& c, const Entry& e) {
  StageMap stages;
  const MapView m(c, e.value, e.path, e.line, {}, "stages (a map of stage names to stage defaults)");
  for (const Entry& s : m.entries()) {
    if (s.key.empty()) c.fail(s.line, s.path, "a stage needs a name");
    const MapView sm(c, s.value, s.path, s.line, kStageKeys, fmt::format("stage '{}'", s.key));
    sm.check_unknown();
    Stage stage;
    stage.section = parse_section_layer(c, sm);
    if (stage.section.joint) check_angle_key(c, stage.section, stage.section.joint->value);
    if (const Entry* ce = sm.find("cable")) {
      const MapView cm(c, ce->value, ce->path, ce->line, kCablePropertyKeys, "the cable defaults of a stage");
      cm.check_unknown();
      stage.cable = parse_cable_layer(c, cm);
    }
    stages.emplace(s.key, std::move(stage));
  }
  return stages;
}

SectionDescription parse_section(const Context& c, const YAML::Node& node, int index, int list_line, const StageMap& stages,
                                 OriginMap& origins) {
  const std::string path = fmt::format("sections[{}]", index);
  const int line = line_of(node, list_line);
  const MapView m(c, node, path, line, kSectionKeys, "a section entry");
  if (const Entry* e = m.find("cable"))
    c.fail(e->line, e->path,
           "a section entry cannot set cable properties; give them in its stage's cable defaults or in each cable entry");
  m.check_unknown();
  origins[path] = {line, path};

  const Entry& stage_entry = m.require("stage", "a section entry names its stage, e.g. {stage: body}");
  const std::string stage_name = read_text(c, stage_entry);
  const auto stage = stages.find(stage_name);
  if (stage == stages.end()) c.fail(stage_entry.line, stage_entry.path, unknown_stage_message(stage_name, stages));
  origins[path + ".stage"] = {stage_entry.line, stage_entry.path};

  const SectionLayer own = parse_section_layer(c, m);
  const SectionLayer& inherited = stage->second.section;
  // The section's own key wins; otherwise the stage's. Records where the value came from.
  auto resolve = [&]<class T>(const std::optional<Item<T>>& mine, const std::optional<Item<T>>& stages_item,
                              const std::string& key) -> const Item<T>& {
    const std::optional<Item<T>>& chosen = mine ? mine : stages_item;
    if (!chosen)
      c.fail(line, path + "." + key,
             fmt::format("missing key '{}': neither this section nor its stage '{}' gives it", key, stage_name));
    record(origins, path + "." + key, chosen->origins);
    return *chosen;
  };

  SectionDescription s;
  s.stage = stage_name;
  s.joint_kind = resolve(own.joint, inherited.joint, "joint").value;
  s.length = resolve(own.length, inherited.length, "length_mm").value;
  s.joint_count = resolve(own.joints, inherited.joints, "joints").value;
  s.disk = resolve(own.disk, inherited.disk, "disk").value;
  s.backbone = resolve(own.backbone, inherited.backbone, "backbone").value;
  check_angle_key(c, own, s.joint_kind);
  if (s.joint_kind != JointKind::Continuous) {
    if (!own.interlock && !inherited.interlock)
      c.fail(line, path + ".interlock_deg",
             fmt::format("missing key 'interlock_deg': a {} section needs its interlock angles {{positive, negative}}, "
                         "and neither this section nor its stage '{}' gives them",
                         model::to_string(s.joint_kind), stage_name));
    const AnglePair a = resolve(own.interlock, inherited.interlock, "interlock_deg").value;
    s.interlock_positive = a.positive;
    s.interlock_negative = a.negative;
    s.has_limits = true;
  } else if (own.limits || inherited.limits) {
    const Item<AnglePair>& limits = resolve(own.limits, inherited.limits, "limits_deg");
    // compile() names a continuous section's limits interlock_deg.
    record(origins, path + ".interlock_deg", limits.origins);
    s.interlock_positive = limits.value.positive;
    s.interlock_negative = limits.value.negative;
    s.has_limits = true;
  } else {
    s.has_limits = false;
  }
  return s;
}

CableDescription parse_cable(const Context& c, const YAML::Node& node, int index, int list_line,
                             const std::vector<SectionDescription>& sections, const StageMap& stages, OriginMap& origins) {
  const std::string path = fmt::format("cables[{}]", index);
  const int line = line_of(node, list_line);
  const MapView m(c, node, path, line, kCableKeys, "a cable entry");
  m.check_unknown();
  origins[path] = {line, path};

  CableDescription cable;
  const Entry& name = m.require("name");
  cable.name = read_text(c, name);
  if (cable.name.empty()) c.fail(name.line, name.path, "a cable needs a name");
  origins[path + ".name"] = {name.line, name.path};

  const Entry& section = m.require("section");
  const int section_number = read_int(c, section, std::numeric_limits<int>::min());
  const int section_count = static_cast<int>(sections.size());
  if (section_number < 1 || section_number > section_count)
    c.fail(section.line, section.path,
           fmt::format("cable '{}' is anchored at section {}, but the robot has sections 1 to {} (numbered from the base)",
                       cable.name, section_number, section_count));
  cable.section = section_number - 1;
  origins[path + ".section"] = {section.line, section.path};

  const Item<HoleDescription> hole = parse_hole(c, m.require("hole"));
  cable.hole = hole.value;
  record(origins, path + ".hole", hole.origins);

  if (const Entry* holes = m.find("holes")) {
    origins[path + ".holes"] = {holes->line, holes->path};
    const MapView hm(c, holes->value, holes->path, holes->line, {}, "holes (a map of stage names to holes)");
    for (const Entry& h : hm.entries()) {
      if (!stages.count(h.key)) c.fail(h.line, h.path, unknown_stage_message(h.key, stages));
      const Item<HoleDescription> stage_hole = parse_hole(c, h);
      cable.stage_holes[h.key] = stage_hole.value;
      record(origins, path + ".holes." + h.key, stage_hole.origins);
    }
  }

  const std::string& stage_name = sections[static_cast<std::size_t>(cable.section)].stage;
  const CableLayer own = parse_cable_layer(c, m);
  const CableLayer& inherited = stages.at(stage_name).cable;
  auto missing = [&](const std::string& key) {
    c.fail(line, path + "." + key,
           fmt::format("missing key '{}': neither this cable nor the cable defaults of stage '{}' (the stage of its "
                       "section {}) give it",
                       key, stage_name, section_number));
  };
  auto resolve = [&](const std::optional<Item<double>>& mine, const std::optional<Item<double>>& stages_item,
                     const std::string& key) {
    const std::optional<Item<double>>& chosen = mine ? mine : stages_item;
    if (!chosen) missing(key);
    record(origins, path + "." + key, chosen->origins);
    return chosen->value;
  };
  cable.diameter = resolve(own.diameter, inherited.diameter, "diameter_mm");
  // EA: the cable's own choice of key wins over the stage's.
  const CableLayer& ea_layer = own.axial_stiffness || own.effective_modulus ? own : inherited;
  if (ea_layer.axial_stiffness) {
    cable.axial_stiffness = ea_layer.axial_stiffness->value;
    record(origins, path + ".axial_stiffness_n", ea_layer.axial_stiffness->origins);
  } else if (ea_layer.effective_modulus) {
    cable.axial_stiffness = ea_layer.effective_modulus->value * units::kPi * cable.diameter * cable.diameter / 4.0;
    record(origins, path + ".axial_stiffness_n", ea_layer.effective_modulus->origins);
    record(origins, path + ".effective_modulus_gpa", ea_layer.effective_modulus->origins);
  } else {
    c.fail(line, path + ".axial_stiffness_n",
           fmt::format("missing key 'axial_stiffness_n' (or effective_modulus_gpa): neither this cable nor the cable "
                       "defaults of stage '{}' (the stage of its section {}) give it",
                       stage_name, section_number));
  }
  cable.breaking_load = resolve(own.breaking_load, inherited.breaking_load, "breaking_load_n");
  cable.rated_load = resolve(own.rated_load, inherited.rated_load, "rated_load_n");
  cable.pretension = resolve(own.pretension, inherited.pretension, "pretension_n");
  cable.outside_length = resolve(own.outside_length, inherited.outside_length, "outside_length_mm");
  return cable;
}

const YAML::Node& require_list(const Context& c, const Entry& e, const char* what) {
  if (!e.value.IsSequence())
    c.fail(e.line, e.path, fmt::format("expected a list of {} (entries starting with '-'), got {}", what, describe(e.value)));
  return e.value;
}

RobotDescription parse_root(const Context& c, const YAML::Node& root, OriginMap& origins) {
  if (!root.IsDefined() || root.IsNull())
    c.fail(1, "", "the file holds no robot description; it should start with 'format_version: 1'");
  const MapView m(c, root, "", 1, kTopKeys, "a robot file");
  RobotDescription d;

  // The version first: a newer file's keys are not errors of this version.
  const Entry& version = m.require("format_version");
  d.format_version = read_int(c, version, std::numeric_limits<int>::min());
  if (d.format_version != kFormatVersion)
    c.fail(version.line, version.path,
           fmt::format("unsupported format version {} (this build reads version {})", d.format_version, kFormatVersion));
  origins["format_version"] = {version.line, version.path};
  m.check_unknown();

  const Entry& name = m.require("name");
  d.name = read_text(c, name);
  if (d.name.empty()) c.fail(name.line, name.path, "the robot needs a name");
  origins["name"] = {name.line, name.path};
  if (const Entry* summary = m.find("summary")) d.summary = read_text(c, *summary);

  const Entry& gravity = m.require("gravity_m_s2");
  d.gravity_W = read_vector3(c, gravity, kAcceleration);
  origins["gravity_m_s2"] = {gravity.line, gravity.path};

  {
    SubMap base(c, m.require("base"), kBaseKeys, "base");
    d.base.position = read_vector3(c, base.get("position_mm"), kMm);
    d.base.rotation_xyz = read_vector3(c, base.get("rotation_deg"), kDeg);
    record(origins, "base", base.take_origins());
  }
  {
    SubMap tool(c, m.require("tool"), kToolKeys, "tool");
    d.tool.position = read_vector3(c, tool.get("position_mm"), kMm);
    d.tool.rotation_xyz = read_vector3(c, tool.get("rotation_deg"), kDeg);
    d.tool_mass = tool.number("mass_g", kGram, Sign::NonNegative);
    record(origins, "tool", tool.take_origins());
  }
  {
    SubMap friction(c, m.require("friction"), kFrictionKeys, "friction");
    const Entry& unit = friction.get("psi_unit");
    const std::string psi_unit = read_text(c, unit);
    if (psi_unit != "deg" && psi_unit != "rad")
      c.fail(unit.line, unit.path, fmt::format("expected deg or rad (the unit of ψ in μ(ψ)), got '{}'", psi_unit));
    const auto mu = read_numbers(c, friction.get("mu_coefficients"), 3, kPlain);
    // μ = c0 + c1·ψ + c2·ψ²: with ψ in degrees, ψ_deg = ψ_rad·(180/π).
    const double scale = psi_unit == "deg" ? units::kDegPerRad : 1.0;
    d.friction.coefficients = {mu[0], mu[1] * scale, mu[2] * scale * scale};
    record(origins, "friction", friction.take_origins());
  }

  StageMap stages;
  if (const Entry* e = m.find("stages")) {
    stages = parse_stages(c, *e);
    origins["stages"] = {e->line, e->path};
  }

  const Entry& sections = m.require("sections");
  origins["sections"] = {sections.line, sections.path};
  const YAML::Node& section_list = require_list(c, sections, "section entries");
  for (std::size_t i = 0; i < section_list.size(); ++i)
    d.sections.push_back(parse_section(c, section_list[i], static_cast<int>(i), sections.line, stages, origins));

  const Entry& cables = m.require("cables");
  origins["cables"] = {cables.line, cables.path};
  const YAML::Node& cable_list = require_list(c, cables, "cable entries");
  for (std::size_t i = 0; i < cable_list.size(); ++i)
    d.cables.push_back(parse_cable(c, cable_list[i], static_cast<int>(i), cables.line, d.sections, stages, origins));
  return d;
}

/// Counts documents and notes where each starts, for the pre-scan in load_document().
class DocumentScan : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  YAML::Mark start = YAML::Mark::null_mark();
};

std::string line_text(const std::string& text, int line) {
  std::istringstream in(text);
  std::string row;
  for (int i = 0; i <= line && std::getline(in, row); ++i) {
  }
  return row;
}

/// Loads the one YAML document of a file. yaml-cpp 0.7 neither reports nor gets past some stray
/// tokens (a document starting with ',' yields an endless run of empty documents, so LoadAll never
/// returns): a pre-scan with the event parser reads at most two documents and stops there.
YAML::Node load_document(const Context& c, const std::string& text) {
  auto syntax_error = [&](const YAML::Mark& mark, const std::string& what) {
    const int line = mark.is_null() ? 0 : mark.line + 1;
    const std::string column = mark.is_null() ? std::string() : fmt::format(" (column {})", mark.column + 1);
    c.fail(line, "", fmt::format("YAML syntax error: {}{}", what, column));
  };
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentScan first;
    if (parser.HandleNextDocument(first)) {
      DocumentScan second;
      if (parser.HandleNextDocument(second)) {
        if (second.start.pos == first.start.pos) {
          const std::string row = line_text(text, first.start.line);
          const auto col = static_cast<std::size_t>(std::max(first.start.column, 0));
          const unsigned char ch = col < row.size() ? static_cast<unsigned char>(row[col]) : 0;
          syntax_error(first.start, ch >= 0x21 && ch < 0x7f ? fmt::format("unexpected '{}'", static_cast<char>(ch))
                                                             : std::string("cannot read this line"));
        }
        c.fail(second.start.is_null() ? 0 : second.start.line + 1, "",
               "the file holds more than one YAML document ('---'); a robot file holds one");
      }
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    syntax_error(e.mark, e.msg);
  }
  return {};
}

RobotDescription parse_with_origins(const std::string& yaml_text, const std::string& file_name, OriginMap& origins) {
  const Context c(file_name);
  const YAML::Node root = load_document(c, yaml_text);
  try {
    return parse_root(c, root, origins);
  } catch (const YAML::Exception& e) {
    // Not expected (every access is checked), but never let a yaml-cpp exception escape.
    c.fail(e.mark.is_null() ? 0 : e.mark.line + 1, "", fmt::format("cannot read the YAML: {}", e.msg));
  }
}

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ParseError(path, 0, "", "cannot read the robot file: no such file");
  if (fs::is_directory(path, ec)) throw ParseError(path, 0, "", "cannot read the robot file: it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ParseError(path, 0, "", fmt::format("cannot read the robot file: {}", errno ? std::strerror(errno) : "cannot open it"));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ParseError(path, 0, "", "cannot read the robot file: read error");
  return text.str();
}

// ---------------------------------------------------------------------------------------------
// Writing

std::string vector_text(const Vector3& v, const Unit& unit) {
  return fmt::format("[{}, {}, {}]", si_to_text(v.x(), unit), si_to_text(v.y(), unit), si_to_text(v.z(), unit));
}

/// A string as a YAML scalar: plain when that is unambiguous, else double-quoted.
std::string quoted(const std::string& s) {
  static const std::set<std::string> reserved = {"null", "Null", "NULL", "true", "True", "TRUE", "false", "False",
                                                 "FALSE", "yes", "Yes", "YES", "no",   "No",   "NO",   "on",
                                                 "On",   "ON",  "off",  "Off", "OFF", "y",    "Y",    "n",   "N"};
  const bool plain = !s.empty() && std::isalpha(static_cast<unsigned char>(s.front())) && !reserved.count(s) &&
                     std::all_of(s.begin(), s.end(), [](char ch) {
                       return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '+' || ch == '.';
                     });
  if (plain) return s;
  std::string out = "\"";
  for (char ch : s) {
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20)
          out += fmt::format("\\x{:02x}", static_cast<unsigned char>(ch));
        else
          out += ch;
    }
  }
  return out + "\"";
}

std::string hole_text(const HoleDescription& h) {
  return fmt::format("{{pitch_radius_mm: {}, phase_deg: {}, diameter_mm: {}}}", si_to_text(h.pitch_radius, kMm),
                     si_to_text(h.phase, kDeg), si_to_text(h.diameter, kMm));
}

}  // namespace

model::RobotDescription parse_robot_description(const std::string& yaml_text, const std::string& file_name) {
  OriginMap origins;
  return parse_with_origins(yaml_text, file_name, origins);
}

model::RobotModel parse_robot(const std::string& yaml_text, const std::string& file_name) {
  OriginMap origins;
  const RobotDescription description = parse_with_origins(yaml_text, file_name, origins);
  try {
    return model::RobotModel::compile(description);
  } catch (const model::DescriptionError& e) {
    const Origin origin = find_origin(origins, e.path());
    std::string what = e.reason();
    if (!origin.source.empty() && !e.path().starts_with(origin.source))
      what += fmt::format(" (the value is given at {})", origin.source);
    throw ParseError(file_name, origin.line, e.path(), what);
  }
}

model::RobotModel load_robot(const std::string& path) { return parse_robot(read_text_file(path), path); }

model::RobotDescription load_robot_description(const std::string& path) {
  return parse_robot_description(read_text_file(path), path);
}

std::string data_directory() {
  std::vector<std::string> tried;
  const auto holds_default = [](const fs::path& dir) {
    std::error_code ec;
    return fs::is_regular_file(dir / kDefaultRobotFile, ec);
  };
  if (const char* env = std::getenv("SLENDER_DATA_DIR"); env != nullptr && *env != '\0') {
    if (holds_default(env)) return env;
    tried.push_back(fmt::format("$SLENDER_DATA_DIR ({})", env));
  }
#ifdef SLENDER_SOURCE_DIR_FALLBACK
  if (holds_default(SLENDER_SOURCE_DIR_FALLBACK)) return SLENDER_SOURCE_DIR_FALLBACK;
  tried.push_back(fmt::format("the source tree ({})", SLENDER_SOURCE_DIR_FALLBACK));
#endif
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path share = (exe.parent_path() / ".." / "share" / "slender").lexically_normal();
    if (holds_default(share)) return share.string();
    tried.push_back(fmt::format("the install prefix ({})", share.string()));
  }
  throw Error(fmt::format("cannot find slender's data directory (the one holding {}); looked in {}. Set "
                          "SLENDER_DATA_DIR to it.",
                          kDefaultRobotFile, tried.empty() ? std::string("nowhere") : join(tried)));
}

std::string default_robot_path() { return (fs::path(data_directory()) / kDefaultRobotFile).string(); }

std::string format_robot_yaml(const model::RobotDescription& d) {
  std::string out;
  auto line = [&out](const std::string& text) { out += text + "\n"; };
  line("# Robot file written by slender: every section and cable spelled out, no stage defaults.");
  line(fmt::format("format_version: {}", d.format_version));
  line(fmt::format("name: {}", quoted(d.name)));
  if (!d.summary.empty()) line(fmt::format("summary: {}", quoted(d.summary)));
  line(fmt::format("gravity_m_s2: {}", vector_text(d.gravity_W, kAcceleration)));
  line("base:");
  line(fmt::format("  position_mm: {}", vector_text(d.base.position, kMm)));
  line(fmt::format("  rotation_deg: {}", vector_text(d.base.rotation_xyz, kDeg)));
  line("tool:");
  line(fmt::format("  position_mm: {}", vector_text(d.tool.position, kMm)));
  line(fmt::format("  rotation_deg: {}", vector_text(d.tool.rotation_xyz, kDeg)));
  line(fmt::format("  mass_g: {}", si_to_text(d.tool_mass, kGram)));
  line("friction:  # mu = c0 + c1*psi + c2*psi^2");
  line("  psi_unit: rad");
  const auto& mu = d.friction.coefficients;
  line(fmt::format("  mu_coefficients: [{}, {}, {}]", si_to_text(mu[0], kPlain), si_to_text(mu[1], kPlain),
                   si_to_text(mu[2], kPlain)));

  // Stage names only (sections name their stage; per-stage holes name stages).
  std::vector<std::string> stage_names;
  auto add_stage = [&stage_names](const std::string& name) {
    if (std::find(stage_names.begin(), stage_names.end(), name) == stage_names.end()) stage_names.push_back(name);
  };
  for (const auto& s : d.sections) add_stage(s.stage);
  for (const auto& c : d.cables)
    for (const auto& [stage, hole] : c.stage_holes) add_stage(stage);
  if (stage_names.empty()) {
    line("stages: {}");
  } else {
    line("stages:");
    for (const auto& name : stage_names) line(fmt::format("  {}: {{}}", quoted(name)));
  }

  line(d.sections.empty() ? "sections: []" : "sections:");
  for (const auto& s : d.sections) {
    line(fmt::format("  - stage: {}", quoted(s.stage)));
    line(fmt::format("    joint: {}", model::to_string(s.joint_kind)));
    line(fmt::format("    length_mm: {}", si_to_text(s.length, kMm)));
    line(fmt::format("    joints: {}", s.joint_count));
    line(fmt::format("    disk: {{outer_diameter_mm: {}, inner_diameter_mm: {}, thickness_mm: {}, mass_g: {}}}",
                     si_to_text(s.disk.outer_diameter, kMm), si_to_text(s.disk.inner_diameter, kMm),
                     si_to_text(s.disk.thickness, kMm), si_to_text(s.disk.mass, kGram)));
    if (s.has_limits)
      line(fmt::format("    {}: {{positive: {}, negative: {}}}",
                       s.joint_kind == JointKind::Continuous ? "limits_deg" : "interlock_deg",
                       si_to_text(s.interlock_positive, kDeg), si_to_text(s.interlock_negative, kDeg)));
    const auto& b = s.backbone;
    line(fmt::format("    backbone: {{youngs_modulus_gpa: {}, rod_diameter_mm: {}, rod_count: {}, rod_offset_mm: {}}}",
                     si_to_text(b.youngs_modulus, kGpa), si_to_text(b.rod_diameter, kMm), b.rod_count,
                     si_to_text(b.rod_offset, kMm)));
  }

  line(d.cables.empty() ? "cables: []" : "cables:");
  for (const auto& c : d.cables) {
    line(fmt::format("  - name: {}", quoted(c.name)));
    line(fmt::format("    section: {}", c.section + 1));
    line(fmt::format("    hole: {}", hole_text(c.hole)));
    if (!c.stage_holes.empty()) {
      line("    holes:");
      for (const auto& [stage, hole] : c.stage_holes) line(fmt::format("      {}: {}", quoted(stage), hole_text(hole)));
    }
    line(fmt::format("    diameter_mm: {}", si_to_text(c.diameter, kMm)));
    line(fmt::format("    axial_stiffness_n: {}", si_to_text(c.axial_stiffness, kNewton)));
    line(fmt::format("    breaking_load_n: {}", si_to_text(c.breaking_load, kNewton)));
    line(fmt::format("    rated_load_n: {}", si_to_text(c.rated_load, kNewton)));
    line(fmt::format("    pretension_n: {}", si_to_text(c.pretension, kNewton)));
    line(fmt::format("    outside_length_mm: {}", si_to_text(c.outside_length, kMm)));
  }
  return out;
}

}  // namespace slender::io
