#pragma once
/// Plain-SVG line and scatter plots for the experiments and reports (no dependencies). Private
/// to io: the reports' plots reach the other modules and the CLI as SVG text.
///
/// A Plot holds a title, two linear axes (label and unit, range fixed or from the data widened
/// to "nice" 1-2-5 ticks), any number of series (markers, a line, vertical error bars), circles
/// in data coordinates (e.g. a fitted C), text notes and a legend. equal_aspect makes one data
/// unit equally long on both axes, so shapes and circles are drawn true to scale.
/// render_svg() returns a standalone SVG document (UTF-8). Elements carry classes for styling
/// and tests: `point` (one <circle> per finite data point), `line` (one <path> per series with
/// a line), `error-bar` (one <path> per point with an error), `shape-circle`, `legend`, `title`,
/// `x-label`, `y-label`, `tick-label`.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace slender::io::detail {

/// One data series, in data coordinates.
struct PlotSeries {
  std::string label;  ///< legend entry; empty: not in the legend
  /// Points; x and y have equal size. A point with a non-finite coordinate is skipped and
  /// breaks the line there.
  std::vector<double> x, y;
  /// Optional ± half-length of a vertical error bar per point (empty, or the size of y; 0: none).
  std::vector<double> y_error;
  bool points = true;  ///< a marker per point
  bool line = false;   ///< a line through the points, in order
  bool dashed = false;
  std::string color;  ///< any SVG colour; empty: the next colour of the palette
  double marker_radius = 3.5;  ///< [px]
  double line_width = 1.5;     ///< [px]
};

/// A circle in data coordinates (drawn as an ellipse unless equal_aspect).
struct PlotCircle {
  double center_x = 0.0;
  double center_y = 0.0;
  double radius = 0.0;  ///< ≥ 0, in data units
  std::string label;    ///< legend entry; empty: none
  std::string color;    ///< empty: the next colour of the palette
  bool dashed = true;
  double line_width = 1.2;  ///< [px]
};

/// A text note anchored at a point in data coordinates.
struct PlotNote {
  double x = 0.0;
  double y = 0.0;
  std::string text;
};

struct PlotAxis {
  std::string label;  ///< e.g. "cable angle θ"
  std::string unit;   ///< e.g. "°": drawn as "cable angle θ [°]"; empty: no brackets
  /// Fixed range; NaN (default): from the data (circles and error bars included), padded and
  /// widened to nice ticks. Either end may be fixed alone.
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
};

enum class LegendPosition { TopRight, TopLeft, BottomRight, BottomLeft };

struct Plot {
  std::string title;
  PlotAxis x;
  PlotAxis y;
  std::vector<PlotSeries> series;
  std::vector<PlotCircle> circles;
  std::vector<PlotNote> notes;
  /// One data unit as long on both axes: the axis with room to spare is widened about its centre.
  bool equal_aspect = false;
  bool grid = true;
  bool legend = true;  ///< drawn when some series or circle has a label
  LegendPosition legend_position = LegendPosition::TopRight;
  int width = 720;   ///< [px], ≥ 200
  int height = 480;  ///< [px], ≥ 150
};

/// Renders the plot as an SVG document.
/// @throws InvalidArgument for mismatched x/y/y_error sizes, a negative or non-finite radius
///   or error, a fixed range with min ≥ max, or a size below the minimum.
std::string render_svg(const Plot& plot);

/// Ticks at multiples of a 1-2-5 step covering [lo, hi] with about target_count ticks: the first
/// is ≤ lo and the last ≥ hi. @pre lo < hi, both finite, target_count ≥ 2.
std::vector<double> nice_ticks(double lo, double hi, int target_count = 6);

/// The i-th colour of the palette used for series without a colour (it repeats after ten),
/// to match other elements to a series.
std::string palette_colour(size_t index);

/// Escapes &, <, >, " and ' for SVG/XML text and attributes.
std::string xml_escape(const std::string& text);

}  // namespace slender::io::detail
