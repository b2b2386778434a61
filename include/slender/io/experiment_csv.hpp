#pragma once
/// The measurement files of tests ii–iv as CSV (docs/experiments.md). Columns are named with
/// their units; other columns are ignored, in any order; `#` starts a comment (a file's comment
/// lines are kept, e.g. "SYNTHETIC ..."). Positions are in the rig frame: origin at the base disk
/// centre, y along the base axis (horizontal), z upwards — world Y and Z of the test rig.
///
///   test ii  (one section):  step, payload_g, disk, y_mm, z_mm [, bend_deg]
///   test iii (C-c shape):    pose, frame, y_mm, z_mm, heading_deg      pose 0 straight, 1 C-c
///   test iv  (stiffness):    pose, payload_g, deflection_mm            pose 0 straight, 1 C-c
///
/// step, disk, frame and pose are whole numbers ≥ 0 (pose 0 or 1); payload_g and deflection_mm
/// are ≥ 0. Each sample's row is its line in the file, so the experiments' messages name it.
/// Errors are ParseError(file, line, column, what); whether the rows fit the experiment (steps,
/// disks, frames, payloads) is checked by the calibration::compare_*() functions.
#include <cstdint>
#include <string>
#include <vector>

#include "slender/calibration/experiments.hpp"
#include "slender/calibration/parameter_fit.hpp"
#include "slender/io/csv.hpp"

namespace slender::io {

enum class MeasurementKind { Section, Cc, Stiffness };
const char* to_string(MeasurementKind kind);

/// Which test a table is from: a `disk` column (ii), a `frame` column (iii) or a `deflection_mm`
/// column (iv). @throws ParseError when it has none of them.
MeasurementKind detect_measurement_kind(const CsvTable& table);

calibration::SectionMeasurement section_measurement_from(const CsvTable& table);
calibration::CcMeasurement cc_measurement_from(const CsvTable& table);
calibration::StiffnessMeasurement stiffness_measurement_from(const CsvTable& table);

/// Reads and parses a file of the given test. @throws ParseError (also when it cannot be read).
calibration::SectionMeasurement load_section_csv(const std::string& path);
calibration::CcMeasurement load_cc_csv(const std::string& path);
calibration::StiffnessMeasurement load_stiffness_csv(const std::string& path);

/// A measurement file of any of the three tests.
struct AnyMeasurement {
  MeasurementKind kind = MeasurementKind::Section;
  calibration::SectionMeasurement section;
  calibration::CcMeasurement cc;
  calibration::StiffnessMeasurement stiffness;
};
/// Reads a file and tells its test from its columns. @throws ParseError.
AnyMeasurement load_measurement_csv(const std::string& path);

/// CSV text of a measurement: its comments as `# ` lines, the header, one row per sample
/// (positions and deflections in mm with 4 decimals, angles in degrees with 5).
std::string format_section_csv(const calibration::SectionMeasurement& measurement);
std::string format_cc_csv(const calibration::CcMeasurement& measurement);
std::string format_stiffness_csv(const calibration::StiffnessMeasurement& measurement);

/// The header comments of a synthetic measurement file: SYNTHETIC, the robot (`robot_path`'s file
/// name) with the `parameters` scaled by `scales` (the truth a fit should recover), the noise and
/// its `seed`, the `command` that remakes it, the rig frame. `test`: "test-ii" and so on.
std::vector<std::string> synthetic_comments(const std::string& test, const std::string& robot_path,
                                            const std::vector<calibration::FitParameter>& parameters,
                                            const std::vector<double>& scales, const std::string& noise_text,
                                            std::uint64_t seed, const std::string& command);

}  // namespace slender::io
