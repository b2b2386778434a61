// libFuzzer target: the CLI's list parsers (configuration_input.hpp, statics_input.hpp).
// The first byte picks the parser and the robot; the rest is the flag's text:
//   n parse_number_list   s parse_sections_deg   j parse_joints_deg   f parse_friction_directions
//   h parse_cable_holds   v parse_vector3        c parse_cable_values (mm)
// lower case on robots/aeroengine-16dof.yaml, upper case on robots/tdcr-two-segment.yaml; any
// other byte b picks parser b % 7 and robot (b / 7) % 2. A slender::Error is the expected answer
// to bad input; anything else is a finding.
#include <cctype>
#include <cstring>

#include "fuzz_support.hpp"
#include "slender/core/error.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/statics_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace slender::io;
  if (size == 0) return 0;
  static const char kLetters[] = "nsjfhvc";
  const unsigned char first = data[0];
  int parser = first % 7;
  int robot = (first / 7) % 2;
  if (first != 0) {
    if (const char* p = std::strchr(kLetters, std::tolower(first))) {
      parser = static_cast<int>(p - kLetters);
      robot = std::isupper(first) ? 1 : 0;
    }
  }
  const slender::model::RobotModel& model = slender::fuzz::shipped_robot(robot);
  const std::string text = slender::fuzz::text_of(data + 1, size - 1);
  try {
    switch (parser) {
      case 0: (void)parse_number_list(text, "--list"); break;
      case 1: (void)parse_sections_deg(model, text); break;
      case 2: (void)parse_joints_deg(model, text); break;
      case 3: (void)parse_friction_directions(model, text); break;
      case 4: (void)parse_cable_holds(model, text, slender::statics::CableHold::Displacement); break;
      case 5: (void)parse_vector3(text, "--force-n"); break;
      default: (void)parse_cable_values(model, text, 1e-3, "--cable-mm"); break;
    }
  } catch (const slender::Error&) {
  }
  return 0;
}
