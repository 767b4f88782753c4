// A cost-against-error plot written as SVG text (no libraries): one panel per knob, cost on
// x, error on y, each point labelled with its setting, the Pareto front (the points that no
// other point beats in both cost and error) filled and joined by a line.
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

}  // namespace bench
}  // namespace shizuku
