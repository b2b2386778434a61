// Reading robot files: the schema's visitors (detail/robot_schema.hpp) over the common YAML reader.
#include <limits>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "io/detail/robot_schema.hpp"
#include "io/detail/yaml_reader.hpp"
#include "slender/core/error.hpp"
#include "slender/io/robot_file.hpp"

namespace slender::io {

namespace {

using namespace detail;
using model::CableDescription;
using model::JointKind;
using model::RobotDescription;
using model::SectionDescription;

constexpr int kFormatVersion = 1;

/// A range the reader leaves to compile(): any finite value.
constexpr Range kAnyFinite = Range::symmetric(std::numeric_limits<double>::max());

/// The word of a choice key as its value.
template <class E>
E read_choice(const Context& c, const Entry& e, const std::vector<Choice<E>>& choices) {
  const std::string word = read_text(c, e);
  std::vector<std::string> words;
  for (const auto& choice : choices) {
    if (word == choice.word) return choice.value;
    words.emplace_back(choice.word);
  }
  std::string expected = words.back();
  if (words.size() > 1) expected = join({words.begin(), words.end() - 1}) + " or " + expected;
  std::string what = fmt::format("expected {}, got '{}'", expected, word);
  if (auto near = closest(word, words)) what += fmt::format("; did you mean '{}'?", *near);
  c.fail(e.line, e.path, what);
}

/// The reading archive of the schema: reads the fields of one map, each from the map itself or
/// else from `inherited` (its stage's defaults), into the description, recording where each value
/// was written under `path` (the description's key path, which a stage's value does not share).
///
/// In `Mode::Check` (a stage's defaults on their own) every key is optional and every key given is
/// read, whether or not it applies to the stage's joint kind, so that its errors name the stage.
class FieldReader {
 public:
  enum class Mode { Resolve, Check };
  /// Says why a key is missing ("neither this section nor its stage 'body' gives it").
  using MissingReason = std::function<std::string(const std::string& quoted_key)>;

  FieldReader(const Context& c, const MapView& own, const MapView* inherited, std::string path, OriginMap& origins,
              Mode mode, MissingReason missing, bool hint_keys = false)
      : c_(c), own_(own), inherited_(inherited), path_(std::move(path)), origins_(origins), mode_(mode),
        missing_(std::move(missing)), hint_keys_(hint_keys) {
    if (!missing_) missing_ = [](const std::string& key) { return fmt::format("missing key {}", key); };
  }

  /// Stage names, for the keys of map_of().
  void set_stage_names(std::vector<std::string> names) { stage_names_ = std::move(names); }

