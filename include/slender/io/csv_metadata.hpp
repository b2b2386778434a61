#pragma once
/// What a CSV file says of itself — what its rows are, whether it is partial or synthetic, how it
/// was made — written beside it as NAME-metadata.json (schema slender.csv-metadata/1,
/// docs/schemas/csv-metadata.v1.json), so that the CSV itself is a header and rows that any CSV
/// reader reads without options (issue 26, docs/interop.md). `--csv-comments` keeps the same
/// text as leading '#' lines in the CSV too, for readers that want it in the file; slender's own
/// reader (csv.hpp) takes either.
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

/// The CSV and its sidecar as the files to write, the CSV first. With `comment_lines` the CSV
/// also starts with the metadata's comments as '#' lines.
std::vector<NamedText> csv_with_sidecar(const std::string& csv_name, const std::string& csv_text, const CsvMetadata& m,
                                        bool comment_lines = false);

/// Writes the CSV at `path` and its sidecar beside it. @throws Error when a file cannot be written.
void write_csv_with_sidecar(const std::filesystem::path& path, const std::string& csv_text, const CsvMetadata& m,
                            bool comment_lines = false);

/// The metadata of the CSV at `csv_path` from its sidecar, if it has one. @throws ParseError
/// naming the sidecar and the key when the sidecar is not JSON or a key has the wrong type.
std::optional<CsvMetadata> read_csv_metadata(const std::filesystem::path& csv_path);

}  // namespace slender::io
