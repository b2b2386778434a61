#include "io/detail/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>

#include "slender/core/error.hpp"

namespace slender::io::detail {

void Context::fail(int line, const std::string& key, const std::string& what) const {
  throw ParseError(file_, line, key, what);
}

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
// Ranges

bool Range::contains(double si) const {
  const bool above = lower_open ? si > lower : si >= lower;
  const bool below = upper_open ? si < upper : si <= upper;
  return above && below;
}

std::string Range::text(const Unit& unit) const {
  const bool degrees = std::string_view(unit.label) == "°";
  const auto bound = [&](double v) { return readable_in(v, unit) + (degrees ? "°" : ""); };
  std::string out = fmt::format("{}{}, {}{}", lower_open ? "(" : "[", bound(lower), bound(upper), upper_open ? ")" : "]");
  if (!degrees && unit.label[0] != '\0') out += fmt::format(" {}", unit.label);
  return out;
}

std::string IntRange::text() const { return fmt::format("[{}, {}]", lower, upper); }

// ---------------------------------------------------------------------------------------------
// Nodes and suggestions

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

namespace {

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

}  // namespace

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

std::string join(const std::vector<std::string>& words, std::string_view separator) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += separator;
    out += words[i];
  }
  return out;
}

std::string unknown_key_message(const std::string& key, const std::vector<std::string>& known, const std::string& what) {
  for (const auto& k : known) {
    const auto [base, unit] = split_unit(k);
    if (unit.empty()) continue;
    if (key == base) return fmt::format("'{}' has no unit; give the unit in the key: {}", key, k);
    if (key.size() > base.size() + 1 && key.starts_with(base + "_") && is_unit_word(key.substr(base.size() + 1)))
      return fmt::format("unknown key '{}': unknown unit '{}'; this key takes {}: write {}", key,
                         key.substr(base.size() + 1), unit, k);
  }
  if (auto near = closest(key, known)) return fmt::format("unknown key '{}'; did you mean '{}'?", key, *near);
  std::string message = fmt::format("unknown key '{}'; {} takes: {}", key, what, join(known));
  for (const auto& k : known)
    if (k.ends_with("_" + key) || k.starts_with(key + "_")) return message + fmt::format("; did you mean '{}'?", k);
  return message;
}

// ---------------------------------------------------------------------------------------------
// Maps

MapView::MapView(const Context& context, const YAML::Node& node, std::string path, int line,
                 std::vector<std::string> known, std::string what)
    : context_(context), path_(std::move(path)), line_(line), known_(std::move(known)), what_(std::move(what)) {
  if (!node.IsMap()) context_.fail(line_, path_, fmt::format("expected {} (a map of keys), got {}", what_, describe(node)));
  for (const auto& kv : node) {
    const int key_line = line_of(kv.first, line_);
    if (!kv.first.IsScalar()) context_.fail(key_line, path_, "a key must be a plain name, not a list or a map");
    Entry entry{kv.first.Scalar(), kv.second, key_line, child_path(path_, kv.first.Scalar())};
    if (const Entry* previous = find(entry.key))
      context_.fail(entry.line, entry.path, fmt::format("duplicate key; it is already given on line {}", previous->line));
    entries_.push_back(std::move(entry));
  }
}

void MapView::check_unknown() const {
  for (const Entry& e : entries_)
    if (std::find(known_.begin(), known_.end(), e.key) == known_.end())
      context_.fail(e.line, e.path, unknown_key_message(e.key, known_, what_));
}

