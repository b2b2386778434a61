#pragma once
/// The test-i friction data set as CSV (docs/experiments.md, "Test i — friction").
///
/// Columns (units in the names; other columns are ignored, in any order):
///   cable_angle_deg   the cable's turn θ at the hole [°]
///   weight_kg         the hanging standard weight as a mass [kg], W = m·9.81 m/s²
///   or weight_n       the hanging weight as a force [N] (exactly one of the two)
///   load_cell_n       the load cell's reading F at slip [N]
/// Each sample's row is its line in the file, so fit_friction()'s messages name that line.
#include <string>
#include <vector>

#include "slender/calibration/friction_fit.hpp"

namespace slender::io {

struct FrictionCsv {
  calibration::FrictionDataset dataset;  ///< SI; source = the file name
  std::vector<std::string> comments;     ///< the file's comment lines (e.g. "SYNTHETIC ...")
};

/// Parses test-i CSV text. @throws ParseError for a missing column (or both weight columns),
///   a ragged row, a non-numeric cell. Value ranges are checked by calibration::fit_friction().
FrictionCsv parse_friction_csv(const std::string& text, const std::string& file_name);

/// Reads and parses a file. @throws ParseError (also when it cannot be read).
FrictionCsv load_friction_csv(const std::string& path);

}  // namespace slender::io
