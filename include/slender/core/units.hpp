#pragma once
/// Unit conversions. SI inside; only io/ and the CLI convert, once, at the boundary.
#include <numbers>

namespace slender::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegPerRad = 180.0 / kPi;

constexpr double deg_to_rad(double deg) { return deg / kDegPerRad; }
constexpr double rad_to_deg(double rad) { return rad * kDegPerRad; }
constexpr double mm_to_m(double mm) { return mm * 1e-3; }
constexpr double m_to_mm(double m) { return m * 1e3; }
constexpr double g_to_kg(double g) { return g * 1e-3; }
constexpr double kg_to_g(double kg) { return kg * 1e3; }
constexpr double gpa_to_pa(double gpa) { return gpa * 1e9; }

/// Standard gravity [m/s²], used to turn a payload mass into a weight.
inline constexpr double kStandardGravity = 9.81;

}  // namespace slender::units
