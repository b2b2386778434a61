// Every key of the robot file's field list, written out of its range in turn: `slender robot show`
// refuses it with exit 2, naming the key, its range and unit.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "cli/cli_support.hpp"
#include "slender/io/robot_file.hpp"

namespace slender {
namespace {

using ::testing::HasSubstr;
using test::run_cli;
using test::run_in_process;

/// One row of the key table: key path (sections[].disk.mass_g), unit and range columns.
struct KeyRow {
  std::string key, unit, range;
};

std::vector<KeyRow> table_rows() {
  std::vector<KeyRow> rows;
  std::istringstream in(io::robot_file_key_table());
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    // Cells are separated by " | "; a "\|" inside a cell is not a separator.
    for (std::size_t i = 1; i < line.size(); ++i) {
      if (line[i] == '|' && line[i - 1] != '\\') {
        const auto b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
        cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
        cell.clear();
      } else {
        cell += line[i];
      }
    }
    if (cells.size() < 3 || cells[0].size() < 3 || cells[0].front() != '`') continue;
    rows.push_back({cells[0].substr(1, cells[0].size() - 2), cells[1], cells[2]});
  }
  return rows;
}

/// The node at a concrete path ("sections[0].disk.mass_g").
YAML::Node at(YAML::Node node, const std::string& path) {
  std::istringstream parts(path);
  std::string part;
  while (std::getline(parts, part, '.')) {
    const auto bracket = part.find('[');
    if (bracket == std::string::npos) {
      node.reset(node[part]);
    } else {
      node.reset(node[part.substr(0, bracket)]);
      node.reset(node[std::stoi(part.substr(bracket + 1))]);
    }
  }
  return node;
}

std::string concrete(std::string key) {
  for (auto at = key.find("[]"); at != std::string::npos; at = key.find("[]")) key.replace(at, 2, "[0]");
  if (const auto at = key.find("<stage>"); at != std::string::npos) key.replace(at, 7, "body");
  return key;
}

TEST(CliRobotRanges, EveryKeyOutOfItsRangeIsRefusedByKey) {
  const std::string source = SLENDER_SOURCE_DIR;
  // Flat files: every key spelled out in every section and cable.
  const std::string flat_default = io::format_robot_yaml(io::load_robot_description(source + "/robots/aeroengine-16dof.yaml"));
  const std::string flat_tdcr = io::format_robot_yaml(io::load_robot_description(source + "/robots/tdcr-two-segment.yaml"));
  const auto path = std::filesystem::temp_directory_path() / ("slender-range-" + std::to_string(::getpid()) + ".yaml");
  int tested = 0;
  for (const KeyRow& row : table_rows()) {
    if (row.range.empty() || row.range == "text" || row.range == "a stage's name" || row.key == "format_version") continue;
    SCOPED_TRACE(row.key);
    const std::string key = concrete(row.key);
    YAML::Node root = YAML::Load(key.find("limits_deg") != std::string::npos ? flat_tdcr : flat_default);
    if (key.find("limits_deg") != std::string::npos) at(root, "sections[0]")["limits_deg"] = YAML::Load("{positive: 10, negative: 10}");
    if (key.find(".holes.") != std::string::npos) at(root, "cables[0]")["holes"] = YAML::Load("{body: {pitch_radius_mm: 5.7, phase_deg: 90, diameter_mm: 1.0}}");
    if (key.find("effective_modulus_gpa") != std::string::npos) at(root, "cables[0]").remove("axial_stiffness_n");
    // A value no robot has: a huge number, a number too large for a whole-number key, a word for a choice.
    std::string value = "1e300";
    std::string expected_range = row.range;
    if (row.range.starts_with("3 numbers")) {
      value = "[1e300, 0, 0]";
      expected_range = row.range.substr(row.range.find("each in ") + 8);
    } else if (row.range.find('`') != std::string::npos) {
      value = "sideways";
      expected_range = "";
    } else if (row.range == "1 to the section count" || row.unit == "–") {
      value = "1000000";
      expected_range = row.range == "1 to the section count" ? "sections 1 to" : row.range;
    }
    if (const auto compile = expected_range.find(" (compile)"); compile != std::string::npos) expected_range.resize(compile);
    at(root, key) = YAML::Load(value);
    YAML::Emitter emitter;
    emitter << root;
    std::ofstream(path) << emitter.c_str() << "\n";
    const auto r = run_in_process("robot show --robot '" + path.string() + "'", true);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr(path.string() + ":")) << "names the file";
    EXPECT_THAT(r.output, HasSubstr(key)) << "names the key";
    EXPECT_THAT(r.output, HasSubstr(expected_range)) << "names the range";
    if (row.unit != "–" && !row.unit.empty()) {
      EXPECT_THAT(r.output, HasSubstr(row.unit)) << "names the unit";
    }
    ++tested;
  }
  std::filesystem::remove(path);
  EXPECT_GE(tested, 35) << "the key table lost its rows";
}

}  // namespace
}  // namespace slender
