// Plots written as SVG text (no libraries). A cost-against-error plot: one panel per knob,
// cost on x, error on y, each point labelled with its setting, the Pareto front (the points
// that no other point beats in both cost and error) filled and joined by a line. And a curve
// figure: series of (x, y) against fixed axes, with shaded bands and vertical marks.
#pragma once

#include <string>
#include <vector>

namespace shizuku {
namespace bench {

struct PlotPoint {
  std::string label;  ///< the setting, e.g. "60 Hz"
  double cost;
  double error;
  bool pareto;  ///< on the front (see ParetoFront)
};

struct PlotPanel {
  std::string title;   ///< the knob
  std::string x_unit;  ///< cost axis label
  std::string y_unit;  ///< error axis label
  std::vector<PlotPoint> points;
};

/// Marks each point's `pareto`: true when no other point has cost <= and error <= with one
/// of them strictly less (lower is better for both).
void ParetoFront(std::vector<PlotPoint>* points);

/// The whole figure: panels in a grid of `columns`, with a title line.
std::string ParetoSvg(const std::string& title, const std::vector<PlotPanel>& panels, int columns);

/// A curve figure (`shizuku-bench chemistry`'s titration): linear axes over given ranges,
/// series drawn as lines or as points, shaded bands across the panel between two y values,
/// and dashed vertical marks.
struct CurveSeries {
  std::string label;  ///< in the legend
  std::string color;  ///< SVG colour, "#d62728"
  bool line;          ///< a polyline through the points; else a circle at each
  double size;        ///< px: the line's width, or the circles' radius
  bool filled;        ///< circles: filled, else a ring
  std::vector<double> x, y;
};

/// A band from y0 to y1 filled with a vertical gradient from `color_low` (at y0) to
/// `color_high` (at y1), pale.
struct CurveBand {
  std::string label;
  double y0, y1;
  std::string color_low, color_high;
};

/// A dashed vertical line at x, labelled at its foot (left of it).
struct CurveMark {
  std::string label;
  double x;
};

struct CurvePanel {
  std::string title;
  std::string x_unit, y_unit;
  double x_lo, x_hi, y_lo, y_hi;
  std::vector<CurveSeries> series;
  std::vector<CurveBand> bands;
  std::vector<CurveMark> marks;
};

/// The whole figure: panels in a grid of `columns`, a title line and a note under it.
std::string CurveSvg(const std::string& title, const std::string& note,
                     const std::vector<CurvePanel>& panels, int columns);

}  // namespace bench
}  // namespace shizuku