  void text(const char* key, std::string& v, bool required, const char*) {
    if (const Entry* e = pick(key, required)) v = read_text(c_, note(key, *e));
  }
  void number(const char* key, double& v, const Unit& unit, const Range& range, const char*, Check check) {
    if (const Entry* e = pick(key, true)) v = read_number(c_, note(key, *e), unit, check == Check::Reader ? range : kAnyFinite);
  }
  void integer(const char* key, int& v, const IntRange& range, const char*) {
    if (const Entry* e = pick(key, true)) v = read_int(c_, note(key, *e), range);
  }
  /// A 1-based number in the file; its upper bound is checked by the caller, who knows it.
  void index(const char* key, int& zero_based, const char*) {
    if (const Entry* e = pick(key, true))
      zero_based = read_int(c_, note(key, *e), {std::numeric_limits<int>::min() + 1, std::numeric_limits<int>::max()}) - 1;
  }
  void vector3(const char* key, Vector3& v, const Unit& unit, const Range& range, const char*) {
    if (const Entry* e = pick(key, true)) v = read_vector3(c_, note(key, *e), unit, range);
  }
  template <class E>
  void choice(const char* key, E& v, const std::vector<Choice<E>>& choices, const char*) {
    if (const Entry* e = pick(key, true)) v = read_choice(c_, note(key, *e), choices);
  }
  /// Read wherever given: compile() refuses a value on a joint it does not belong to, naming it.
  void optional_number(const char* key, bool, double& v, double default_value, const Unit& unit, const Range& range,
                       const char*) {
    const Entry* e = pick(key, false);
    v = e ? read_number(c_, note(key, *e), unit, range) : default_value;
  }
  template <class E>
  void optional_choice(const char* key, bool, E& v, E default_value, const std::vector<Choice<E>>& choices, const char*) {
    const Entry* e = pick(key, false);
    v = e ? read_choice(c_, note(key, *e), choices) : default_value;
  }
  template <class F>
  void map(const char* key, bool applies, F&& visit, const char*) {
    if (!applies && mode_ == Mode::Resolve) return;
    if (const Entry* e = pick(key, true)) read_map(key, *e, visit);
  }
  template <class F>
  void optional_map(const char* key, bool applies, bool& present, F&& visit, const char*) {
    if (!applies && mode_ == Mode::Resolve) return;
    const Entry* e = pick(key, false);
    present = e != nullptr;
    if (e) read_map(key, *e, visit);
  }
  /// One of two keys for one value; the entry's own choice of key wins over its stage's.
  template <class F>
  void either(const char* key, double& v, const Unit& unit, const Range& range, const char* meaning,
              const char* other_key, const Unit& other_unit, const Range& other_range, const char* other_meaning,
              F&& from_other) {
    const auto in = [&](const MapView& m) { return m.find(key) || m.find(other_key); };
    const MapView* layer = in(own_) || mode_ == Mode::Check || !inherited_ ? &own_ : inherited_;
    const Entry* a = layer->find(key);
    const Entry* b = layer->find(other_key);
    if (a && b)
      c_.fail(std::max(a->line, b->line), (b->line > a->line ? b : a)->path,
              fmt::format("give either {} ({}) or {} ({}), not both", other_key, other_meaning, key, meaning));
    if (a) {
      v = read_number(c_, note(key, *a), unit, range);
    } else if (b) {
      v = from_other(read_number(c_, note(other_key, *b), other_unit, other_range));
      note(key, *b);
    } else if (mode_ == Mode::Resolve) {
      c_.fail(own_.line(), child_path(path_, key), missing_(fmt::format("'{}' (or {})", key, other_key)));
    }
  }
  template <class T, class F>
  void map_of(const char* key, std::map<std::string, T>& out, F&& visit, const char*) {
    const Entry* e = pick(key, false);
    if (!e) return;
    note(key, *e);
    const MapView names(c_, *e, stage_names_, fmt::format("{} (a map of stage names)", key));
    for (const Entry& item : names.entries()) {
      if (std::find(stage_names_.begin(), stage_names_.end(), item.key) == stage_names_.end())
        c_.fail(item.line, item.path, unknown_stage_message(item.key, stage_names_));
      T value{};
      read_map(fmt::format("{}.{}", key, item.key), item, [&](auto& archive) { visit(archive, value); });
      out[item.key] = value;
    }
  }

  static std::string unknown_stage_message(const std::string& name, const std::vector<std::string>& names) {
    if (names.empty()) return fmt::format("unknown stage '{}': the file defines no stages", name);
    std::string what = fmt::format("unknown stage '{}'", name);
    if (auto near = closest(name, names)) what += fmt::format("; did you mean '{}'?", *near);
    return what + fmt::format(" (the file's stages: {})", join(names));
  }

