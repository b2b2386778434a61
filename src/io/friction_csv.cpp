#include "slender/io/friction_csv.hpp"

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/csv.hpp"

namespace slender::io {

namespace {

FrictionCsv from_table(const CsvTable& table) {
  const auto kg = table.find_column("weight_kg");
  const auto newton = table.find_column("weight_n");
  if (kg && newton)
    throw ParseError(table.file, table.header_line, "weight_n",
                     "both weight_kg and weight_n are given; keep one (the weight as a mass or as a force)");
  if (!kg && !newton)
    throw ParseError(table.file, table.header_line, "weight_kg",
                     "missing column: give the hanging weight as weight_kg (mass) or weight_n (force)");
  const size_t angle = table.column("cable_angle_deg");
  const size_t load = table.column("load_cell_n");
  const size_t weight = kg ? *kg : *newton;
  const double weight_scale = kg ? units::kStandardGravity : 1.0;

  FrictionCsv out;
  out.comments = table.comments;
  out.dataset.source = table.file;
  out.dataset.samples.reserve(table.rows.size());
  for (const auto& row : table.rows) {
    calibration::FrictionSample s;
    s.cable_angle = units::deg_to_rad(row.values[angle]);
    s.weight_force = row.values[weight] * weight_scale;
    s.load_cell_force = row.values[load];
    s.row = row.line;
    out.dataset.samples.push_back(s);
  }
  return out;
}

}  // namespace

FrictionCsv parse_friction_csv(const std::string& text, const std::string& file_name) {
  return from_table(parse_csv(text, file_name));
}

FrictionCsv load_friction_csv(const std::string& path) { return from_table(read_csv(path)); }

}  // namespace slender::io
