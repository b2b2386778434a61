#pragma once
/// The one place where a file's units meet SI: a number's text in the unit its key names
/// (`length_mm: 12.7`) to its SI value and back. Every input file of io reads numbers through it,
/// so "0.1 mm" becomes the same double in the robot, scene and configuration files.
#include <optional>
#include <string>
#include <string_view>

namespace slender::io::detail {

/// How a unit converts to SI.
enum class Scale {
  None,     ///< already SI (N, m/s², plain numbers)
  Decimal,  ///< a power of ten (mm, g, GPa): the decimal exponent is shifted before rounding, so the
            ///< value reads exactly as if it had been written in SI
  Degree,   ///< degrees: converted in extended precision, rounded once
};

/// A unit a key names in its suffix.
struct Unit {
  const char* label;   ///< for messages and tables ("mm", "°", ...); "" for a plain number
  const char* suffix;  ///< the key suffix that names it ("mm", "deg", ...); "" for none
  const char* si_suffix;  ///< the suffix of the same key in SI output ("m", "rad", ...)
  Scale scale;
  int exponent;  ///< SI value = file value × 10^exponent (Scale::Decimal)
};

inline constexpr Unit kPlain{"", "", "", Scale::None, 0};
inline constexpr Unit kMm{"mm", "mm", "m", Scale::Decimal, -3};
inline constexpr Unit kDeg{"°", "deg", "rad", Scale::Degree, 0};
inline constexpr Unit kGram{"g", "g", "kg", Scale::Decimal, -3};
inline constexpr Unit kGpa{"GPa", "gpa", "pa", Scale::Decimal, 9};
inline constexpr Unit kMpa{"MPa", "mpa", "pa", Scale::Decimal, 6};
inline constexpr Unit kPercent{"%", "pct", "", Scale::Decimal, -2};
inline constexpr Unit kNewton{"N", "n", "n", Scale::None, 0};
inline constexpr Unit kAcceleration{"m/s²", "m_s2", "m_s2", Scale::None, 0};

/// True for "[+-]digits[.digits][e[+-]digits]": words, hex, .inf and .nan are not numbers.
bool is_decimal(std::string_view text);

/// The SI value of a number written in the unit; nullopt when it is not a decimal or not finite in SI.
std::optional<double> text_to_si(std::string_view text, const Unit& unit);

/// The shortest text, in the unit, that text_to_si() reads back as exactly `si`.
std::string si_to_text(double si, const Unit& unit);

/// A number for a message: the shortest exact text when it is short, else 4 significant digits
/// (1.797e+308, not 309 digits).
std::string readable(double value);

/// An SI value as readable() text in the unit ("10000" for 10 m in mm).
std::string readable_in(double si, const Unit& unit);

/// `value` followed by the unit's label ("12.7 mm", "90°", "0.5").
std::string with_unit(const std::string& value, const Unit& unit);

/// Unit-like words ("cm", "inch", "kg", ...), to tell a wrong unit suffix from a misspelled key.
bool is_unit_word(std::string word);

/// The same key in SI: its unit suffix replaced by the SI one ("length_mm" → "length_m",
/// "interlock_deg" → "interlock_rad"); unchanged without a unit suffix.
std::string si_key(const std::string& key);

/// Splits a key into its name and unit suffix: "length_mm" → {"length", "mm"}; {key, ""} without one.
std::pair<std::string, std::string> split_unit(const std::string& key);

}  // namespace slender::io::detail
