#pragma once
// Minimal dependency-free SVG line plots for experiment results (time series, a few series per
// panel, stacked panels sharing the time axis).
#include <string>
#include <vector>

namespace dronebee::experiments {

struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  std::string color;  // any SVG colour
};

struct Panel {
  std::string y_label;
  std::vector<Series> series;
};

/// Writes the panels stacked vertically to `path`; throws std::runtime_error if it cannot.
void writeSvgPlot(const std::string& path, const std::string& title, const std::string& x_label,
                  const std::vector<Panel>& panels);

}  // namespace dronebee::experiments