 private:
  /// The entry giving key: the own map's, else the stage's; nullptr (or an error) when neither does.
  const Entry* pick(const std::string& key, bool required) const {
    if (const Entry* e = own_.find(key)) return e;
    if (inherited_ && mode_ == Mode::Resolve)
      if (const Entry* e = inherited_->find(key)) return e;
    if (required && mode_ == Mode::Resolve) {
      if (hint_keys_)
        (void)own_.require(key, fmt::format("{} needs: {}", own_.what(), join(own_.known())));
      c_.fail(own_.line(), child_path(path_, key), missing_(fmt::format("'{}'", key)));
    }
    return nullptr;
  }
  /// Records where the value of key (under path) was written; returns the entry.
  const Entry& note(const std::string& key, const Entry& e) {
    origins_[child_path(path_, key)] = {e.line, e.path};
    return e;
  }
  template <class F>
  void read_map(const std::string& key, const Entry& e, F&& visit) {
    note(key, e);
    KeyCollector known;
    visit(known);
    const MapView m(c_, e, known.keys, e.key);
    m.check_unknown();
    FieldReader sub(c_, m, nullptr, child_path(path_, key), origins_, Mode::Resolve, nullptr, true);
    visit(sub);
  }
  const Context& c_;
  const MapView& own_;
  const MapView* inherited_;
  std::string path_;
  OriginMap& origins_;
  Mode mode_;
  MissingReason missing_;
  bool hint_keys_;
  std::vector<std::string> stage_names_;
};

/// A stage's defaults: its map and, if given, the map of its cable defaults.
struct Stage {
  std::unique_ptr<MapView> section;
  std::unique_ptr<MapView> cable;
  std::optional<JointKind> joint;
};
using StageMap = std::map<std::string, Stage>;

std::vector<std::string> section_keys() {
  return keys_of<SectionDescription>([](auto& a, SectionDescription& s) { visit_section_keys(a, s); });
}
std::vector<std::string> cable_property_keys() {
  return keys_of<CableDescription>([](auto& a, CableDescription& c) { visit_cable_properties(a, c); });
}
std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// interlock_deg belongs to bevelled and twin-pivot joints, limits_deg to continuous ones.
void check_angle_key(const Context& c, const MapView& m, JointKind kind) {
  if (const Entry* e = m.find("interlock_deg"); e && kind == JointKind::Continuous)
    c.fail(e->line, e->path,
           "a continuous joint has no bevels to interlock: give its bending limits as limits_deg {positive, negative}, "
           "or leave them out for none");
  if (const Entry* e = m.find("limits_deg"); e && kind != JointKind::Continuous)
    c.fail(e->line, e->path,
           fmt::format("limits_deg is for continuous joints; a {} joint takes interlock_deg {{positive, negative}}",
                       model::to_string(kind)));
}

StageMap parse_stages(const Context& c, const Entry& e) {
  StageMap stages;
  const MapView m(c, e, {}, "stages (a map of stage names to stage defaults)");
  for (const Entry& s : m.entries()) {
    if (s.key.empty()) c.fail(s.line, s.path, "a stage needs a name");
    Stage stage;
    stage.section = std::make_unique<MapView>(c, s, with(section_keys(), {"cable"}), fmt::format("stage '{}'", s.key));
    stage.section->check_unknown();
    // Every value a stage gives is checked here, at the stage's line, even if no section uses it.
    OriginMap unused;
    SectionDescription probe;
    FieldReader reader(c, *stage.section, nullptr, s.path, unused, FieldReader::Mode::Check, nullptr);
    visit_section_keys(reader, probe);
    if (stage.section->find("joint")) {
      stage.joint = probe.joint_kind;
      check_angle_key(c, *stage.section, probe.joint_kind);
    }
    if (const Entry* ce = stage.section->find("cable")) {
      stage.cable = std::make_unique<MapView>(c, *ce, cable_property_keys(), "the cable defaults of a stage");
      stage.cable->check_unknown();
      CableDescription cable_probe;
      FieldReader cable_reader(c, *stage.cable, nullptr, ce->path, unused, FieldReader::Mode::Check, nullptr);
      visit_cable_properties(cable_reader, cable_probe);
    }
    stages.emplace(s.key, std::move(stage));
  }
  return stages;
}

std::vector<std::string> names_of(const StageMap& stages) {
  std::vector<std::string> names;
  for (const auto& [name, stage] : stages) names.push_back(name);
  return names;
}

SectionDescription parse_section(const Context& c, const YAML::Node& node, int index, int list_line, const StageMap& stages,
                                 OriginMap& origins) {
  const std::string path = fmt::format("sections[{}]", index);
  const int line = line_of(node, list_line);
  const MapView m(c, node, path, line, with({"stage"}, section_keys()), "a section entry");
  if (const Entry* e = m.find("cable"))
    c.fail(e->line, e->path,
           "a section entry cannot set cable properties; give them in its stage's cable defaults or in each cable entry");
  m.check_unknown();
  origins[path] = {line, path};

  SectionDescription s;
  const Entry& stage_entry = m.require("stage", "a section entry names its stage, e.g. {stage: body}");
  s.stage = read_text(c, stage_entry);
  const auto stage = stages.find(s.stage);
  if (stage == stages.end())
    c.fail(stage_entry.line, stage_entry.path, FieldReader::unknown_stage_message(s.stage, names_of(stages)));
  origins[path + ".stage"] = {stage_entry.line, stage_entry.path};

  FieldReader reader(c, m, stage->second.section.get(), path, origins, FieldReader::Mode::Resolve,
                     [&](const std::string& key) {
                       if (key == "'interlock_deg'")
                         return fmt::format("missing key 'interlock_deg': a {} section needs its interlock angles "
                                            "{{positive, negative}}, and neither this section nor its stage '{}' gives them",
                                            model::to_string(s.joint_kind), s.stage);
                       return fmt::format("missing key {}: neither this section nor its stage '{}' gives it", key, s.stage);
                     });
  // The joint kind decides which angle key belongs: check the section's own keys before they are read.
  if (const Entry* joint = m.find("joint")) check_angle_key(c, m, read_choice(c, *joint, kJointKinds));
  else if (stage->second.joint) check_angle_key(c, m, *stage->second.joint);
  visit_section_keys(reader, s);
  if (s.joint_kind == JointKind::Continuous && s.has_limits) {
    // compile() names a continuous section's limits interlock_deg.
    for (const char* key : {"", ".positive", ".negative"})
      origins[path + ".interlock_deg" + key] = origins[path + ".limits_deg" + key];
  }
  return s;
}

CableDescription parse_cable(const Context& c, const YAML::Node& node, int index, int list_line,
                             const std::vector<SectionDescription>& sections, const StageMap& stages, OriginMap& origins) {
  const std::string path = fmt::format("cables[{}]", index);
  const int line = line_of(node, list_line);
  const std::vector<std::string> own_keys =
      keys_of<CableDescription>([](auto& a, CableDescription& cable) { visit_cable_own(a, cable); });
  const MapView m(c, node, path, line, with(own_keys, cable_property_keys()), "a cable entry");
  m.check_unknown();
  origins[path] = {line, path};

  CableDescription cable;
  FieldReader own(c, m, nullptr, path, origins, FieldReader::Mode::Resolve,
                  [](const std::string& key) { return fmt::format("missing key {} in a cable entry", key); });
  own.set_stage_names(names_of(stages));
  visit_cable_own(own, cable);
  if (cable.name.empty()) c.fail(m.find("name")->line, path + ".name", "a cable needs a name");
  const int section_count = static_cast<int>(sections.size());
  if (cable.section < 0 || cable.section >= section_count) {
    const Entry* section = m.find("section");
    c.fail(section->line, section->path,
           fmt::format("cable '{}' is anchored at section {}, but the robot has sections 1 to {} (numbered from the base)",
                       cable.name, cable.section + 1, section_count));
  }

  const std::string& stage_name = sections[static_cast<std::size_t>(cable.section)].stage;
  FieldReader properties(c, m, stages.at(stage_name).cable.get(), path, origins, FieldReader::Mode::Resolve,
                         [&](const std::string& key) {
                           return fmt::format("missing key {}: neither this cable nor the cable defaults of stage '{}' "
                                              "(the stage of its section {}) give it",
                                              key, stage_name, cable.section + 1);
                         });
  visit_cable_properties(properties, cable);
  return cable;
}

/// The top-level map: its keys are the schema's top keys and the structural ones.
std::vector<std::string> top_keys() {
  std::vector<std::string> keys{"format_version"};
  RobotDescription d;
  FrictionText f;
  KeyCollector collector;
  visit_top(collector, d, f);
  return with(with(keys, collector.keys), {"stages", "sections", "cables"});
}

RobotDescription parse_root(const Context& c, const YAML::Node& root, OriginMap& origins) {
  if (!root.IsDefined() || root.IsNull())
    c.fail(1, "", "the file holds no robot description; it should start with 'format_version: 1'");
  const MapView m(c, root, "", 1, top_keys(), "a robot file");
  RobotDescription d;

  // The version first: a newer file's keys are not errors of this version.
  const Entry& version = m.require("format_version");
  d.format_version = read_int(c, version, {std::numeric_limits<int>::min(), std::numeric_limits<int>::max()});
  if (d.format_version != kFormatVersion)
    c.fail(version.line, version.path,
           fmt::format("unsupported format version {} (this build reads version {})", d.format_version, kFormatVersion));
  origins["format_version"] = {version.line, version.path};
  m.check_unknown();

  FrictionText friction;
  FieldReader top(c, m, nullptr, "", origins, FieldReader::Mode::Resolve,
                  [](const std::string& key) { return fmt::format("missing key {}", key); });
  visit_top(top, d, friction);
  if (d.name.empty()) c.fail(m.find("name")->line, "name", "the robot needs a name");
  // μ = c0 + c1·ψ + c2·ψ²: with ψ in degrees, ψ_deg = ψ_rad·(180/π).
  const double scale = friction.psi_unit == PsiUnit::Deg ? units::kDegPerRad : 1.0;
  const Vector3& mu = friction.coefficients;
  d.friction.coefficients = {mu[0], mu[1] * scale, mu[2] * scale * scale};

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

RobotDescription parse_with_origins(const std::string& yaml_text, const std::string& file_name, OriginMap& origins) {
  const Context c(file_name);
  const YAML::Node root = load_document(c, yaml_text, "a robot file");
  try {
    return parse_root(c, root, origins);
  } catch (const YAML::Exception& e) {
    // Not expected (every access is checked), but never let a yaml-cpp exception escape.
    c.fail(e.mark.is_null() ? 0 : e.mark.line + 1, "", fmt::format("cannot read the YAML: {}", e.msg));
  }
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

model::RobotModel load_robot(const std::string& path) { return parse_robot(read_text_file(path, "robot file"), path); }

model::RobotDescription load_robot_description(const std::string& path) {
  return parse_robot_description(read_text_file(path, "robot file"), path);
}

}  // namespace slender::io
