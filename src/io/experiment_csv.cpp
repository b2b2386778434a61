#include "slender/io/experiment_csv.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"

namespace slender::io {

namespace {

/// A whole number ≥ 0 (and ≤ max) in a cell. @throws ParseError naming line and column.
int whole(const CsvTable& table, const CsvRow& row, size_t column, int max = 1000000) {
  const double v = row.values[column];
  if (v < 0 || v != std::floor(v) || v > max)
    throw ParseError(table.file, row.line, table.columns[column],
                     max < 1000000 ? fmt::format("must be a whole number from 0 to {}, got {:g}", max, v)
                                   : fmt::format("must be a whole number ≥ 0, got {:g}", v));
  return static_cast<int>(v);
}

double non_negative(const CsvTable& table, const CsvRow& row, size_t column) {
  const double v = row.values[column];
  if (v < 0) throw ParseError(table.file, row.line, table.columns[column], fmt::format("must be ≥ 0, got {:g}", v));
  return v;
}

void comment_lines(std::string& out, const std::vector<std::string>& comments) {
  for (const auto& c : comments) out += c.empty() ? "#\n" : "# " + c + "\n";
}

std::string mm(double m) { return fmt::format("{:.4f}", units::m_to_mm(m)); }
std::string deg(double rad) { return fmt::format("{:.5f}", units::rad_to_deg(rad)); }
std::string g(double kg) { return fmt::format("{:g}", units::kg_to_g(kg)); }

template <typename Measurement>
Measurement header_of(const CsvTable& table) {
  Measurement m;
  m.source = table.file;
  m.comments = table.comments;
  return m;
}

}  // namespace

const char* to_string(MeasurementKind kind) {
  switch (kind) {
    case MeasurementKind::Section: return "section";
    case MeasurementKind::Cc: return "cc";
    case MeasurementKind::Stiffness: return "stiffness";
  }
  return "?";
}

MeasurementKind detect_measurement_kind(const CsvTable& table) {
  if (table.find_column("disk")) return MeasurementKind::Section;
  if (table.find_column("frame")) return MeasurementKind::Cc;
  if (table.find_column("deflection_mm")) return MeasurementKind::Stiffness;
  std::string header;
  for (const auto& c : table.columns) header += (header.empty() ? "" : ", ") + c;
  throw ParseError(table.file, table.header_line, "",
                   "cannot tell which experiment this file is from: expected a 'disk' (test ii), 'frame' (test iii) or "
                   "'deflection_mm' (test iv) column; the header has: " + header);
}

calibration::SectionMeasurement section_measurement_from(const CsvTable& table) {
  const size_t step = table.column("step"), payload = table.column("payload_g"), disk = table.column("disk"),
               y = table.column("y_mm"), z = table.column("z_mm");
  const auto bend = table.find_column("bend_deg");
  auto m = header_of<calibration::SectionMeasurement>(table);
  for (const auto& row : table.rows) {
    calibration::SectionSample s;
    s.row = row.line;
    s.step = whole(table, row, step);
    s.payload_mass = units::g_to_kg(non_negative(table, row, payload));
    s.disk = whole(table, row, disk);
    s.position = {units::mm_to_m(row.values[y]), units::mm_to_m(row.values[z])};
    if (bend) s.bend = units::deg_to_rad(row.values[*bend]);
    m.samples.push_back(s);
  }
  return m;
}

calibration::CcMeasurement cc_measurement_from(const CsvTable& table) {
  const size_t pose = table.column("pose"), frame = table.column("frame"), y = table.column("y_mm"),
               z = table.column("z_mm"), heading = table.column("heading_deg");
  auto m = header_of<calibration::CcMeasurement>(table);
  for (const auto& row : table.rows) {
    calibration::CcSample s;
    s.row = row.line;
    s.shape = whole(table, row, pose, 1) == 0 ? calibration::TestShape::Straight : calibration::TestShape::Cc;
    s.frame = whole(table, row, frame);
    s.position = {units::mm_to_m(row.values[y]), units::mm_to_m(row.values[z])};
    s.heading = units::deg_to_rad(row.values[heading]);
    m.samples.push_back(s);
  }
  return m;
}

calibration::StiffnessMeasurement stiffness_measurement_from(const CsvTable& table) {
  const size_t pose = table.column("pose"), payload = table.column("payload_g"),
               deflection = table.column("deflection_mm");
  auto m = header_of<calibration::StiffnessMeasurement>(table);
  for (const auto& row : table.rows) {
    calibration::StiffnessSample s;
    s.row = row.line;
    s.shape = whole(table, row, pose, 1) == 0 ? calibration::TestShape::Straight : calibration::TestShape::Cc;
    s.payload_mass = units::g_to_kg(non_negative(table, row, payload));
    s.deflection = units::mm_to_m(non_negative(table, row, deflection));
    m.samples.push_back(s);
  }
  return m;
}

calibration::SectionMeasurement load_section_csv(const std::string& path) { return section_measurement_from(read_csv(path)); }
calibration::CcMeasurement load_cc_csv(const std::string& path) { return cc_measurement_from(read_csv(path)); }
calibration::StiffnessMeasurement load_stiffness_csv(const std::string& path) {
  return stiffness_measurement_from(read_csv(path));
}

AnyMeasurement load_measurement_csv(const std::string& path) {
  const CsvTable table = read_csv(path);
  AnyMeasurement any;
  any.kind = detect_measurement_kind(table);
  switch (any.kind) {
    case MeasurementKind::Section: any.section = section_measurement_from(table); break;
    case MeasurementKind::Cc: any.cc = cc_measurement_from(table); break;
    case MeasurementKind::Stiffness: any.stiffness = stiffness_measurement_from(table); break;
  }
  return any;
}

std::string format_section_csv(const calibration::SectionMeasurement& m) {
  std::string out;
  comment_lines(out, m.comments);
  // bend_deg only when every sample states it (an empty cell is not a number).
  const bool bend = !m.samples.empty() && std::all_of(m.samples.begin(), m.samples.end(),
                                                      [](const auto& s) { return std::isfinite(s.bend); });
  out += bend ? "step,payload_g,bend_deg,disk,y_mm,z_mm\n" : "step,payload_g,disk,y_mm,z_mm\n";
  for (const auto& s : m.samples) {
    out += fmt::format("{},{},", s.step, g(s.payload_mass));
    if (bend) out += fmt::format("{:g},", std::round(units::rad_to_deg(s.bend) * 1e6) / 1e6);
    out += fmt::format("{},{},{}\n", s.disk, mm(s.position.x()), mm(s.position.y()));
  }
  return out;
}

std::string format_cc_csv(const calibration::CcMeasurement& m) {
  std::string out;
  comment_lines(out, m.comments);
  out += "pose,frame,y_mm,z_mm,heading_deg\n";
  for (const auto& s : m.samples)
    out += fmt::format("{},{},{},{},{}\n", static_cast<int>(s.shape), s.frame, mm(s.position.x()), mm(s.position.y()),
                       deg(s.heading));
  return out;
}

std::string format_stiffness_csv(const calibration::StiffnessMeasurement& m) {
  std::string out;
  comment_lines(out, m.comments);
  out += "pose,payload_g,deflection_mm\n";
  for (const auto& s : m.samples)
    out += fmt::format("{},{},{}\n", static_cast<int>(s.shape), g(s.payload_mass), mm(s.deflection));
  return out;
}

std::vector<std::string> synthetic_comments(const std::string& test, const std::string& robot_path,
                                            const std::vector<calibration::FitParameter>& parameters,
                                            const std::vector<double>& scales, const std::string& noise_text,
                                            std::uint64_t seed, const std::string& command) {
  std::string truth;
  for (size_t i = 0; i < parameters.size(); ++i)
    truth += fmt::format("{}{} x {:g}", i ? ", " : "", calibration::parameter_name(parameters[i]), scales[i]);
  return {
      fmt::format("SYNTHETIC {} data set: NOT a measurement. Made by the model, for trying the comparison and "
                  "`slender fit`.",
                  test),
      fmt::format("Robot: {} with {}", std::filesystem::path(robot_path).filename().string(),
                  truth.empty() ? "its own parameters" : truth + " (the 'true' values a fit should recover)"),
      fmt::format("Noise: {}, seed {} (mt19937_64, Box-Muller)", noise_text, seed),
      "Made by: " + command + " (scripts/generate-experiment-data.sh remakes the shipped files)",
      "Rig frame: origin at the base disk centre, y along the base axis (horizontal), z up [mm]."};
}

}  // namespace slender::io
