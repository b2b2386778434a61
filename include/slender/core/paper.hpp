#pragma once
/// The paper's numbers that defaults are made of, in one place: the C-c shape of the tests and
/// the mission (model-notes §5), the tool (Sec. II) and the test payloads (Sec. IV). Test
/// payloads are in grams, as the paper gives its test weights, so that a default in g is the
/// paper's number exactly (units::g_to_kg for SI). The design requirements of Sec. II are
/// calibration::Requirements' defaults.
#include <array>

namespace slender::paper {

/// Radius of the C of the C-c shape [m].
inline constexpr double kCcRadius = 0.56414;
/// The flame-spray tool at the tip: the payload of the requirement, the mission and the scene [kg].
inline constexpr double kToolMass = 0.125;
/// Test ii: the payload of the loaded run, on the end disk [g].
inline constexpr double kSectionTestPayloadG = 90.8;
/// Test iv: the payloads hung on the tool [g].
inline constexpr std::array<double, 4> kStiffnessTestPayloadsG{0.0, 45.4, 90.8, 136.2};

}  // namespace slender::paper
