#pragma once
/// The one YAML reader of io: every input file (robot, scene, configuration) reads its maps, keys
/// and numbers through it, so that every file reports file:line:key, suggests the key meant,
/// converts units the same way (unit_text.hpp) and refuses a value outside its physical range.
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "io/detail/unit_text.hpp"
#include "slender/core/types.hpp"

namespace slender::io::detail {

/// Throws ParseError for one file.
class Context {
 public:
  /// How "not a number" reads: "expected a number in mm" (robot files) or "expected a number"
  /// (scene files, whose messages are older and pinned by their tests; the key names the unit).
  enum class Wording { NumberWithUnit, PlainNumber };
  explicit Context(std::string file, Wording wording = Wording::NumberWithUnit)
      : file_(std::move(file)), wording_(wording) {}
  [[noreturn]] void fail(int line, const std::string& key, const std::string& what) const;
  const std::string& file() const { return file_; }
  Wording wording() const { return wording_; }

 private:
  std::string file_;
  Wording wording_;
};

/// Where a value was written in the file: its line and its key path there.
struct Origin {
  int line = 0;
  std::string source;
};
/// Key path → where its value was written.
using OriginMap = std::map<std::string, Origin>;

/// The origin of the longest prefix of path that the map knows ("cables[4].hole.diameter_mm" →
/// "cables[4].hole" → "cables[4]" → "cables").
Origin find_origin(const OriginMap& map, std::string path);

/// The physical range of a number, in SI. Every number a file holds has one, so that a value no
/// robot or scene can have (a 1e300 mm section, μ = −0.5) is refused where it is written.
struct Range {
  double lower = 0.0;
  double upper = 0.0;
  bool lower_open = false;
  bool upper_open = false;

  static constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static constexpr Range closed_open(double lo, double hi) { return {lo, hi, false, true}; }
  static constexpr Range symmetric(double bound) { return {-bound, bound, false, false}; }

  bool contains(double si) const;
  /// "(0, 10000) mm", "[-360°, 360°]", "[0, 10]".
  std::string text(const Unit& unit) const;
};

/// A range of whole numbers.
struct IntRange {
  int lower = 0;
  int upper = 0;
  std::string text() const;
};

int line_of(const YAML::Node& node, int fallback);
/// "a single value", "a list", "a map", "no value".
const char* describe(const YAML::Node& node);
std::string child_path(const std::string& parent, const std::string& key);

/// The candidate closest to word, if it is close enough to be a likely typo.
std::optional<std::string> closest(const std::string& word, const std::vector<std::string>& candidates);
std::string join(const std::vector<std::string>& words, std::string_view separator = ", ");

/// The message for a key a map does not know: a missing unit, a wrong unit, a typo, or none of these.
/// @param what names the map ("port", "a cable entry").
std::string unknown_key_message(const std::string& key, const std::vector<std::string>& known, const std::string& what);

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
  /// @param what names the map in messages ("a disk", "port", ...).
  MapView(const Context& context, const YAML::Node& node, std::string path, int line, std::vector<std::string> known,
          std::string what);
  MapView(const Context& context, const Entry& entry, std::vector<std::string> known, std::string what)
      : MapView(context, entry.value, entry.path, entry.line, std::move(known), std::move(what)) {}

  /// Throws for the first key that is not one of the known keys.
  void check_unknown() const;
  const Entry* find(std::string_view key) const;
  /// @param hint what to say after "missing key '...'"; by default, where it is missing.
  const Entry& require(const std::string& key, const std::string& hint = "") const;
  /// Records the line of every key (for messages of checks made after reading).
  void record(OriginMap& origins) const;

  const std::vector<std::string>& known() const { return known_; }
  const std::string& what() const { return what_; }
  const std::vector<Entry>& entries() const { return entries_; }
  const std::string& path() const { return path_; }
  int line() const { return line_; }
  const Context& context() const { return context_; }

 private:
  const Context& context_;
  std::string path_;
  int line_;
  std::vector<std::string> known_;
  std::string what_;
  std::vector<Entry> entries_;
};

/// A number in the key's unit, returned in SI. @throws ParseError when it is not a decimal, not
/// finite or outside the range (the message names the range in the file's unit).
double read_number(const Context& c, const YAML::Node& node, int line, const std::string& path, const Unit& unit,
                   const Range& range);
double read_number(const Context& c, const Entry& e, const Unit& unit, const Range& range);
/// A whole number within the range.
int read_int(const Context& c, const Entry& e, const IntRange& range);
std::string read_text(const Context& c, const Entry& e);
/// A list of n numbers in the key's unit, each within the range, in SI.
std::vector<double> read_numbers(const Context& c, const Entry& e, std::size_t n, const Unit& unit, const Range& range);
Vector3 read_vector3(const Context& c, const Entry& e, const Unit& unit, const Range& range);
/// The entry's value as a list. @param what names the entries ("cable entries").
const YAML::Node& require_list(const Context& c, const Entry& e, const char* what);

/// The one YAML document of a text. Guards against yaml-cpp 0.7's endless run of empty documents
/// (a document starting with ','), and refuses a second document.
/// @param kind names the file in messages ("a robot file").
YAML::Node load_document(const Context& c, const std::string& text, const std::string& kind);

/// The whole file. @param kind names it in messages ("robot file"). @throws ParseError.
std::string read_text_file(const std::string& path, const std::string& kind);

}  // namespace slender::io::detail
