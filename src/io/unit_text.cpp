#include "io/detail/unit_text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <vector>

#include <fmt/format.h>

#include "slender/core/units.hpp"

namespace slender::io::detail {

namespace {

/// A decimal number split into its mantissa ("-12.7") and decimal exponent.
struct DecimalText {
  std::string mantissa;
  long exponent = 0;
};

/// Splits "[+-]digits[.digits][e[+-]digits]"; nullopt for anything else (words, hex, .inf, ...).
std::optional<DecimalText> split_decimal(std::string_view s) {
  DecimalText out;
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
    if (s[i] == '-') out.mantissa += '-';
    ++i;
  }
  bool digits = false;
  bool point = false;
  for (; i < s.size(); ++i) {
    const char ch = s[i];
    if (std::isdigit(static_cast<unsigned char>(ch))) {
      out.mantissa += ch;
      digits = true;
    } else if (ch == '.' && !point) {
      if (!digits) out.mantissa += '0';
      out.mantissa += ch;
      point = true;
    } else {
      break;
    }
  }
  if (!digits) return std::nullopt;
  if (out.mantissa.back() == '.') out.mantissa += '0';
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
    if (i == s.size()) return std::nullopt;
    for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i)
      out.exponent = std::min(out.exponent * 10 + (s[i] - '0'), 100000L);
    if (negative) out.exponent = -out.exponent;
  }
  if (i != s.size()) return std::nullopt;
  return out;
}

}  // namespace

bool is_decimal(std::string_view text) { return split_decimal(text).has_value(); }

/// The SI value of a number written in the unit; nullopt when it is not a number or out of range.
std::optional<double> text_to_si(std::string_view text, const Unit& unit) {
  const auto parts = split_decimal(text);
  if (!parts) return std::nullopt;
  const long exponent = parts->exponent + (unit.scale == Scale::Decimal ? unit.exponent : 0);
  const std::string number = fmt::format("{}e{}", parts->mantissa, exponent);
  const char* first = number.data();
  const char* last = number.data() + number.size();
  if (unit.scale == Scale::Degree) {
    long double degrees = 0;
    const auto [end, ec] = std::from_chars(first, last, degrees);
    if (ec != std::errc() || end != last) return std::nullopt;
    const double si = static_cast<double>(degrees * (std::numbers::pi_v<long double> / 180.0L));
    return std::isfinite(si) ? std::optional<double>(si) : std::nullopt;
  }
  double si = 0;
  const auto [end, ec] = std::from_chars(first, last, si);
  if (ec != std::errc() || end != last || !std::isfinite(si)) return std::nullopt;
  return si;
}

namespace {
/// Moves the decimal point of a number's text by `shift` places, in plain notation where it is short.
std::string shift_decimal(const std::string& text, long shift) {
  const auto parts = split_decimal(text);
  if (!parts) return text;
  std::string digits = parts->mantissa;
  const bool negative = !digits.empty() && digits.front() == '-';
  if (negative) digits.erase(0, 1);
  long exponent = parts->exponent + shift;  // value = digits × 10^exponent
  if (const auto dot = digits.find('.'); dot != std::string::npos) {
    exponent -= static_cast<long>(digits.size() - dot - 1);
    digits.erase(dot, 1);
  }
  digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size() - 1));
  if (digits == "0") return negative ? "-0" : "0";
  while (digits.size() > 1 && digits.back() == '0') {
    digits.pop_back();
    ++exponent;
  }
  const long n = static_cast<long>(digits.size());
  std::string out;
  if (exponent >= 0 && n + exponent <= 17) {
    out = digits + std::string(static_cast<std::size_t>(exponent), '0');
  } else if (exponent < 0 && n + exponent > 0) {
    out = digits.substr(0, static_cast<std::size_t>(n + exponent)) + "." + digits.substr(static_cast<std::size_t>(n + exponent));
  } else if (exponent < 0 && n + exponent > -5) {
    out = "0." + std::string(static_cast<std::size_t>(-(n + exponent)), '0') + digits;
  } else {
    out = digits.substr(0, 1);
    if (n > 1) out.append(".").append(digits, 1);
    out += fmt::format("e{}", exponent + n - 1);
  }
  if (negative) out.insert(out.begin(), '-');
  return out;
}

}  // namespace

