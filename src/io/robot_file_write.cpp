// Writing robot files (the flat form) and the key table of docs/robot-file.md, both from the
// schema's visitors (detail/robot_schema.hpp).
#include <algorithm>
#include <cctype>
#include <set>

#include <fmt/format.h>

#include "io/detail/robot_schema.hpp"
#include "slender/io/robot_file.hpp"

namespace slender::io {

namespace {

using namespace detail;

/// A string as a YAML scalar: plain when that is unambiguous, else double-quoted.
std::string yaml_scalar(const std::string& s) {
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

/// Writes the visited fields as "key: value" items; a sub-map as a block (top level) or a flow map.
class YamlWriter {
 public:
  explicit YamlWriter(bool block) : block_(block) {}
  std::vector<std::string> items;

  void text(const char* key, std::string& v, bool required, const char*) {
    if (required || !v.empty()) add(key, yaml_scalar(v));
  }
  void number(const char* key, double& v, const Unit& unit, const Range&, const char*, Check) {
    add(key, si_to_text(v, unit));
  }
  void integer(const char* key, int& v, const IntRange&, const char*) { add(key, std::to_string(v)); }
  void index(const char* key, int& zero_based, const char*) { add(key, std::to_string(zero_based + 1)); }
  void vector3(const char* key, Vector3& v, const Unit& unit, const Range&, const char*) {
    add(key, fmt::format("[{}, {}, {}]", si_to_text(v.x(), unit), si_to_text(v.y(), unit), si_to_text(v.z(), unit)));
  }
  template <class E>
  void choice(const char* key, E& v, const std::vector<Choice<E>>& choices, const char*) {
    for (const auto& choice : choices)
      if (choice.value == v) add(key, choice.word);
  }
  void optional_number(const char* key, bool applies, double& v, double default_value, const Unit& unit,
                       const Range& range, const char* meaning) {
    if (applies && v != default_value) number(key, v, unit, range, meaning, Check::Reader);
  }
  template <class E>
  void optional_choice(const char* key, bool applies, E& v, E default_value, const std::vector<Choice<E>>& choices,
                       const char* meaning) {
    if (applies && v != default_value) choice(key, v, choices, meaning);
  }
  template <class F>
  void map(const char* key, bool applies, F&& visit, const char*) {
    if (!applies) return;
    YamlWriter sub(false);
    visit(sub);
    add_map(key, sub.items);
  }
  template <class F>
  void optional_map(const char* key, bool applies, bool& present, F&& visit, const char* meaning) {
    if (present) map(key, applies, visit, meaning);
  }
  /// Always the first key (EA directly): it reads back exactly.
  template <class F>
  void either(const char* key, double& v, const Unit& unit, const Range& range, const char* meaning, const char*,
              const Unit&, const Range&, const char*, F&&) {
    number(key, v, unit, range, meaning, Check::Reader);
  }
  template <class T, class F>
  void map_of(const char* key, std::map<std::string, T>& m, F&& visit, const char*) {
    if (m.empty()) return;
    YamlWriter sub(false);
    for (auto& [name, value] : m) {
      YamlWriter inner(false);
      visit(inner, value);
      sub.add_map(yaml_scalar(name), inner.items);
    }
    add_map(key, sub.items);
  }

 private:
  void add(const std::string& key, const std::string& value) { items.push_back(key + ": " + value); }
  void add_map(const std::string& key, const std::vector<std::string>& sub) {
    if (block_) {
      std::string text = key + ":";
      for (const auto& item : sub) text += "\n  " + item;
      items.push_back(text);
    } else {
      items.push_back(key + ": {" + join(sub) + "}");
    }
  }
  bool block_;
};

/// A list entry: "  - first\n    second\n...".
std::string list_entry(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i == 0 ? "  - " : "    ") + items[i] + "\n";
  return out;
}

// ---------------------------------------------------------------------------------------------
// The key table

/// One row per key, with the key path relative to `prefix`.
class TableWriter {
 public:
  TableWriter(std::string prefix, std::string required, std::vector<std::string>& rows)
      : prefix_(std::move(prefix)), required_(std::move(required)), rows_(rows) {}

