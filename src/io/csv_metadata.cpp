#include "slender/io/csv_metadata.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/io/json_output.hpp"
#include "slender/io/staged_directory.hpp"

namespace slender::io {

namespace {

constexpr const char* kSchema = "slender.csv-metadata/1";

std::vector<std::string> header_of(const std::string& csv_text) {
  std::istringstream in(csv_text);
  std::string line;
  while (std::getline(in, line) && (line.empty() || line[0] == '#')) {
  }
  std::vector<std::string> columns;
  std::istringstream cells(line);
  for (std::string cell; std::getline(cells, cell, ',');) columns.push_back(cell);
  return columns;
}


}  // namespace

std::vector<std::string> take_comment_lines(std::string& csv_text) {
  std::vector<std::string> lines;
  size_t at = 0;
  while (at < csv_text.size() && csv_text[at] == '#') {
    const size_t end = csv_text.find('\n', at);
    std::string line = csv_text.substr(at + 1, end == std::string::npos ? std::string::npos : end - at - 1);
    if (!line.empty() && line[0] == ' ') line.erase(0, 1);
    lines.push_back(std::move(line));
    at = end == std::string::npos ? csv_text.size() : end + 1;
  }
  csv_text.erase(0, at);
  return lines;
}

std::string csv_sidecar_name(const std::string& csv_name) {
  const std::string stem = csv_name.size() > 4 && csv_name.ends_with(".csv") ? csv_name.substr(0, csv_name.size() - 4) : csv_name;
  return stem + "-metadata.json";
}

nlohmann::json csv_metadata_json(const std::string& csv_name, const std::string& csv_text, const CsvMetadata& m) {
  nlohmann::json j;
  j["schema"] = kSchema;
  j["csv"] = std::filesystem::path(csv_name).filename().string();
  j["title"] = m.title;
  j["partial"] = m.partial;
  j["synthetic"] = m.synthetic;
  j["comments"] = m.comments;
  j["columns"] = header_of(csv_text);
  return j;
}

std::vector<NamedText> csv_with_sidecar(const std::string& csv_name, std::string csv_text, CsvMetadata m) {
  auto lines = take_comment_lines(csv_text);
  m.comments.insert(m.comments.begin(), lines.begin(), lines.end());
  nlohmann::json sidecar = csv_metadata_json(csv_name, csv_text, m);
  return {{csv_name, std::move(csv_text)}, {csv_sidecar_name(csv_name), sidecar.dump(1) + "\n"}};
}

void add_csv_with_sidecar(std::vector<NamedText>& files, const std::string& csv_name, std::string csv_text,
                          CsvMetadata m) {
  for (auto& f : csv_with_sidecar(csv_name, std::move(csv_text), std::move(m))) files.push_back(std::move(f));
}

void write_csv_with_sidecar(const std::filesystem::path& path, std::string csv_text, CsvMetadata m) {
  const auto files = csv_with_sidecar(path.filename().string(), std::move(csv_text), std::move(m));
  write_text_file(path, files[0].second);
  write_text_file(path.parent_path() / files[1].first, files[1].second);
}

std::optional<CsvMetadata> read_csv_metadata(const std::filesystem::path& csv_path) {
  const std::filesystem::path sidecar = csv_path.parent_path() / csv_sidecar_name(csv_path.filename().string());
  std::ifstream in(sidecar, std::ios::binary);
  if (!in) return std::nullopt;
  const std::string file = sidecar.string();
  const nlohmann::json j = parse_json(in, file);
  if (!j.is_object()) throw ParseError(file, 0, "", "expected a JSON object (schema slender.csv-metadata/1)");
  CsvMetadata m;
  auto text = [&](const char* key, std::string& to) {
    if (!j.contains(key)) return;
    if (!j[key].is_string()) throw ParseError(file, 0, key, "must be a string");
    to = j[key].get<std::string>();
  };
  auto flag = [&](const char* key, bool& to) {
    if (!j.contains(key)) return;
    if (!j[key].is_boolean()) throw ParseError(file, 0, key, "must be true or false");
    to = j[key].get<bool>();
  };
  std::string schema;
  text("schema", schema);
  if (!schema.empty() && schema != kSchema)
    throw ParseError(file, 0, "schema", fmt::format("'{}' is not {}", schema, kSchema));
  text("title", m.title);
  flag("partial", m.partial);
  flag("synthetic", m.synthetic);
  if (j.contains("comments")) {
    if (!j["comments"].is_array()) throw ParseError(file, 0, "comments", "must be a list of strings");
    for (const auto& c : j["comments"]) {
      if (!c.is_string()) throw ParseError(file, 0, "comments", "must be a list of strings");
      m.comments.push_back(c.get<std::string>());
    }
  }
  return m;
}

}  // namespace slender::io
