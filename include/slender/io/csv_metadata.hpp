#pragma once
/// What a CSV file says of itself — what its rows are, whether it is partial or synthetic, how it
/// was made — written beside it as NAME-metadata.json (schema slender.csv-metadata/1,
/// docs/schemas/csv-metadata.v1.json), so that the CSV itself is a header and rows that any CSV
/// reader reads without options (issue 26, docs/interop.md). Slender's own reader (csv.hpp)
/// takes the sidecar's comments, or a file's own '#' lines (files written by others, older files).
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace slender::io {

struct CsvMetadata {
  std::string title;                  ///< what the rows are, e.g. "slender insertion plan"
  bool partial = false;               ///< the rows up to a stop, not the whole result
  bool synthetic = false;             ///< made by the model, not measured
  std::vector<std::string> comments;  ///< free text, one line each: how it was made, its frame, its noise
};

/// A (file name, text) pair to write into a directory.
using NamedText = std::pair<std::string, std::string>;

/// Moves the leading '#' lines of csv_text (the comments a formatter such as plan_steps_csv puts
/// first) into the returned lines, without the '#' and one space.
std::vector<std::string> take_comment_lines(std::string& csv_text);

/// NAME.csv → NAME-metadata.json (the CSV on the Web convention for locating a CSV's metadata).
std::string csv_sidecar_name(const std::string& csv_name);

/// The sidecar: the metadata, the CSV's file name and its columns (the header of csv_text).
nlohmann::json csv_metadata_json(const std::string& csv_name, const std::string& csv_text, const CsvMetadata& m);

/// The CSV and its sidecar as the files to write, the CSV first. Leading '#' lines of csv_text
/// (a formatter's comments) go into the sidecar's comments, before m's own.
std::vector<NamedText> csv_with_sidecar(const std::string& csv_name, std::string csv_text, CsvMetadata m);

/// Appends csv_with_sidecar's two files to `files`.
void add_csv_with_sidecar(std::vector<NamedText>& files, const std::string& csv_name, std::string csv_text,
                          CsvMetadata m);

/// Writes the CSV at `path` and its sidecar beside it (as csv_with_sidecar).
/// @throws Error when a file cannot be written.
void write_csv_with_sidecar(const std::filesystem::path& path, std::string csv_text, CsvMetadata m);

/// The metadata of the CSV at `csv_path` from its sidecar, if it has one. @throws ParseError
/// naming the sidecar and the key when the sidecar is not JSON or a key has the wrong type.
std::optional<CsvMetadata> read_csv_metadata(const std::filesystem::path& csv_path);

}  // namespace slender::io