  void text(const char* key, std::string&, bool required, const char* meaning) {
    row(key, "–", "text", required ? required_ : "no", meaning);
  }
  void number(const char* key, double&, const Unit& unit, const Range& range, const char* meaning, Check check) {
    row(key, unit_label(unit), range.text(unit) + (check == Check::Compile ? " (compile)" : ""), required_, meaning);
  }
  void integer(const char* key, int&, const IntRange& range, const char* meaning) {
    row(key, "–", range.text(), required_, meaning);
  }
  void index(const char* key, int&, const char* meaning) { row(key, "–", "1 to the section count", required_, meaning); }
  void vector3(const char* key, Vector3&, const Unit& unit, const Range& range, const char* meaning) {
    row(key, unit_label(unit), "3 numbers, each in " + range.text(unit), required_, meaning);
  }
  template <class E>
  void choice(const char* key, E&, const std::vector<Choice<E>>& choices, const char* meaning) {
    std::vector<std::string> words;
    for (const auto& choice : choices) words.push_back(fmt::format("`{}`", choice.word));
    row(key, "–", join(words, " \\| "), required_, meaning);
  }
  void optional_number(const char* key, bool, double&, double default_value, const Unit& unit, const Range& range,
                       const char* meaning) {
    row(key, unit_label(unit), range.text(unit), "no", meaning);
    (void)default_value;
  }
  template <class E>
  void optional_choice(const char* key, bool, E&, E default_value, const std::vector<Choice<E>>& choices,
                       const char* meaning) {
    std::vector<std::string> words;
    std::string fallback;
    for (const auto& choice : choices) {
      words.push_back(fmt::format("`{}`", choice.word));
      if (choice.value == default_value) fallback = choice.word;
    }
    row(key, "–", join(words, " \\| "), fmt::format("no (`{}`)", fallback), meaning);
  }
  template <class F>
  void map(const char* key, bool, F&& visit, const char* meaning) {
    sub(key, required_, visit, meaning);
  }
  template <class F>
  void optional_map(const char* key, bool, bool&, F&& visit, const char* meaning) {
    sub(key, "no", visit, meaning);
  }
  template <class F>
  void either(const char* key, double& v, const Unit& unit, const Range& range, const char* meaning,
              const char* other_key, const Unit& other_unit, const Range& other_range, const char* other_meaning, F&&) {
    const std::string one_of = fmt::format("{} (or {})", required_, other_key);
    row(key, unit_label(unit), range.text(unit), one_of, meaning);
    row(other_key, unit_label(other_unit), other_range.text(other_unit), fmt::format("{} (or {})", required_, key),
        other_meaning);
    (void)v;
  }
  template <class T, class F>
  void map_of(const char* key, std::map<std::string, T>&, F&& visit, const char* meaning) {
    row(key, "", "", "no", meaning);
    T probe{};
    TableWriter inner(prefix_ + key + ".<stage>.", required_, rows_);
    visit(inner, probe);
  }

  void row(const std::string& key, const std::string& unit, const std::string& range, const std::string& required,
           const std::string& meaning) {
    rows_.push_back(fmt::format("| `{}{}` | {} | {} | {} | {} |", prefix_, key, unit, range, required, meaning));
  }

 private:
  static std::string unit_label(const Unit& unit) { return unit.label[0] == '\0' ? "–" : unit.label; }
  template <class F>
  void sub(const char* key, const std::string& required, F&& visit, const char* meaning) {
    row(key, "", "", required, meaning);
    TableWriter inner(prefix_ + key + ".", required == "no" ? "yes" : required, rows_);
    visit(inner);
  }
  std::string prefix_;
  std::string required_;
  std::vector<std::string>& rows_;
};

}  // namespace

std::string format_robot_yaml(const model::RobotDescription& description) {
  model::RobotDescription d = description;  // the visitors take their targets by reference
  std::string out;
  out += "# Robot file written by slender: every section and cable spelled out, no stage defaults.\n";
  out += fmt::format("format_version: {}\n", d.format_version);
  YamlWriter top(true);
  FrictionText friction{PsiUnit::Rad, Vector3(d.friction.coefficients[0], d.friction.coefficients[1],
                                              d.friction.coefficients[2])};
  visit_top(top, d, friction);
  for (const auto& item : top.items) out += item + "\n";

  // Stage names only (sections name their stage; per-stage holes name stages).
  std::vector<std::string> stage_names;
  auto add_stage = [&stage_names](const std::string& name) {
    if (std::find(stage_names.begin(), stage_names.end(), name) == stage_names.end()) stage_names.push_back(name);
  };
  for (const auto& s : d.sections) add_stage(s.stage);
  for (const auto& c : d.cables)
    for (const auto& [stage, hole] : c.stage_holes) add_stage(stage);
  out += stage_names.empty() ? "stages: {}\n" : "stages:\n";
  for (const auto& name : stage_names) out += fmt::format("  {}: {{}}\n", yaml_scalar(name));

  out += d.sections.empty() ? "sections: []\n" : "sections:\n";
  for (auto& s : d.sections) {
    YamlWriter w(false);
    w.items.push_back("stage: " + yaml_scalar(s.stage));
    visit_section_keys(w, s);
    out += list_entry(w.items);
  }
  out += d.cables.empty() ? "cables: []\n" : "cables:\n";
  for (auto& c : d.cables) {
    YamlWriter w(false);
    visit_cable_own(w, c);
    visit_cable_properties(w, c);
    out += list_entry(w.items);
  }
  return out;
}

std::string robot_file_key_table() {
  std::vector<std::string> rows = {"| key | unit | range | required | meaning |", "|---|---|---|---|---|",
                                   "| `format_version` | – | 1 | yes | file format (checked first) |"};
  model::RobotDescription d;
  FrictionText friction;
  TableWriter top("", "yes", rows);
  visit_top(top, d, friction);
  top.row("stages", "", "", "no", "map of stage name → stage defaults: any key of a section entry but `stage`, and `cable`");
  top.row("stages.<stage>.cable", "", "", "no", "cable defaults of the stage: any cable property (the yes* keys of `cables[]`)");
  top.row("sections", "", "", "yes", "list of section entries, from the base");
  top.row("sections[].stage", "–", "a stage's name", "yes", "the stage whose defaults the section takes");
  model::SectionDescription section;
  TableWriter sections("sections[].", "yes*", rows);
  visit_section_keys(sections, section);
  top.row("cables", "", "", "yes", "list of cable entries");
  model::CableDescription cable;
  TableWriter cables("cables[].", "yes", rows);
  visit_cable_own(cables, cable);
  TableWriter properties("cables[].", "yes*", rows);
  visit_cable_properties(properties, cable);
  return join(rows, "\n") + "\n";
}

}  // namespace slender::io
