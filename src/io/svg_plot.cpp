#include "io/detail/svg_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "slender/core/error.hpp"

namespace slender::io::detail {

namespace {

constexpr std::array<const char*, 10> kPalette = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                                  "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

// Margins around the plot area [px].
constexpr double kLeft = 78.0, kRight = 24.0, kTop = 44.0, kBottom = 58.0;

struct Range {
  double lo = 0.0, hi = 1.0;
};

/// Data extent of one axis over series (with error bars on y), circles and notes.
struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

std::string num(double v) {
  if (std::abs(v) < 5e-3) v = 0.0;
  return fmt::format("{:.2f}", v);
}

/// Characters (UTF-8 code points) of a label, for sizing the legend.
size_t display_length(const std::string& text) {
  return static_cast<size_t>(
      std::count_if(text.begin(), text.end(), [](char ch) { return (static_cast<unsigned char>(ch) & 0xC0) != 0x80; }));
}

std::string axis_title(const PlotAxis& axis) {
  if (axis.unit.empty()) return axis.label;
  return axis.label.empty() ? fmt::format("[{}]", axis.unit) : fmt::format("{} [{}]", axis.label, axis.unit);
}

std::string tick_text(double value, double step, double largest) {
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  if (decimals > 6 || largest >= 1e6) return fmt::format("{:g}", value);
  std::string s = fmt::format("{:.{}f}", value, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos && s.front() == '-') s.erase(0, 1);  // "-0.0" → "0.0"
  return s;
}

/// The axis range: fixed ends as given, free ends from the data, padded and snapped to nice ticks.
Range axis_range(const PlotAxis& axis, const Extent& data, const char* name) {
  const bool fixed_lo = std::isfinite(axis.min), fixed_hi = std::isfinite(axis.max);
  if (fixed_lo && fixed_hi) {
    if (!(axis.min < axis.max))
      throw InvalidArgument(fmt::format("plot: {} axis range must have min < max, got [{:g}, {:g}]", name, axis.min,
                                        axis.max));
    return {axis.min, axis.max};
  }
  double lo = fixed_lo ? axis.min : (data.empty() ? 0.0 : data.lo);
  double hi = fixed_hi ? axis.max : (data.empty() ? 1.0 : data.hi);
  if (fixed_lo && !data.empty() && data.hi > lo) hi = data.hi;
  if (fixed_hi && !data.empty() && data.lo < hi) lo = data.lo;
  if (!(lo < hi)) {
    const double centre = fixed_lo ? lo : fixed_hi ? hi : 0.5 * (lo + hi);
    const double half = centre != 0.0 ? 0.1 * std::abs(centre) : 1.0;
    if (!fixed_lo) lo = fixed_hi ? hi - 2.0 * half : centre - half;
    if (!fixed_hi) hi = fixed_lo ? lo + 2.0 * half : centre + half;
  }
  // A free end moves out by a small margin, and on to the next tick if that is close.
  const double span = hi - lo, pad = 0.04 * span;
  const auto ticks = nice_ticks(lo - pad, hi + pad, 6);
  if (!fixed_lo) lo = lo - ticks.front() <= 0.1 * span ? ticks.front() : lo - pad;
  if (!fixed_hi) hi = ticks.back() - hi <= 0.1 * span ? ticks.back() : hi + pad;
  return {lo, hi};
}

void check_finite_size(const Plot& plot) {
  if (plot.width < 200 || plot.height < 150)
    throw InvalidArgument(fmt::format("plot: size must be at least 200×150 px, got {}×{}", plot.width, plot.height));
  for (size_t i = 0; i < plot.series.size(); ++i) {
    const auto& s = plot.series[i];
    if (s.x.size() != s.y.size())
      throw InvalidArgument(fmt::format("plot: series {} ('{}') has {} x values but {} y values", i + 1, s.label,
                                        s.x.size(), s.y.size()));
    if (!s.y_error.empty() && s.y_error.size() != s.y.size())
      throw InvalidArgument(fmt::format("plot: series {} ('{}') has {} error values for {} points", i + 1, s.label,
                                        s.y_error.size(), s.y.size()));
    for (double e : s.y_error)
      if (!(e >= 0.0) || !std::isfinite(e))
        throw InvalidArgument(fmt::format("plot: series {} ('{}') has an error bar of {:g}; expected finite and ≥ 0",
                                          i + 1, s.label, e));
  }
  for (size_t i = 0; i < plot.circles.size(); ++i) {
    const auto& c = plot.circles[i];
    if (!std::isfinite(c.radius) || c.radius < 0.0 || !std::isfinite(c.center_x) || !std::isfinite(c.center_y))
      throw InvalidArgument(fmt::format("plot: circle {} ('{}') needs a finite centre and a finite radius ≥ 0",
                                        i + 1, c.label));
  }
}

}  // namespace

std::string palette_colour(size_t index) { return kPalette[index % kPalette.size()]; }

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += ch;
    }
  }
  return out;
}