const Entry* MapView::find(std::string_view key) const {
  for (const Entry& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

const Entry& MapView::require(const std::string& key, const std::string& hint) const {
  if (const Entry* e = find(key)) return *e;
  context_.fail(line_, child_path(path_, key),
                fmt::format("missing key '{}'{}", key, hint.empty() ? fmt::format(" in {}", what_) : "; " + hint));
}

void MapView::record(OriginMap& origins) const {
  for (const Entry& e : entries_) origins[e.path] = {e.line, e.path};
}

// ---------------------------------------------------------------------------------------------
// Values

namespace {

/// The value as written, in the file's unit, for a message.
std::string written(std::string_view text, const Unit& unit) {
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  const bool plain = ec == std::errc() && end == text.data() + text.size() && std::isfinite(value);
  return with_unit(plain ? readable(value) : std::string(text.substr(0, 24)) + (text.size() > 24 ? "…" : ""), unit);
}

}  // namespace

double read_number(const Context& c, const YAML::Node& node, int line, const std::string& path, const Unit& unit,
                   const Range& range) {
  const bool plain = unit.label[0] == '\0' || c.wording() == Context::Wording::PlainNumber;
  const std::string expected = plain ? std::string("a number") : fmt::format("a number in {}", unit.label);
  if (!node.IsScalar()) c.fail(line, path, fmt::format("expected {}, got {}", expected, describe(node)));
  const std::string& text = node.Scalar();
  if (!is_decimal(text)) c.fail(line, path, fmt::format("expected {}, got '{}'", expected, text));
  const auto value = text_to_si(text, unit);
  if (!value) c.fail(line, path, fmt::format("'{}' is out of range; expected a finite number in {}", written(text, kPlain), range.text(unit)));
  if (!range.contains(*value)) {
    const std::string got = written(text, unit);
    if (range.lower == 0.0 && range.lower_open && *value <= 0.0)
      c.fail(line, path, fmt::format("must be greater than zero, got {}; the range is {}", got, range.text(unit)));
    if (range.lower == 0.0 && !range.lower_open && *value < 0.0)
      c.fail(line, path, fmt::format("must not be negative, got {}; the range is {}", got, range.text(unit)));
    c.fail(line, path, fmt::format("must lie in {}, got {}", range.text(unit), got));
  }
  return *value;
}

double read_number(const Context& c, const Entry& e, const Unit& unit, const Range& range) {
  return read_number(c, e.value, e.line, e.path, unit, range);
}

int read_int(const Context& c, const Entry& e, const IntRange& range) {
  if (!e.value.IsScalar()) c.fail(e.line, e.path, fmt::format("expected a whole number, got {}", describe(e.value)));
  std::string_view text = e.value.Scalar();
  if (text.size() > 1 && text.front() == '+') text.remove_prefix(1);
  long long value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range)
    c.fail(e.line, e.path, fmt::format("must lie in {}, got {}", range.text(), written(text, kPlain)));
  if (ec != std::errc() || end != text.data() + text.size())
    c.fail(e.line, e.path, fmt::format("expected a whole number, got '{}'", e.value.Scalar()));
  if (value < range.lower)
    c.fail(e.line, e.path, fmt::format("must be at least {}, got {}; the range is {}", range.lower, value, range.text()));
  if (value > range.upper)
    c.fail(e.line, e.path, fmt::format("must be at most {}, got {}; the range is {}", range.upper, value, range.text()));
  return static_cast<int>(value);
}

std::string read_text(const Context& c, const Entry& e) {
  if (!e.value.IsScalar()) c.fail(e.line, e.path, fmt::format("expected a text value, got {}", describe(e.value)));
  return e.value.Scalar();
}

std::vector<double> read_numbers(const Context& c, const Entry& e, std::size_t n, const Unit& unit, const Range& range) {
  const std::string like = n == 3 ? "[0, 0, 0]" : "[...]";
  if (!e.value.IsSequence())
    c.fail(e.line, e.path, fmt::format("expected a list of {} numbers like {}, got {}", n, like, describe(e.value)));
  if (e.value.size() != n) c.fail(e.line, e.path, fmt::format("expected a list of {} numbers, got {}", n, e.value.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(read_number(c, e.value[i], line_of(e.value[i], e.line), fmt::format("{}[{}]", e.path, i), unit, range));
  return out;
}

Vector3 read_vector3(const Context& c, const Entry& e, const Unit& unit, const Range& range) {
  const auto v = read_numbers(c, e, 3, unit, range);
  return {v[0], v[1], v[2]};
}

const YAML::Node& require_list(const Context& c, const Entry& e, const char* what) {
  if (!e.value.IsSequence())
    c.fail(e.line, e.path, fmt::format("expected a list of {} (entries starting with '-'), got {}", what, describe(e.value)));
  return e.value;
}

// ---------------------------------------------------------------------------------------------
// Documents and files

namespace {

/// Notes where a document starts, for the pre-scan in load_document().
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

}  // namespace

YAML::Node load_document(const Context& c, const std::string& text, const std::string& kind) {
  auto syntax_error = [&](const YAML::Mark& mark, const std::string& what) {
    const int line = mark.is_null() ? 0 : mark.line + 1;
    const std::string column = mark.is_null() ? std::string() : fmt::format(" (column {})", mark.column + 1);
    c.fail(line, "", fmt::format("YAML syntax error: {}{}", what, column));
  };
  try {
    // yaml-cpp 0.7 neither reports nor gets past some stray tokens (a document starting with ','
    // yields an endless run of empty documents, so LoadAll never returns): a pre-scan with the
    // event parser reads at most two documents and stops there.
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
               fmt::format("the file holds more than one YAML document ('---'); {} holds one", kind));
      }
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    syntax_error(e.mark, e.msg);
  }
  return {};
}

std::string read_text_file(const std::string& path, const std::string& kind) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ParseError(path, 0, "", fmt::format("cannot read the {}: no such file", kind));
  if (fs::is_directory(path, ec)) throw ParseError(path, 0, "", fmt::format("cannot read the {}: it is a directory", kind));
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ParseError(path, 0, "",
                     fmt::format("cannot read the {}: {}", kind, errno ? std::strerror(errno) : "cannot open it"));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ParseError(path, 0, "", fmt::format("cannot read the {}: read error", kind));
  return text.str();
}

}  // namespace slender::io::detail