/// The shortest text, in the unit, that text_to_si() reads back as exactly `si`.
std::string si_to_text(double si, const Unit& unit) {
  if (std::isnan(si)) return ".nan";
  if (std::isinf(si)) return si > 0 ? ".inf" : "-.inf";
  if (unit.scale == Scale::None) return fmt::format("{}", si);
  if (unit.scale == Scale::Decimal) return shift_decimal(fmt::format("{}", si), -unit.exponent);
  // Degrees: try the neighbours of the double and of the extended-precision value; keep the shortest exact one.
  std::vector<std::string> candidates;
  double d = si * units::kDegPerRad;
  double d_down = d;
  candidates.push_back(fmt::format("{}", d));
  for (int k = 0; k < 8; ++k) {
    d = std::nextafter(d, std::numeric_limits<double>::infinity());
    d_down = std::nextafter(d_down, -std::numeric_limits<double>::infinity());
    candidates.push_back(fmt::format("{}", d));
    candidates.push_back(fmt::format("{}", d_down));
  }
  long double e = static_cast<long double>(si) * (180.0L / std::numbers::pi_v<long double>);
  long double e_down = e;
  candidates.push_back(fmt::format("{}", e));
  for (int k = 0; k < 4; ++k) {
    e = std::nextafterl(e, std::numeric_limits<long double>::infinity());
    e_down = std::nextafterl(e_down, -std::numeric_limits<long double>::infinity());
    candidates.push_back(fmt::format("{}", e));
    candidates.push_back(fmt::format("{}", e_down));
  }
  std::optional<std::string> best;
  for (const auto& text : candidates)
    if (text_to_si(text, unit) == si && (!best || text.size() < best->size())) best = text;
  return best ? *best : candidates.front();
}

std::string readable(double value) {
  const std::string shortest = fmt::format("{}", value);
  return shortest.size() <= 12 ? shortest : fmt::format("{:.4g}", value);
}

std::string readable_in(double si, const Unit& unit) {
  const std::string exact = si_to_text(si, unit);
  if (exact.size() <= 12) return exact;
  double value = 0;
  std::from_chars(exact.data(), exact.data() + exact.size(), value);
  return readable(value);
}

std::string with_unit(const std::string& value, const Unit& unit) {
  if (unit.label[0] == '\0') return value;
  return std::string_view(unit.label) == "°" ? value + "°" : value + " " + unit.label;
}

/// Unit suffixes of the schema's keys (compound ones first).
constexpr std::string_view kKeyUnitSuffixes[] = {"m_s2", "mm", "deg", "gpa", "mpa", "pct", "g", "n"};

/// Words that look like a unit, to tell a wrong unit suffix from a misspelled key.
bool is_unit_word(std::string word) {
  std::transform(word.begin(), word.end(), word.begin(), [](unsigned char ch) { return std::tolower(ch); });
  static const std::set<std::string> words = {
      "m",    "cm",      "mm",     "um",     "µm",      "nm",  "km",     "in",    "inch", "inches", "ft",
      "deg",  "degs",    "degree", "degrees", "rad",    "rads", "radian", "radians", "g",  "kg",     "mg",
      "gram", "grams",   "lb",     "n",      "kn",      "mn",  "newton", "newtons", "pa", "kpa",    "mpa",
      "gpa",  "psi",     "m_s2",   "mm_s2",  "m_s_2",   "ms2", "g0",     "percent", "s",  "ms"};
  return words.count(word) > 0;
}

/// Splits a schema key into its name and unit suffix: "length_mm" → {"length", "mm"}.
std::pair<std::string, std::string> split_unit(const std::string& key) {
  for (std::string_view suffix : kKeyUnitSuffixes) {
    std::string tail = "_";
    tail += suffix;
    if (key.size() > tail.size() && key.ends_with(tail)) return {key.substr(0, key.size() - tail.size()), std::string(suffix)};
  }
  return {key, ""};
}

}  // namespace slender::io::detail

namespace slender::io::detail {

std::string si_key(const std::string& key) {
  const auto [name, suffix] = split_unit(key);
  // A percentage is a plain fraction in SI ("strain_limit_pct" → "strain_limit").
  for (const Unit* unit : {&kMm, &kDeg, &kGram, &kGpa, &kMpa, &kPercent, &kNewton, &kAcceleration})
    if (suffix == unit->suffix) return *unit->si_suffix ? name + "_" + unit->si_suffix : name;
  return key;
}

}  // namespace slender::io::detail
