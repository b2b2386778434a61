// libFuzzer target: the CSV readers — io::parse_csv, then every measurement reader of tests
// ii–iv on the table (experiment_csv.hpp), and the test-i friction reader (friction_csv.hpp).
// A slender::Error is the expected answer to bad input; anything else is a finding.
#include "fuzz_support.hpp"
#include "slender/core/error.hpp"
#include "slender/io/csv.hpp"
#include "slender/io/experiment_csv.hpp"
#include "slender/io/friction_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace slender::io;
  const std::string text = slender::fuzz::text_of(data, size);
  try {
    const CsvTable table = parse_csv(text, "fuzz.csv");
    try {
      (void)detect_measurement_kind(table);
    } catch (const slender::Error&) {
    }
    try {
      (void)section_measurement_from(table);
    } catch (const slender::Error&) {
    }
    try {
      (void)cc_measurement_from(table);
    } catch (const slender::Error&) {
    }
    try {
      (void)stiffness_measurement_from(table);
    } catch (const slender::Error&) {
    }
  } catch (const slender::Error&) {
  }
  try {
    (void)parse_friction_csv(text, "fuzz.csv");
  } catch (const slender::Error&) {
  }
  return 0;
}