std::vector<double> nice_ticks(double lo, double hi, int target_count) {
  SLENDER_DEMAND(std::isfinite(lo) && std::isfinite(hi) && lo < hi && target_count >= 2, "nice_ticks: bad range");
  const double raw = (hi - lo) / (target_count - 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  const double step = (f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0) * magnitude;
  const auto k0 = static_cast<long long>(std::floor(lo / step + 1e-9));
  const auto k1 = static_cast<long long>(std::ceil(hi / step - 1e-9));
  std::vector<double> ticks;
  for (long long k = k0; k <= k1; ++k) ticks.push_back(k == 0 ? 0.0 : static_cast<double>(k) * step);
  if (ticks.size() < 2) ticks.push_back(static_cast<double>(k0 + 1) * step);
  return ticks;
}

std::string render_svg(const Plot& plot) {
  check_finite_size(plot);
  const double width = plot.width, height = plot.height;
  const double pw = width - kLeft - kRight, ph = height - kTop - kBottom;

  // Data extents.
  Extent ex, ey;
  for (const auto& s : plot.series)
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      ex.add(s.x[i]);
      const double e = s.y_error.empty() ? 0.0 : s.y_error[i];
      ey.add(s.y[i] - e);
      ey.add(s.y[i] + e);
    }
  for (const auto& c : plot.circles) {
    ex.add(c.center_x - c.radius);
    ex.add(c.center_x + c.radius);
    ey.add(c.center_y - c.radius);
    ey.add(c.center_y + c.radius);
  }
  for (const auto& n : plot.notes) {
    ex.add(n.x);
    ey.add(n.y);
  }
  Range rx = axis_range(plot.x, ex, "x");
  Range ry = axis_range(plot.y, ey, "y");
  if (plot.equal_aspect) {
    // Widen the axis with room to spare about its centre: equal data units per pixel.
    const double ux = (rx.hi - rx.lo) / pw, uy = (ry.hi - ry.lo) / ph;
    if (ux > uy) {
      const double c = 0.5 * (ry.lo + ry.hi), half = 0.5 * ux * ph;
      ry = {c - half, c + half};
    } else {
      const double c = 0.5 * (rx.lo + rx.hi), half = 0.5 * uy * pw;
      rx = {c - half, c + half};
    }
  }
  const double sx = pw / (rx.hi - rx.lo), sy = ph / (ry.hi - ry.lo);
  auto px = [&](double x) { return kLeft + (x - rx.lo) * sx; };
  auto py = [&](double y) { return kTop + ph - (y - ry.lo) * sy; };

  auto ticks_in = [](const Range& r, int target) {
    std::vector<double> out;
    const double eps = 1e-9 * (r.hi - r.lo);
    for (double t : nice_ticks(r.lo, r.hi, target))
      if (t >= r.lo - eps && t <= r.hi + eps) out.push_back(t);
    return out;
  };
  const auto xt = ticks_in(rx, std::max(3, static_cast<int>(pw / 90.0)));
  const auto yt = ticks_in(ry, std::max(3, static_cast<int>(ph / 60.0)));
  const double x_step = xt.size() > 1 ? xt[1] - xt[0] : rx.hi - rx.lo;
  const double y_step = yt.size() > 1 ? yt[1] - yt[0] : ry.hi - ry.lo;
  const double x_largest = std::max(std::abs(rx.lo), std::abs(rx.hi));
  const double y_largest = std::max(std::abs(ry.lo), std::abs(ry.hi));

  std::string svg;
  auto add = [&svg](const std::string& s) { svg += s + "\n"; };
  add(R"svg(<?xml version="1.0" encoding="UTF-8"?>)svg");
  add(fmt::format(R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="{0}" height="{1}" viewBox="0 0 {0} {1}" )svg"
                  R"svg(font-family="DejaVu Sans, Helvetica, Arial, sans-serif" font-size="12">)svg",
                  plot.width, plot.height));
  if (!plot.title.empty()) add(fmt::format("<title>{}</title>", xml_escape(plot.title)));
  add(fmt::format(R"svg(<rect x="0" y="0" width="{}" height="{}" fill="white"/>)svg", plot.width, plot.height));
  add(fmt::format(R"svg(<defs><clipPath id="plot-area"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath></defs>)svg",
                  num(kLeft), num(kTop), num(pw), num(ph)));
  if (!plot.title.empty())
    add(fmt::format(R"svg(<text class="title" x="{}" y="{}" text-anchor="middle" font-size="15" font-weight="bold">{}</text>)svg",
                    num(kLeft + 0.5 * pw), num(kTop - 16.0), xml_escape(plot.title)));

  // Grid, frame, ticks and labels.
  if (plot.grid) {
    add(R"svg(<g class="grid" stroke="#e3e3e3" stroke-width="1">)svg");
    for (double t : xt)
      add(fmt::format(R"svg(<line x1="{0}" y1="{1}" x2="{0}" y2="{2}"/>)svg", num(px(t)), num(kTop), num(kTop + ph)));
    for (double t : yt)
      add(fmt::format(R"svg(<line x1="{1}" y1="{0}" x2="{2}" y2="{0}"/>)svg", num(py(t)), num(kLeft), num(kLeft + pw)));
    add("</g>");
  }
  add(R"svg(<g class="axes" stroke="#222" stroke-width="1">)svg");
  add(fmt::format(R"svg(<rect x="{}" y="{}" width="{}" height="{}" fill="none"/>)svg", num(kLeft), num(kTop), num(pw),
                  num(ph)));
  for (double t : xt)
    add(fmt::format(R"svg(<line x1="{0}" y1="{1}" x2="{0}" y2="{2}"/>)svg", num(px(t)), num(kTop + ph), num(kTop + ph + 5)));
  for (double t : yt)
    add(fmt::format(R"svg(<line x1="{1}" y1="{0}" x2="{2}" y2="{0}"/>)svg", num(py(t)), num(kLeft - 5), num(kLeft)));
  add("</g>");
  add(R"svg(<g class="tick-labels" fill="#222">)svg");
  for (double t : xt)
    add(fmt::format(R"svg(<text class="tick-label" x="{}" y="{}" text-anchor="middle">{}</text>)svg", num(px(t)),
                    num(kTop + ph + 19), xml_escape(tick_text(t, x_step, x_largest))));
  for (double t : yt)
    add(fmt::format(R"svg(<text class="tick-label" x="{}" y="{}" text-anchor="end">{}</text>)svg", num(kLeft - 8),
                    num(py(t) + 4), xml_escape(tick_text(t, y_step, y_largest))));
  add("</g>");
  add(fmt::format(R"svg(<text class="x-label" x="{}" y="{}" text-anchor="middle" font-size="13">{}</text>)svg",
                  num(kLeft + 0.5 * pw), num(height - 14), xml_escape(axis_title(plot.x))));
  const double yl_x = 20.0, yl_y = kTop + 0.5 * ph;
  add(fmt::format(R"svg(<text class="y-label" x="{0}" y="{1}" text-anchor="middle" font-size="13" )svg"
                  R"svg(transform="rotate(-90 {0} {1})">{2}</text>)svg",
                  num(yl_x), num(yl_y), xml_escape(axis_title(plot.y))));

  // Series and circles without a colour take the next one of the palette.
  size_t next_colour = 0;
  auto colour_of = [&](const std::string& given) {
    return given.empty() ? palette_colour(next_colour++) : given;
  };
  struct LegendEntry {
    std::string label, colour;
    bool line, marker, dashed;
  };
  std::vector<LegendEntry> legend;

  // Circles.
  for (const auto& c : plot.circles) {
    const std::string colour = colour_of(c.color);
    const std::string dash = c.dashed ? R"svg( stroke-dasharray="6 4")svg" : "";
    const double rpx = c.radius * sx, rpy = c.radius * sy;
    if (std::abs(rpx - rpy) <= 1e-9 * std::max(rpx, rpy))
      add(fmt::format(R"svg(<circle class="shape-circle" cx="{}" cy="{}" r="{}" fill="none" stroke="{}" stroke-width="{}"{} )svg"
                      R"svg(clip-path="url(#plot-area)"/>)svg",
                      num(px(c.center_x)), num(py(c.center_y)), num(rpx), colour, c.line_width, dash));
    else
      add(fmt::format(R"svg(<ellipse class="shape-circle" cx="{}" cy="{}" rx="{}" ry="{}" fill="none" stroke="{}" )svg"
                      R"svg(stroke-width="{}"{} clip-path="url(#plot-area)"/>)svg",
                      num(px(c.center_x)), num(py(c.center_y)), num(rpx), num(rpy), colour, c.line_width, dash));
    if (!c.label.empty()) legend.push_back({c.label, colour, true, false, c.dashed});
  }

  // Series: error bars, line, markers.
  for (const auto& s : plot.series) {
    const std::string colour = colour_of(s.color);
    add(fmt::format(R"svg(<g class="series" data-label="{}">)svg", xml_escape(s.label)));
    if (!s.y_error.empty())
      for (size_t i = 0; i < s.y.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || s.y_error[i] <= 0.0) continue;
        const double x = px(s.x[i]), y0 = py(s.y[i] - s.y_error[i]), y1 = py(s.y[i] + s.y_error[i]);
        add(fmt::format(R"svg(<path class="error-bar" d="M{0} {1}V{2}M{3} {1}H{4}M{3} {2}H{4}" stroke="{5}" )svg"
                        R"svg(stroke-width="1.2" fill="none" clip-path="url(#plot-area)"/>)svg",
                        num(x), num(y0), num(y1), num(x - 4), num(x + 4), colour));
      }
    if (s.line) {
      std::string d;
      bool pen_down = false;
      for (size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
          pen_down = false;
          continue;
        }
        d += fmt::format("{}{} {}", pen_down ? "L" : "M", num(px(s.x[i])), num(py(s.y[i])));
        pen_down = true;
      }
      if (!d.empty())
        add(fmt::format(R"svg(<path class="line" d="{}" fill="none" stroke="{}" stroke-width="{}" )svg"
                        R"svg(stroke-linejoin="round"{} clip-path="url(#plot-area)"/>)svg",
                        d, colour, s.line_width, s.dashed ? R"svg( stroke-dasharray="6 4")svg" : ""));
    }
    if (s.points)
      for (size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        add(fmt::format(R"svg(<circle class="point" cx="{}" cy="{}" r="{}" fill="{}" stroke="white" stroke-width="0.8"/>)svg",
                        num(px(s.x[i])), num(py(s.y[i])), s.marker_radius, colour));
      }
    add("</g>");
    if (!s.label.empty()) legend.push_back({s.label, colour, s.line, s.points, s.dashed});
  }

  for (const auto& n : plot.notes)
    add(fmt::format(R"svg(<text class="note" x="{}" y="{}" font-size="11" fill="#333">{}</text>)svg", num(px(n.x) + 4),
                    num(py(n.y) - 4), xml_escape(n.text)));

  // Legend: a box in a corner of the plot area.
  if (plot.legend && !legend.empty()) {
    size_t longest = 0;
    for (const auto& e : legend) longest = std::max(longest, display_length(e.label));
    const double row = 18.0, box_w = 46.0 + 6.6 * static_cast<double>(longest), box_h = 8.0 + row * static_cast<double>(legend.size());
    const bool right = plot.legend_position == LegendPosition::TopRight ||
                       plot.legend_position == LegendPosition::BottomRight;
    const bool top = plot.legend_position == LegendPosition::TopRight || plot.legend_position == LegendPosition::TopLeft;
    const double bx = right ? kLeft + pw - box_w - 8 : kLeft + 8;
    const double by = top ? kTop + 8 : kTop + ph - box_h - 8;
    add(R"svg(<g class="legend">)svg");
    add(fmt::format(R"svg(<rect x="{}" y="{}" width="{}" height="{}" fill="white" fill-opacity="0.85" stroke="#999"/>)svg",
                    num(bx), num(by), num(box_w), num(box_h)));
    for (size_t i = 0; i < legend.size(); ++i) {
      const auto& e = legend[i];
      const double y = by + 4 + row * (static_cast<double>(i) + 0.5);
      if (e.line)
        add(fmt::format(R"svg(<line x1="{0}" y1="{2}" x2="{1}" y2="{2}" stroke="{3}" stroke-width="2"{4}/>)svg", num(bx + 8),
                        num(bx + 32), num(y), e.colour, e.dashed ? R"svg( stroke-dasharray="6 4")svg" : ""));
      if (e.marker)
        add(fmt::format(R"svg(<circle class="legend-marker" cx="{}" cy="{}" r="3.5" fill="{}"/>)svg", num(bx + 20), num(y),
                        e.colour));
      add(fmt::format(R"svg(<text x="{}" y="{}">{}</text>)svg", num(bx + 40), num(y + 4), xml_escape(e.label)));
    }
    add("</g>");
  }
  add("</svg>");
  return svg;
}

}  // namespace slender::io::detail
